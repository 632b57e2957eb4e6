//! What the queue operations answer: heartbeat, complete, fail, lease-guarded updates, cancel.

use std::time::Duration;

use chrono::{DateTime, Utc};

use super::types::{JobOutput, JobState};
#[cfg(doc)]
use crate::Store;

/// The answer to a heartbeat.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeartbeatOutcome {
    /// The lease is renewed until this time: carry on.
    Renewed {
        /// The new end of the lease.
        lease_expires_at: DateTime<Utc>,
    },
    /// The tenant cancelled the job: stop and drop the work.
    Cancelled,
    /// Another worker holds the job now (the lease expired) or it ended: stop.
    LeaseLost,
}

/// The answer to [`Store::complete`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CompleteOutcome {
    /// The result is stored; the job succeeded.
    Stored(JobOutput),
    /// The job had already succeeded: nothing changed, this is the stored result.
    AlreadyDone(JobOutput),
    /// The job was cancelled: nothing stored.
    Cancelled,
    /// This worker no longer holds the job: nothing stored.
    LeaseLost,
}

/// The answer to [`Store::fail`] and [`Store::fail_permanently`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailOutcome {
    /// Queued again; claimable after `delay`.
    Retrying {
        /// Attempts made so far.
        attempts: u32,
        /// The backoff before the next attempt.
        delay: Duration,
    },
    /// No attempts left (or a permanent failure): the job is `failed` with the reason.
    Failed,
    /// The job was cancelled meanwhile.
    Cancelled,
    /// This worker no longer holds the job.
    LeaseLost,
}

/// The answer to lease-guarded updates ([`Store::release`], [`Store::save_checkpoint`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LeaseOutcome {
    /// Done.
    Applied,
    /// This worker no longer holds the job: nothing changed.
    LeaseLost,
}

/// The answer to [`Store::cancel`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CancelOutcome {
    /// The job is now cancelled (a running worker learns it at its next heartbeat).
    Cancelled,
    /// The job had already ended in this state; nothing changed.
    AlreadyFinished(JobState),
}

impl LeaseOutcome {
    /// `Applied` when the guarded update changed the one row, else `LeaseLost`.
    pub(super) fn from_rows_affected(rows: u64) -> Self {
        if rows == 1 {
            LeaseOutcome::Applied
        } else {
            LeaseOutcome::LeaseLost
        }
    }
}
