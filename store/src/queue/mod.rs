//! The durable job queue: its types, SQL, row decoding and `Store` methods, one concern a file.
//!
//! Leases are renewed by heartbeat, expired leases reclaimed, failed attempts retried with
//! exponential backoff; jobs can be cancelled, checkpointed, and end with exactly one stored
//! result.
//!
//! Execution is at-least-once: a worker that dies keeps its job until the lease expires, then
//! another worker claims it (and may resume from the checkpoint). Only the lease holder can
//! store a result, and the result and the state change are one transaction, so a job ends with
//! exactly one result however often it ran.
//!
//! - `types.rs`: jobs, their kinds, states, progress and results;
//! - `outcomes.rs`: what each queue operation answers;
//! - `limits.rs`: the bounds on what the queue accepts, and their checks;
//! - `sql.rs`: the statements, per backend;
//! - `decode.rs`: rows into jobs;
//! - `submit.rs`: enqueueing;
//! - `claim.rs`: a worker's lease (claim, heartbeat, checkpoint);
//! - `finish.rs`: ending an attempt or a job (complete, fail with backoff, release, cancel);
//! - `preview.rs`: a running capture's preview materials;
//! - `read.rs`: looking jobs up and the queue depth;
//! - `purge.rs`: deleting old finished jobs.

mod claim;
mod decode;
mod finish;
mod limits;
mod outcomes;
mod preview;
mod purge;
mod read;
mod sql;
mod submit;
mod types;

pub use finish::backoff;
pub use limits::{
    MAX_ATTEMPTS_LIMIT, MAX_DEDUPE_KEY_LEN, MAX_ERROR_LEN, MAX_KEY_LEN, MAX_LEASE,
    MAX_PAYLOAD_BYTES, MAX_WORKER_ID_LEN,
};
pub use outcomes::{CancelOutcome, CompleteOutcome, FailOutcome, HeartbeatOutcome, LeaseOutcome};
pub use preview::{MAX_PREVIEWS_PER_JOB, NewPreview};
pub use types::{
    ClaimedJob, Job, JobKind, JobOutput, JobResult, JobState, NewJob, Preview, Progress, QueueDepth,
};

pub(crate) use limits::validate_key;
// The statements `insert_job_tx!` names by `$crate::queue::…` where it expands (also outside
// this module, in the idempotent enqueue).
pub(crate) use sql::{INSERT_JOB, LIVE_BY_DEDUPE, LIVE_COUNTS};
pub(crate) use submit::insert_job_tx;
