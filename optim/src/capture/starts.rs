//! The choice among initialisations: a few seeded starts run a short warm-up each and the
//! best goes on, because some starts saturate roughness early and never find the highlight.

use swatch_core::Architecture;
use swatch_core::prior::Layout;

use super::Control;
use crate::engine::{Engine, EngineError, LossRecord, OptimState};

/// How [`choose_start`] tries several initialisations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Starts {
    /// Initialisations tried (the seed's own first).
    pub count: u32,
    /// Iterations each one runs before they are compared.
    pub warmup: u32,
    /// Captures of fewer iterations than this take the seed's own initialisation.
    pub min_total: u64,
    /// Iterations of the first start after which its state is shown (a first preview while
    /// the choice goes on); 0, or not below `warmup`, shows none.
    pub look: u32,
}

impl Default for Starts {
    /// Three starts of 50 iterations, for captures of at least 500 (shorter ones start matte
    /// instead, [`MATTE_START_BELOW`]): 5% more work at 2000 iterations. Fifty iterations are
    /// enough to tell a start that has found the flash highlight from one whose roughness has
    /// saturated (which never recovers). The first
    /// start is shown after 16: at 256² on two CPU cores (0.39 s an iteration) that is a
    /// first material 7 s into the capture, where the choice's 150 iterations take a minute.
    fn default() -> Self {
        Self {
            count: 3,
            warmup: 50,
            min_total: MATTE_START_BELOW,
            look: 16,
        }
    }
}

/// Captures of fewer iterations than this start matte ([`MATTE_ROUGHNESS_BIAS`]); longer ones
/// start where SPEC.md does. The same bound as the start choice's [`Starts::default`]: a
/// capture too short to choose among starts takes the one that is safe in a short fit (300
/// and 2000 iterations are what was measured).
pub const MATTE_START_BELOW: u64 = 500;

/// Added to the roughness output's initial bias of a short capture, so roughness starts near
/// sigmoid(1.5) = 0.82 instead of SPEC.md's 0.5. In 300 iterations, fits of matte photos
/// (concrete, brick) from 0.5 settle on a small, glossy, sparkling highlight and never leave
/// it, and glossy photos still find their gloss from 0.82 (ten photos: TD x0.93, spectrum
/// distance x0.975). At 2000 the SPEC start has time to recover and fits better (seven photos:
/// TD x1.09 from the matte start).
pub const MATTE_ROUGHNESS_BIAS: f32 = 1.5;

/// The seed of start `k`'s initial weights in a capture seeded `seed`.
fn start_seed(seed: u64, k: u32) -> u64 {
    seed ^ u64::from(k).wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// The initial state of start `k` of a capture seeded `seed` of `total` iterations (start 0
/// is the seed's own): SPEC.md's initialisation, matte below [`MATTE_START_BELOW`].
pub fn start_state(arch: &Architecture, seed: u64, k: u32, total: u64) -> OptimState {
    let mut state = crate::engine::initial_state(arch, start_seed(seed, k));
    if total < MATTE_START_BELOW {
        let bias = Layout::new(arch).p3.1.start + Architecture::ROUGHNESS_OUTPUT;
        state.params[bias] += MATTE_ROUGHNESS_BIAS;
    }
    state
}

/// What the start choice reports as it goes.
pub enum StartEvent<'a> {
    /// The first start has run `starts.look` iterations, its state in `engine` (to show).
    Look {
        /// The engine, at the first start's iteration `look`.
        engine: &'a dyn Engine,
        /// Its loss there.
        loss: f64,
    },
    /// Start `k` finished its warm-up with `loss`.
    Tried {
        /// Which start.
        k: u32,
        /// Its loss at the end of the warm-up.
        loss: f64,
    },
}

/// For a fresh capture of `total` iterations, runs `starts.count` initialisations for
/// `starts.warmup` iterations each and leaves the engine in the state of the one with the
/// lowest loss, its records appended to `history`; returns which start won. Nothing happens
/// (`None`) for short captures or an engine that has already run (a resumed checkpoint).
/// Deterministic: the same seed picks the same start, looked at or not.
///
/// `on_event` hears of the first start's look and of each start as it finishes; when it
/// answers [`Control::Stop`] the engine goes back to the seed's fresh state (so a resumed
/// job makes the same choice) and `None` is returned.
pub fn choose_start(
    engine: &mut dyn Engine,
    arch: &Architecture,
    seed: u64,
    total: u64,
    starts: Starts,
    history: &mut Vec<LossRecord>,
    mut on_event: impl FnMut(StartEvent<'_>) -> Control,
) -> Result<Option<u32>, EngineError> {
    if engine.iteration() != 0
        || starts.count < 2
        || starts.warmup == 0
        || total < starts.min_total.max(u64::from(starts.warmup))
    {
        return Ok(None);
    }
    let mut best: Option<(f64, u32, OptimState, Vec<LossRecord>)> = None;
    for k in 0..starts.count {
        engine.set_state(start_state(arch, seed, k, total))?;
        let mut records = Vec::new();
        // Split in two for the look: the iterations are the same either way.
        let look = if k == 0 && starts.look > 0 && starts.look < starts.warmup {
            starts.look
        } else {
            0
        };
        if look > 0 {
            let loss = engine.run(look, &mut records)?.total;
            if on_event(StartEvent::Look {
                engine: &*engine,
                loss,
            }) == Control::Stop
            {
                engine.set_state(start_state(arch, seed, 0, total))?;
                return Ok(None);
            }
        }
        let loss = engine.run(starts.warmup - look, &mut records)?.total;
        // A non-finite loss never wins; ties go to the earlier start.
        let better = loss.is_finite() && best.as_ref().is_none_or(|b| loss < b.0);
        if better {
            best = Some((loss, k, engine.state()?, records));
        }
        if on_event(StartEvent::Tried { k, loss }) == Control::Stop {
            engine.set_state(start_state(arch, seed, 0, total))?;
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
            engine.set_state(start_state(arch, seed, 0, total))?;
            Ok(None)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capture::test_engines::Bowl;

    #[test]
    fn the_start_with_the_lowest_warm_up_loss_goes_on() {
        let arch = Architecture::default();
        let starts = Starts {
            count: 4,
            warmup: 7,
            min_total: 100,
            look: 3,
        };
        for seed in [0u64, 5, 11] {
            let distance = |k: u32| -> f64 {
                start_state(&arch, seed, k, 1000)
                    .params
                    .iter()
                    .map(|p| ((p - 1.0) as f64).powi(2))
                    .sum()
            };
            let want = (0..starts.count)
                .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
                .unwrap();
            let mut engine = Bowl(start_state(&arch, seed, 0, 1000));
            let mut history = Vec::new();
            let mut heard = Vec::new();
            let won = choose_start(&mut engine, &arch, seed, 1000, starts, &mut history, |e| {
                heard.push(match e {
                    // The first start, at its third iteration.
                    StartEvent::Look { engine, .. } => {
                        assert_eq!(engine.state().unwrap(), {
                            let mut b = Bowl(start_state(&arch, seed, 0, 1000));
                            b.run(3, &mut Vec::new()).unwrap();
                            b.state().unwrap()
                        });
                        (None, engine.iteration())
                    }
                    StartEvent::Tried { k, .. } => (Some(k), 0),
                });
                Control::Continue
            })
            .unwrap();
            assert_eq!(
                heard,
                [
                    (None, 3),
                    (Some(0), 0),
                    (Some(1), 0),
                    (Some(2), 0),
                    (Some(3), 0)
                ]
            );
            assert_eq!(won, Some(want), "seed {seed}");
            // Looking changes nothing: the same choice, state and records without it.
            let mut unseen = Bowl(start_state(&arch, seed, 0, 1000));
            let mut unseen_history = Vec::new();
            let no_look = Starts { look: 0, ..starts };
            let again = choose_start(
                &mut unseen,
                &arch,
                seed,
                1000,
                no_look,
                &mut unseen_history,
                |e| {
                    assert!(matches!(e, StartEvent::Tried { .. }));
                    Control::Continue
                },
            )
            .unwrap();
            assert_eq!(again, won);
            assert_eq!(unseen.state().unwrap(), engine.state().unwrap());
            assert_eq!(unseen_history, history);
            // The winner's state after its warm-up, and only its records.
            let mut alone = Bowl(start_state(&arch, seed, want, 1000));
            let mut expected = Vec::new();
            alone.run(starts.warmup, &mut expected).unwrap();
            assert_eq!(engine.state().unwrap(), alone.state().unwrap());
            assert_eq!(history, expected);
            assert_eq!(engine.iteration(), 7);
        }
        // Distinct starts: the choice is not between copies.
        assert_ne!(
            start_state(&arch, 0, 0, 1000).params,
            start_state(&arch, 0, 1, 1000).params
        );
    }

    #[test]
    fn short_or_resumed_captures_keep_their_own_start() {
        let arch = Architecture::default();
        let starts = Starts::default();
        let fresh = start_state(&arch, 3, 0, 100);
        let mut engine = Bowl(fresh.clone());
        let mut history = Vec::new();
        assert_eq!(
            choose_start(&mut engine, &arch, 3, 100, starts, &mut history, |_| {
                Control::Continue
            })
            .unwrap(),
            None
        );
        assert_eq!(engine.state().unwrap(), fresh);
        engine.run(3, &mut history).unwrap();
        let resumed = engine.state().unwrap();
        history.clear();
        assert_eq!(
            choose_start(&mut engine, &arch, 3, 2000, starts, &mut history, |_| {
                Control::Continue
            })
            .unwrap(),
            None
        );
        assert_eq!(engine.state().unwrap(), resumed);
        assert!(history.is_empty());
    }

    #[test]
    fn a_stop_during_the_choice_leaves_the_fresh_state() {
        let arch = Architecture::default();
        let fresh = start_state(&arch, 9, 0, 2000);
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
            // The first start's look, then its end: a stop there.
            |_| {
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
        assert_eq!(engine.state().unwrap(), fresh);
        assert!(history.is_empty());
    }

    #[test]
    fn short_captures_start_matte_and_long_ones_where_spec_does() {
        let arch = Architecture::default();
        let (n, r) = (arch.inputs as usize, 16);
        let data = (0..n * r * r)
            .map(|i| ((i * 37) % 101) as f32 / 100.0)
            .collect();
        let inputs = swatch_core::Tensor::from_vec(n, r, r, data);
        let means = |state: &OptimState| -> Vec<f32> {
            let weights = &state.params[..Layout::new(&arch).len()];
            let maps = swatch_core::prior::forward(&arch, weights, &inputs).maps;
            (0..Architecture::OUTPUTS)
                .map(|c| maps.plane(c).iter().sum::<f32>() / (r * r) as f32)
                .collect()
        };
        for k in 0..3 {
            let long = start_state(&arch, 5, k, MATTE_START_BELOW);
            let spec = crate::engine::initial_state(&arch, start_seed(5, k));
            assert_eq!(long, spec, "start {k}");
            let short = means(&start_state(&arch, 5, k, MATTE_START_BELOW - 1));
            let long = means(&long);
            let rough = Architecture::ROUGHNESS_OUTPUT;
            assert!((0.7..0.9).contains(&short[rough]), "start {k}: {short:?}");
            assert!((0.4..0.6).contains(&long[rough]), "start {k}: {long:?}");
            // Only roughness differs.
            for c in 0..rough {
                assert_eq!(short[c], long[c], "start {k}, output {c}");
            }
        }
    }
}
