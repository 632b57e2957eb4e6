//! Driving an engine: iterations in chunks, progress with ETA, and a stop asked for between
//! chunks (cancellation, shutdown, a checkpoint).

use std::time::{Duration, Instant};

use crate::engine::{Engine, EngineError, LossRecord};
use crate::pipeline::LossTerms;

/// A progress report.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Iterations done.
    pub iteration: u64,
    /// Iterations asked for.
    pub total: u64,
    /// The schedule level being optimised (0, the coarsest, for a one-level schedule).
    pub level: usize,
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
    let mut history = Vec::new();
    optimise_into(engine, total, report_every, &mut history, |p, e, _| {
        on_progress(p, e)
    })?;
    Ok(history)
}

/// [`optimise`] appending to a caller-held `history` (which may already hold the records of
/// a checkpointed earlier run) and showing it to `on_progress`, so that a checkpoint taken in
/// the callback can store the history so far.
pub fn optimise_into(
    engine: &mut dyn Engine,
    total: u64,
    report_every: u32,
    history: &mut Vec<LossRecord>,
    mut on_progress: impl FnMut(&Progress, &dyn Engine, &[LossRecord]) -> Control,
) -> Result<(), EngineError> {
    let start = Instant::now();
    let first = engine.iteration();
    let mut done = first;
    while done < total {
        let n = (report_every.max(1) as u64).min(total - done) as u32;
        let loss = engine.run(n, history)?;
        done += n as u64;
        let elapsed = start.elapsed();
        let per = elapsed.as_secs_f64() / (done - first) as f64;
        let eta = Duration::from_secs_f64(per * (total - done) as f64);
        let p = Progress {
            iteration: done,
            total,
            level: 0,
            loss,
            elapsed,
            eta,
        };
        if on_progress(&p, engine, history) == Control::Stop {
            break;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capture::test_engines::counter;

    #[test]
    fn optimise_into_appends_to_an_earlier_history_and_shows_it() {
        let mut engine = counter();
        let mut history = Vec::new();
        optimise_into(&mut engine, 25, 10, &mut history, |p, _, h| {
            assert_eq!(h.len() as u64, p.iteration);
            if p.iteration >= 10 {
                Control::Stop
            } else {
                Control::Continue
            }
        })
        .unwrap();
        assert_eq!(history.len(), 10);
        // Resuming carries on from the state's step and keeps the old records.
        let mut seen = Vec::new();
        optimise_into(&mut engine, 25, 10, &mut history, |p, _, _| {
            seen.push(p.iteration);
            Control::Continue
        })
        .unwrap();
        assert_eq!(seen, vec![20, 25]);
        let its: Vec<u64> = history.iter().map(|r| r.iteration).collect();
        assert_eq!(its, (1..=25).collect::<Vec<_>>());
    }

    #[test]
    fn optimise_returns_only_this_runs_history() {
        let mut engine = counter();
        engine.0.adam.step = 5;
        let h = optimise(&mut engine, 12, 4, |_, _| Control::Continue).unwrap();
        let its: Vec<u64> = h.iter().map(|r| r.iteration).collect();
        assert_eq!(its, (6..=12).collect::<Vec<_>>());
    }
}
