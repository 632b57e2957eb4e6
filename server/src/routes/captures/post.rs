//! `POST /v1/captures`: a multipart upload of a `photo`, an `options` JSON part and any
//! `pattern_image` parts. Everything is checked — the photo is decoded under the size limits —
//! before anything is stored or queued; then the files go to object storage by content hash
//! and a capture job is queued (idempotently with an `Idempotency-Key`).

use axum::Json;
use axum::body::Bytes;
use axum::extract::State;
use axum::extract::multipart::{Multipart, MultipartError, MultipartRejection};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use swatch_core::image_io::{self, ImageIoError};
use swatch_core::patterns;
use swatch_store::{
    CaptureJob, JobKind, JobState, MAX_IDEMPOTENCY_KEY_LEN, NewJob, ObjectError, PatternImageRef,
    QueueScope, StoreError, TenantId, pattern_image_key, photo_key, request_hash,
};

use super::{SignedCaptureLinks, capture_url};
use crate::auth::Tenant;
use crate::domain::{CaptureOptions, OptionsError};
use crate::problem::Problem;
use crate::signing::Expiring;
use crate::state::AppState;

/// Most `pattern_image` parts in one submission (a list has at most 16 patterns).
pub const MAX_PATTERN_IMAGES: usize = patterns::MAX_PATTERNS;
/// The header that marks a replayed idempotent submission.
pub const REPLAYED_HEADER: &str = "idempotent-replayed";

/// Why a submission was refused.
#[derive(Debug, thiserror::Error)]
pub enum SubmitError {
    /// Not `multipart/form-data`.
    #[error("expected a multipart/form-data body, got {0}")]
    ContentType(String),
    /// The multipart body is malformed.
    #[error("malformed multipart body: {0}")]
    Malformed(String),
    /// Over the upload limit.
    #[error("the upload exceeds the limit of {0} bytes")]
    TooLarge(usize),
    /// A required part is missing.
    #[error("the `photo` file part is missing")]
    MissingPhoto,
    /// A part that may appear once appeared again.
    #[error("the `{0}` part appears more than once")]
    DuplicatePart(&'static str),
    /// A part this endpoint does not take.
    #[error("unexpected part `{0}` (expected photo, options, pattern_image)")]
    UnknownPart(String),
    /// Too many pattern images.
    #[error("at most {MAX_PATTERN_IMAGES} pattern_image parts are accepted")]
    TooManyImages,
    /// Bad options.
    #[error(transparent)]
    Options(#[from] OptionsError),
    /// The photo is not an image this service reads.
    #[error("photo: {0}")]
    Photo(ImageIoError),
    /// A pattern image does not decode.
    #[error("pattern image {sha256}: {reason}")]
    PatternImage {
        /// Its digest.
        sha256: String,
        /// Why.
        reason: String,
    },
    /// The patterns refer to an image that was not uploaded.
    #[error("the patterns use image sha256={0}, but no pattern_image part has that digest")]
    MissingPatternImage(String),
    /// The `Idempotency-Key` header is malformed.
    #[error("Idempotency-Key must be 1..={MAX_IDEMPOTENCY_KEY_LEN} visible ASCII characters")]
    IdempotencyKey,
    /// The key was used before with another request.
    #[error("Idempotency-Key was already used for a different request (capture {0})")]
    IdempotencyConflict(String),
    /// A queue limit was reached.
    #[error("queue full")]
    QueueFull(QueueScope, u64),
    /// Object storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
    /// The database failed.
    #[error(transparent)]
    Store(StoreError),
    /// A blocking task failed.
    #[error("decoding task failed: {0}")]
    Task(String),
}

impl SubmitError {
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
            Self::ContentType(_) => Problem::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                detail,
            ),
            Self::Malformed(_) => Problem::malformed(detail),
            Self::TooLarge(_) => Problem::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "too-large",
                "Upload too large",
                detail,
            ),
            Self::Photo(e) => image_problem(e, detail),
            Self::IdempotencyKey => Problem::malformed(detail),
            Self::IdempotencyConflict(_) => {
                unprocessable("idempotency-conflict", "Idempotency key reused")
            }
            Self::QueueFull(scope, limit) => Problem::queue_full(*scope, *limit),
            Self::Storage(e) => Problem::internal(e),
            Self::Store(e) => Problem::store(e),
            Self::Task(_) => Problem::internal(self),
            Self::Options(_) => unprocessable("invalid-options", "Invalid capture options"),
            Self::PatternImage { .. } | Self::MissingPatternImage(_) => {
                unprocessable("invalid-pattern-image", "Invalid pattern image")
            }
            Self::MissingPhoto
            | Self::DuplicatePart(_)
            | Self::UnknownPart(_)
            | Self::TooManyImages => unprocessable("invalid-upload", "Invalid upload"),
        }
    }

    /// A multipart read error, over `limit` or malformed.
    pub(crate) fn multipart(e: MultipartError, limit: usize) -> Self {
        match e.status() {
            StatusCode::PAYLOAD_TOO_LARGE => Self::TooLarge(limit),
            // Anything else is the client's stream: cut off, or not multipart.
            _ => Self::Malformed(e.body_text()),
        }
    }

    /// A store error, queue limits and idempotency conflicts told apart.
    pub(crate) fn store(e: StoreError) -> Self {
        match e {
            StoreError::QueueFull { scope, limit } => Self::QueueFull(scope, limit),
            StoreError::IdempotencyConflict { job } => Self::IdempotencyConflict(job.to_string()),
            other => Self::Store(other),
        }
    }
}

crate::problem_response!(SubmitError);

/// The answer to an uploaded image (a photo or an edit's guide) that does not decode: 415 for
/// what is not an image this service reads, 413 for a file over the limit, 422 otherwise.
pub(crate) fn image_problem(e: &ImageIoError, detail: String) -> Problem {
    match e {
        ImageIoError::NotAnImage | ImageIoError::Unsupported(_) => Problem::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            "unsupported-image",
            "Unsupported image",
            detail,
        ),
        ImageIoError::FileTooLarge { .. } => Problem::new(
            StatusCode::PAYLOAD_TOO_LARGE,
            "too-large",
            "Upload too large",
            detail,
        ),
        ImageIoError::Io(err) => Problem::internal(err),
        _ => Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-image",
            "Invalid image",
            detail,
        ),
    }
}

/// The answer to an accepted submission.
#[derive(Debug, Clone, Serialize)]
pub struct Accepted {
    /// The capture's id.
    pub id: String,
    /// Its URL.
    pub url: String,
    /// Its state now (`queued` unless this is a replay).
    pub state: JobState,
    /// Its URL and event stream, signed (for `EventSource`, which cannot send a key).
    pub signed: Expiring<SignedCaptureLinks>,
}

/// The parts of a submission, read and bounded.
#[derive(Default)]
struct Parts {
    photo: Option<Bytes>,
    options: Option<Bytes>,
    images: Vec<Bytes>,
}

async fn read_parts(multipart: &mut Multipart, limit: usize) -> Result<Parts, SubmitError> {
    let mut parts = Parts::default();
    while let Some(field) = multipart
        .next_field()
        .await
        .map_err(|e| SubmitError::multipart(e, limit))?
    {
        let name = field.name().unwrap_or("").to_owned();
        let slot = match name.as_str() {
            "photo" if parts.photo.is_some() => return Err(SubmitError::DuplicatePart("photo")),
            "options" if parts.options.is_some() => {
                return Err(SubmitError::DuplicatePart("options"));
            }
            "pattern_image" if parts.images.len() >= MAX_PATTERN_IMAGES => {
                return Err(SubmitError::TooManyImages);
            }
            "photo" | "options" | "pattern_image" => name,
            other => return Err(SubmitError::UnknownPart(other.chars().take(64).collect())),
        };
        let bytes = field
            .bytes()
            .await
            .map_err(|e| SubmitError::multipart(e, limit))?;
        match slot.as_str() {
            "photo" => parts.photo = Some(bytes),
            "options" => parts.options = Some(bytes),
            _ => parts.images.push(bytes),
        }
    }
    Ok(parts)
}

/// `multipart/form-data` (parameters aside)?
pub(crate) fn is_multipart(headers: &HeaderMap) -> Result<(), SubmitError> {
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    let essence = ct.split(';').next().unwrap_or("").trim();
    if essence.eq_ignore_ascii_case("multipart/form-data") {
        Ok(())
    } else {
        Err(SubmitError::ContentType(if ct.is_empty() {
            "no Content-Type".into()
        } else {
            ct.chars().take(64).collect()
        }))
    }
}

/// The `Idempotency-Key`, if any, checked.
pub(crate) fn idempotency_key(headers: &HeaderMap) -> Result<Option<String>, SubmitError> {
    let Some(v) = headers.get("idempotency-key") else {
        return Ok(None);
    };
    let s = v.to_str().map_err(|_| SubmitError::IdempotencyKey)?;
    let ok = !s.is_empty()
        && s.len() <= MAX_IDEMPOTENCY_KEY_LEN
        && s.bytes().all(|b| b.is_ascii_graphic() || b == b' ');
    if ok {
        Ok(Some(s.to_owned()))
    } else {
        Err(SubmitError::IdempotencyKey)
    }
}

/// Decodes the photo under the limits (on a blocking thread, one of the CPU-gated slots).
pub(crate) async fn check_photo(
    state: &AppState,
    photo: Bytes,
    resolution: u32,
) -> Result<(), SubmitError> {
    let _permit = state
        .cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| SubmitError::Task(e.to_string()))?;
    let limits = state.photo_limits;
    tokio::task::spawn_blocking(move || image_io::load_photo(&photo, resolution, &limits))
        .await
        .map_err(|e| SubmitError::Task(e.to_string()))?
        .map(|_| ())
        .map_err(SubmitError::Photo)
}

/// Decodes each pattern image; returns their digests in upload order.
async fn check_images(images: &[Bytes]) -> Result<Vec<[u8; 32]>, SubmitError> {
    let mut digests = Vec::with_capacity(images.len());
    for bytes in images {
        let bytes = bytes.clone();
        let (digest, decoded) = tokio::task::spawn_blocking(move || {
            (patterns::sha256(&bytes), patterns::decode_gray(&bytes))
        })
        .await
        .map_err(|e| SubmitError::Task(e.to_string()))?;
        decoded.map_err(|e| SubmitError::PatternImage {
            sha256: patterns::hex(&digest),
            reason: e.to_string(),
        })?;
        digests.push(digest);
    }
    Ok(digests)
}

/// Stores the photo and the used pattern images; returns the job payload.
async fn store_files(
    state: &AppState,
    tenant: TenantId,
    options: &CaptureOptions,
    photo: &Bytes,
    images: &[Bytes],
    digests: &[[u8; 32]],
) -> Result<CaptureJob, SubmitError> {
    let photo_key = photo_key(tenant, &patterns::hex(&patterns::sha256(photo)));
    state.objects.put(&photo_key, photo.to_vec()).await?;
    let mut refs = Vec::new();
    for wanted in options.image_digests() {
        let hex = patterns::hex(&wanted);
        let i = digests
            .iter()
            .position(|d| *d == wanted)
            .ok_or_else(|| SubmitError::MissingPatternImage(hex.clone()))?;
        let key = pattern_image_key(tenant, &hex);
        state.objects.put(&key, images[i].to_vec()).await?;
        refs.push(PatternImageRef {
            sha256: hex,
            object_key: key,
        });
    }
    Ok(CaptureJob {
        photo_key,
        class: options.class.name().to_owned(),
        patterns: Some(options.pattern_list()),
        pattern_images: refs,
        schedule: Some(options.schedule),
        resolution: options.resolution,
        iterations: options.iterations,
        seed: options.seed,
    })
}

/// Accepts a capture: 202 with its id and URL, `Location` set.
#[tracing::instrument(name = "submit_capture", skip_all, fields(tenant = %tenant.0))]
pub async fn submit(
    State(state): State<AppState>,
    tenant: Tenant,
    headers: HeaderMap,
    multipart: Result<Multipart, MultipartRejection>,
) -> Result<Response, SubmitError> {
    let outcome = submit_inner(&state, tenant.0, &headers, multipart).await;
    state.metrics.count_capture(match &outcome {
        Ok((_, true)) => "replayed",
        Ok((_, false)) => "accepted",
        Err(_) => "refused",
    });
    let (accepted, replayed) = outcome?;
    tracing::info!(capture = %accepted.id, replayed, "capture accepted");
    Ok(accepted_response(&accepted, replayed))
}

/// The 202 of an accepted job (capture or edit): the body, `Location`, and the replay header
/// when an idempotency key returned an earlier job.
pub(crate) fn accepted_response(accepted: &Accepted, replayed: bool) -> Response {
    let mut response = (StatusCode::ACCEPTED, Json(accepted)).into_response();
    let h = response.headers_mut();
    if let Ok(v) = HeaderValue::from_str(&accepted.url) {
        h.insert(header::LOCATION, v);
    }
    if replayed {
        h.insert(REPLAYED_HEADER, HeaderValue::from_static("true"));
    }
    response
}

async fn submit_inner(
    state: &AppState,
    tenant: TenantId,
    headers: &HeaderMap,
    multipart: Result<Multipart, MultipartRejection>,
) -> Result<(Accepted, bool), SubmitError> {
    is_multipart(headers)?;
    let key = idempotency_key(headers)?;
    let limit = state.limits.upload_body_bytes();
    let declared = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > limit as u64) {
        return Err(SubmitError::TooLarge(limit));
    }
    let mut multipart = multipart.map_err(|e| SubmitError::Malformed(e.body_text()))?;
    let parts = read_parts(&mut multipart, limit).await?;
    let options_bytes = parts.options.unwrap_or_default();
    let options = CaptureOptions::parse(&options_bytes)?;
    let photo = parts.photo.ok_or(SubmitError::MissingPhoto)?;
    let digests = check_images(&parts.images).await?;
    if let Some(missing) = options
        .image_digests()
        .iter()
        .find(|d| !digests.contains(d))
    {
        return Err(SubmitError::MissingPatternImage(patterns::hex(missing)));
    }
    check_photo(state, photo.clone(), options.resolution).await?;

    let payload = store_files(state, tenant, &options, &photo, &parts.images, &digests).await?;
    let payload = serde_json::to_value(&payload).map_err(|e| SubmitError::Task(e.to_string()))?;
    let job = NewJob::new(tenant, JobKind::Capture, payload);
    let (id, replayed) = match key {
        None => (
            state
                .store
                .enqueue(&job)
                .await
                .map_err(SubmitError::store)?,
            false,
        ),
        Some(key) => {
            let mut hashed: Vec<&[u8]> = vec![&options_bytes, &photo];
            hashed.extend(parts.images.iter().map(|b| b.as_ref()));
            let e = state
                .store
                .enqueue_idempotent(&job, &key, &request_hash(&hashed))
                .await
                .map_err(SubmitError::store)?;
            (e.id, e.replayed)
        }
    };
    let state_now = if replayed {
        state
            .store
            .get(id, tenant)
            .await
            .map_err(SubmitError::store)?
            .state
    } else {
        JobState::Queued
    };
    Ok((
        Accepted {
            id: id.to_string(),
            url: capture_url(id),
            state: state_now,
            signed: SignedCaptureLinks::of(&state.signer, id, tenant),
        },
        replayed,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn headers(pairs: &[(&'static str, &str)]) -> HeaderMap {
        let mut h = HeaderMap::new();
        for &(k, v) in pairs {
            h.insert(k, HeaderValue::from_str(v).unwrap());
        }
        h
    }

    #[test]
    fn only_multipart_form_data_is_taken() {
        assert!(
            is_multipart(&headers(&[(
                "content-type",
                "multipart/form-data; boundary=x"
            )]))
            .is_ok()
        );
        assert!(is_multipart(&headers(&[("content-type", "application/json")])).is_err());
        assert!(is_multipart(&HeaderMap::new()).is_err());
    }

    #[test]
    fn idempotency_keys_are_bounded_visible_text() {
        assert_eq!(
            idempotency_key(&headers(&[("idempotency-key", "abc-1")])).unwrap(),
            Some("abc-1".into())
        );
        assert!(idempotency_key(&HeaderMap::new()).unwrap().is_none());
        let long = "k".repeat(MAX_IDEMPOTENCY_KEY_LEN + 1);
        assert!(idempotency_key(&headers(&[("idempotency-key", &long)])).is_err());
    }

    #[test]
    fn photo_errors_map_to_415_413_and_422() {
        let status = |e| SubmitError::Photo(e).problem().status();
        assert_eq!(
            status(ImageIoError::NotAnImage),
            StatusCode::UNSUPPORTED_MEDIA_TYPE
        );
        assert_eq!(
            status(ImageIoError::FileTooLarge { len: 9, max: 1 }),
            StatusCode::PAYLOAD_TOO_LARGE
        );
        assert_eq!(
            status(ImageIoError::Truncated),
            StatusCode::UNPROCESSABLE_ENTITY
        );
        assert_eq!(
            status(ImageIoError::TooLarge("huge".into())),
            StatusCode::UNPROCESSABLE_ENTITY
        );
    }
}
