//! The one place where a capture's engine and a map synthesis's device are chosen, shared by
//! the worker and the CLI.
//!
//! `auto` takes the GPU when a real adapter exists (never a software one such as
//! llvmpipe/lavapipe) and the CPU otherwise; `gpu` makes the absence an error; `cpu` never
//! opens a device. The GPU context is opened once per process and shared.

use std::sync::{Arc, OnceLock};

use swatch_core::Tensor;
use swatch_core::maps::MapPlanes;
use swatch_optim::engine::{CpuEngine, Device, Engine, EngineError, EngineMaker, Problem};

use crate::ops::conv3x3::Precision;
use crate::vgg::VggOptions;
use crate::{GpuContext, GpuEngine, GpuError};

static CONTEXT: OnceLock<Result<Arc<GpuContext>, String>> = OnceLock::new();

/// The process's context on a real GPU, opened on first use, or why there is none.
pub fn shared_gpu_context() -> Result<Arc<GpuContext>, String> {
    CONTEXT
        .get_or_init(|| match GpuContext::new(Device::Gpu) {
            Ok(Some(ctx)) => Ok(Arc::new(ctx)),
            Ok(None) => Err("no GPU adapter found".into()),
            Err(e) => Err(e.to_string()),
        })
        .clone()
}

/// True when work can run on `device` here (`gpu` needs a real adapter).
pub fn device_available(device: Device) -> bool {
    match device {
        Device::Auto | Device::Cpu => true,
        Device::Gpu => shared_gpu_context().is_ok(),
    }
}

impl From<GpuError> for EngineError {
    /// Shapes and sizes the GPU cannot take are the problem's fault; the rest is the device's.
    fn from(e: GpuError) -> Self {
        match e {
            GpuError::Shape(_) | GpuError::Invalid(_) => EngineError::Invalid(e.to_string()),
            _ => EngineError::Device(e.to_string()),
        }
    }
}

/// The engine a device choice gives: [`EngineChoice::make`] is the only way the CLI and the
/// worker make one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EngineChoice {
    /// Where to run.
    pub device: Device,
    /// The GPU engine's VGG convolution arithmetic (the CPU engine is always f32).
    pub precision: Precision,
}

impl EngineMaker for EngineChoice {
    /// `cpu` gives the CPU engine, `gpu` the GPU engine (an error without a real adapter or
    /// when the adapter cannot take the problem), `auto` the GPU engine where it can and the
    /// CPU engine otherwise.
    fn make(&self, problem: Problem) -> Result<Box<dyn Engine>, EngineError> {
        let gpu = |context| GpuMaker {
            context,
            precision: self.precision,
        };
        let cpu = |p: Problem| -> Result<Box<dyn Engine>, EngineError> {
            Ok(Box::new(CpuEngine::for_problem(p)?))
        };
        match self.device {
            Device::Cpu => cpu(problem),
            Device::Gpu => {
                let ctx = shared_gpu_context().map_err(EngineError::Unavailable)?;
                gpu(ctx).make(problem)
            }
            Device::Auto => match shared_gpu_context() {
                Ok(ctx) => match gpu(ctx).engine(&problem) {
                    Ok(engine) => Ok(Box::new(engine)),
                    // A GPU that cannot take this capture (memory, limits, no f16): the CPU can.
                    Err(_) => cpu(problem),
                },
                Err(_) => cpu(problem),
            },
        }
    }
}

/// GPU engines on one given context: what [`EngineChoice`] uses for `gpu`, and what a
/// benchmark uses to run on an adapter of its choosing (a software one, for a dry run).
#[derive(Clone)]
pub struct GpuMaker {
    /// The device the engines run on.
    pub context: Arc<GpuContext>,
    /// The VGG convolution arithmetic.
    pub precision: Precision,
}

impl GpuMaker {
    /// The GPU engine for `problem`, or why this device cannot take it.
    pub fn engine(&self, p: &Problem) -> Result<GpuEngine, EngineError> {
        let options = VggOptions {
            precision: self.precision,
            ..VggOptions::default()
        };
        let engine = GpuEngine::with_options(
            self.context.clone(),
            p.arch,
            &p.inputs,
            &p.photo,
            &p.vgg,
            p.state.clone(),
            options,
            p.photo_term,
            &p.guides,
        )?;
        Ok(engine.fitting_specular(p.fit_specular))
    }
}

impl EngineMaker for GpuMaker {
    fn make(&self, problem: Problem) -> Result<Box<dyn Engine>, EngineError> {
        Ok(Box::new(self.engine(&problem)?))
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
    device: Device,
    material: &swatch_core::Material,
    size: usize,
    images: &swatch_core::patterns::ImageInputs,
) -> Result<Tensor<f32>, MapsChoiceError> {
    Ok(planes_at(device, material, size, images)?.to_tensor())
}

/// [`maps_at`] as planes (see `swatch_core::maps::MapPlanes`): what large maps are written
/// from, row by row.
pub fn planes_at(
    device: Device,
    material: &swatch_core::Material,
    size: usize,
    images: &swatch_core::patterns::ImageInputs,
) -> Result<MapPlanes, MapsChoiceError> {
    let gpu = |ctx: Arc<GpuContext>| {
        crate::synth::planes_at(&ctx, material, size, images, Default::default())
    };
    let cpu = || swatch_core::maps::planes_at(material, size, images);
    match device {
        Device::Cpu => Ok(cpu()?),
        Device::Gpu => {
            let ctx = shared_gpu_context().map_err(MapsChoiceError::GpuUnavailable)?;
            Ok(gpu(ctx)?)
        }
        Device::Auto => match shared_gpu_context().map(gpu) {
            Ok(Ok(maps)) => Ok(maps),
            // Bad sizes and patterns are the caller's error on either engine.
            Ok(Err(
                e @ (crate::synth::SynthError::Size(_) | crate::synth::SynthError::Pattern(_)),
            )) => Err(e.into()),
            Ok(Err(crate::synth::SynthError::Gpu(_))) | Err(_) => Ok(cpu()?),
        },
    }
}

/// Why a map could not be drawn on a device.
#[derive(Debug, thiserror::Error)]
pub enum DrawOnError {
    /// The maps could not be synthesised.
    #[error(transparent)]
    Maps(#[from] MapsChoiceError),
    /// The image could not be encoded.
    #[error(transparent)]
    Export(#[from] swatch_core::export::ExportError),
}

/// [`swatch_core::maps::draw`] with the synthesis on `device` (render jobs: large sizes).
pub fn draw_on(
    device: Device,
    material: &swatch_core::Material,
    images: &swatch_core::patterns::ImageInputs,
    request: &swatch_core::maps::MapRequest,
) -> Result<swatch_core::maps::EncodedMap, DrawOnError> {
    let planes = planes_at(device, material, request.size as usize, images)?;
    Ok(swatch_core::maps::encode_planes(
        material, &planes, request,
    )?)
}
