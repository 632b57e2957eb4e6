//! The one place where the worker chooses a capture's engine (through
//! `swatch_gpu::engines`, which the CLI uses too).

use std::sync::Arc;

use swatch_core::{Architecture, Tensor};
use swatch_gpu::DevicePreference;
use swatch_gpu::ops::conv3x3::Precision;
use swatch_optim::Vgg;
use swatch_optim::engine::{Engine, OptimState};

use crate::Device;

/// Everything an engine needs to optimise one capture.
pub struct Problem {
    /// The prior's architecture (its input count is the pattern count).
    pub arch: Architecture,
    /// The input patterns, `N × R × R`.
    pub inputs: Tensor<f32>,
    /// The target photo, `3 × R × R` in [0, 1].
    pub photo: Tensor<f32>,
    /// The texture loss's network, shared by every job of the worker.
    pub vgg: Arc<Vgg<f32>>,
    /// The starting state (fresh, or a checkpoint's).
    pub state: OptimState,
}

/// Why no engine could be made.
pub type MakeEngineError = swatch_gpu::engines::EngineChoiceError;

/// The GPU crate's name for a worker's device setting.
pub(crate) fn preference(device: Device) -> DevicePreference {
    match device {
        Device::Auto => DevicePreference::Auto,
        Device::Cpu => DevicePreference::Cpu,
        Device::Gpu => DevicePreference::Gpu,
    }
}

/// True when this machine can run captures on `device` (`gpu` needs a real GPU adapter).
pub fn device_available(device: Device) -> bool {
    swatch_gpu::engines::device_available(preference(device))
}

/// The engine for `problem` on `device`: `cpu` gives the CPU engine, `gpu` the GPU engine
/// (an error without a real adapter), `auto` the GPU engine where a real adapter exists and
/// the CPU engine otherwise (software adapters such as lavapipe are never taken).
pub fn make_engine(device: Device, problem: Problem) -> Result<Box<dyn Engine>, MakeEngineError> {
    make_engine_with(device, Precision::F32, problem)
}

/// [`make_engine`] with the GPU engine's VGG convolutions in `precision` (the CPU engine is
/// always f32).
pub fn make_engine_with(
    device: Device,
    precision: Precision,
    problem: Problem,
) -> Result<Box<dyn Engine>, MakeEngineError> {
    swatch_gpu::engines::make_engine_with(
        preference(device),
        precision,
        problem.arch,
        problem.inputs,
        &problem.photo,
        problem.vgg,
        problem.state,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use swatch_core::patterns::{self, MaterialClass};
    use swatch_optim::engine::initial_state;
    use swatch_optim::vgg::VggArch;

    fn problem() -> Problem {
        let specs = patterns::class_defaults(MaterialClass::Wood, 0);
        let inputs = patterns::generate_inputs(&specs, 32, &patterns::ImageInputs::new()).unwrap();
        let arch = Architecture {
            inputs: specs.len() as u16,
            ..Architecture::default()
        };
        Problem {
            arch,
            inputs,
            photo: Tensor::from_vec(3, 32, 32, vec![0.5; 3 * 32 * 32]),
            vgg: Arc::new(Vgg::random(VggArch::Vgg16, 0, [2; 5])),
            state: initial_state(&arch, 0),
        }
    }

    #[test]
    fn cpu_gives_the_cpu_engine_and_auto_the_gpu_one_only_on_a_real_gpu() {
        assert!(device_available(Device::Cpu));
        assert_eq!(make_engine(Device::Cpu, problem()).unwrap().name(), "cpu");
        let want = if device_available(Device::Gpu) {
            "gpu"
        } else {
            "cpu"
        };
        assert_eq!(make_engine(Device::Auto, problem()).unwrap().name(), want);
    }

    #[test]
    fn gpu_without_a_real_adapter_is_refused_with_a_clear_message() {
        match make_engine(Device::Gpu, problem()) {
            Ok(e) => assert_eq!(e.name(), "gpu"),
            Err(err) => {
                assert!(!device_available(Device::Gpu));
                assert!(
                    err.to_string().starts_with("GPU engine not available"),
                    "{err}"
                );
            }
        }
    }

    #[test]
    fn the_cpu_engine_ignores_the_gpu_precision() {
        let e = make_engine_with(Device::Cpu, Precision::F16, problem()).unwrap();
        assert_eq!(e.name(), "cpu");
    }

    #[test]
    fn a_photo_the_loss_cannot_take_is_an_error_not_a_panic() {
        let mut p = problem();
        p.photo = Tensor::from_vec(3, 8, 8, vec![0.5; 3 * 64]);
        assert!(matches!(
            make_engine(Device::Cpu, p),
            Err(MakeEngineError::Loss(_))
        ));
    }
}
