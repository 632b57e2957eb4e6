//! The durable job queue: leases renewed by heartbeat, reclaim of expired leases, retries with
//! exponential backoff, cancellation, checkpoints, and exactly one stored result.
//!
//! Execution is at-least-once: a worker that dies keeps its job until the lease expires, then
//! another worker claims it (and may resume from the checkpoint). Only the lease holder can
//! store a result, and the result and the state change are one transaction, so a job ends with
//! exactly one result however often it ran.

use std::time::Duration;

use chrono::{DateTime, Utc};
use serde::{Deserialize, Serialize};

use crate::db::{BEGIN_WRITE, Col, Sql, from_ms, ms, on_pool};
use crate::materials::{INSERT_MATERIAL, MaterialInput};
use crate::{JobId, MaterialId, Store, StoreError, TenantId};

/// Largest serialised job payload (photos and pattern images go to object storage).
pub const MAX_PAYLOAD_BYTES: usize = 256 * 1024;
/// Longest stored error text; longer reasons are truncated.
pub const MAX_ERROR_LEN: usize = 4096;
/// Longest worker id.
pub const MAX_WORKER_ID_LEN: usize = 128;
/// Longest object key (checkpoint or result).
pub const MAX_KEY_LEN: usize = 1024;
/// Longest de-duplication key.
pub const MAX_DEDUPE_KEY_LEN: usize = 256;
/// Most attempts a job may be given.
pub const MAX_ATTEMPTS_LIMIT: u32 = 100;
/// Longest lease a worker may take.
pub const MAX_LEASE: Duration = Duration::from_secs(24 * 3600);

/// What a job does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JobKind {
    /// Optimise a material from a photo.
    Capture,
    /// Render maps of a stored material (large sizes, on a GPU worker where there is one).
    Render,
}

impl JobKind {
    /// The stored name.
    pub fn as_str(self) -> &'static str {
        match self {
            JobKind::Capture => "capture",
            JobKind::Render => "render",
        }
    }

    fn parse(s: &str) -> Result<Self, StoreError> {
        match s {
            "capture" => Ok(JobKind::Capture),
            "render" => Ok(JobKind::Render),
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

    fn parse(s: &str) -> Result<Self, StoreError> {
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
}

impl Progress {
    fn to_json(self) -> Result<String, StoreError> {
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

/// Live jobs, for metrics and back-pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct QueueDepth {
    /// Jobs waiting for a worker.
    pub queued: u64,
    /// Jobs held by a worker.
    pub running: u64,
}

/// `count` as an unsigned attempt counter (rows hold small non-negative numbers).
fn count_u32(v: i64, what: &str) -> Result<u32, StoreError> {
    u32::try_from(v).map_err(|_| StoreError::Corrupt(format!("{what} = {v}")))
}

/// `reason` cut to [`MAX_ERROR_LEN`] bytes at a character boundary.
fn truncate_reason(reason: &str) -> String {
    if reason.len() <= MAX_ERROR_LEN {
        return reason.to_owned();
    }
    let mut end = MAX_ERROR_LEN;
    while !reason.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}…", &reason[..end])
}

fn validate_worker(worker: &str) -> Result<(), StoreError> {
    if worker.is_empty() || worker.len() > MAX_WORKER_ID_LEN || worker.chars().any(char::is_control)
    {
        return Err(StoreError::Invalid(format!(
            "worker id must be 1..={MAX_WORKER_ID_LEN} bytes without control characters"
        )));
    }
    Ok(())
}

pub(crate) fn validate_key(key: &str, what: &str, max: usize) -> Result<(), StoreError> {
    if key.is_empty() || key.len() > max || key.chars().any(char::is_control) {
        return Err(StoreError::Invalid(format!(
            "{what} must be 1..={max} bytes without control characters"
        )));
    }
    Ok(())
}

/// The backoff before the attempt after `attempts` failed ones: `base · 2^(attempts-1)`, capped.
pub fn backoff(base: Duration, cap: Duration, attempts: u32) -> Duration {
    let exp = attempts.saturating_sub(1).min(62);
    base.checked_mul(1u32.checked_shl(exp).unwrap_or(u32::MAX))
        .unwrap_or(Duration::MAX)
        .min(cap)
}

/// Validated, serialised fields of a [`NewJob`].
pub(crate) struct PreparedJob {
    pub(crate) payload: String,
    pub(crate) max_attempts: i64,
}

impl Store {
    pub(crate) fn prepare_job(&self, job: &NewJob) -> Result<PreparedJob, StoreError> {
        let payload = job.payload.to_string();
        if payload.len() > MAX_PAYLOAD_BYTES {
            return Err(StoreError::Invalid(format!(
                "job payload exceeds {MAX_PAYLOAD_BYTES} bytes"
            )));
        }
        let max_attempts = job.max_attempts.unwrap_or(self.config.default_max_attempts);
        if !(1..=MAX_ATTEMPTS_LIMIT).contains(&max_attempts) {
            return Err(StoreError::Invalid(format!(
                "max_attempts must be 1..={MAX_ATTEMPTS_LIMIT}"
            )));
        }
        if let Some(k) = &job.dedupe_key {
            validate_key(k, "dedupe key", MAX_DEDUPE_KEY_LEN)?;
        }
        Ok(PreparedJob {
            payload,
            max_attempts: i64::from(max_attempts),
        })
    }
}

pub(crate) static LIVE_BY_DEDUPE: Sql = Sql::both(
    "SELECT id FROM jobs WHERE tenant_id = $1 AND dedupe_key = $2 \
     AND state IN ('queued', 'running')",
);
pub(crate) static LIVE_COUNTS: Sql = Sql::both(
    "SELECT CAST(COUNT(*) AS BIGINT) AS total, \
     CAST(COALESCE(SUM(CASE WHEN tenant_id = $1 THEN 1 ELSE 0 END), 0) AS BIGINT) AS tenant \
     FROM jobs WHERE state IN ('queued', 'running')",
);
pub(crate) static INSERT_JOB: Sql = Sql::both(
    "INSERT INTO jobs (id, tenant_id, kind, state, payload, dedupe_key, attempts, max_attempts, \
     run_after, created_at, updated_at) \
     VALUES ($1, $2, $3, 'queued', $4, $5, 0, $6, NOW_MS, NOW_MS, NOW_MS)",
);

/// Inside an open write transaction `$tx`: takes the enqueue lock, returns the live job with the
/// same de-duplication key if any, else checks the queue limits and inserts the job. Evaluates
/// to `(JobId, existed)`; `?` returns errors from the enclosing function.
macro_rules! insert_job_tx {
    ($store:expr, $tx:expr, $b:expr, $job:expr, $prepared:expr) => {{
        if $b == $crate::db::Backend::Postgres {
            sqlx::query($crate::db::ENQUEUE_LOCK.get($b))
                .execute(&mut *$tx)
                .await?;
        }
        let existing = match &$job.dedupe_key {
            Some(k) => sqlx::query($crate::queue::LIVE_BY_DEDUPE.get($b))
                .bind($job.tenant.to_string())
                .bind(k.as_str())
                .fetch_optional(&mut *$tx)
                .await?
                .map(|r| $crate::JobId::from_db(&$crate::db::Col::text(&r, "id")?))
                .transpose()?,
            None => None,
        };
        match existing {
            Some(id) => (id, true),
            None => {
                let counts = sqlx::query($crate::queue::LIVE_COUNTS.get($b))
                    .bind($job.tenant.to_string())
                    .fetch_one(&mut *$tx)
                    .await?;
                let (total, tenant) = (
                    $crate::db::Col::int(&counts, "total")?,
                    $crate::db::Col::int(&counts, "tenant")?,
                );
                let cfg = &$store.config;
                if u64::try_from(total).unwrap_or(0) >= cfg.max_queue_len {
                    return Err($crate::StoreError::QueueFull {
                        scope: $crate::QueueScope::Global,
                        limit: cfg.max_queue_len,
                    });
                }
                if u64::try_from(tenant).unwrap_or(0) >= cfg.max_tenant_queue_len {
                    return Err($crate::StoreError::QueueFull {
                        scope: $crate::QueueScope::Tenant,
                        limit: cfg.max_tenant_queue_len,
                    });
                }
                let id = $crate::JobId::new();
                sqlx::query($crate::queue::INSERT_JOB.get($b))
                    .bind(id.to_string())
                    .bind($job.tenant.to_string())
                    .bind($job.kind.as_str())
                    .bind($prepared.payload.as_str())
                    .bind($job.dedupe_key.as_deref())
                    .bind($prepared.max_attempts)
                    .execute(&mut *$tx)
                    .await?;
                (id, false)
            }
        }
    }};
}
pub(crate) use insert_job_tx;

macro_rules! job_columns {
    () => {
        "id, tenant_id, kind, state, payload, attempts, max_attempts, run_after, lease_owner, \
         lease_expires_at, heartbeat_at, progress, checkpoint_key, result_material, \
         result_object, error, created_at, updated_at, finished_at"
    };
}

macro_rules! claimed_columns {
    () => {
        "id, tenant_id, kind, payload, attempts, max_attempts, checkpoint_key, progress, \
         lease_expires_at"
    };
}

/// Running jobs whose lease expired on their last attempt cannot be reclaimed: they fail (a job
/// that keeps killing its workers must not loop forever). `SKIP LOCKED` avoids deadlocks
/// between workers reaping at once.
static REAP: Sql = Sql::split(
    "UPDATE jobs SET state = 'failed', \
     error = 'lease expired on attempt ' || attempts || ' of ' || max_attempts \
     || ' (worker lost)', lease_expires_at = NULL, finished_at = NOW_MS, updated_at = NOW_MS \
     WHERE id IN (SELECT id FROM jobs WHERE state = 'running' AND lease_expires_at <= NOW_MS \
     AND attempts >= max_attempts)",
    "UPDATE jobs SET state = 'failed', \
     error = 'lease expired on attempt ' || attempts || ' of ' || max_attempts \
     || ' (worker lost)', lease_expires_at = NULL, finished_at = NOW_MS, updated_at = NOW_MS \
     WHERE id IN (SELECT id FROM jobs WHERE state = 'running' AND lease_expires_at <= NOW_MS \
     AND attempts >= max_attempts FOR UPDATE SKIP LOCKED)",
);

/// One atomic statement: pick the oldest claimable job (queued and due, or running with an
/// expired lease and attempts left) and take it. SQLite serialises writers, so the sub-select
/// and the update cannot interleave with another claim; PostgreSQL locks the picked row and
/// skips rows other claimers hold.
static CLAIM: Sql = Sql::split(
    concat!(
        "UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = $1, \
         lease_ms = $2, lease_expires_at = NOW_MS + $2, heartbeat_at = NOW_MS, \
         updated_at = NOW_MS \
         WHERE id = (SELECT id FROM jobs \
         WHERE kind IN (SELECT value FROM json_each($3)) \
         AND ((state = 'queued' AND run_after <= NOW_MS) \
         OR (state = 'running' AND lease_expires_at <= NOW_MS AND attempts < max_attempts)) \
         ORDER BY created_at, id LIMIT 1) RETURNING ",
        claimed_columns!()
    ),
    concat!(
        "UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = $1, \
         lease_ms = $2, lease_expires_at = NOW_MS + $2, heartbeat_at = NOW_MS, \
         updated_at = NOW_MS \
         WHERE id = (SELECT id FROM jobs \
         WHERE kind IN (SELECT jsonb_array_elements_text(CAST($3 AS jsonb))) \
         AND ((state = 'queued' AND run_after <= NOW_MS) \
         OR (state = 'running' AND lease_expires_at <= NOW_MS AND attempts < max_attempts)) \
         ORDER BY created_at, id LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING ",
        claimed_columns!()
    ),
);

static HEARTBEAT: Sql = Sql::both(
    "UPDATE jobs SET lease_expires_at = NOW_MS + lease_ms, heartbeat_at = NOW_MS, \
     updated_at = NOW_MS, progress = COALESCE($3, progress) \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running' RETURNING lease_expires_at",
);
static STATE_OF: Sql = Sql::both("SELECT state FROM jobs WHERE id = $1");
static LOCK_FOR_FINISH: Sql = Sql::both(
    "SELECT tenant_id, state, lease_owner, attempts, max_attempts, result_material, \
     result_object FROM jobs WHERE id = $1 FOR_UPDATE",
);
static SUCCEED: Sql = Sql::both(
    "UPDATE jobs SET state = 'succeeded', result_material = $2, result_object = $3, \
     error = NULL, lease_expires_at = NULL, finished_at = NOW_MS, updated_at = NOW_MS \
     WHERE id = $1",
);
static RETRY: Sql = Sql::both(
    "UPDATE jobs SET state = 'queued', run_after = NOW_MS + $2, error = $3, \
     lease_owner = NULL, lease_ms = NULL, lease_expires_at = NULL, updated_at = NOW_MS \
     WHERE id = $1",
);
static GIVE_UP: Sql = Sql::both(
    "UPDATE jobs SET state = 'failed', error = $2, lease_expires_at = NULL, \
     finished_at = NOW_MS, updated_at = NOW_MS WHERE id = $1",
);
static RELEASE: Sql = Sql::both(
    "UPDATE jobs SET state = 'queued', \
     attempts = CASE WHEN attempts > 0 THEN attempts - 1 ELSE 0 END, run_after = NOW_MS, \
     lease_owner = NULL, lease_ms = NULL, lease_expires_at = NULL, updated_at = NOW_MS \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running'",
);
static SAVE_CHECKPOINT: Sql = Sql::both(
    "UPDATE jobs SET checkpoint_key = $3, updated_at = NOW_MS \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running'",
);
static CANCEL: Sql = Sql::both(
    "UPDATE jobs SET state = 'cancelled', lease_expires_at = NULL, finished_at = NOW_MS, \
     updated_at = NOW_MS WHERE id = $1 AND tenant_id = $2 AND state IN ('queued', 'running')",
);
static TENANT_STATE_OF: Sql = Sql::both("SELECT state FROM jobs WHERE id = $1 AND tenant_id = $2");
static GET_JOB: Sql = Sql::both(concat!(
    "SELECT ",
    job_columns!(),
    " FROM jobs WHERE id = $1 AND tenant_id = $2"
));
static GET_JOB_UNSCOPED: Sql = Sql::both(concat!(
    "SELECT ",
    job_columns!(),
    " FROM jobs WHERE id = $1"
));
static DEPTH: Sql = Sql::both(
    "SELECT state, CAST(COUNT(*) AS BIGINT) AS n FROM jobs \
     WHERE state IN ('queued', 'running') GROUP BY state",
);
static PURGE: Sql = Sql::both(
    "DELETE FROM jobs WHERE state IN ('succeeded', 'failed', 'cancelled') \
     AND finished_at < NOW_MS - $1",
);

fn decode_progress(text: Option<String>) -> Result<Option<Progress>, StoreError> {
    text.map(|t| {
        serde_json::from_str(&t).map_err(|e| StoreError::Corrupt(format!("job progress: {e}")))
    })
    .transpose()
}

fn decode_payload(text: &str) -> Result<serde_json::Value, StoreError> {
    serde_json::from_str(text).map_err(|e| StoreError::Corrupt(format!("job payload: {e}")))
}

fn decode_output(r: &impl Col) -> Result<Option<JobOutput>, StoreError> {
    if let Some(m) = r.text_opt("result_material")? {
        return Ok(Some(JobOutput::Material(MaterialId::from_db(&m)?)));
    }
    Ok(r.text_opt("result_object")?.map(JobOutput::Object))
}

fn decode_job(r: &impl Col) -> Result<Job, StoreError> {
    let opt_time = |c: &str| r.int_opt(c)?.map(from_ms).transpose();
    Ok(Job {
        id: JobId::from_db(&r.text("id")?)?,
        tenant: TenantId::from_db(&r.text("tenant_id")?)?,
        kind: JobKind::parse(&r.text("kind")?)?,
        state: JobState::parse(&r.text("state")?)?,
        payload: decode_payload(&r.text("payload")?)?,
        attempts: count_u32(r.int("attempts")?, "attempts")?,
        max_attempts: count_u32(r.int("max_attempts")?, "max_attempts")?,
        run_after: from_ms(r.int("run_after")?)?,
        lease_owner: r.text_opt("lease_owner")?,
        lease_expires_at: opt_time("lease_expires_at")?,
        heartbeat_at: opt_time("heartbeat_at")?,
        progress: decode_progress(r.text_opt("progress")?)?,
        checkpoint_key: r.text_opt("checkpoint_key")?,
        output: decode_output(r)?,
        error: r.text_opt("error")?,
        created_at: from_ms(r.int("created_at")?)?,
        updated_at: from_ms(r.int("updated_at")?)?,
        finished_at: opt_time("finished_at")?,
    })
}

fn decode_claimed(r: &impl Col) -> Result<ClaimedJob, StoreError> {
    Ok(ClaimedJob {
        id: JobId::from_db(&r.text("id")?)?,
        tenant: TenantId::from_db(&r.text("tenant_id")?)?,
        kind: JobKind::parse(&r.text("kind")?)?,
        payload: decode_payload(&r.text("payload")?)?,
        attempt: count_u32(r.int("attempts")?, "attempts")?,
        max_attempts: count_u32(r.int("max_attempts")?, "max_attempts")?,
        checkpoint_key: r.text_opt("checkpoint_key")?,
        progress: decode_progress(r.text_opt("progress")?)?,
        lease_expires_at: from_ms(r.int("lease_expires_at")?)?,
    })
}

/// A validated [`JobResult`]: the material with its serialised metadata, or the object key.
enum PreparedResult<'a> {
    Material(&'a MaterialInput, String),
    Object(&'a str),
}

/// What the finishing operations learn from the locked row.
enum Holder {
    /// This worker holds the running job.
    Held { tenant: TenantId, attempts: u32 },
    /// The job already succeeded with this output.
    Done(Option<JobOutput>),
    /// It was cancelled.
    Cancelled,
    /// Someone else holds it, or it ended otherwise.
    Lost,
}

fn holder(r: &impl Col, worker: &str) -> Result<Holder, StoreError> {
    let state = JobState::parse(&r.text("state")?)?;
    Ok(match state {
        JobState::Succeeded => Holder::Done(decode_output(r)?),
        JobState::Cancelled => Holder::Cancelled,
        JobState::Running if r.text_opt("lease_owner")?.as_deref() == Some(worker) => {
            Holder::Held {
                tenant: TenantId::from_db(&r.text("tenant_id")?)?,
                attempts: count_u32(r.int("attempts")?, "attempts")?,
            }
        }
        _ => Holder::Lost,
    })
}

impl Store {
    /// Queues a job; with a `dedupe_key`, returns the tenant's live job with that key instead
    /// of adding one. [`StoreError::QueueFull`] when a queue limit is reached.
    pub async fn enqueue(&self, job: &NewJob) -> Result<JobId, StoreError> {
        let prepared = self.prepare_job(job)?;
        on_pool!(self, p, b => {
            let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
            let (id, _existed) = insert_job_tx!(self, tx, b, job, prepared);
            tx.commit().await?;
            Ok(id)
        })
    }

    /// Claims the oldest due job of one of `kinds` for `worker` under a lease of `lease`,
    /// reclaiming jobs whose lease expired; `None` when nothing is claimable.
    pub async fn claim(
        &self,
        worker: &str,
        kinds: &[JobKind],
        lease: Duration,
    ) -> Result<Option<ClaimedJob>, StoreError> {
        validate_worker(worker)?;
        if kinds.is_empty() {
            return Err(StoreError::Invalid(
                "claim needs at least one job kind".into(),
            ));
        }
        if lease.is_zero() || lease > MAX_LEASE || ms(lease) == 0 {
            return Err(StoreError::Invalid("lease must be 1 ms ..= 24 h".into()));
        }
        let kinds_json =
            serde_json::to_string(&kinds.iter().map(|k| k.as_str()).collect::<Vec<_>>())
                .map_err(|e| StoreError::Invalid(e.to_string()))?;
        on_pool!(self, p, b => {
            let reaped = sqlx::query(REAP.get(b)).execute(p).await?.rows_affected();
            if reaped > 0 {
                tracing::warn!(reaped, "jobs failed after their last lease expired");
            }
            let row = sqlx::query(CLAIM.get(b))
                .bind(worker)
                .bind(ms(lease))
                .bind(kinds_json)
                .fetch_optional(p)
                .await?;
            row.map(|r| decode_claimed(&r)).transpose()
        })
    }

    /// Renews `worker`'s lease on `job` (by the lease length it claimed with) and records
    /// `progress`; says whether to carry on. A lease that expired but was not yet reclaimed is
    /// still this worker's and is renewed.
    pub async fn heartbeat(
        &self,
        job: JobId,
        worker: &str,
        progress: Option<&Progress>,
    ) -> Result<HeartbeatOutcome, StoreError> {
        let progress = progress.map(|p| p.to_json()).transpose()?;
        on_pool!(self, p, b => {
            let renewed = sqlx::query(HEARTBEAT.get(b))
                .bind(job.to_string())
                .bind(worker)
                .bind(progress)
                .fetch_optional(p)
                .await?;
            if let Some(r) = renewed {
                return Ok(HeartbeatOutcome::Renewed {
                    lease_expires_at: from_ms(r.int("lease_expires_at")?)?,
                });
            }
            let state = sqlx::query(STATE_OF.get(b))
                .bind(job.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            Ok(match JobState::parse(&state.text("state")?)? {
                JobState::Cancelled => HeartbeatOutcome::Cancelled,
                _ => HeartbeatOutcome::LeaseLost,
            })
        })
    }

    /// Stores the result of `job` and marks it succeeded, in one transaction, if `worker`
    /// holds it. A job that already succeeded is left alone ([`CompleteOutcome::AlreadyDone`]).
    pub async fn complete(
        &self,
        job: JobId,
        worker: &str,
        result: &JobResult,
    ) -> Result<CompleteOutcome, StoreError> {
        // Validated before the transaction so that bad input never holds the write lock.
        let prepared = match result {
            JobResult::Material(m) => PreparedResult::Material(m, m.validate()?),
            JobResult::Object(key) => {
                validate_key(key, "result object key", MAX_KEY_LEN)?;
                PreparedResult::Object(key)
            }
        };
        on_pool!(self, p, b => {
            let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
            let row = sqlx::query(LOCK_FOR_FINISH.get(b))
                .bind(job.to_string())
                .fetch_optional(&mut *tx)
                .await?
                .ok_or(StoreError::NotFound)?;
            let tenant = match holder(&row, worker)? {
                Holder::Held { tenant, .. } => tenant,
                Holder::Done(Some(out)) => return Ok(CompleteOutcome::AlreadyDone(out)),
                Holder::Done(None) => {
                    return Err(StoreError::Corrupt(format!("job {job} succeeded without result")));
                }
                Holder::Cancelled => return Ok(CompleteOutcome::Cancelled),
                Holder::Lost => return Ok(CompleteOutcome::LeaseLost),
            };
            let output = match &prepared {
                PreparedResult::Material(m, metadata) => {
                    let id = MaterialId::new();
                    sqlx::query(INSERT_MATERIAL.get(b))
                        .bind(id.to_string())
                        .bind(tenant.to_string())
                        .bind(m.blob.as_slice())
                        .bind(metadata.as_str())
                        .bind(m.loss)
                        .bind(job.to_string())
                        .execute(&mut *tx)
                        .await?;
                    JobOutput::Material(id)
                }
                PreparedResult::Object(key) => JobOutput::Object((*key).to_owned()),
            };
            let (material, object) = match &output {
                JobOutput::Material(id) => (Some(id.to_string()), None),
                JobOutput::Object(key) => (None, Some(key.clone())),
            };
            sqlx::query(SUCCEED.get(b))
                .bind(job.to_string())
                .bind(material)
                .bind(object)
                .execute(&mut *tx)
                .await?;
            tx.commit().await?;
            Ok(CompleteOutcome::Stored(output))
        })
    }

    /// Records a failed attempt: queued again after the backoff while attempts remain, else
    /// `failed` with `reason`.
    pub async fn fail(
        &self,
        job: JobId,
        worker: &str,
        reason: &str,
    ) -> Result<FailOutcome, StoreError> {
        self.finish_failed(job, worker, reason, true).await
    }

    /// Fails `job` now with `reason`, without retrying (the input can never succeed).
    pub async fn fail_permanently(
        &self,
        job: JobId,
        worker: &str,
        reason: &str,
    ) -> Result<FailOutcome, StoreError> {
        self.finish_failed(job, worker, reason, false).await
    }

    async fn finish_failed(
        &self,
        job: JobId,
        worker: &str,
        reason: &str,
        retry: bool,
    ) -> Result<FailOutcome, StoreError> {
        let reason = truncate_reason(reason);
        on_pool!(self, p, b => {
            let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
            let row = sqlx::query(LOCK_FOR_FINISH.get(b))
                .bind(job.to_string())
                .fetch_optional(&mut *tx)
                .await?
                .ok_or(StoreError::NotFound)?;
            let max_attempts = count_u32(row.int("max_attempts")?, "max_attempts")?;
            let attempts = match holder(&row, worker)? {
                Holder::Held { attempts, .. } => attempts,
                Holder::Cancelled => return Ok(FailOutcome::Cancelled),
                Holder::Done(_) | Holder::Lost => return Ok(FailOutcome::LeaseLost),
            };
            let outcome = if retry && attempts < max_attempts {
                let delay = backoff(self.config.retry_base, self.config.retry_cap, attempts);
                sqlx::query(RETRY.get(b))
                    .bind(job.to_string())
                    .bind(ms(delay))
                    .bind(reason.as_str())
                    .execute(&mut *tx)
                    .await?;
                FailOutcome::Retrying { attempts, delay }
            } else {
                sqlx::query(GIVE_UP.get(b))
                    .bind(job.to_string())
                    .bind(reason.as_str())
                    .execute(&mut *tx)
                    .await?;
                FailOutcome::Failed
            };
            tx.commit().await?;
            Ok(outcome)
        })
    }

    /// Hands `job` back to the queue at once (graceful shutdown); the attempt is not counted.
    pub async fn release(&self, job: JobId, worker: &str) -> Result<LeaseOutcome, StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(RELEASE.get(b))
                .bind(job.to_string())
                .bind(worker)
                .execute(p)
                .await?;
            Ok(lease_outcome(done.rows_affected()))
        })
    }

    /// Records the object key of `job`'s latest checkpoint (written by the worker beforehand),
    /// so that the next claimer resumes from it.
    pub async fn save_checkpoint(
        &self,
        job: JobId,
        worker: &str,
        key: &str,
    ) -> Result<LeaseOutcome, StoreError> {
        validate_key(key, "checkpoint key", MAX_KEY_LEN)?;
        on_pool!(self, p, b => {
            let done = sqlx::query(SAVE_CHECKPOINT.get(b))
                .bind(job.to_string())
                .bind(worker)
                .bind(key)
                .execute(p)
                .await?;
            Ok(lease_outcome(done.rows_affected()))
        })
    }

    /// Cancels `tenant`'s `job`; [`StoreError::NotFound`] for another tenant's.
    pub async fn cancel(&self, job: JobId, tenant: TenantId) -> Result<CancelOutcome, StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(CANCEL.get(b))
                .bind(job.to_string())
                .bind(tenant.to_string())
                .execute(p)
                .await?;
            if done.rows_affected() == 1 {
                return Ok(CancelOutcome::Cancelled);
            }
            let row = sqlx::query(TENANT_STATE_OF.get(b))
                .bind(job.to_string())
                .bind(tenant.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            Ok(CancelOutcome::AlreadyFinished(JobState::parse(&row.text("state")?)?))
        })
    }

    /// `tenant`'s job `job`; [`StoreError::NotFound`] for another tenant's.
    pub async fn get(&self, job: JobId, tenant: TenantId) -> Result<Job, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(GET_JOB.get(b))
                .bind(job.to_string())
                .bind(tenant.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            decode_job(&row)
        })
    }

    /// Job `job` whoever owns it: for trusted internal callers (a worker's host reporting
    /// metrics); requests on behalf of a tenant use [`Store::get`].
    pub async fn get_unscoped(&self, job: JobId) -> Result<Job, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(GET_JOB_UNSCOPED.get(b))
                .bind(job.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            decode_job(&row)
        })
    }

    /// Queued and running jobs (for `/metrics`).
    pub async fn queue_depth(&self) -> Result<QueueDepth, StoreError> {
        on_pool!(self, p, b => {
            let rows = sqlx::query(DEPTH.get(b)).fetch_all(p).await?;
            let mut depth = QueueDepth::default();
            for r in &rows {
                let n = u64::try_from(r.int("n")?).unwrap_or(0);
                match JobState::parse(&r.text("state")?)? {
                    JobState::Queued => depth.queued = n,
                    JobState::Running => depth.running = n,
                    _ => {}
                }
            }
            Ok(depth)
        })
    }

    /// Deletes jobs that ended more than `older_than` ago (their materials stay); returns how
    /// many.
    pub async fn purge_finished(&self, older_than: Duration) -> Result<u64, StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(PURGE.get(b)).bind(ms(older_than)).execute(p).await?;
            Ok(done.rows_affected())
        })
    }
}

fn lease_outcome(rows: u64) -> LeaseOutcome {
    if rows == 1 {
        LeaseOutcome::Applied
    } else {
        LeaseOutcome::LeaseLost
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backoff_doubles_from_the_base_and_stops_at_the_cap() {
        let base = Duration::from_secs(5);
        let cap = Duration::from_secs(60);
        assert_eq!(backoff(base, cap, 1), Duration::from_secs(5));
        assert_eq!(backoff(base, cap, 2), Duration::from_secs(10));
        assert_eq!(backoff(base, cap, 3), Duration::from_secs(20));
        assert_eq!(backoff(base, cap, 5), cap);
        assert_eq!(backoff(base, cap, u32::MAX), cap);
    }

    #[test]
    fn long_reasons_are_truncated_at_a_character_boundary() {
        let r = "é".repeat(MAX_ERROR_LEN);
        let t = truncate_reason(&r);
        assert!(t.len() <= MAX_ERROR_LEN + '…'.len_utf8());
        assert!(t.ends_with('…'));
        assert_eq!(truncate_reason("short"), "short");
    }

    #[test]
    fn kinds_and_states_round_trip_through_their_names() {
        for k in [JobKind::Capture, JobKind::Render] {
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
        };
        assert!(p.to_json().is_err());
        let ok = Progress {
            loss: Some(0.5),
            ..p
        };
        assert!(ok.to_json().unwrap().contains("\"iteration\":1"));
    }

    #[test]
    fn worker_ids_are_bounded() {
        assert!(validate_worker("gpu-1:1234").is_ok());
        assert!(validate_worker("").is_err());
        assert!(validate_worker("a\nb").is_err());
        assert!(validate_worker(&"w".repeat(MAX_WORKER_ID_LEN + 1)).is_err());
    }
}
