//! The optimisation schedule: levels of increasing resolution, each with its iterations and
//! learning rate, and when the last one may stop early.
//!
//! The prior is resolution independent (procedural inputs are regenerated at each level's
//! resolution, the slope factor `s = H·R/768` keeps normals the same), so a capture can start
//! small, where an iteration costs a sixteenth of one at 256², and carry its weights and
//! Adam's moments up level by level; the engine of each level computes its own target Gram
//! matrices once. Level boundaries are fixed iteration counts, so the level of any
//! checkpoint follows from its iteration and a resumed capture takes the path an
//! uninterrupted one does.

use serde::{Deserialize, Serialize};
use swatch_core::limits;
pub use swatch_core::schedule::ScheduleKind;

use super::plateau::PlateauRule;
use crate::adam::AdamConfig;

/// One level of a schedule.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Level {
    /// The optimisation resolution of this level.
    pub resolution: u32,
    /// Adam iterations at this level.
    pub iterations: u64,
    /// Adam's learning rate at this level.
    pub lr: f64,
}

/// A capture's levels, coarsest first (the last one at R0), and its early stop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// The kind this schedule was planned from.
    pub kind: ScheduleKind,
    /// The levels, coarsest first; their iterations add up to the capture's at most (a
    /// pyramid runs fewer, cheaper ones).
    pub levels: Vec<Level>,
    /// Early stopping on the last level (`None`: every iteration runs).
    pub stop: Option<PlateauRule>,
    /// The material is the mean of the parameters over the last level's last this many
    /// iterations (1: the last iterate, as the paper takes; materials from before it read 1).
    #[serde(default = "one")]
    pub average_last: u32,
}

fn one() -> u32 {
    1
}

/// Iterates a pyramid's material averages at the end of R0. There Adam's steps make TD swing
/// by several per cent from one iteration to the next; over 20 default captures (the ten
/// photos, seeds 0 and 1) the mean of the last 10 iterates had TD x0.96 of the last iterate's
/// (95%: x0.93-0.99) at spectrum x1.00 and L1 x0.99, and over R0's last 100 iterations its
/// TD wandered a fifth as much from report to report. The mean of the last 2 or 3 cancels
/// less of the swing (x0.99, x0.97); of 25 or 50, or a moving average, gains no more.
pub const PYRAMID_AVERAGE_LAST: u32 = 10;

/// Share of a pyramid's iterations run at each level below R0, up to [`COARSE_CAPS`].
const LEVEL_SHARE: f64 = 0.25;
/// The most iterations run at R0/4 and at R0/2. On the CPU engine an iteration there costs about
/// a fifth and 0.38 of one at R0 (its pixels, plus the VGG's fixed costs), and past a few hundred
/// the coarse levels add little that R0 does not redo: capped, a pyramid of 2000 (300 + 400 +
/// 400) took x0.29 of the paper's time over the ten shared photos at TD x1.06 (seed 0), against
/// x0.34 at TD x1.08 uncapped (500 + 500 + 400); over 48 photo-seed pairs (seeds 0 to 4) it took
/// x0.28 at TD x1.01 and spectrum x0.95 (TD x0.97 with the material the mean of R0's last
/// [`PYRAMID_AVERAGE_LAST`] iterates). Short budgets never reach the caps.
const COARSE_CAPS: [u64; COARSE_LEVELS as usize] = [300, 400];
/// Share run at R0 (more at short budgets, up to [`PYRAMID_FLOOR`]). With a quarter at each of
/// 64², 128² and 256² a pyramid of 2000 took ×0.35 of the paper's time on the CPU engine (most
/// of it at R0); with a fifth at R0 it takes ×0.32 (black leather: 407 s against ~1257 s on two
/// cores), at about the paper's quality.
const LAST_LEVEL_SHARE: f64 = 0.2;
/// Fewer iterations per level than this, and a pyramid is one level.
const MIN_LEVEL_ITERATIONS: u64 = 10;
/// A pyramid's levels below R0, at most.
const COARSE_LEVELS: u32 = 2;
/// Iterations of R0 a pyramid runs at least before it may stop: the coarse levels have
/// done most of the work by then.
const PYRAMID_FLOOR: u64 = 200;

impl Schedule {
    /// The schedule of `kind` for a capture of `iterations` at `resolution` (R0).
    pub fn plan(kind: ScheduleKind, resolution: u32, iterations: u64) -> Self {
        let lr = AdamConfig::default().lr;
        let single = || {
            vec![Level {
                resolution,
                iterations,
                lr,
            }]
        };
        match kind {
            ScheduleKind::Paper => Self {
                kind,
                levels: single(),
                stop: None,
                average_last: 1,
            },
            ScheduleKind::Plateau => Self {
                kind,
                levels: single(),
                stop: Some(PlateauRule::default()),
                average_last: 1,
            },
            ScheduleKind::Pyramid => {
                // (resolution, cap) of each level below R0, coarsest first.
                let coarse: Vec<(u32, u64)> = (1..=COARSE_LEVELS)
                    .rev()
                    .filter(|&k| resolution.is_multiple_of(1 << k))
                    .map(|k| (resolution >> k, COARSE_CAPS[(COARSE_LEVELS - k) as usize]))
                    .filter(|&(r, _)| limits::check_resolution(r).is_ok())
                    .collect();
                let each = (iterations as f64 * LEVEL_SHARE).round() as u64;
                let mut levels: Vec<Level> = coarse
                    .iter()
                    .map(|&(r, cap)| Level {
                        resolution: r,
                        iterations: each.min(cap),
                        lr,
                    })
                    .collect();
                // Too short to share (or no coarser level): one level of every iteration.
                let last = if each < MIN_LEVEL_ITERATIONS || levels.is_empty() {
                    levels.clear();
                    iterations
                } else {
                    // A fifth of a short budget is below the plateau's floor: R0 then gets up
                    // to the floor from what the coarse levels left (at 300: 75 + 75 + 150;
                    // over ten photos TD went from x0.68 to x0.56 of the reference's).
                    let coarse_total: u64 = levels.iter().map(|l| l.iterations).sum();
                    let left = iterations.saturating_sub(coarse_total);
                    ((iterations as f64 * LAST_LEVEL_SHARE).round() as u64)
                        .max(left.min(PYRAMID_FLOOR))
                        .max(MIN_LEVEL_ITERATIONS)
                };
                levels.push(Level {
                    resolution,
                    iterations: last,
                    lr,
                });
                Self {
                    kind,
                    levels,
                    stop: Some(PlateauRule {
                        floor: PYRAMID_FLOOR,
                        ..PlateauRule::default()
                    }),
                    average_last: PYRAMID_AVERAGE_LAST,
                }
            }
        }
    }

    /// Iterations in all.
    pub fn total(&self) -> u64 {
        self.levels.iter().map(|l| l.iterations).sum()
    }

    /// The engine step at which each level ends, when `offset` of the first level's
    /// iterations went to a race instead (the race runs at the first level).
    pub fn ends(&self, offset: u64) -> Vec<u64> {
        self.levels
            .iter()
            .scan(0u64, |end, l| {
                *end += l.iterations;
                Some(end.saturating_sub(offset))
            })
            .collect()
    }

    /// The level an engine at `step` works on (the last one once every level is done).
    pub fn level_at(&self, step: u64, offset: u64) -> usize {
        let ends = self.ends(offset);
        ends.iter()
            .position(|&end| step < end)
            .unwrap_or(ends.len().saturating_sub(1))
    }

    /// The first level's iterations: the budget a race or the start choice works within.
    pub fn first_iterations(&self) -> u64 {
        self.levels.first().map_or(0, |l| l.iterations)
    }

    /// Whether the first level is coarser than the last (R0), as a pyramid's is.
    pub fn starts_coarse(&self) -> bool {
        match (self.levels.first(), self.levels.last()) {
            (Some(first), Some(last)) => first.resolution < last.resolution,
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_schedule_is_one_level_without_a_stop() {
        let s = Schedule::plan(ScheduleKind::Paper, 256, 2000);
        assert_eq!(s.levels.len(), 1);
        assert_eq!(
            (s.levels[0].resolution, s.levels[0].iterations),
            (256, 2000)
        );
        assert_eq!(s.levels[0].lr, AdamConfig::default().lr);
        assert!(s.stop.is_none());
        assert_eq!(s.average_last, 1);
        assert!(!s.starts_coarse());
        assert!(
            Schedule::plan(ScheduleKind::Plateau, 256, 2000)
                .stop
                .is_some()
        );
    }

    #[test]
    fn a_pyramid_climbs_by_halves_through_valid_resolutions() {
        let s = Schedule::plan(ScheduleKind::Pyramid, 256, 2000);
        assert!(s.starts_coarse());
        let res: Vec<u32> = s.levels.iter().map(|l| l.resolution).collect();
        assert_eq!(res, [64, 128, 256]);
        let its: Vec<u64> = s.levels.iter().map(|l| l.iterations).collect();
        assert_eq!(its, [300, 400, 400]);
        assert_eq!(s.total(), 1100);
        assert_eq!(s.stop.unwrap().floor, PYRAMID_FLOOR);
        assert_eq!(s.average_last, PYRAMID_AVERAGE_LAST);
        // 64 is the smallest resolution; 96 has no valid half.
        for (r0, want) in [
            (64u32, vec![64u32]),
            (96, vec![96]),
            (128, vec![64, 128]),
            (192, vec![96, 192]),
            (512, vec![128, 256, 512]),
        ] {
            let s = Schedule::plan(ScheduleKind::Pyramid, r0, 1000);
            let got: Vec<u32> = s.levels.iter().map(|l| l.resolution).collect();
            assert_eq!(got, want, "R0 {r0}");
            let one = want.len() == 1;
            let coarse = 250 * (want.len() as u64 - 1);
            assert_eq!(s.total(), if one { 1000 } else { coarse + 200 });
        }
        // Too few iterations to share: one level.
        let s = Schedule::plan(ScheduleKind::Pyramid, 256, 30);
        assert_eq!(s.levels.len(), 1);
        assert_eq!(s.total(), 30);
        // A short budget: R0 gets up to the plateau's floor from what the coarse levels left.
        let its = |n| -> Vec<u64> {
            Schedule::plan(ScheduleKind::Pyramid, 256, n)
                .levels
                .iter()
                .map(|l| l.iterations)
                .collect()
        };
        assert_eq!(its(40), [10, 10, 20]);
        assert_eq!(its(300), [75, 75, 150]);
        assert_eq!(its(600), [150, 150, 200]);
        assert_eq!(its(1000), [250, 250, 200]);
        // Long budgets: the coarse levels stop at their caps, R0 takes its fifth.
        assert_eq!(its(1400), [300, 350, 280]);
        assert_eq!(its(10000), [300, 400, 2000]);
        // One level below R0 (128²: only 64²) takes R0/2's cap.
        let s = Schedule::plan(ScheduleKind::Pyramid, 128, 4000);
        let got: Vec<(u32, u64)> = s
            .levels
            .iter()
            .map(|l| (l.resolution, l.iterations))
            .collect();
        assert_eq!(got, [(64, 400), (128, 800)]);
    }

    #[test]
    fn a_schedule_recorded_before_averaging_reads_as_the_last_iterate() {
        let s = Schedule::plan(ScheduleKind::Pyramid, 256, 2000);
        let mut json = serde_json::to_value(&s).unwrap();
        assert_eq!(json["average_last"], PYRAMID_AVERAGE_LAST);
        json.as_object_mut().unwrap().remove("average_last");
        let old: Schedule = serde_json::from_value(json).unwrap();
        assert_eq!(old.average_last, 1);
        assert_eq!(old.levels, s.levels);
    }

    #[test]
    fn levels_follow_from_the_step_and_a_race_comes_off_the_first() {
        let s = Schedule::plan(ScheduleKind::Pyramid, 256, 2000);
        assert_eq!(s.ends(0), [300, 700, 1100]);
        assert_eq!(s.ends(100), [200, 600, 1000]);
        assert_eq!(s.level_at(0, 0), 0);
        assert_eq!(s.level_at(299, 0), 0);
        assert_eq!(s.level_at(300, 0), 1);
        assert_eq!(s.level_at(700, 0), 2);
        assert_eq!(s.level_at(1500, 0), 2);
        assert_eq!(s.level_at(250, 100), 1);
        assert_eq!(s.first_iterations(), 300);
    }
}
