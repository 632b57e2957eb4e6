//! The CPU engine: the pipeline of [`crate::pipeline`] in `f32`, with gemm and rayon doing
//! the heavy work inside the VGG.

use std::sync::Arc;

use swatch_core::{Architecture, Tensor};

use super::{Engine, EngineError, EngineMaker, LossRecord, OptimState, Problem};
use crate::loss::GramLoss;
use crate::pipeline::{self, GuideTerm, LossTerms};

/// Optimises one capture on the CPU.
pub struct CpuEngine {
    arch: Architecture,
    inputs: Tensor<f32>,
    loss: GramLoss<f32>,
    guides: Vec<GuideTerm<f32>>,
    state: OptimState,
    fit_specular: bool,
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
            guides: Vec::new(),
            state,
            fit_specular: true,
        }
    }

    /// The engine for `problem`: its loss prepared against the photo, and one guide term per
    /// guide map.
    pub fn for_problem(problem: Problem) -> Result<Self, EngineError> {
        let loss =
            GramLoss::for_photo(Arc::clone(&problem.vgg), &problem.photo, problem.photo_term)?;
        let guides = problem
            .guides
            .iter()
            .map(|g| GuideTerm::new(Arc::clone(&problem.vgg), g))
            .collect::<Result<Vec<_>, _>>()?;
        let mut me = Self::new(problem.arch, problem.inputs, loss, problem.state);
        me.guides = guides;
        me.fit_specular = problem.fit_specular;
        Ok(me)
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
            spectrum: f64::NAN,
        };
        for _ in 0..n {
            let (terms, mut grad) = pipeline::loss_and_grad_guided(
                &self.arch,
                &self.state.params,
                &self.inputs,
                &mut self.loss,
                &mut self.guides,
            )?;
            if !self.fit_specular {
                pipeline::hold_specular(&mut grad);
            }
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

    fn iteration(&self) -> u64 {
        self.state.iteration()
    }

    fn state(&self) -> Result<OptimState, EngineError> {
        Ok(self.state.clone())
    }

    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
        state.check_len(self.state.params.len())?;
        self.state = state;
        Ok(())
    }
}

/// Makes [`CpuEngine`]s.
#[derive(Debug, Clone, Copy, Default)]
pub struct CpuMaker;

impl EngineMaker for CpuMaker {
    fn make(&self, problem: Problem) -> Result<Box<dyn Engine>, EngineError> {
        Ok(Box::new(CpuEngine::for_problem(problem)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::initial_state;
    use crate::vgg::{Vgg, VggArch};

    /// A 32² one-input problem from seed 0's start.
    fn problem() -> Problem {
        let arch = Architecture {
            inputs: 1,
            ..Architecture::default()
        };
        let photo = Tensor::from_vec(3, 32, 32, vec![0.5; 3 * 32 * 32]);
        let inputs = (0..32 * 32).map(|i| ((i * 37) % 101) as f32 / 101.0);
        Problem {
            arch,
            inputs: Tensor::from_vec(1, 32, 32, inputs.collect()),
            photo,
            vgg: Arc::new(Vgg::random(VggArch::Vgg16, 0, [2; 5])),
            state: initial_state(&arch, 0),
            guides: Vec::new(),
            fit_specular: true,
            photo_term: crate::loss::PhotoTerm::PAPER,
        }
    }

    #[test]
    fn evaluate_gives_the_loss_the_next_iteration_records_and_leaves_the_state() {
        let mut engine = CpuMaker.make(problem()).unwrap();
        engine.run(3, &mut Vec::new()).unwrap();
        let before = engine.state().unwrap();
        let terms = engine.evaluate().unwrap();
        assert_eq!(engine.state().unwrap(), before);
        let mut history = Vec::new();
        engine.run(1, &mut history).unwrap();
        assert_eq!(history.len(), 1);
        assert_eq!(history[0].terms, terms);
        assert!(terms.total.is_finite() && terms.total > 0.0);
    }

    #[test]
    fn set_state_refuses_a_state_short_in_any_length() {
        let mut engine = CpuMaker.make(problem()).unwrap();
        let good = engine.state().unwrap();
        let mut short_v = good.clone();
        short_v.adam.v.pop();
        assert!(matches!(
            engine.set_state(short_v),
            Err(EngineError::StateMismatch { .. })
        ));
        assert_eq!(engine.state().unwrap(), good);
        assert!(engine.set_state(good).is_ok());
    }
}
