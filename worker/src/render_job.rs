//! Render jobs: one map of a stored material at a size too large for the request path,
//! written to object storage and recorded in the render cache index.

use std::sync::Arc;

use swatch_core::blob;
use swatch_core::maps::{MapRequest, MapRequestError, Target};
use swatch_store::{
    ClaimedJob, JobResult, NewRender, RenderJob, StoreError, load_material_images,
    validate_object_key,
};
use tokio::sync::mpsc;

use crate::error::JobError;
use crate::supervise::{Shared, supervise};
use crate::{Inner, Step};

/// The request a render job describes, parsed as the API parses it.
fn request(job: &RenderJob) -> Result<MapRequest, MapRequestError> {
    let target =
        Target::from_name(&job.map).ok_or_else(|| MapRequestError::Target(job.map.clone()))?;
    MapRequest::parse(
        target,
        Some(&job.size.to_string()),
        Some(&job.format),
        Some(&job.normal),
    )
}

/// Runs a claimed render job to its end.
pub(crate) async fn execute(inner: &Arc<Inner>, claimed: &ClaimedJob) -> Result<Step, JobError> {
    let job: RenderJob = serde_json::from_value(claimed.payload.clone())
        .map_err(|e| JobError::permanent(format!("invalid render job: {e}")))?;
    let request = request(&job).map_err(|e| JobError::permanent(e.to_string()))?;
    validate_object_key(&job.object_key)
        .map_err(|e| JobError::permanent(format!("render object key: {e}")))?;
    let record = match inner.store.get_material(job.material, claimed.tenant).await {
        Ok(r) => r,
        Err(StoreError::NotFound) => {
            return Err(JobError::permanent(format!(
                "material {} not found",
                job.material
            )));
        }
        Err(e) => return Err(JobError::transient(format!("loading the material: {e}"))),
    };
    let material = blob::decode(&record.blob)
        .map_err(|e| JobError::permanent(format!("stored material: {e}")))?;
    let images = load_material_images(&inner.storage, &record.metadata, &material.patterns)
        .await
        .map_err(JobError::from_images)?;

    // Map synthesis cannot be interrupted; the heartbeats keep the lease meanwhile and tell
    // us whether the result is still wanted.
    let shared = Arc::new(Shared::default());
    let (_tx, rx) = mpsc::channel(1);
    let task = {
        let (inner, span) = (inner.clone(), tracing::Span::current());
        tokio::task::spawn_blocking(move || {
            let _entered = span.enter();
            inner.in_pool(|| {
                swatch_gpu::engines::draw_on(inner.config.device, &material, &images, &request)
            })
        })
    };
    let encoded = supervise(inner, claimed.id, &shared, rx, task)
        .await
        .map_err(|e| JobError::transient(format!("render task failed: {e}")))?
        .map_err(|e| JobError::permanent(format!("rendering: {e}")))?;
    if let Some(reason) = shared.stopped() {
        return Ok(Step::Stopped(reason));
    }
    let len = encoded.bytes.len() as u64;
    inner
        .storage
        .put(&job.object_key, encoded.bytes)
        .await
        .map_err(|e| JobError::transient(format!("writing the render: {e}")))?;
    let entry = NewRender {
        variant: job.variant.clone(),
        object_key: job.object_key.clone(),
        etag: encoded.etag,
        content_type: encoded.content_type.to_owned(),
        bytes: len,
    };
    inner
        .store
        .put_render(claimed.tenant, job.material, &entry)
        .await
        .map_err(|e| JobError::from_store("recording the render", e))?;
    tracing::info!(variant = %job.variant, bytes = len, "render stored");
    Ok(Step::Complete {
        result: JobResult::Object(job.object_key),
        iterations_per_second: None,
    })
}
