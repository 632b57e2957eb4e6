//! Driving a capture: iterations in chunks, progress with ETA, cancellation, and the
//! material that comes out.

use std::time::{Duration, Instant};

use swatch_core::patterns::PatternSpec;
use swatch_core::{Architecture, Material};

use crate::engine::{Engine, EngineError, LossRecord, OptimState};
use crate::pipeline::{LossTerms, split};

/// A progress report.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Iterations done.
    pub iteration: u64,
    /// Iterations asked for.
    pub total: u64,
    /// Latest loss.
    pub loss: LossTerms,
    /// Time since this run started.
    pub elapsed: Duration,
    /// Estimated time left.
    pub eta: Duration,
}

/// Whether to go on after a progress report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Keep optimising.
    Continue,
    /// Stop now (cancelled, or a checkpoint says enough).
    Stop,
}

/// Runs the engine until `total` iterations are done (counting those already in its state),
/// reporting every `report_every` iterations. Returns the loss history of this run.
pub fn optimise(
    engine: &mut dyn Engine,
    total: u64,
    report_every: u32,
    mut on_progress: impl FnMut(&Progress, &dyn Engine) -> Control,
) -> Result<Vec<LossRecord>, EngineError> {
    let start = Instant::now();
    let first = engine.state().iteration();
    let mut history = Vec::new();
    let mut done = first;
    while done < total {
        let n = (report_every.max(1) as u64).min(total - done) as u32;
        let loss = engine.run(n, &mut history)?;
        done += n as u64;
        let elapsed = start.elapsed();
        let per = elapsed.as_secs_f64() / (done - first) as f64;
        let eta = Duration::from_secs_f64(per * (total - done) as f64);
        let p = Progress {
            iteration: done,
            total,
            loss,
            elapsed,
            eta,
        };
        if on_progress(&p, engine) == Control::Stop {
            break;
        }
    }
    Ok(history)
}

/// The material described by an optimisation state.
pub fn material(
    arch: Architecture,
    r0: u32,
    state: &OptimState,
    patterns: Vec<PatternSpec>,
) -> Material {
    let (w, h, s) = split(&state.params);
    Material {
        arch,
        r0,
        weights: w.to_vec(),
        height_scale: h,
        light_scale: s,
        patterns,
    }
}
