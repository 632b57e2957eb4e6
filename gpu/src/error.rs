//! The crate's one error type.

/// Everything that can go wrong on the GPU path.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// A real GPU was required and none was found (software adapters do not count).
    #[error("no GPU adapter found (adapters seen: {seen})")]
    NoAdapter {
        /// The adapters that were seen and passed over, for the message.
        seen: String,
    },
    /// The adapter refused to open a device.
    #[error("could not open the GPU device: {0}")]
    RequestDevice(#[from] wgpu::RequestDeviceError),
    /// A WGSL shader or its pipeline did not compile (a bug in this crate).
    #[error("shader {shader}, entry point {entry}: {message}")]
    Shader {
        /// Shader file name.
        shader: &'static str,
        /// Entry point.
        entry: &'static str,
        /// The compiler's message.
        message: String,
    },
    /// A buffer larger than the device can bind.
    #[error("a buffer of {bytes} bytes exceeds the device's storage binding limit of {limit}")]
    TooLarge {
        /// Requested size.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// A dispatch larger than the device allows.
    #[error("a dispatch of {groups} workgroups exceeds the device's limit")]
    TooManyWorkgroups {
        /// Requested workgroups.
        groups: usize,
    },
    /// Arrays or sizes that do not fit together.
    #[error("shape mismatch: {0}")]
    Shape(String),
    /// An argument outside its valid range (a step count of zero, a β outside [0, 1)).
    #[error("invalid argument: {0}")]
    Invalid(String),
    /// Mapping a buffer for reading failed.
    #[error("reading a buffer back failed: {0}")]
    Readback(String),
    /// Waiting for the device failed (lost device, timeout).
    #[error("waiting for the GPU failed: {0}")]
    Poll(#[from] wgpu::PollError),
    /// The device reported an error (validation, out of memory, lost).
    #[error("GPU device error: {0}")]
    Device(String),
}
