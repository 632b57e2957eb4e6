//! The engines that run a capture: one interface, [`Engine`]; [`CpuEngine`] here, the GPU
//! engine in `swatch-gpu`. What an engine is made from is a [`Problem`]; who makes it is an
//! [`EngineMaker`] ([`CpuMaker`] here, the device choice of `swatch_gpu::engines` there).

mod cpu;
mod device;

pub use cpu::{CpuEngine, CpuMaker};
pub use device::{Device, DeviceParseError};

use std::sync::Arc;

use serde::{Deserialize, Serialize};
use swatch_core::guide::Guide;
use swatch_core::{Architecture, Tensor};

use crate::adam::{Adam, AdamConfig};
use crate::pipeline::LossTerms;
use crate::vgg::Vgg;

/// Everything that changes while optimising: enough to resume a capture exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OptimState {
    /// Prior weights followed by height scale H, light scale S and specular level F0.
    pub params: Vec<f32>,
    /// Adam's moments and step.
    pub adam: Adam,
}

impl OptimState {
    /// Iterations done so far.
    pub fn iteration(&self) -> u64 {
        self.adam.step
    }

    /// Checks that this state fits a problem of `want` parameters: the parameters and both of
    /// Adam's moments have that length.
    pub fn check_len(&self, want: usize) -> Result<(), EngineError> {
        let lens = [self.params.len(), self.adam.m.len(), self.adam.v.len()];
        match lens.into_iter().find(|&got| got != want) {
            Some(got) => Err(EngineError::StateMismatch { want, got }),
            None => Ok(()),
        }
    }
}

/// One recorded loss value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LossRecord {
    /// 1-based iteration whose loss (before its update) this is.
    pub iteration: u64,
    /// The terms.
    #[serde(flatten)]
    pub terms: LossTerms,
}

/// Runs optimisation steps for one capture.
pub trait Engine: Send {
    /// Short name for logs ("cpu", "gpu").
    fn name(&self) -> &'static str;
    /// Runs `n` iterations, appending the losses it observed to `history` (the CPU engine
    /// sees every iteration's; a GPU engine only reads back the last one).
    fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError>;
    /// Iterations done so far (no read-back).
    fn iteration(&self) -> u64;
    /// The current state; an error when it cannot be read (never an older state instead).
    fn state(&self) -> Result<OptimState, EngineError>;
    /// The current parameters alone (a device engine reads back less than [`Engine::state`]).
    fn params(&self) -> Result<Vec<f32>, EngineError> {
        self.state().map(|s| s.params)
    }
    /// Replaces the state (to resume from a checkpoint); a state of the wrong size is refused.
    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError>;
    /// The loss at the current parameters, the state left as it was. The default runs one
    /// iteration (whose recorded loss is the one before its update) and puts the state back.
    fn evaluate(&mut self) -> Result<LossTerms, EngineError> {
        let state = self.state()?;
        let terms = self.run(1, &mut Vec::new());
        self.set_state(state)?;
        terms
    }
}

/// Everything an engine needs to optimise one capture.
pub struct Problem {
    /// The prior's architecture (its input count is the pattern count).
    pub arch: Architecture,
    /// The input patterns, `N × R × R`.
    pub inputs: Tensor<f32>,
    /// The target photo, `3 × R × R` in [0, 1].
    pub photo: Tensor<f32>,
    /// The texture loss's network (shared by every capture of a process).
    pub vgg: Arc<Vgg<f32>>,
    /// The starting state.
    pub state: OptimState,
    /// Guide maps of an edit, each adding `λe · (TD + 0.1·L1₃₂)(map, guide)` to the loss
    /// (none for a capture).
    pub guides: Vec<Guide>,
    /// How the photo term weighs its parts (see [`crate::loss::PhotoTerm`]).
    pub photo_term: crate::loss::PhotoTerm,
    /// Whether the specular level is optimised; when not, its gradient is zero, so Adam
    /// leaves it where the state holds it (see [`crate::capture::fits_specular`]).
    pub fit_specular: bool,
}

/// Makes the engine for a problem (the CPU one, or whichever a device choice picks).
pub trait EngineMaker {
    /// The engine for `problem`.
    fn make(&self, problem: Problem) -> Result<Box<dyn Engine>, EngineError>;
}

/// Errors of an engine.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// A state whose size does not match the problem.
    #[error("state has {got} values where the problem needs {want}")]
    StateMismatch {
        /// Expected count.
        want: usize,
        /// Count given.
        got: usize,
    },
    /// The loss could not be evaluated.
    #[error(transparent)]
    Loss(#[from] crate::loss::LossError),
    /// The problem is one this engine cannot take (shapes, sizes).
    #[error("invalid problem: {0}")]
    Invalid(String),
    /// The device asked for is not there (no real GPU adapter).
    #[error("GPU engine not available: {0}")]
    Unavailable(String),
    /// The device running the engine failed (a GPU error, a lost device, a failed read-back).
    #[error("device error: {0}")]
    Device(String),
    /// The loss stopped being a number.
    #[error("the loss became non-finite at iteration {0}")]
    NonFinite(u64),
}

impl EngineError {
    /// True when trying again cannot help: the problem itself is wrong or diverges. A device
    /// that failed or is missing, or a state that did not fit, may do better on another try.
    pub fn is_permanent(&self) -> bool {
        matches!(
            self,
            EngineError::Loss(_) | EngineError::Invalid(_) | EngineError::NonFinite(_)
        )
    }
}

/// A fresh optimisation state: the seeded initial weights, H = 10, S = 1 and F0 = 0.04
/// (SPEC.md's, where F0 stays fixed).
pub fn initial_state(arch: &Architecture, seed: u64) -> OptimState {
    let mut params = swatch_core::prior::init_weights(arch, seed);
    params.push(INITIAL_HEIGHT_SCALE);
    params.push(INITIAL_LIGHT_SCALE);
    params.push(crate::pipeline::specular_param(
        swatch_core::render::DEFAULT_SPECULAR,
    ));
    let n = params.len();
    OptimState {
        params,
        adam: Adam::new(n, AdamConfig::default()),
    }
}

/// Height scale H at the start (SPEC.md).
pub const INITIAL_HEIGHT_SCALE: f32 = 10.0;
/// Light scale S at the start (SPEC.md).
pub const INITIAL_LIGHT_SCALE: f32 = 1.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_is_checked_in_every_length() {
        let arch = Architecture::default();
        let s = initial_state(&arch, 0);
        let n = s.params.len();
        assert!(s.check_len(n).is_ok());
        assert!(s.check_len(n + 1).is_err());
        for cut in 0..3 {
            let mut bad = s.clone();
            match cut {
                0 => drop(bad.params.pop()),
                1 => drop(bad.adam.m.pop()),
                _ => drop(bad.adam.v.pop()),
            }
            assert!(
                matches!(bad.check_len(n), Err(EngineError::StateMismatch { got, .. }) if got == n - 1),
                "cut {cut}"
            );
        }
    }
}
