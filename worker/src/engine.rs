//! The one place where a capture's engine is chosen, so that the GPU engine (issue 3) plugs in
//! here and nowhere else.

use std::sync::Arc;

use swatch_core::{Architecture, Tensor};
use swatch_optim::engine::{CpuEngine, Engine, OptimState};
use swatch_optim::{GramLoss, LossError, Vgg};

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
#[derive(Debug, thiserror::Error)]
pub enum MakeEngineError {
    /// `gpu` was asked for and this build has no GPU engine.
    #[error("GPU engine not available in this build")]
    GpuUnavailable,
    /// The loss could not be prepared against the photo.
    #[error("cannot prepare the loss: {0}")]
    Loss(#[from] LossError),
}

/// True when this build can run captures on `device`.
pub fn device_available(device: Device) -> bool {
    match device {
        Device::Auto | Device::Cpu => true,
        Device::Gpu => false,
    }
}

/// The engine for `problem` on `device`: `auto` and `cpu` give the CPU engine; `gpu` is an
/// error until the GPU engine exists (then `auto` should prefer it where an adapter is found).
pub fn make_engine(device: Device, problem: Problem) -> Result<Box<dyn Engine>, MakeEngineError> {
    match device {
        Device::Auto | Device::Cpu => {
            let loss = GramLoss::new(problem.vgg, &problem.photo)?;
            Ok(Box::new(CpuEngine::new(
                problem.arch,
                problem.inputs,
                loss,
                problem.state,
            )))
        }
        Device::Gpu => Err(MakeEngineError::GpuUnavailable),
    }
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
    fn auto_and_cpu_give_the_cpu_engine() {
        for d in [Device::Auto, Device::Cpu] {
            assert!(device_available(d));
            assert_eq!(make_engine(d, problem()).unwrap().name(), "cpu");
        }
    }

    #[test]
    fn gpu_is_refused_with_a_clear_message() {
        assert!(!device_available(Device::Gpu));
        let err = make_engine(Device::Gpu, problem()).err().unwrap();
        assert_eq!(err.to_string(), "GPU engine not available in this build");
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
