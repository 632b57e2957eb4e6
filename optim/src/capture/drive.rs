//! Driving an engine: iterations in chunks, progress with ETA, and a stop asked for between
//! chunks (cancellation, shutdown, a checkpoint), and the mean of each chunk's last iterates.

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
    optimise_into(
        engine,
        total,
        report_every,
        1,
        &mut history,
        |p, e, _, _| on_progress(p, &*e),
    )?;
    Ok(history)
}

/// [`optimise`] appending to a caller-held `history` (which may already hold the records of
/// a checkpointed earlier run) and showing it to `on_progress`, so that a checkpoint taken in
/// the callback can store the history so far.
///
/// With `average_last` above 1, every chunk ends with that many iterations run one by one and
/// `on_progress` also gets the mean of their parameters (of fewer where the run has fewer).
/// The chunk before the end absorbs a shorter remainder, so no report (and no checkpoint)
/// falls among the last iterates: a resumed run averages the iterates an uninterrupted one
/// does.
pub fn optimise_into(
    engine: &mut dyn Engine,
    total: u64,
    report_every: u32,
    average_last: u32,
    history: &mut Vec<LossRecord>,
    mut on_progress: impl FnMut(&Progress, &mut dyn Engine, &[LossRecord], Option<&[f32]>) -> Control,
) -> Result<(), EngineError> {
    let start = Instant::now();
    let first = engine.iteration();
    let mut done = first;
    let tail = u64::from(average_last.max(1));
    while done < total {
        let mut n = (report_every.max(1) as u64).min(total - done);
        if tail > 1 && total - done - n < tail {
            n = total - done;
        }
        let (loss, mean) = if tail > 1 {
            let (loss, mean) = run_averaging(engine, n, tail.min(n), history)?;
            (loss, Some(mean))
        } else {
            (engine.run(n as u32, history)?, None)
        };
        done += n;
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
        if on_progress(&p, engine, history, mean.as_deref()) == Control::Stop {
            break;
        }
    }
    Ok(())
}

/// Runs `n` iterations, the last `k` (1 to `n`) one by one, and returns the last loss and the
/// mean of those `k` iterates' parameters (summed in f64, in order).
fn run_averaging(
    engine: &mut dyn Engine,
    n: u64,
    k: u64,
    history: &mut Vec<LossRecord>,
) -> Result<(LossTerms, Vec<f32>), EngineError> {
    if n > k {
        engine.run((n - k) as u32, history)?;
    }
    let mut loss = engine.run(1, history)?;
    let mut sum: Vec<f64> = engine.params()?.iter().map(|&p| f64::from(p)).collect();
    for _ in 1..k {
        loss = engine.run(1, history)?;
        let params = engine.params()?;
        sum.iter_mut()
            .zip(&params)
            .for_each(|(s, &p)| *s += f64::from(p));
    }
    let mean = sum.iter().map(|s| (s / k as f64) as f32).collect();
    Ok((loss, mean))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capture::test_engines::{bowl, counter};

    #[test]
    fn optimise_into_appends_to_an_earlier_history_and_shows_it() {
        let mut engine = counter();
        let mut history = Vec::new();
        optimise_into(&mut engine, 25, 10, 1, &mut history, |p, _, h, _| {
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
        optimise_into(&mut engine, 25, 10, 1, &mut history, |p, _, _, _| {
            seen.push(p.iteration);
            Control::Continue
        })
        .unwrap();
        assert_eq!(seen, vec![20, 25]);
        let its: Vec<u64> = history.iter().map(|r| r.iteration).collect();
        assert_eq!(its, (1..=25).collect::<Vec<_>>());
    }

    #[test]
    fn averaging_reports_the_mean_of_each_chunks_last_iterates_and_none_between_them() {
        let start = || bowl(vec![3.0, -1.0]);
        // The iterates one by one, for the means to be checked against.
        let mut one = start();
        let mut iterates = vec![one.0.params.clone()];
        for _ in 0..22 {
            one.run(1, &mut Vec::new()).unwrap();
            iterates.push(one.0.params.clone());
        }
        let mean = |from: usize, to: usize| -> Vec<f32> {
            (0..2)
                .map(|j| {
                    let s: f64 = iterates[from..=to].iter().map(|p| f64::from(p[j])).sum();
                    (s / (to - from + 1) as f64) as f32
                })
                .collect()
        };
        let mut engine = start();
        let mut history = Vec::new();
        let mut seen = Vec::new();
        optimise_into(&mut engine, 22, 10, 3, &mut history, |p, e, _, m| {
            assert_eq!(e.params().unwrap(), iterates[p.iteration as usize]);
            seen.push((p.iteration, m.map(<[f32]>::to_vec)));
            Control::Continue
        })
        .unwrap();
        // 22 = 10 + 12: a chunk of 10 would leave 2, fewer than the 3 averaged.
        assert_eq!(
            seen,
            vec![(10, Some(mean(8, 10))), (22, Some(mean(20, 22)))]
        );
        assert_eq!(engine.0.params, iterates[22]);
        let its: Vec<u64> = history.iter().map(|r| r.iteration).collect();
        assert_eq!(its, (1..=22).collect::<Vec<_>>());
        // A run shorter than the average: the mean of what there is.
        let mut engine = start();
        let mut got = None;
        optimise_into(&mut engine, 2, 10, 3, &mut Vec::new(), |_, _, _, m| {
            got = m.map(<[f32]>::to_vec);
            Control::Continue
        })
        .unwrap();
        assert_eq!(got, Some(mean(1, 2)));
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
