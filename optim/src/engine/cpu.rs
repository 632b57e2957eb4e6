//! The CPU engine: the pipeline of [`crate::pipeline`] in `f32`, with gemm and rayon doing
//! the heavy work inside the VGG.

use swatch_core::{Architecture, Tensor};

use super::{Engine, EngineError, LossRecord, OptimState};
use crate::loss::GramLoss;
use crate::pipeline::{self, LossTerms};

/// Optimises one capture on the CPU.
pub struct CpuEngine {
    arch: Architecture,
    inputs: Tensor<f32>,
    loss: GramLoss<f32>,
    state: OptimState,
}

impl CpuEngine {
    /// An engine for `inputs` (N × R × R) against the loss `loss`, starting from `state`.
    pub fn new(
        arch: Architecture,
        inputs: Tensor<f32>,
        loss: GramLoss<f32>,
        state: OptimState,
    ) -> Self {
        Self {
            arch,
            inputs,
            loss,
            state,
        }
    }
}

impl Engine for CpuEngine {
    fn name(&self) -> &'static str {
        "cpu"
    }

    fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError> {
        let mut last = LossTerms {
            total: f64::NAN,
            td: f64::NAN,
            l1: f64::NAN,
        };
        for _ in 0..n {
            let (terms, grad) = pipeline::loss_and_grad(
                &self.arch,
                &self.state.params,
                &self.inputs,
                &mut self.loss,
            )?;
            let iteration = self.state.adam.step + 1;
            if !terms.total.is_finite() || grad.iter().any(|g| !g.is_finite()) {
                return Err(EngineError::NonFinite(iteration));
            }
            self.state.adam.update(&mut self.state.params, &grad);
            history.push(LossRecord { iteration, terms });
            last = terms;
        }
        Ok(last)
    }

    fn state(&self) -> OptimState {
        self.state.clone()
    }

    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
        if state.params.len() != self.state.params.len() || state.adam.m.len() != state.params.len()
        {
            return Err(EngineError::StateMismatch {
                want: self.state.params.len(),
                got: state.params.len(),
            });
        }
        self.state = state;
        Ok(())
    }
}
