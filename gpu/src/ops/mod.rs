//! The GPU twins of `swatch_core`'s ops. Each function records its dispatches into a
//! command encoder and returns; nothing is read back. Sizes and array lengths are checked
//! before anything is recorded, so a bad call is a [`GpuError::Shape`], never a device error.
//!
//! Arrays follow the CPU layout: channel-major `c × h × w`, weights in
//! [`swatch_core::prior::Layout`] order (each layer's weight, then its bias).

pub mod activation;
pub mod adam;
pub mod depthwise;
pub mod pointwise;
pub mod prior;
pub(crate) mod reduce;
pub mod render;

use crate::GpuArray;
use crate::error::GpuError;

/// Checks that `array` holds at least `len` values.
pub(crate) fn need(array: &GpuArray, len: usize, what: &str) -> Result<(), GpuError> {
    if array.len() < len {
        return Err(GpuError::Shape(format!(
            "{what} holds {} values, needs {len}",
            array.len()
        )));
    }
    Ok(())
}

/// Converts a size or offset to the `u32` the shaders index with.
pub(crate) fn u32_of(v: usize, what: &str) -> Result<u32, GpuError> {
    u32::try_from(v).map_err(|_| GpuError::Shape(format!("{what} = {v} does not fit in 32 bits")))
}

/// `a · b`, or a shape error when it overflows.
pub(crate) fn mul(a: usize, b: usize, what: &str) -> Result<usize, GpuError> {
    a.checked_mul(b)
        .ok_or_else(|| GpuError::Shape(format!("{what} overflows")))
}
