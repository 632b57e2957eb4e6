//! The race among candidate input sets (`patterns: auto`): every candidate runs a short
//! budget from its own start, the better half by loss goes on for another, until one is
//! left (successive halving), and the winner's run continues as the capture.
//!
//! At the capture's own resolution the race's work comes out of the capture's iterations: the
//! losers' iterations are taken off the winner's, beyond what the start choice it replaces
//! already spent, so a capture costs what it did before the race. At a pyramid's coarse first
//! level they come on top (see `Prepared::race_offset`).
//!
//! The class defaults too race from one seeded start, without a start choice: tried at 64² on
//! the ten shared photos, the chosen start ended the race worse as often as better (wood_desk
//! 0.00517 against 0.00457), and it cut the tread plate on rusty_metal, the race's one pick
//! clearly closer to the eye.

use serde::{Deserialize, Serialize};

use super::Control;
use crate::engine::{Engine, EngineError, LossRecord, OptimState};

/// A first level coarser than the capture's resolution shorter than this takes the class
/// defaults without a race.
pub const MIN_RACE_TOTAL: u64 = 150;

/// A capture on one level (the paper's schedule) shorter than this takes the class defaults
/// without a race. There the losers' iterations, at full cost, come out of the winner's, beyond
/// the start choice's 100 that the race replaces from 500 on: at 300 the class defaults kept
/// the win on every shared photo but ran 200 iterations, and ended up to ×1.4 worse in TD
/// (concrete, bricks_red_2) than a class capture's 300.
pub const MIN_RACE_TOTAL_AT_R0: u64 = 500;

/// Iterations at the end of a round whose mean loss ranks a candidate: one iteration's loss
/// wobbles with Adam's steps.
const SCORE_TAIL: u32 = 5;

/// How much lower a challenger's final score must be to win over the first candidate (the
/// class defaults), which always reaches the last round. A short race's loss says more about
/// how fast a set finds the colour and the highlight than about where it ends. At a pyramid's
/// 64² level (2000 iterations, rounds of 125) on the ten shared photos, the challengers that
/// ended better or level led by 12% or more (tread plate on the tread-plate photo 0.883 of the
/// class defaults' loss, bricks on dark wood 0.842, detail on jeans 0.803), those that ended
/// worse by 6 to 8% (planks on black leather 0.942 and on a brick wall 0.919).
pub const CHALLENGE_MARGIN: f64 = 0.10;

/// Longest round at a level coarser than the capture's resolution.
const MAX_COARSE_ROUND: u32 = 150;

/// The race's schedule: iterations every surviving candidate runs in each round; after each
/// round the better half (rounded up) goes on.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RacePlan {
    /// Iterations per candidate, round by round.
    pub rounds: Vec<u32>,
}

impl RacePlan {
    /// The default plan for `candidates` sets racing over a first level of `total`
    /// iterations: as many rounds as halvings leave one. At the capture's own resolution each
    /// round is `total / 12` iterations (10 to 50) long. At a coarser first level (a pyramid's
    /// 64², a sixteenth of a 256² iteration's cost) the winner races through half the level
    /// (rounds up to 150 long): a few dozen iterations' loss tells how fast a set finds the
    /// colour, not where it ends, and later in the fit the loss ranks the sets better.
    /// `None` when there is nothing to race or the level is too short
    /// ([`RacePlan::min_total`]).
    pub fn for_capture(total: u64, candidates: usize, coarse: bool) -> Option<Self> {
        if candidates < 2 || total < Self::min_total(coarse) {
            return None;
        }
        // Halvings (rounded up) that leave one: ceil(log2(candidates)).
        let count = u64::from(candidates.next_power_of_two().trailing_zeros());
        let per = if coarse {
            (total / (2 * count)).clamp(10, u64::from(MAX_COARSE_ROUND))
        } else {
            (total / 12).clamp(10, 50)
        } as u32;
        Some(Self {
            rounds: vec![per; count as usize],
        })
    }

    /// The shortest first level that races: [`MIN_RACE_TOTAL`] when it is coarser than the
    /// capture's resolution, [`MIN_RACE_TOTAL_AT_R0`] when it is the capture's resolution.
    pub fn min_total(coarse: bool) -> u64 {
        if coarse {
            MIN_RACE_TOTAL
        } else {
            MIN_RACE_TOTAL_AT_R0
        }
    }

    /// How many candidates run in round `r` of a race of `candidates`.
    pub(crate) fn running(&self, candidates: usize, r: usize) -> usize {
        (0..r).fold(candidates, |n, _| n.div_ceil(2))
    }

    /// Iterations the winner runs in the race.
    pub fn winner_iterations(&self) -> u64 {
        self.rounds.iter().map(|&n| u64::from(n)).sum()
    }

    /// Iterations every candidate runs in all, when the first candidate goes on by its own
    /// merit (one more run per round where it is carried beside the better half).
    pub fn work(&self, candidates: usize) -> u64 {
        self.rounds
            .iter()
            .enumerate()
            .map(|(r, &n)| u64::from(n) * self.running(candidates, r) as u64)
            .sum()
    }

    /// Iterations the losers run: the race's cost beyond the winner's own.
    pub fn losers_work(&self, candidates: usize) -> u64 {
        self.work(candidates) - self.winner_iterations()
    }
}

/// One candidate's part in a race, for the material's metadata.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RaceEntry {
    /// The candidate's name (`class`, `detail`, `structure:hexagons`...).
    pub name: String,
    /// Its pattern list.
    pub patterns: String,
    /// What was fitted to the photo.
    pub notes: Vec<String>,
    /// Its score (mean loss at the end of the round) in each round it ran; `None` where the
    /// loss was not finite.
    pub scores: Vec<Option<f64>>,
}

/// What a race decided.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RaceRecord {
    /// The plan it ran.
    pub plan: RacePlan,
    /// Index of the winner in `entries`.
    pub winner: usize,
    /// Every candidate, in the order proposed.
    pub entries: Vec<RaceEntry>,
    /// Iterations the losers ran: taken off the winner's at the capture's own resolution, on
    /// top of them at a coarser first level.
    pub losers_work: u64,
}

impl RaceRecord {
    /// The winner's name.
    pub fn winner_name(&self) -> &str {
        self.entries
            .get(self.winner)
            .map_or("", |e| e.name.as_str())
    }
}

/// A race's report after each candidate's run in a round.
#[derive(Clone, Copy, Debug)]
pub struct RaceStep {
    /// The round, from 0.
    pub round: usize,
    /// Rounds planned.
    pub rounds: usize,
    /// Index of the candidate that just ran.
    pub candidate: usize,
    /// Its score.
    pub score: f64,
    /// Iterations the race has run so far (every candidate's).
    pub work: u64,
    /// Iterations the race will run in all.
    pub work_total: u64,
}

/// What a race tells as it runs.
pub(crate) enum RaceEvent<'a> {
    /// The first candidate has run `look` iterations of its first round, its state in
    /// `engine` (to show while the race goes on).
    Look {
        /// The engine, at the first candidate's iteration `look`.
        engine: &'a dyn Engine,
        /// Its loss there.
        loss: f64,
    },
    /// A candidate finished its run in a round.
    Ran(&'a RaceStep),
}

/// The winner of a finished race.
pub(crate) struct Won {
    /// Its index.
    pub index: usize,
    /// Its state after the race.
    pub state: OptimState,
    /// Its loss records in the race.
    pub history: Vec<LossRecord>,
    /// Every candidate's scores, by index.
    pub scores: Vec<Vec<Option<f64>>>,
    /// Iterations every candidate ran, in all.
    pub work: u64,
}

/// Runs `plan` over `count` candidates. `make(i, state)` gives the engine of candidate `i`
/// set to `state` (its own fresh start when `None`); only one engine lives at a time, so a
/// race needs no more memory than a capture. `on_event` hears of the first candidate's look
/// after `look` iterations (none when 0 or not inside its first round) and of every run, and
/// may stop the race (then `None`). Deterministic: ties keep the earlier candidate, a
/// candidate whose loss is not finite never goes on while another's is, and looking changes
/// nothing.
pub(crate) fn race(
    count: usize,
    plan: &RacePlan,
    look: u32,
    mut make: impl FnMut(usize, Option<OptimState>) -> Result<Box<dyn Engine>, EngineError>,
    mut on_event: impl FnMut(RaceEvent<'_>) -> Control,
) -> Result<Option<Won>, EngineError> {
    let mut states: Vec<Option<OptimState>> = vec![None; count];
    let mut histories: Vec<Vec<LossRecord>> = vec![Vec::new(); count];
    let mut scores: Vec<Vec<Option<f64>>> = vec![Vec::new(); count];
    let mut alive: Vec<usize> = (0..count).collect();
    let work_total = plan.work(count);
    let mut work = 0;
    for (round, &n) in plan.rounds.iter().enumerate() {
        if alive.len() < 2 {
            break;
        }
        let mut ranked = Vec::with_capacity(alive.len());
        for &i in &alive {
            let mut engine = make(i, states[i].take())?;
            let tail = SCORE_TAIL.min(n);
            // Split in two for the look: the iterations are the same either way.
            let look = if round == 0 && i == 0 && look > 0 && look < n - tail {
                look
            } else {
                0
            };
            if look > 0 {
                let loss = engine.run(look, &mut histories[i])?.total;
                let event = RaceEvent::Look {
                    engine: engine.as_ref(),
                    loss,
                };
                if on_event(event) == Control::Stop {
                    return Ok(None);
                }
            }
            engine.run(n - tail - look, &mut histories[i])?;
            let mut sum = 0.0;
            for _ in 0..tail {
                sum += engine.run(1, &mut histories[i])?.total;
            }
            let score = sum / f64::from(tail.max(1));
            states[i] = Some(engine.state()?);
            scores[i].push(Some(score).filter(|s| s.is_finite()));
            work += u64::from(n);
            let step = RaceStep {
                round,
                rounds: plan.rounds.len(),
                candidate: i,
                score,
                work,
                work_total,
            };
            if on_event(RaceEvent::Ran(&step)) == Control::Stop {
                return Ok(None);
            }
            ranked.push((
                if score.is_finite() {
                    score
                } else {
                    f64::INFINITY
                },
                i,
            ));
        }
        // Stable: equal scores keep the proposal order.
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let keep = ranked.len().div_ceil(2);
        if keep == 1 || round + 1 == plan.rounds.len() {
            // The last round: its runners are judged below, with the margin.
            alive = ranked.iter().map(|&(_, i)| i).collect();
            break;
        }
        alive = ranked[..keep].iter().map(|&(_, i)| i).collect();
        // The first candidate goes on beside the kept ones (one more run in the round).
        if !alive.contains(&0) && ranked.iter().any(|&(_, i)| i == 0) {
            alive.push(0);
        }
        alive.sort_unstable();
    }
    // The best of the last round, where the first candidate keeps the win unless beaten by
    // CHALLENGE_MARGIN.
    let last = |i: usize| scores[i].last().copied().flatten().unwrap_or(f64::INFINITY);
    let best = alive
        .iter()
        .copied()
        .min_by(|&a, &b| last(a).total_cmp(&last(b)).then(a.cmp(&b)))
        .unwrap_or(0);
    let index = if alive.contains(&0)
        && last(0).is_finite()
        && last(best) >= last(0) * (1.0 - CHALLENGE_MARGIN)
    {
        0
    } else {
        best
    };
    let Some(state) = states[index].take() else {
        return Ok(None);
    };
    Ok(Some(Won {
        index,
        state,
        history: std::mem::take(&mut histories[index]),
        scores,
        work,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adam::{Adam, AdamConfig};
    use crate::capture::test_engines::Bowl;

    fn state(p: f32) -> OptimState {
        OptimState {
            params: vec![p; 4],
            adam: Adam::new(4, AdamConfig::default()),
        }
    }

    #[test]
    fn plans_halve_to_one_and_count_their_work() {
        assert_eq!(RacePlan::for_capture(2000, 1, false), None);
        assert_eq!(RacePlan::for_capture(100, 4, false), None);
        assert_eq!(RacePlan::for_capture(100, 4, true), None);
        // On one level a race needs 500 iterations; a coarse first level 150.
        assert_eq!(RacePlan::for_capture(499, 4, false), None);
        assert_eq!(
            RacePlan::for_capture(150, 2, true).unwrap().rounds,
            vec![75]
        );
        let p = RacePlan::for_capture(600, 4, false).unwrap();
        assert_eq!(p.rounds, vec![50, 50]);
        assert_eq!(p.work(4), 4 * 50 + 2 * 50);
        assert_eq!(p.winner_iterations(), 100);
        assert_eq!(p.losers_work(4), 200);
        let p = RacePlan::for_capture(2000, 5, false).unwrap();
        assert_eq!(p.rounds, vec![50, 50, 50]);
        assert_eq!(p.work(5), 50 * (5 + 3 + 2));
        assert_eq!(
            RacePlan::for_capture(500, 2, false).unwrap().rounds,
            vec![41]
        );
        // At a coarse first level the winner races through half of it: a 2000-iteration
        // pyramid's 500 at 64², four candidates in two rounds of 125; longer levels cap the
        // rounds.
        let p = RacePlan::for_capture(500, 4, true).unwrap();
        assert_eq!(p.rounds, vec![125, 125]);
        assert_eq!(p.winner_iterations(), 250);
        assert_eq!(
            RacePlan::for_capture(500, 5, true).unwrap().rounds,
            vec![83; 3]
        );
        assert_eq!(
            RacePlan::for_capture(2000, 4, true).unwrap().rounds,
            vec![150; 2]
        );
        assert_eq!(
            RacePlan::for_capture(150, 2, true).unwrap().rounds,
            vec![75]
        );
    }

    #[test]
    fn the_best_half_goes_on_and_the_best_of_the_last_round_wins() {
        // Bowls starting nearer 1 stay ahead: candidate 2 is nearest, then 0, 3, 1.
        let starts = [1.5f32, 3.0, 1.1, 2.0];
        let plan = RacePlan { rounds: vec![6, 6] };
        let mut made = Vec::new();
        let mut stepped = Vec::new();
        let mut looked = Vec::new();
        let won = race(
            4,
            &plan,
            0,
            |i, s| {
                made.push((i, s.as_ref().map(|s| s.iteration())));
                Ok(Box::new(Bowl(s.unwrap_or_else(|| state(starts[i])))))
            },
            |event| {
                match event {
                    RaceEvent::Ran(step) => stepped.push((step.round, step.candidate, step.work)),
                    RaceEvent::Look { engine, .. } => looked.push(engine.iteration()),
                }
                Control::Continue
            },
        )
        .unwrap()
        .unwrap();
        assert_eq!(won.index, 2);
        assert!(looked.is_empty());
        // Round 0 runs all four from fresh; round 1 the better two (candidate 0 among them
        // on its own merit) from their states.
        assert_eq!(
            made,
            vec![
                (0, None),
                (1, None),
                (2, None),
                (3, None),
                (0, Some(6)),
                (2, Some(6))
            ]
        );
        assert_eq!(stepped.last(), Some(&(1, 2, plan.work(4))));
        assert_eq!(won.state.iteration(), 12);
        let its: Vec<u64> = won.history.iter().map(|r| r.iteration).collect();
        assert_eq!(its, (1..=12).collect::<Vec<_>>());
        assert_eq!(won.scores[1].len(), 1);
        assert_eq!(won.scores[2].len(), 2);
        assert!(won.scores[2][1].unwrap() < won.scores[0][1].unwrap());

        // Looking at the first candidate (inside its first round, before the scored tail)
        // changes nothing: the same winner, state and scores.
        let plan = RacePlan {
            rounds: vec![10, 10],
        };
        let run = |look: u32, looked: &mut Vec<(u64, f64)>| {
            race(
                4,
                &plan,
                look,
                |i, s| Ok(Box::new(Bowl(s.unwrap_or_else(|| state(starts[i]))))),
                |event| {
                    if let RaceEvent::Look { engine, loss } = event {
                        looked.push((engine.iteration(), loss));
                    }
                    Control::Continue
                },
            )
            .unwrap()
            .unwrap()
        };
        let mut looked = Vec::new();
        let plain = run(0, &mut looked);
        assert!(looked.is_empty());
        let seen = run(2, &mut looked);
        assert_eq!(looked.len(), 1);
        assert_eq!(looked[0].0, 2);
        // The first candidate's own loss after two iterations.
        let own = Bowl(state(starts[0]))
            .run(2, &mut Vec::new())
            .unwrap()
            .total;
        assert_eq!(looked[0].1, own);
        assert_eq!(seen.index, plain.index);
        assert_eq!(seen.state.params, plain.state.params);
        assert_eq!(seen.scores, plain.scores);
        // A look at or past the scored tail is not taken.
        looked.clear();
        run(5, &mut looked);
        assert!(looked.is_empty());
    }

    #[test]
    fn a_stop_ends_the_race_without_a_winner() {
        let plan = RacePlan { rounds: vec![3] };
        let out = race(
            3,
            &plan,
            0,
            |_, s| Ok(Box::new(Bowl(s.unwrap_or_else(|| state(2.0))))),
            |event| match event {
                RaceEvent::Ran(step) if step.candidate == 1 => Control::Stop,
                _ => Control::Continue,
            },
        )
        .unwrap();
        assert!(out.is_none());
        // A stop at the look too.
        let mut made = 0;
        let out = race(
            3,
            &RacePlan { rounds: vec![8] },
            2,
            |_, s| {
                made += 1;
                Ok(Box::new(Bowl(s.unwrap_or_else(|| state(2.0)))))
            },
            |event| match event {
                RaceEvent::Look { .. } => Control::Stop,
                RaceEvent::Ran(_) => Control::Continue,
            },
        )
        .unwrap();
        assert!(out.is_none());
        assert_eq!(made, 1);
    }

    #[test]
    fn a_diverging_candidate_never_wins() {
        let plan = RacePlan { rounds: vec![4] };
        let won = race(
            2,
            &plan,
            0,
            |i, s| {
                let p = if i == 0 { f32::NAN } else { 5.0 };
                Ok(Box::new(Bowl(s.unwrap_or_else(|| state(p)))))
            },
            |_| Control::Continue,
        )
        .unwrap()
        .unwrap();
        assert_eq!(won.index, 1);
        assert_eq!(won.scores[0], vec![None]);
    }

    #[test]
    fn the_first_candidate_reaches_the_last_round_and_wins_unless_clearly_beaten() {
        // Bowls from 3.0 (candidate 0), 1.1, 1.2, 1.3: candidate 0 is last after round 0 but
        // goes on beside the two kept, and loses the final by far.
        let plan = RacePlan { rounds: vec![4, 4] };
        let starts = [3.0f32, 1.1, 1.2, 1.3];
        let mut made = Vec::new();
        let won = race(
            4,
            &plan,
            0,
            |i, s| {
                made.push(i);
                Ok(Box::new(Bowl(s.unwrap_or_else(|| state(starts[i])))))
            },
            |_| Control::Continue,
        )
        .unwrap()
        .unwrap();
        assert_eq!(made, vec![0, 1, 2, 3, 0, 1, 2]);
        assert_eq!(won.work, 7 * 4);
        assert_eq!(won.index, 1);
        // A challenger within the margin does not take the win.
        let near = [1.1f32, 1.098, 3.0];
        let won = race(
            3,
            &RacePlan { rounds: vec![4, 4] },
            0,
            |i, s| Ok(Box::new(Bowl(s.unwrap_or_else(|| state(near[i]))))),
            |_| Control::Continue,
        )
        .unwrap()
        .unwrap();
        assert_eq!(won.index, 0);
        let (a, b) = (won.scores[0][1].unwrap(), won.scores[1][1].unwrap());
        assert!(b < a && b > a * (1.0 - CHALLENGE_MARGIN), "{a} {b}");
    }
}
