//! Engines without a network, to test the drivers: their losses are simple functions of
//! their state, so what a driver did can be checked exactly.

use crate::adam::{Adam, AdamConfig};
use crate::engine::{Engine, EngineError, LossRecord, OptimState};
use crate::pipeline::LossTerms;

/// An engine whose loss is its step count, to test the driver without a network.
pub(crate) struct Counter(pub(crate) OptimState);

impl Engine for Counter {
    fn name(&self) -> &'static str {
        "counter"
    }
    fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError> {
        let mut terms = LossTerms {
            total: 0.0,
            td: 0.0,
            l1: 0.0,
            spectrum: 0.0,
        };
        for _ in 0..n {
            self.0.adam.step += 1;
            let v = self.0.adam.step as f64;
            terms = LossTerms {
                total: v,
                td: v,
                l1: 0.0,
                spectrum: 0.0,
            };
            history.push(LossRecord {
                iteration: self.0.adam.step,
                terms,
            });
        }
        Ok(terms)
    }
    fn iteration(&self) -> u64 {
        self.0.adam.step
    }
    fn state(&self) -> Result<OptimState, EngineError> {
        Ok(self.0.clone())
    }
    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
        self.0 = state;
        Ok(())
    }
}

/// An engine descending `Σ (p − 1)²` by plain gradient steps: its loss after any number
/// of steps ranks the starts as their initial distance to 1 does.
pub(crate) struct Bowl(pub(crate) OptimState);

impl Engine for Bowl {
    fn name(&self) -> &'static str {
        "bowl"
    }
    fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError> {
        let mut total = 0.0;
        for _ in 0..n {
            self.0
                .params
                .iter_mut()
                .for_each(|p| *p -= 0.1 * (*p - 1.0));
            self.0.adam.step += 1;
            total = self
                .0
                .params
                .iter()
                .map(|p| ((p - 1.0) as f64).powi(2))
                .sum();
            history.push(LossRecord {
                iteration: self.0.adam.step,
                terms: LossTerms {
                    total,
                    td: total,
                    l1: 0.0,
                    spectrum: 0.0,
                },
            });
        }
        Ok(LossTerms {
            total,
            td: total,
            l1: 0.0,
            spectrum: 0.0,
        })
    }
    fn iteration(&self) -> u64 {
        self.0.adam.step
    }
    fn state(&self) -> Result<OptimState, EngineError> {
        Ok(self.0.clone())
    }
    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
        self.0 = state;
        Ok(())
    }
}

pub(crate) fn counter() -> Counter {
    Counter(OptimState {
        params: vec![0.0; 3],
        adam: Adam::new(3, AdamConfig::default()),
    })
}

pub(crate) fn bowl(params: Vec<f32>) -> Bowl {
    Bowl(OptimState {
        adam: Adam::new(params.len(), AdamConfig::default()),
        params,
    })
}
