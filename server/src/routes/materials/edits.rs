//! `POST /v1/materials/{id}/edits`: queue a fine-tune of a stored material after pattern edits
//! and/or toward guide maps (issue 10). The result is a new material whose parent is this one;
//! the parent never changes. The job is followed and cancelled like a capture, at
//! `/v1/captures/{job}`.
//!
//! The body is JSON (`{"patterns": ["2=bricks:rows=8"], "iterations": 50}`), or multipart with
//! that JSON as the `options` part and optional files `photo`, `guide_albedo`,
//! `guide_roughness` and `guide_height`. Everything is checked — the edits against the
//! material's inputs, every image decoded under the limits — before anything is stored or
//! queued. The fine-tune's loss is taken against the material's own photo, or the `photo` sent
//! with the edit (an imported material has none: 409 without one).

use std::collections::BTreeMap;

use axum::body::Bytes;
use axum::extract::multipart::Multipart;
use axum::extract::{FromRequest, Path, Request, State};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::Response;
use swatch_core::Material;
use swatch_core::guide::{Guide, GuideMap};
use swatch_core::image_io::ImageIoError;
use swatch_core::patterns;
use swatch_store::{
    EditJob, GuideRef, JobKind, JobState, MaterialRecord, NewJob, ObjectError, PatternImageRef,
    StoreError, TenantId, guide_key, pattern_image_key, photo_key, request_hash,
};

use super::{LookupError, find};
use crate::auth::Tenant;
use crate::domain::pattern_edits::{self, EditedPatterns, EditsError};
use crate::domain::{EditOptions, EditOptionsError};
use crate::problem::Problem;
use crate::routes::captures::post::{
    Accepted, SubmitError, accepted_response, check_photo, idempotency_key, image_problem,
    is_multipart,
};
use crate::routes::captures::{SignedCaptureLinks, capture_url};
use crate::state::AppState;

/// The resolution a guide is decoded at to check it (the worker resamples it again for the
/// fine-tune).
pub const GUIDE_CHECK_RESOLUTION: u32 = 64;
/// The metadata key under which workers record the object key of a material's photo.
pub const PHOTO_KEY: &str = "photo_key";

/// Why an edit was refused.
#[derive(Debug, thiserror::Error)]
pub enum EditSubmitError {
    /// No such material for this tenant.
    #[error(transparent)]
    Lookup(#[from] LookupError),
    /// Neither JSON nor multipart.
    #[error("expected an application/json or multipart/form-data body, got {0}")]
    ContentType(String),
    /// The options do not parse or are out of range.
    #[error(transparent)]
    Options(#[from] EditOptionsError),
    /// Nothing to do.
    #[error(
        "an edit needs at least one pattern edit (`patterns`) or guide \
         (guide_albedo, guide_roughness, guide_height)"
    )]
    NoEdits,
    /// A pattern edit does not parse or apply to the material.
    #[error(transparent)]
    Edits(#[from] EditsError),
    /// An edit names a user image that is stored neither with the material nor for the tenant.
    #[error(
        "the edits use image sha256={0}, which is neither one of the material's pattern images \
         nor an image uploaded for this tenant"
    )]
    ImageNotUploaded(String),
    /// A guide is not an image this service reads.
    #[error("guide_{map}: {source}")]
    Guide {
        /// The map it guides.
        map: GuideMap,
        /// Why.
        source: ImageIoError,
    },
    /// No photo to take the fine-tune's loss against.
    #[error(
        "material {0} has no photo (it was imported): send one as the `photo` part of a \
         multipart edit"
    )]
    NoPhoto(String),
    /// A part that may appear once appeared again.
    #[error("the `{0}` part appears more than once")]
    DuplicatePart(&'static str),
    /// A part this endpoint does not take.
    #[error(
        "unexpected part `{0}` (expected options, photo, guide_albedo, guide_roughness, \
         guide_height)"
    )]
    UnknownPart(String),
    /// What the capture submission shares: the body bound, a malformed body, the photo, the
    /// idempotency key, the queue.
    #[error(transparent)]
    Submit(#[from] SubmitError),
    /// Object storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
    /// A blocking task failed.
    #[error("decoding task failed: {0}")]
    Task(String),
}

impl EditSubmitError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        let detail = self.to_string();
        let unprocessable = |slug, title| {
            Problem::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                slug,
                title,
                detail.clone(),
            )
        };
        match self {
            Self::Lookup(e) => e.problem(),
            Self::ContentType(_) => Problem::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                detail,
            ),
            Self::Options(_) => unprocessable("invalid-options", "Invalid edit options"),
            Self::NoEdits | Self::Edits(_) => unprocessable("invalid-edit", "Invalid edit"),
            Self::ImageNotUploaded(_) => {
                unprocessable("invalid-pattern-image", "Invalid pattern image")
            }
            Self::Guide { source, .. } => image_problem(source, detail),
            Self::NoPhoto(_) => Problem::new(
                StatusCode::CONFLICT,
                "no-photo",
                "Material has no photo",
                detail,
            ),
            Self::DuplicatePart(_) | Self::UnknownPart(_) => {
                unprocessable("invalid-upload", "Invalid upload")
            }
            Self::Submit(e) => e.problem(),
            Self::Storage(e) => Problem::internal(e),
            Self::Task(_) => Problem::internal(self),
        }
    }
}

crate::problem_response!(EditSubmitError);

/// The parts of an edit request, read and bounded.
#[derive(Default)]
struct Parts {
    options: Bytes,
    photo: Option<Bytes>,
    guides: BTreeMap<GuideMap, Bytes>,
}

impl Parts {
    /// What the request hash of an `Idempotency-Key` covers: the material, the options and
    /// every file, each named.
    fn hash(&self, material: &str) -> String {
        let mut hashed: Vec<&[u8]> = vec![b"edit", material.as_bytes(), b"options", &self.options];
        if let Some(photo) = &self.photo {
            hashed.extend([b"photo".as_slice(), photo.as_ref()]);
        }
        for (map, bytes) in &self.guides {
            hashed.extend([map.name().as_bytes(), bytes.as_ref()]);
        }
        request_hash(&hashed)
    }
}

/// The guide map a part name (`guide_albedo`...) stands for.
fn guide_part(name: &str) -> Option<GuideMap> {
    name.strip_prefix("guide_")?.parse().ok()
}

async fn read_multipart(mut multipart: Multipart, limit: usize) -> Result<Parts, EditSubmitError> {
    let mut parts = Parts::default();
    let mut seen_options = false;
    while let Some(field) = multipart
        .next_field()
        .await
        .map_err(|e| SubmitError::multipart(e, limit))?
    {
        let name = field.name().unwrap_or("").to_owned();
        let guide = guide_part(&name);
        match (name.as_str(), guide) {
            ("options", _) if seen_options => {
                return Err(EditSubmitError::DuplicatePart("options"));
            }
            ("photo", _) if parts.photo.is_some() => {
                return Err(EditSubmitError::DuplicatePart("photo"));
            }
            (_, Some(map)) if parts.guides.contains_key(&map) => {
                return Err(EditSubmitError::DuplicatePart(match map {
                    GuideMap::Albedo => "guide_albedo",
                    GuideMap::Roughness => "guide_roughness",
                    GuideMap::Height => "guide_height",
                }));
            }
            ("options" | "photo", _) | (_, Some(_)) => {}
            (other, None) => {
                return Err(EditSubmitError::UnknownPart(
                    other.chars().take(64).collect(),
                ));
            }
        }
        let bytes = field
            .bytes()
            .await
            .map_err(|e| SubmitError::multipart(e, limit))?;
        match (name.as_str(), guide) {
            ("options", _) => {
                seen_options = true;
                parts.options = bytes;
            }
            ("photo", _) => parts.photo = Some(bytes),
            (_, Some(map)) => {
                parts.guides.insert(map, bytes);
            }
            _ => {}
        }
    }
    Ok(parts)
}

/// Reads the body, JSON or multipart, under the upload bound.
async fn read_body(
    state: &AppState,
    headers: &HeaderMap,
    request: Request,
) -> Result<Parts, EditSubmitError> {
    let limit = state.limits.upload_body_bytes();
    let declared = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > limit as u64) {
        return Err(SubmitError::TooLarge(limit).into());
    }
    if is_multipart(headers).is_ok() {
        let multipart = Multipart::from_request(request, state)
            .await
            .map_err(|e| SubmitError::Malformed(e.body_text()))?;
        return read_multipart(multipart, limit).await;
    }
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    let essence = ct.split(';').next().unwrap_or("").trim();
    if !essence.eq_ignore_ascii_case("application/json") {
        return Err(EditSubmitError::ContentType(if ct.is_empty() {
            "no Content-Type".into()
        } else {
            ct.chars().take(64).collect()
        }));
    }
    let body = Bytes::from_request(request, state)
        .await
        .map_err(|e| match e.status() {
            StatusCode::PAYLOAD_TOO_LARGE => SubmitError::TooLarge(limit),
            _ => SubmitError::Malformed(e.body_text()),
        })?;
    Ok(Parts {
        options: body,
        ..Parts::default()
    })
}

/// The user images the edits bring in: each must be stored for the tenant already (uploaded
/// with an earlier capture), since an edit request carries none.
async fn new_image_refs(
    state: &AppState,
    tenant: TenantId,
    edited: &EditedPatterns,
) -> Result<Vec<PatternImageRef>, EditSubmitError> {
    let mut refs = Vec::new();
    for digest in &edited.new_images {
        let hex = patterns::hex(digest);
        let key = pattern_image_key(tenant, &hex);
        if !state.objects.exists(&key).await? {
            return Err(EditSubmitError::ImageNotUploaded(hex));
        }
        refs.push(PatternImageRef {
            sha256: hex,
            object_key: key,
        });
    }
    Ok(refs)
}

/// Decodes each guide as the fine-tune will (on a blocking thread, one of the CPU-gated slots).
async fn check_guides(
    state: &AppState,
    guides: &BTreeMap<GuideMap, Bytes>,
) -> Result<(), EditSubmitError> {
    for (&map, bytes) in guides {
        let _permit = state
            .cpu
            .clone()
            .acquire_owned()
            .await
            .map_err(|e| EditSubmitError::Task(e.to_string()))?;
        let bytes = bytes.clone();
        tokio::task::spawn_blocking(move || Guide::decode(map, &bytes, GUIDE_CHECK_RESOLUTION))
            .await
            .map_err(|e| EditSubmitError::Task(e.to_string()))?
            .map_err(|source| EditSubmitError::Guide { map, source })?;
    }
    Ok(())
}

/// The object key of the photo the material was made from: what its metadata records, or
/// else the payload of the job that made it (materials captured before workers recorded it),
/// if that photo is still stored.
async fn stored_photo(
    state: &AppState,
    tenant: TenantId,
    record: &MaterialRecord,
) -> Result<Option<String>, EditSubmitError> {
    let mut candidates: Vec<String> = record
        .metadata
        .get(PHOTO_KEY)
        .and_then(|v| v.as_str())
        .map(str::to_owned)
        .into_iter()
        .collect();
    if let Some(job) = record.source_job {
        match state.store.get(job, tenant).await {
            Ok(job) if job.kind.optimises() => candidates.extend(
                job.payload
                    .get(PHOTO_KEY)
                    .and_then(|v| v.as_str())
                    .map(str::to_owned),
            ),
            Ok(_) | Err(StoreError::NotFound) => {}
            Err(e) => return Err(SubmitError::store(e).into()),
        }
    }
    // Only this tenant's photos, whatever the metadata says.
    let own = photo_key(tenant, "");
    for key in candidates.into_iter().filter(|k| k.starts_with(&own)) {
        if state.objects.exists(&key).await? {
            return Ok(Some(key));
        }
    }
    Ok(None)
}

/// Checks everything, stores the uploads and returns the job payload.
async fn prepare(
    state: &AppState,
    tenant: TenantId,
    record: &MaterialRecord,
    material: &Material,
    options: &EditOptions,
    parts: &Parts,
) -> Result<EditJob, EditSubmitError> {
    if options.patterns.is_empty() && parts.guides.is_empty() {
        return Err(EditSubmitError::NoEdits);
    }
    let edits = pattern_edits::parse_edits(options.patterns.iter().map(String::as_str))?;
    let edited = pattern_edits::apply(&material.patterns, edits)?;
    let pattern_images = new_image_refs(state, tenant, &edited).await?;
    check_guides(state, &parts.guides).await?;
    let photo_key = match &parts.photo {
        Some(photo) => {
            check_photo(state, photo.clone(), material.r0).await?;
            let key = photo_key(tenant, &patterns::hex(&patterns::sha256(photo)));
            state.objects.put(&key, photo.to_vec()).await?;
            key
        }
        None => stored_photo(state, tenant, record)
            .await?
            .ok_or_else(|| EditSubmitError::NoPhoto(record.id.to_string()))?,
    };
    let mut guides = Vec::with_capacity(parts.guides.len());
    for (map, bytes) in &parts.guides {
        let sha256 = patterns::hex(&patterns::sha256(bytes));
        let object_key = guide_key(tenant, &sha256);
        state.objects.put(&object_key, bytes.to_vec()).await?;
        guides.push(GuideRef {
            map: map.name().to_owned(),
            sha256,
            object_key,
        });
    }
    Ok(EditJob {
        parent: record.id,
        photo_key,
        edits: edited.edits.iter().map(ToString::to_string).collect(),
        pattern_images,
        guides,
        iterations: options.iterations,
    })
}

/// Accepts an edit: 202 with the job's id and URL (under `/v1/captures`), `Location` set.
#[tracing::instrument(name = "submit_edit", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn submit(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
    headers: HeaderMap,
    request: Request,
) -> Result<Response, EditSubmitError> {
    let outcome = submit_inner(&state, tenant.0, &id, &headers, request).await;
    state.metrics.count_edit(match &outcome {
        Ok((_, true)) => "replayed",
        Ok((_, false)) => "accepted",
        Err(_) => "refused",
    });
    let (accepted, replayed) = outcome?;
    tracing::info!(job = %accepted.id, replayed, "edit accepted");
    Ok(accepted_response(&accepted, replayed))
}

async fn submit_inner(
    state: &AppState,
    tenant: TenantId,
    id: &str,
    headers: &HeaderMap,
    request: Request,
) -> Result<(Accepted, bool), EditSubmitError> {
    let key = idempotency_key(headers)?;
    let parts = read_body(state, headers, request).await?;
    let options = EditOptions::parse(&parts.options)?;
    let (record, material) = find(&state.store, tenant, id).await?;
    let payload = prepare(state, tenant, &record, &material, &options, &parts).await?;
    let payload =
        serde_json::to_value(&payload).map_err(|e| EditSubmitError::Task(e.to_string()))?;
    let job = NewJob::new(tenant, JobKind::Edit, payload);
    let (job_id, replayed) = match key {
        None => (
            state
                .store
                .enqueue(&job)
                .await
                .map_err(SubmitError::store)?,
            false,
        ),
        Some(key) => {
            let hash = parts.hash(&record.id.to_string());
            let e = state
                .store
                .enqueue_idempotent(&job, &key, &hash)
                .await
                .map_err(SubmitError::store)?;
            (e.id, e.replayed)
        }
    };
    let state_now = if replayed {
        state
            .store
            .get(job_id, tenant)
            .await
            .map_err(SubmitError::store)?
            .state
    } else {
        JobState::Queued
    };
    Ok((
        Accepted {
            id: job_id.to_string(),
            url: capture_url(job_id),
            state: state_now,
            signed: SignedCaptureLinks::of(&state.signer, job_id, tenant),
        },
        replayed,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guide_parts_name_their_maps() {
        assert_eq!(guide_part("guide_albedo"), Some(GuideMap::Albedo));
        assert_eq!(guide_part("guide_height"), Some(GuideMap::Height));
        assert_eq!(guide_part("guide_normal"), None);
        assert_eq!(guide_part("albedo"), None);
    }

    #[test]
    fn the_request_hash_covers_the_material_and_every_part() {
        let base = Parts {
            options: Bytes::from_static(b"{}"),
            ..Parts::default()
        };
        let mut guided = Parts {
            options: Bytes::from_static(b"{}"),
            ..Parts::default()
        };
        guided
            .guides
            .insert(GuideMap::Albedo, Bytes::from_static(b"png"));
        let mut photo = Parts {
            options: Bytes::from_static(b"{}"),
            ..Parts::default()
        };
        photo.photo = Some(Bytes::from_static(b"png"));
        let hashes = [
            base.hash("m1"),
            base.hash("m2"),
            guided.hash("m1"),
            photo.hash("m1"),
        ];
        for (i, a) in hashes.iter().enumerate() {
            for b in &hashes[i + 1..] {
                assert_ne!(a, b);
            }
        }
        assert_eq!(base.hash("m1"), base.hash("m1"));
    }

    #[test]
    fn edit_errors_map_to_their_statuses() {
        let status = |e: EditSubmitError| e.problem().status();
        assert_eq!(
            status(EditSubmitError::NoEdits),
            StatusCode::UNPROCESSABLE_ENTITY
        );
        assert_eq!(
            status(EditSubmitError::NoPhoto("m".into())),
            StatusCode::CONFLICT
        );
        assert_eq!(
            status(EditSubmitError::Guide {
                map: GuideMap::Albedo,
                source: ImageIoError::NotAnImage
            }),
            StatusCode::UNSUPPORTED_MEDIA_TYPE
        );
        assert_eq!(
            status(EditSubmitError::Guide {
                map: GuideMap::Height,
                source: ImageIoError::FileTooLarge { len: 9, max: 1 }
            }),
            StatusCode::PAYLOAD_TOO_LARGE
        );
        assert_eq!(
            status(EditSubmitError::ContentType("text/plain".into())),
            StatusCode::UNSUPPORTED_MEDIA_TYPE
        );
    }
}
