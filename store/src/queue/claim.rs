//! A worker's lease: claiming a job (reaping the expired ones), heartbeats, checkpoints.

use std::time::Duration;

use super::decode::decode_claimed;
use super::limits::{MAX_KEY_LEN, MAX_LEASE, validate_key, validate_worker};
use super::outcomes::{HeartbeatOutcome, LeaseOutcome};
use super::sql::{CLAIM, HEARTBEAT, REAP, SAVE_CHECKPOINT, STATE_OF};
use super::types::{ClaimedJob, JobKind, JobState, Progress};
use crate::db::{Col, from_ms, ms, on_pool};
use crate::{JobId, Store, StoreError};

impl Store {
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
            Ok(LeaseOutcome::from_rows_affected(done.rows_affected()))
        })
    }
}
