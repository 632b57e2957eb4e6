//! The one place where a capture's engine is chosen, shared by the worker and the CLI.
//!
//! `auto` takes the GPU engine when a real GPU adapter exists (never a software one such as
//! llvmpipe/lavapipe) and the CPU engine otherwise; `gpu` makes the absence an error; `cpu`
//! never opens a device. The GPU context is opened once per process and shared.

use std::sync::{Arc, OnceLock};

use swatch_core::{Architecture, Tensor};
use swatch_optim::engine::{CpuEngine, Engine, OptimState};
use swatch_optim::{GramLoss, LossError, Vgg};

use crate::ops::conv3x3::Precision;
use crate::vgg::VggOptions;
use crate::{DevicePreference, GpuContext, GpuEngine, GpuError};

/// Why no engine could be made.
#[derive(Debug, thiserror::Error)]
pub enum EngineChoiceError {
    /// `gpu` was asked for and no real GPU adapter could be opened.
    #[error("GPU engine not available: {0}")]
    GpuUnavailable(String),
    /// The GPU engine could not be set up on the adapter.
    #[error("cannot set up the GPU engine: {0}")]
    Gpu(#[from] GpuError),
    /// The loss could not be prepared against the photo.
    #[error("cannot prepare the loss: {0}")]
    Loss(#[from] LossError),
}

static CONTEXT: OnceLock<Result<Arc<GpuContext>, String>> = OnceLock::new();

/// The process's context on a real GPU, opened on first use, or why there is none.
pub fn shared_gpu_context() -> Result<Arc<GpuContext>, String> {
    CONTEXT
        .get_or_init(|| match GpuContext::new(DevicePreference::Gpu) {
            Ok(Some(ctx)) => Ok(Arc::new(ctx)),
            Ok(None) => Err("no GPU adapter found".into()),
            Err(e) => Err(e.to_string()),
        })
        .clone()
}

/// True when captures can run on `device` here (`gpu` needs a real adapter).
pub fn device_available(device: DevicePreference) -> bool {
    match device {
        DevicePreference::Auto | DevicePreference::Cpu => true,
        DevicePreference::Gpu => shared_gpu_context().is_ok(),
    }
}

/// The engine for `inputs` (`N × R × R`) against `photo` (`3 × h × w` in [0, 1]) on
/// `device`, starting from `state`, with the GPU's convolutions in f32.
pub fn make_engine(
    device: DevicePreference,
    arch: Architecture,
    inputs: Tensor<f32>,
    photo: &Tensor<f32>,
    vgg: Arc<Vgg<f32>>,
    state: OptimState,
) -> Result<Box<dyn Engine>, EngineChoiceError> {
    make_engine_with(device, Precision::F32, arch, inputs, photo, vgg, state)
}

/// [`make_engine`] with the GPU engine's convolutions in `precision` (the CPU engine is
/// always f32). A GPU without f16 arithmetic is an error for `gpu` and takes the CPU
/// engine for `auto`.
pub fn make_engine_with(
    device: DevicePreference,
    precision: Precision,
    arch: Architecture,
    inputs: Tensor<f32>,
    photo: &Tensor<f32>,
    vgg: Arc<Vgg<f32>>,
    state: OptimState,
) -> Result<Box<dyn Engine>, EngineChoiceError> {
    let cpu = |inputs, state| -> Result<Box<dyn Engine>, EngineChoiceError> {
        let loss = GramLoss::new(Arc::clone(&vgg), photo)?;
        Ok(Box::new(CpuEngine::new(arch, inputs, loss, state)))
    };
    let options = VggOptions {
        precision,
        ..VggOptions::default()
    };
    let gpu = |ctx, state| GpuEngine::with_options(ctx, arch, &inputs, photo, &vgg, state, options);
    match device {
        DevicePreference::Cpu => cpu(inputs, state),
        DevicePreference::Gpu => {
            let ctx = shared_gpu_context().map_err(EngineChoiceError::GpuUnavailable)?;
            Ok(Box::new(gpu(ctx, state)?))
        }
        DevicePreference::Auto => match shared_gpu_context() {
            Ok(ctx) => match gpu(ctx, state.clone()) {
                Ok(engine) => Ok(Box::new(engine)),
                // A GPU that cannot take this capture (memory, limits): the CPU still can.
                Err(_) => cpu(inputs, state),
            },
            Err(_) => cpu(inputs, state),
        },
    }
}

/// Why maps could not be made.
#[derive(Debug, thiserror::Error)]
pub enum MapsChoiceError {
    /// `gpu` was asked for and no real GPU adapter could be opened.
    #[error("GPU engine not available: {0}")]
    GpuUnavailable(String),
    /// Synthesis failed on the CPU.
    #[error(transparent)]
    Cpu(#[from] swatch_core::maps::MapsError),
    /// Synthesis failed on the GPU.
    #[error(transparent)]
    Gpu(#[from] crate::synth::SynthError),
}

/// The material's 5 maps at `size` on `device`: the GPU when asked or, for `auto`, when a
/// real one exists (falling back to the CPU if the device fails); the CPU otherwise.
pub fn maps_at(
    device: DevicePreference,
    material: &swatch_core::Material,
    size: usize,
    images: &swatch_core::patterns::ImageInputs,
) -> Result<Tensor<f32>, MapsChoiceError> {
    let gpu = |ctx: Arc<GpuContext>| {
        crate::synth::maps_at(&ctx, material, size, images, Default::default())
    };
    match device {
        DevicePreference::Cpu => Ok(swatch_core::maps::maps_at(material, size, images)?),
        DevicePreference::Gpu => {
            let ctx = shared_gpu_context().map_err(MapsChoiceError::GpuUnavailable)?;
            Ok(gpu(ctx)?)
        }
        DevicePreference::Auto => match shared_gpu_context().map(gpu) {
            Ok(Ok(maps)) => Ok(maps),
            // Bad sizes and patterns are the caller's error on either engine.
            Ok(Err(
                e @ (crate::synth::SynthError::Size(_) | crate::synth::SynthError::Pattern(_)),
            )) => Err(e.into()),
            Ok(Err(crate::synth::SynthError::Gpu(_))) | Err(_) => {
                Ok(swatch_core::maps::maps_at(material, size, images)?)
            }
        },
    }
}
