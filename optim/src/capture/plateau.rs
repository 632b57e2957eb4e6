//! Early stopping: a capture ends once its smoothed loss stops improving, between a floor and
//! the capture's iterations (the ceiling).
//!
//! One iteration's loss wobbles with Adam's steps (and the loss is not even monotone), so the
//! rule watches an exponential moving average of it and compares the average now with the
//! average `window` iterations earlier. The detector is a pure function of the loss history,
//! so a resumed capture, replaying its checkpoint's history, stops where an uninterrupted one
//! would.

use serde::{Deserialize, Serialize};

use crate::engine::LossRecord;

/// When a capture counts as finished before its last iteration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateauRule {
    /// Never stop before this many iterations.
    pub floor: u64,
    /// Half-life of the moving average, in iterations.
    pub half_life: f64,
    /// Iterations between the two averages compared.
    pub window: u64,
    /// Stop when the average fell by less than this fraction over the window.
    pub min_gain: f64,
}

impl Default for PlateauRule {
    /// At least 400 iterations; stop when the loss averaged over ~50 iterations fell by less
    /// than 1% over the last 200.
    fn default() -> Self {
        Self {
            floor: 400,
            half_life: 35.0,
            window: 200,
            min_gain: 0.01,
        }
    }
}

/// Why an optimisation ended.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum StopReason {
    /// Every iteration asked for was run.
    Budget {
        /// Iterations run.
        iteration: u64,
    },
    /// The smoothed loss stopped improving.
    Plateau {
        /// The iteration it stopped at.
        iteration: u64,
        /// The average's relative fall over the last window.
        gain: f64,
    },
}

/// The moving average of a loss history and its past values, fed record by record.
#[derive(Clone, Debug)]
pub struct Plateau {
    rule: PlateauRule,
    /// The iteration the watched stretch starts after (a schedule's last level starts there):
    /// earlier records are ignored and the floor counts from it.
    origin: u64,
    /// `(iteration, average)` after each record, oldest first (at most a window's worth kept).
    averages: std::collections::VecDeque<(u64, f64)>,
}

impl Plateau {
    /// A detector for `rule` watching the iterations after `origin`, fed with `history` so
    /// far.
    pub fn new(rule: PlateauRule, origin: u64, history: &[LossRecord]) -> Self {
        let mut p = Self {
            rule,
            origin,
            averages: Default::default(),
        };
        for r in history {
            p.push(r);
        }
        p
    }

    /// Takes one more record (records may skip iterations, as a GPU engine's do).
    pub fn push(&mut self, record: &LossRecord) {
        let loss = record.terms.total;
        if !loss.is_finite() || record.iteration <= self.origin {
            return;
        }
        let average = match self.averages.back() {
            Some(&(at, avg)) if record.iteration > at => {
                // The weight of the new value grows with the iterations it stands for.
                let gap = (record.iteration - at) as f64;
                let keep = 0.5f64.powf(gap / self.rule.half_life.max(1e-9));
                keep * avg + (1.0 - keep) * loss
            }
            Some(_) => return,
            None => loss,
        };
        self.averages.push_back((record.iteration, average));
        // Keep one entry at or before `now - window`, and everything after it.
        while self.averages.len() > 2 && self.averages[1].0 + self.rule.window <= record.iteration {
            self.averages.pop_front();
        }
    }

    /// The stop, if the history fed so far has reached a plateau.
    pub fn reached(&self) -> Option<StopReason> {
        let &(now, avg) = self.averages.back()?;
        let &(then, old) = self.averages.front()?;
        if now < self.origin + self.rule.floor || now < then + self.rule.window || old <= 0.0 {
            return None;
        }
        let gain = (old - avg) / old;
        (gain < self.rule.min_gain).then_some(StopReason::Plateau {
            iteration: now,
            gain,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::LossTerms;

    fn record(iteration: u64, total: f64) -> LossRecord {
        LossRecord {
            iteration,
            terms: LossTerms {
                total,
                td: total,
                l1: 0.0,
                spectrum: 0.0,
            },
        }
    }

    /// A loss falling as `1 + 10/i`, with a wobble: it keeps falling slower and slower.
    fn falling(i: u64) -> f64 {
        1.0 + 10.0 / i as f64 + 0.02 * ((i * 7919 % 13) as f64 / 13.0 - 0.5)
    }

    fn first_stop(rule: PlateauRule, loss: impl Fn(u64) -> f64, upto: u64) -> Option<StopReason> {
        let mut p = Plateau::new(rule, 0, &[]);
        (1..=upto).find_map(|i| {
            p.push(&record(i, loss(i)));
            p.reached()
        })
    }

    #[test]
    fn a_falling_loss_goes_on_and_a_flat_one_stops_after_the_floor() {
        let rule = PlateauRule::default();
        // Steady 10% falls never stop.
        assert_eq!(first_stop(rule, |i| 0.999f64.powi(i as i32), 3000), None);
        // A flat loss stops at the floor, not before.
        let stop = first_stop(rule, |i| 1.0 + 0.01 * ((i % 3) as f64), 3000).unwrap();
        assert!(matches!(stop, StopReason::Plateau { iteration, .. } if iteration == rule.floor));
        // 1 + 10/i: the average (lagging ~50 iterations) falls by under 1% over 200
        // iterations once 2000 / ((i − 250)(i − 50)) < 0.01, near i = 610.
        let StopReason::Plateau { iteration, gain } = first_stop(rule, falling, 5000).unwrap()
        else {
            panic!("no plateau")
        };
        assert!((560..720).contains(&iteration), "{iteration}");
        assert!(gain < rule.min_gain);
    }

    #[test]
    fn the_detector_is_a_function_of_the_history_however_it_is_fed() {
        let rule = PlateauRule::default();
        let history: Vec<LossRecord> = (1..=1500).map(|i| record(i, falling(i))).collect();
        let whole = Plateau::new(rule, 0, &history);
        let mut fed = Plateau::new(rule, 0, &history[..700]);
        for r in &history[700..] {
            fed.push(r);
        }
        assert_eq!(whole.reached(), fed.reached());
        assert_eq!(whole.averages, fed.averages);
    }

    #[test]
    fn a_later_origin_ignores_what_came_before_and_moves_the_floor() {
        let rule = PlateauRule::default();
        // A coarse level's losses (here ten times larger, still falling) do not count.
        let history: Vec<LossRecord> = (1..=300).map(|i| record(i, 10.0 * falling(i))).collect();
        let mut p = Plateau::new(rule, 300, &history);
        assert!(p.averages.is_empty());
        let stop = (301..=3000).find_map(|i| {
            p.push(&record(i, 1.0 + 0.01 * ((i % 3) as f64)));
            p.reached()
        });
        assert!(
            matches!(stop, Some(StopReason::Plateau { iteration, .. }) if iteration == 300 + rule.floor),
            "{stop:?}"
        );
    }

    #[test]
    fn sparse_records_and_bad_values_are_taken_in_stride() {
        let rule = PlateauRule::default();
        // Every 10th iteration only (a GPU engine's read-backs) stops near the dense run.
        let mut p = Plateau::new(rule, 0, &[]);
        let sparse = (1..=500)
            .map(|k| k * 10)
            .find_map(|i| {
                p.push(&record(i, falling(i)));
                p.reached()
            })
            .unwrap();
        let dense = first_stop(rule, falling, 5000).unwrap();
        let it = |s: StopReason| match s {
            StopReason::Plateau { iteration, .. } | StopReason::Budget { iteration } => iteration,
        };
        assert!(it(sparse).abs_diff(it(dense)) <= 60, "{sparse:?} {dense:?}");
        // Non-finite losses and repeated iterations are ignored.
        let mut q = Plateau::new(rule, 0, &[record(1, 2.0)]);
        q.push(&record(2, f64::NAN));
        q.push(&record(1, 5.0));
        assert_eq!(q.averages.len(), 1);
        assert_eq!(Plateau::new(rule, 0, &[]).reached(), None);
    }
}
