//! Capture checkpoints: the optimisation state (weights, Adam's moments and step) and the loss
//! history so far, as JSON in object storage under `checkpoints/<job id>.json`.
//!
//! Floats of the state are stored as their IEEE bit patterns (JSON integers), because a
//! resumed run must continue from exactly the same numbers, and decimal round trips of
//! floats are only as exact as the JSON parser. The history is metadata and stays decimal.

use serde::{Deserialize, Serialize};
use swatch_optim::adam::{Adam, AdamConfig};
use swatch_optim::capture::RaceRecord;
use swatch_optim::engine::{LossRecord, OptimState};
use swatch_store::JobId;

/// Version of the checkpoint document.
const FORMAT: u32 = 1;
/// Largest checkpoint read back (a 64 KiB blob's state and a long history fit easily).
pub const MAX_CHECKPOINT_BYTES: u64 = 32 * 1024 * 1024;

/// The object key of `job`'s checkpoint.
pub fn checkpoint_key(job: JobId) -> String {
    format!("checkpoints/{job}.json")
}

/// A capture's resumable state.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// The job it belongs to.
    pub job: JobId,
    /// The optimisation state.
    pub state: OptimState,
    /// The losses of every iteration done so far.
    pub history: Vec<LossRecord>,
    /// Optimisation seconds spent so far (over all attempts).
    pub seconds: f64,
    /// The race's outcome, for a capture that raced its candidate inputs: a resumed job
    /// keeps the winner instead of racing again.
    pub race: Option<RaceRecord>,
}

#[derive(Serialize, Deserialize)]
struct Document {
    format: u32,
    job: JobId,
    step: u64,
    params: Vec<u32>,
    m: Vec<u32>,
    v: Vec<u32>,
    /// lr, beta1, beta2, eps as f64 bits.
    adam: [u64; 4],
    seconds: f64,
    history: Vec<LossRecord>,
    /// Absent in checkpoints of captures that did not race (and of earlier versions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    race: Option<RaceRecord>,
}

/// Why a stored checkpoint cannot be used (the job then starts over).
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum CheckpointError {
    /// Not a checkpoint document.
    #[error("malformed checkpoint: {0}")]
    Malformed(String),
    /// Written by an unknown format version.
    #[error("checkpoint format {0} is not supported")]
    Format(u32),
    /// Another job's checkpoint.
    #[error("checkpoint belongs to job {0}")]
    OtherJob(JobId),
    /// Inconsistent contents (lengths, non-finite values, history beyond the step).
    #[error("inconsistent checkpoint: {0}")]
    Inconsistent(&'static str),
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn floats(v: &[u32]) -> Vec<f32> {
    v.iter().map(|&b| f32::from_bits(b)).collect()
}

impl Checkpoint {
    /// The JSON bytes.
    pub fn encode(&self) -> Result<Vec<u8>, CheckpointError> {
        let c = self.state.adam.config;
        let doc = Document {
            format: FORMAT,
            job: self.job,
            step: self.state.adam.step,
            params: bits(&self.state.params),
            m: bits(&self.state.adam.m),
            v: bits(&self.state.adam.v),
            adam: [
                c.lr.to_bits(),
                c.beta1.to_bits(),
                c.beta2.to_bits(),
                c.eps.to_bits(),
            ],
            seconds: if self.seconds.is_finite() {
                self.seconds.max(0.0)
            } else {
                0.0
            },
            history: self.history.clone(),
            race: self.race.clone(),
        };
        serde_json::to_vec(&doc).map_err(|e| CheckpointError::Malformed(e.to_string()))
    }

    /// Reads a checkpoint of `job` back, checking it is whole and consistent.
    pub fn decode(bytes: &[u8], job: JobId) -> Result<Self, CheckpointError> {
        let doc: Document =
            serde_json::from_slice(bytes).map_err(|e| CheckpointError::Malformed(e.to_string()))?;
        if doc.format != FORMAT {
            return Err(CheckpointError::Format(doc.format));
        }
        if doc.job != job {
            return Err(CheckpointError::OtherJob(doc.job));
        }
        if doc.params.len() != doc.m.len() || doc.params.len() != doc.v.len() {
            return Err(CheckpointError::Inconsistent(
                "parameter and moment counts differ",
            ));
        }
        let [lr, beta1, beta2, eps] = doc.adam.map(f64::from_bits);
        let config = AdamConfig {
            lr,
            beta1,
            beta2,
            eps,
        };
        let (params, m, v) = (floats(&doc.params), floats(&doc.m), floats(&doc.v));
        if params.iter().chain(&m).chain(&v).any(|x| !x.is_finite())
            || [lr, beta1, beta2, eps].iter().any(|x| !x.is_finite())
        {
            return Err(CheckpointError::Inconsistent("non-finite values"));
        }
        if doc
            .history
            .iter()
            .any(|r| r.iteration == 0 || r.iteration > doc.step)
        {
            return Err(CheckpointError::Inconsistent("history beyond the step"));
        }
        Ok(Self {
            job,
            state: OptimState {
                params,
                adam: Adam {
                    config,
                    m,
                    v,
                    step: doc.step,
                },
            },
            history: doc.history,
            race: doc.race,
            seconds: if doc.seconds.is_finite() {
                doc.seconds.max(0.0)
            } else {
                0.0
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swatch_optim::pipeline::LossTerms;

    fn sample(job: JobId) -> Checkpoint {
        // Values chosen to be awkward in decimal: subnormals, long mantissas, negative zero.
        let params = vec![0.1f32, -0.0, f32::MIN_POSITIVE / 3.0, 1.0 / 3.0, 12345.679];
        let mut adam = Adam::new(params.len(), AdamConfig::default());
        adam.m = params.iter().map(|x| x * 0.7).collect();
        adam.v = params.iter().map(|x| x * x + 1e-30).collect();
        adam.step = 3;
        let terms = LossTerms {
            total: 0.123456789,
            td: 0.1,
            l1: 0.02,
            spectrum: 0.0,
        };
        Checkpoint {
            job,
            state: OptimState { params, adam },
            history: (1..=3)
                .map(|iteration| LossRecord { iteration, terms })
                .collect(),
            seconds: 1.5,
            race: None,
        }
    }

    #[test]
    fn checkpoints_round_trip_bit_for_bit() {
        let job = JobId::new();
        let c = sample(job);
        let back = Checkpoint::decode(&c.encode().unwrap(), job).unwrap();
        assert_eq!(bits(&back.state.params), bits(&c.state.params));
        assert_eq!(bits(&back.state.adam.m), bits(&c.state.adam.m));
        assert_eq!(bits(&back.state.adam.v), bits(&c.state.adam.v));
        assert_eq!(back.state.adam.step, 3);
        assert_eq!(back.state.adam.config, c.state.adam.config);
        assert_eq!(back.history.len(), 3);
        assert_eq!(back.seconds, 1.5);
        assert_eq!(back.race, None);
    }

    #[test]
    fn a_race_outcome_round_trips() {
        use swatch_optim::capture::{RaceEntry, RacePlan};
        let job = JobId::new();
        let mut c = sample(job);
        c.race = Some(RaceRecord {
            plan: RacePlan {
                rounds: vec![25, 25],
            },
            winner: 1,
            entries: ["class", "structure:hexagons"]
                .iter()
                .map(|name| RaceEntry {
                    name: name.to_string(),
                    patterns: "fbm;hexagons:cells=8".into(),
                    notes: vec!["hexagons cells=8".into()],
                    scores: vec![Some(0.25), None],
                })
                .collect(),
            losers_work: 25,
        });
        let back = Checkpoint::decode(&c.encode().unwrap(), job).unwrap();
        assert_eq!(back.race, c.race);
    }

    #[test]
    fn another_jobs_checkpoint_is_refused() {
        let c = sample(JobId::new());
        let other = JobId::new();
        assert!(matches!(
            Checkpoint::decode(&c.encode().unwrap(), other),
            Err(CheckpointError::OtherJob(_))
        ));
    }

    #[test]
    fn garbage_and_inconsistent_checkpoints_are_refused() {
        let job = JobId::new();
        assert!(matches!(
            Checkpoint::decode(b"{not json", job),
            Err(CheckpointError::Malformed(_))
        ));
        let mut c = sample(job);
        c.state.adam.m.pop();
        assert!(matches!(
            Checkpoint::decode(&c.encode().unwrap(), job),
            Err(CheckpointError::Inconsistent(_))
        ));
        let mut c = sample(job);
        c.state.params[0] = f32::NAN;
        assert!(Checkpoint::decode(&c.encode().unwrap(), job).is_err());
        let mut c = sample(job);
        c.state.adam.step = 2;
        assert!(Checkpoint::decode(&c.encode().unwrap(), job).is_err());
    }

    #[test]
    fn the_key_names_the_job() {
        let job = JobId::new();
        assert_eq!(checkpoint_key(job), format!("checkpoints/{job}.json"));
        assert!(swatch_store::validate_object_key(&checkpoint_key(job)).is_ok());
    }
}
