//! Ending an attempt or a job: complete, fail (retry with backoff), release, and cancel.

use std::time::Duration;

use super::decode::{count_u32, decode_output, decode_progress};
use super::limits::{MAX_KEY_LEN, truncate_reason, validate_key};
use super::outcomes::{CancelOutcome, CompleteOutcome, FailOutcome, LeaseOutcome};
use super::sql::{CANCEL, GIVE_UP, LOCK_FOR_FINISH, RELEASE, RETRY, SUCCEED, TENANT_STATE_OF};
use super::types::{JobOutput, JobResult, JobState, Progress};
use crate::db::{BEGIN_WRITE, Col, ms, on_pool};
use crate::materials::{INSERT_MATERIAL, MaterialInput, PARENT_TENANT, ParentCheck};
use crate::{JobId, MaterialId, Store, StoreError, TenantId};

/// The backoff before the attempt after `attempts` failed ones: `base · 2^(attempts-1)`, capped.
pub fn backoff(base: Duration, cap: Duration, attempts: u32) -> Duration {
    let exp = attempts.saturating_sub(1).min(62);
    base.checked_mul(1u32.checked_shl(exp).unwrap_or(u32::MAX))
        .unwrap_or(Duration::MAX)
        .min(cap)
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

/// Inside `on_pool!`: opens a write transaction on `$p` and reads `$job`'s row under lock
/// ([`LOCK_FOR_FINISH`]). Evaluates to `(tx, row)`; `?` returns errors, and
/// [`StoreError::NotFound`] for a missing job, from the enclosing function.
macro_rules! begin_locked {
    ($p:expr, $b:expr, $job:expr) => {{
        let mut tx = $p.begin_with(BEGIN_WRITE.get($b)).await?;
        let row = sqlx::query(LOCK_FOR_FINISH.get($b))
            .bind($job.to_string())
            .fetch_optional(&mut *tx)
            .await?
            .ok_or(StoreError::NotFound)?;
        (tx, row)
    }};
}

/// Reads the row [`LOCK_FOR_FINISH`] locked, from `worker`'s point of view.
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

/// The progress of a job that just produced a material whose final loss is `loss`: every
/// planned iteration done and the material's own loss, so that the job and its material agree
/// (the last report was taken a few iterations earlier, or none was: a short capture can end
/// before its first report, and readers take the plan from the job's payload then).
fn final_progress(r: &impl Col, loss: Option<f64>) -> Result<Option<String>, StoreError> {
    let total = decode_progress(r.text_opt("progress")?)?.map_or(0, |p| p.total);
    Progress {
        iteration: total,
        total,
        loss,
        eta_seconds: None,
        preview: None,
    }
    .to_json()
    .map(Some)
}

impl Store {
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
            let (mut tx, row) = begin_locked!(p, b, job);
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
                    if let Some(parent) = m.parent {
                        let row = sqlx::query(PARENT_TENANT.get(b))
                            .bind(parent.to_string())
                            .fetch_optional(&mut *tx)
                            .await?;
                        match ParentCheck::of(row.as_ref(), tenant)? {
                            // Deleted while the edit ran: the result stands, without a
                            // parent (as if the parent were deleted afterwards).
                            ParentCheck::Fine | ParentCheck::Missing => {}
                            ParentCheck::Foreign => {
                                return Err(StoreError::Invalid(format!(
                                    "material {parent} is another tenant's"
                                )));
                            }
                        }
                    }
                    sqlx::query(INSERT_MATERIAL.get(b))
                        .bind(id.to_string())
                        .bind(tenant.to_string())
                        .bind(m.blob.as_slice())
                        .bind(metadata.as_str())
                        .bind(m.loss)
                        .bind(job.to_string())
                        .bind(m.parent.map(|p| p.to_string()))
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
            let progress = match &prepared {
                PreparedResult::Material(m, _) => final_progress(&row, m.loss)?,
                PreparedResult::Object(_) => None,
            };
            sqlx::query(SUCCEED.get(b))
                .bind(job.to_string())
                .bind(material)
                .bind(object)
                .bind(progress)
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
            let (mut tx, row) = begin_locked!(p, b, job);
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
            Ok(LeaseOutcome::from_rows_affected(done.rows_affected()))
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
}
