//! Edit jobs: a stored material's inputs edited and/or guide maps given, then the short
//! fine-tune of [`swatch_optim::edit`] from the parent's weights against its photo, run through
//! the same supervised path as captures (progress, checkpoints, cancellation, resume). The
//! result is a new material that names its parent; the parent is never changed.

use std::sync::Arc;

use serde_json::json;
use swatch_core::blob;
use swatch_core::guide::GuideMap;
use swatch_core::limits::MAX_PHOTO_BYTES;
use swatch_core::patterns::{self, PatternEdit};
use swatch_optim::capture::PhotoSource;
use swatch_optim::edit::{self, EditError, EditSpec, GuideFile};
use swatch_optim::loss::{L1_WEIGHT, TD_WEIGHT};
use swatch_store::{
    ClaimedJob, EditJob, JobResult, MaterialInput, StoreError, fetch_pattern_images,
    pattern_image_refs,
};

use crate::capture::{Ran, load_checkpoint, merge, rate, run_metadata, supervised};
use crate::error::JobError;
use crate::{Inner, Step};

fn edit_error(e: EditError) -> JobError {
    if e.is_permanent() {
        JobError::permanent(e.to_string())
    } else {
        JobError::transient(e.to_string())
    }
}

/// Runs a claimed edit job to its end (or to a stop).
pub(crate) async fn execute(inner: &Arc<Inner>, claimed: &ClaimedJob) -> Result<Step, JobError> {
    let job: EditJob = serde_json::from_value(claimed.payload.clone())
        .map_err(|e| JobError::permanent(format!("invalid edit job: {e}")))?;
    let parent = match inner.store.get_material(job.parent, claimed.tenant).await {
        Ok(p) => p,
        Err(StoreError::NotFound) => {
            return Err(JobError::permanent(format!(
                "the material {} to edit no longer exists",
                job.parent
            )));
        }
        Err(e) => return Err(JobError::from_store("reading the material to edit", e)),
    };
    let material = blob::decode(&parent.blob)
        .map_err(|e| JobError::permanent(format!("the material to edit is unreadable: {e}")))?;
    let edits = job
        .edits
        .iter()
        .map(|e| e.parse::<PatternEdit>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| JobError::permanent(e.to_string()))?;
    let edited = patterns::apply_edits(&material.patterns, &edits)
        .map_err(|e| JobError::permanent(e.to_string()))?;
    let mut image_refs = pattern_image_refs(&parent.metadata);
    image_refs.extend(job.pattern_images.iter().cloned());
    let images = fetch_pattern_images(&inner.storage, &edited, &image_refs)
        .await
        .map_err(JobError::from_images)?;
    let photo = inner
        .storage
        .get_bounded(&job.photo_key, MAX_PHOTO_BYTES as u64)
        .await
        .map_err(|e| JobError::from_object("photo", e))?;
    let mut guides = Vec::with_capacity(job.guides.len());
    for g in &job.guides {
        let map: GuideMap = g
            .map
            .parse()
            .map_err(|e: swatch_core::guide::UnknownGuideMap| JobError::permanent(e.to_string()))?;
        let bytes = inner
            .storage
            .get_bounded(&g.object_key, MAX_PHOTO_BYTES as u64)
            .await
            .map_err(|e| JobError::from_object("guide", e))?;
        guides.push((map, bytes));
    }
    let resume = match &claimed.checkpoint_key {
        Some(key) => load_checkpoint(inner, claimed, key, job.iterations).await?,
        None => None,
    };
    let spec = EditSpec {
        edits,
        iterations: job.iterations,
    };
    let parent_material = material.clone();
    let finished = match supervised(
        inner,
        claimed,
        resume,
        move || {
            let files: Vec<GuideFile<'_>> = guides
                .iter()
                .map(|(map, bytes)| GuideFile { map: *map, bytes })
                .collect();
            edit::prepare(
                &parent_material,
                PhotoSource::Bytes(&photo),
                &spec,
                &files,
                &images,
            )
            .map_err(edit_error)
        },
        false,
    )
    .await?
    {
        Ran::Done(f) => f,
        Ran::Step(step) => return Ok(step),
    };
    let child = finished.prepared.material(&finished.captured.state);
    let blob = blob::encode(&child)
        .map_err(|e| JobError::permanent(format!("encoding the material: {e}")))?;
    // The loss against the photo alone (the guide terms left out), comparable with the
    // parent's.
    let terms = finished.captured.loss;
    let loss = terms
        .map(|t| {
            let spectrum = finished.prepared.photo_term().spectrum_weight;
            TD_WEIGHT * t.td + L1_WEIGHT * t.l1 + spectrum * t.spectrum
        })
        .filter(|l| l.is_finite());
    let mut metadata = run_metadata(&finished, blob.len(), claimed.attempt);
    let used: Vec<_> = image_refs
        .into_iter()
        .filter(|r| {
            patterns::parse_hex(&r.sha256).is_some_and(|sha| {
                child
                    .patterns
                    .iter()
                    .any(|p| matches!(p, patterns::PatternSpec::Image { sha256 } if *sha256 == sha))
            })
        })
        .collect();
    merge(
        &mut metadata,
        json!({
            "class": parent.metadata.get("class"),
            "seed": parent.metadata.get("seed"),
            "pattern_images": used,
            "photo_key": job.photo_key,
            "edit": {
                "parent": job.parent,
                "patterns": job.edits,
                "guides": job.guides.iter().map(|g| g.map.as_str()).collect::<Vec<_>>(),
                "iterations": job.iterations,
                "loss": loss,
                "parent_loss": parent.loss,
            },
        }),
    );
    Ok(Step::Complete {
        result: JobResult::Material(MaterialInput {
            blob,
            metadata,
            loss,
            parent: Some(job.parent),
        }),
        iterations_per_second: rate(job.iterations, finished.seconds),
    })
}
