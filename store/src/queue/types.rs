//! Jobs and what they carry: kinds, states, progress, new jobs, results, and jobs as shown.

use chrono::{DateTime, Utc};
use serde::{Deserialize, Serialize};

#[cfg(doc)]
use super::limits::MAX_PAYLOAD_BYTES;
#[cfg(doc)]
use crate::Store;
use crate::materials::MaterialInput;
use crate::{JobId, MaterialId, StoreError, TenantId};

/// What a job does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JobKind {
    /// Optimise a material from a photo.
    Capture,
    /// Render maps of a stored material (large sizes, on a GPU worker where there is one).
    Render,
    /// Fine-tune a stored material after pattern edits or toward guide maps.
    Edit,
}

impl JobKind {
    /// True for the kinds that run the optimiser (with progress and checkpoints).
    pub fn optimises(self) -> bool {
        matches!(self, JobKind::Capture | JobKind::Edit)
    }

    /// The stored name.
    pub fn as_str(self) -> &'static str {
        match self {
            JobKind::Capture => "capture",
            JobKind::Render => "render",
            JobKind::Edit => "edit",
        }
    }

    pub(super) fn parse(s: &str) -> Result<Self, StoreError> {
        match s {
            "capture" => Ok(JobKind::Capture),
            "render" => Ok(JobKind::Render),
            "edit" => Ok(JobKind::Edit),
            _ => Err(StoreError::Corrupt(format!("job kind {s:?}"))),
        }
    }
}

/// Where a job is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JobState {
    /// Waiting for a worker (possibly until `run_after`, after a failed attempt).
    Queued,
    /// Held by a worker under a lease.
    Running,
    /// Finished with a stored result.
    Succeeded,
    /// Gave up after its last attempt, or failed permanently; `error` says why.
    Failed,
    /// Cancelled by its tenant.
    Cancelled,
}

impl JobState {
    /// The stored name.
    pub fn as_str(self) -> &'static str {
        match self {
            JobState::Queued => "queued",
            JobState::Running => "running",
            JobState::Succeeded => "succeeded",
            JobState::Failed => "failed",
            JobState::Cancelled => "cancelled",
        }
    }

    /// True for states a job never leaves.
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            JobState::Succeeded | JobState::Failed | JobState::Cancelled
        )
    }

    pub(super) fn parse(s: &str) -> Result<Self, StoreError> {
        match s {
            "queued" => Ok(JobState::Queued),
            "running" => Ok(JobState::Running),
            "succeeded" => Ok(JobState::Succeeded),
            "failed" => Ok(JobState::Failed),
            "cancelled" => Ok(JobState::Cancelled),
            _ => Err(StoreError::Corrupt(format!("job state {s:?}"))),
        }
    }
}

/// Progress reported by the worker at each heartbeat (stored as JSON).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// Iterations done.
    pub iteration: u32,
    /// Iterations planned.
    pub total: u32,
    /// The current loss, if known.
    pub loss: Option<f64>,
    /// Estimated seconds to completion, if known.
    pub eta_seconds: Option<f64>,
    /// The latest preview material published ([`Store::publish_preview`]), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preview: Option<Preview>,
}

/// A preview material of a running capture: what it had reached, and where.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Preview {
    /// The material.
    pub material: MaterialId,
    /// The schedule level it comes from (0 is the coarsest).
    pub level: u32,
    /// That level's optimisation resolution.
    pub resolution: u32,
    /// The capture's iteration it was taken at.
    pub iteration: u32,
}

impl Progress {
    pub(super) fn to_json(self) -> Result<String, StoreError> {
        let finite = |x: Option<f64>| x.is_none_or(f64::is_finite);
        if !finite(self.loss)
            || !finite(self.eta_seconds)
            || self.eta_seconds.is_some_and(|e| e < 0.0)
        {
            return Err(StoreError::Invalid(
                "progress loss and ETA must be finite (ETA non-negative)".into(),
            ));
        }
        serde_json::to_string(&self).map_err(|e| StoreError::Invalid(e.to_string()))
    }
}

/// A job to enqueue.
#[derive(Debug, Clone, PartialEq)]
pub struct NewJob {
    /// Its owner.
    pub tenant: TenantId,
    /// What it does.
    pub kind: JobKind,
    /// Its parameters (at most [`MAX_PAYLOAD_BYTES`] serialised).
    pub payload: serde_json::Value,
    /// Attempts before it fails; `None` takes [`crate::StoreConfig::default_max_attempts`].
    pub max_attempts: Option<u32>,
    /// If set, enqueueing while a live job of the tenant has the same key returns that job
    /// instead (e.g. one render job per material and variant).
    pub dedupe_key: Option<String>,
}

impl NewJob {
    /// A job with default attempts and no de-duplication.
    pub fn new(tenant: TenantId, kind: JobKind, payload: serde_json::Value) -> Self {
        Self {
            tenant,
            kind,
            payload,
            max_attempts: None,
            dedupe_key: None,
        }
    }
}

/// What a successful job produced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JobOutput {
    /// A stored material (captures).
    Material(MaterialId),
    /// An object in object storage (renders).
    Object(String),
}

/// What a worker hands to [`Store::complete`].
#[derive(Debug, Clone, PartialEq)]
pub enum JobResult {
    /// A material, inserted in the same transaction as the state change.
    Material(MaterialInput),
    /// The key of an object the worker already wrote.
    Object(String),
}

/// A job as the API shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Its id.
    pub id: JobId,
    /// Its owner.
    pub tenant: TenantId,
    /// What it does.
    pub kind: JobKind,
    /// Where it is.
    pub state: JobState,
    /// Its parameters.
    pub payload: serde_json::Value,
    /// Attempts started so far.
    pub attempts: u32,
    /// Attempts allowed.
    pub max_attempts: u32,
    /// Not claimable before this time.
    pub run_after: DateTime<Utc>,
    /// The worker holding (or last holding) it.
    pub lease_owner: Option<String>,
    /// When the current lease ends (running jobs).
    pub lease_expires_at: Option<DateTime<Utc>>,
    /// The last heartbeat.
    pub heartbeat_at: Option<DateTime<Utc>>,
    /// The last reported progress.
    pub progress: Option<Progress>,
    /// The object key of the latest checkpoint.
    pub checkpoint_key: Option<String>,
    /// The result, once succeeded.
    pub output: Option<JobOutput>,
    /// Why the last attempt failed (or why it was given up).
    pub error: Option<String>,
    /// When it was enqueued.
    pub created_at: DateTime<Utc>,
    /// The last change.
    pub updated_at: DateTime<Utc>,
    /// When it reached a terminal state.
    pub finished_at: Option<DateTime<Utc>>,
}

/// A job a worker now holds under a lease.
#[derive(Debug, Clone, PartialEq)]
pub struct ClaimedJob {
    /// Its id.
    pub id: JobId,
    /// Its owner.
    pub tenant: TenantId,
    /// What it does.
    pub kind: JobKind,
    /// Its parameters.
    pub payload: serde_json::Value,
    /// This attempt's number, from 1.
    pub attempt: u32,
    /// Attempts allowed.
    pub max_attempts: u32,
    /// The checkpoint a previous attempt left, to resume from.
    pub checkpoint_key: Option<String>,
    /// The progress a previous attempt reported.
    pub progress: Option<Progress>,
    /// When the lease ends unless renewed by [`Store::heartbeat`].
    pub lease_expires_at: DateTime<Utc>,
}

/// Live jobs, for metrics and back-pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct QueueDepth {
    /// Jobs waiting for a worker.
    pub queued: u64,
    /// Jobs held by a worker.
    pub running: u64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_and_states_round_trip_through_their_names() {
        for k in [JobKind::Capture, JobKind::Render, JobKind::Edit] {
            assert_eq!(JobKind::parse(k.as_str()).unwrap(), k);
        }
        for s in [
            JobState::Queued,
            JobState::Running,
            JobState::Succeeded,
            JobState::Failed,
            JobState::Cancelled,
        ] {
            assert_eq!(JobState::parse(s.as_str()).unwrap(), s);
        }
        assert!(JobState::parse("paused").is_err());
    }

    #[test]
    fn non_finite_progress_is_refused() {
        let p = Progress {
            iteration: 1,
            total: 2,
            loss: Some(f64::INFINITY),
            eta_seconds: None,
            preview: None,
        };
        assert!(p.to_json().is_err());
        let ok = Progress {
            loss: Some(0.5),
            ..p
        };
        assert!(ok.to_json().unwrap().contains("\"iteration\":1"));
    }
}
