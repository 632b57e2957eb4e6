//! Submitting jobs: validating a new job, and inserting it (de-duplicated, within the limits).

use super::limits::{MAX_ATTEMPTS_LIMIT, MAX_DEDUPE_KEY_LEN, MAX_PAYLOAD_BYTES, validate_key};
use super::types::NewJob;
use crate::db::{BEGIN_WRITE, on_pool};
use crate::{JobId, Store, StoreError};

/// Validated, serialised fields of a [`NewJob`].
pub(crate) struct PreparedJob {
    pub(crate) payload: String,
    pub(crate) max_attempts: i64,
}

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

impl Store {
    /// Checks `job` against the queue's limits and serialises its payload.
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
}
