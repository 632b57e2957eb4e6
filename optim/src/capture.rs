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

/// Largest iteration count a capture may ask for.
pub const MAX_ITERATIONS: u32 = 100_000;
/// Smallest optimisation resolution R0 (SPEC.md).
pub const MIN_RESOLUTION: u32 = 64;
/// Largest optimisation resolution R0 (SPEC.md).
pub const MAX_RESOLUTION: u32 = 1024;

/// Capture parameters outside what SPEC.md allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ParamError {
    /// R0 is not a multiple of 32 in [`MIN_RESOLUTION`]..=[`MAX_RESOLUTION`].
    #[error(
        "resolution must be a multiple of 32 between {MIN_RESOLUTION} and {MAX_RESOLUTION} (got {0})"
    )]
    Resolution(u32),
    /// The iteration count is 0 or above [`MAX_ITERATIONS`].
    #[error("iterations must be between 1 and {MAX_ITERATIONS} (got {0})")]
    Iterations(u32),
}

/// Checks R0 against SPEC.md's rule: a multiple of 32 from 64 to 1024.
pub fn check_resolution(res: u32) -> Result<(), ParamError> {
    if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&res) || !res.is_multiple_of(32) {
        return Err(ParamError::Resolution(res));
    }
    Ok(())
}

/// Checks an iteration count: 1 to [`MAX_ITERATIONS`].
pub fn check_iterations(iterations: u32) -> Result<(), ParamError> {
    if iterations == 0 || iterations > MAX_ITERATIONS {
        return Err(ParamError::Iterations(iterations));
    }
    Ok(())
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
    let first = engine.state().iteration();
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

/// How [`choose_start`] tries several initialisations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Starts {
    /// Initialisations tried (the seed's own first).
    pub count: u32,
    /// Iterations each one runs before they are compared.
    pub warmup: u32,
    /// Captures of fewer iterations than this take the seed's own initialisation.
    pub min_total: u64,
}

impl Default for Starts {
    /// Three starts of 50 iterations, for captures of at least 500: 5% more work at 2000
    /// iterations. Fifty iterations are enough to tell a start that has found the flash
    /// highlight from one whose roughness has saturated (which never recovers).
    fn default() -> Self {
        Self {
            count: 3,
            warmup: 50,
            min_total: 500,
        }
    }
}

/// The initial state of start `k` of a capture seeded `seed` (start 0 is the seed's own).
pub fn start_state(arch: &Architecture, seed: u64, k: u32) -> OptimState {
    crate::engine::initial_state(
        arch,
        seed ^ u64::from(k).wrapping_mul(0x9e37_79b9_7f4a_7c15),
    )
}

/// For a fresh capture of `total` iterations, runs `starts.count` initialisations for
/// `starts.warmup` iterations each and leaves the engine in the state of the one with the
/// lowest loss, its records appended to `history`; returns which start won. Nothing happens
/// (`None`) for short captures or an engine that has already run (a resumed checkpoint).
/// Deterministic: the same seed picks the same start.
///
/// `on_start(k, loss)` hears of each start as it finishes; when it answers [`Control::Stop`]
/// the engine goes back to the seed's fresh state (so a resumed job makes the same choice)
/// and `None` is returned.
pub fn choose_start(
    engine: &mut dyn Engine,
    arch: &Architecture,
    seed: u64,
    total: u64,
    starts: Starts,
    history: &mut Vec<LossRecord>,
    mut on_start: impl FnMut(u32, f64) -> Control,
) -> Result<Option<u32>, EngineError> {
    if engine.state().iteration() != 0
        || starts.count < 2
        || starts.warmup == 0
        || total < starts.min_total.max(u64::from(starts.warmup))
    {
        return Ok(None);
    }
    let mut best: Option<(f64, u32, OptimState, Vec<LossRecord>)> = None;
    for k in 0..starts.count {
        engine.set_state(start_state(arch, seed, k))?;
        let mut records = Vec::new();
        let loss = engine.run(starts.warmup, &mut records)?.total;
        // A non-finite loss never wins; ties go to the earlier start.
        let better = loss.is_finite() && best.as_ref().is_none_or(|b| loss < b.0);
        if better {
            best = Some((loss, k, engine.state(), records));
        }
        if on_start(k, loss) == Control::Stop {
            engine.set_state(start_state(arch, seed, 0))?;
            return Ok(None);
        }
    }
    match best {
        Some((_, k, state, records)) => {
            engine.set_state(state)?;
            history.extend(records);
            Ok(Some(k))
        }
        // Every start diverged: go on from the seed's own, as without the choice.
        None => {
            engine.set_state(start_state(arch, seed, 0))?;
            Ok(None)
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adam::{Adam, AdamConfig};

    /// An engine whose loss is its step count, to test the driver without a network.
    struct Counter(OptimState);

    impl Engine for Counter {
        fn name(&self) -> &'static str {
            "counter"
        }
        fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError> {
            let mut terms = LossTerms {
                total: 0.0,
                td: 0.0,
                l1: 0.0,
            };
            for _ in 0..n {
                self.0.adam.step += 1;
                let v = self.0.adam.step as f64;
                terms = LossTerms {
                    total: v,
                    td: v,
                    l1: 0.0,
                };
                history.push(LossRecord {
                    iteration: self.0.adam.step,
                    terms,
                });
            }
            Ok(terms)
        }
        fn state(&self) -> OptimState {
            self.0.clone()
        }
        fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
            self.0 = state;
            Ok(())
        }
    }

    /// An engine descending `Σ (p − 1)²` by plain gradient steps: its loss after any number
    /// of steps ranks the starts as their initial distance to 1 does.
    struct Bowl(OptimState);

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
                    },
                });
            }
            Ok(LossTerms {
                total,
                td: total,
                l1: 0.0,
            })
        }
        fn state(&self) -> OptimState {
            self.0.clone()
        }
        fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
            self.0 = state;
            Ok(())
        }
    }

    #[test]
    fn the_start_with_the_lowest_warm_up_loss_goes_on() {
        let arch = Architecture::default();
        let starts = Starts {
            count: 4,
            warmup: 7,
            min_total: 100,
        };
        for seed in [0u64, 5, 11] {
            let distance = |k: u32| -> f64 {
                start_state(&arch, seed, k)
                    .params
                    .iter()
                    .map(|p| ((p - 1.0) as f64).powi(2))
                    .sum()
            };
            let want = (0..starts.count)
                .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
                .unwrap();
            let mut engine = Bowl(start_state(&arch, seed, 0));
            let mut history = Vec::new();
            let mut heard = Vec::new();
            let won = choose_start(
                &mut engine,
                &arch,
                seed,
                1000,
                starts,
                &mut history,
                |k, l| {
                    heard.push((k, l));
                    Control::Continue
                },
            )
            .unwrap();
            assert_eq!(heard.iter().map(|h| h.0).collect::<Vec<_>>(), [0, 1, 2, 3]);
            assert_eq!(won, Some(want), "seed {seed}");
            // The winner's state after its warm-up, and only its records.
            let mut alone = Bowl(start_state(&arch, seed, want));
            let mut expected = Vec::new();
            alone.run(starts.warmup, &mut expected).unwrap();
            assert_eq!(engine.state(), alone.state());
            assert_eq!(history, expected);
            assert_eq!(engine.state().iteration(), 7);
        }
        // Distinct starts: the choice is not between copies.
        assert_ne!(
            start_state(&arch, 0, 0).params,
            start_state(&arch, 0, 1).params
        );
    }

    #[test]
    fn short_or_resumed_captures_keep_their_own_start() {
        let arch = Architecture::default();
        let starts = Starts::default();
        let fresh = start_state(&arch, 3, 0);
        let mut engine = Bowl(fresh.clone());
        let mut history = Vec::new();
        assert_eq!(
            choose_start(&mut engine, &arch, 3, 100, starts, &mut history, |_, _| {
                Control::Continue
            })
            .unwrap(),
            None
        );
        assert_eq!(engine.state(), fresh);
        engine.run(3, &mut history).unwrap();
        let resumed = engine.state();
        history.clear();
        assert_eq!(
            choose_start(&mut engine, &arch, 3, 2000, starts, &mut history, |_, _| {
                Control::Continue
            })
            .unwrap(),
            None
        );
        assert_eq!(engine.state(), resumed);
        assert!(history.is_empty());
    }

    #[test]
    fn a_stop_during_the_choice_leaves_the_fresh_state() {
        let arch = Architecture::default();
        let fresh = start_state(&arch, 9, 0);
        let mut engine = Bowl(fresh.clone());
        let mut history = Vec::new();
        let mut seen = 0;
        let won = choose_start(
            &mut engine,
            &arch,
            9,
            2000,
            Starts::default(),
            &mut history,
            |_, _| {
                seen += 1;
                if seen == 2 {
                    Control::Stop
                } else {
                    Control::Continue
                }
            },
        )
        .unwrap();
        assert_eq!((won, seen), (None, 2));
        assert_eq!(engine.state(), fresh);
        assert!(history.is_empty());
    }

    fn counter() -> Counter {
        Counter(OptimState {
            params: vec![0.0; 3],
            adam: Adam::new(3, AdamConfig::default()),
        })
    }

    #[test]
    fn resolutions_follow_the_multiple_of_32_rule() {
        for ok in [64, 96, 256, 1024] {
            assert_eq!(check_resolution(ok), Ok(()));
        }
        for bad in [0, 32, 65, 100, 1056, 2048] {
            assert_eq!(check_resolution(bad), Err(ParamError::Resolution(bad)));
        }
    }

    #[test]
    fn iteration_counts_must_be_positive_and_bounded() {
        assert!(check_iterations(1).is_ok());
        assert!(check_iterations(MAX_ITERATIONS).is_ok());
        assert!(check_iterations(0).is_err());
        assert!(check_iterations(MAX_ITERATIONS + 1).is_err());
    }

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
