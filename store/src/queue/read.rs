//! Reading jobs back: a tenant's job, any job (trusted callers), and the queue depth.

use super::decode::decode_job;
use super::sql::{DEPTH, GET_JOB, GET_JOB_UNSCOPED};
use super::types::{Job, JobState, QueueDepth};
use crate::db::{Col, on_pool};
use crate::{JobId, Store, StoreError, TenantId};

impl Store {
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
}
