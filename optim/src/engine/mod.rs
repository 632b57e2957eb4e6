//! The engines that run a capture. One interface, [`Engine`]; the CPU implementation is
//! [`CpuEngine`] (a GPU one comes with the wgpu work).

mod cpu;

pub use cpu::CpuEngine;

use serde::{Deserialize, Serialize};

use crate::adam::{Adam, AdamConfig};
use crate::pipeline::LossTerms;

/// Everything that changes while optimising: enough to resume a capture exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OptimState {
    /// Prior weights followed by height scale H and light scale S.
    pub params: Vec<f32>,
    /// Adam's moments and step.
    pub adam: Adam,
}

impl OptimState {
    /// Iterations done so far.
    pub fn iteration(&self) -> u64 {
        self.adam.step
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
    /// The current state.
    fn state(&self) -> OptimState;
    /// Replaces the state (to resume from a checkpoint).
    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError>;
}

/// Errors of an engine.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// A state whose size does not match the problem.
    #[error("state has {got} parameters, the problem needs {want}")]
    StateMismatch {
        /// Expected count.
        want: usize,
        /// Count given.
        got: usize,
    },
    /// The loss could not be evaluated.
    #[error(transparent)]
    Loss(#[from] crate::loss::LossError),
    /// The device running the engine failed (a GPU error, a lost device).
    #[error("device error: {0}")]
    Device(String),
    /// The loss stopped being a number.
    #[error("the loss became non-finite at iteration {0}")]
    NonFinite(u64),
}

/// A fresh optimisation state: the seeded initial weights, H = 10, S = 1.
pub fn initial_state(arch: &swatch_core::Architecture, seed: u64) -> OptimState {
    let mut params = swatch_core::prior::init_weights(arch, seed);
    params.push(INITIAL_HEIGHT_SCALE);
    params.push(INITIAL_LIGHT_SCALE);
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
