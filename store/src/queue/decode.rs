//! Row decoding: jobs, claimed jobs, outputs, progress and counters from either backend's rows.

use super::types::{ClaimedJob, Job, JobKind, JobOutput, JobState, Progress};
use crate::db::{Col, from_ms};
use crate::{JobId, MaterialId, StoreError, TenantId};

/// `count` as an unsigned attempt counter (rows hold small non-negative numbers).
pub(super) fn count_u32(v: i64, what: &str) -> Result<u32, StoreError> {
    u32::try_from(v).map_err(|_| StoreError::Corrupt(format!("{what} = {v}")))
}

/// The stored progress JSON, if any.
pub(super) fn decode_progress(text: Option<String>) -> Result<Option<Progress>, StoreError> {
    text.map(|t| {
        serde_json::from_str(&t).map_err(|e| StoreError::Corrupt(format!("job progress: {e}")))
    })
    .transpose()
}

/// The stored payload JSON.
fn decode_payload(text: &str) -> Result<serde_json::Value, StoreError> {
    serde_json::from_str(text).map_err(|e| StoreError::Corrupt(format!("job payload: {e}")))
}

/// The result columns: a material, an object key, or none yet.
pub(super) fn decode_output(r: &impl Col) -> Result<Option<JobOutput>, StoreError> {
    if let Some(m) = r.text_opt("result_material")? {
        return Ok(Some(JobOutput::Material(MaterialId::from_db(&m)?)));
    }
    Ok(r.text_opt("result_object")?.map(JobOutput::Object))
}

/// A row of `job_columns!()` as a [`Job`].
pub(super) fn decode_job(r: &impl Col) -> Result<Job, StoreError> {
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

/// A row of `claimed_columns!()` (a claim's `RETURNING`) as a [`ClaimedJob`].
pub(super) fn decode_claimed(r: &impl Col) -> Result<ClaimedJob, StoreError> {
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
