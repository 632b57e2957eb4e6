//! `POST /v1/materials`: import a material blob (`application/octet-stream`). The blob is
//! decoded and validated like any untrusted input; the user images it refers to must already be
//! in the tenant's storage (uploaded with a capture).

use axum::Json;
use axum::body::Bytes;
use axum::extract::State;
use axum::extract::rejection::BytesRejection;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use swatch_core::blob::{self, BlobError};
use swatch_core::patterns;
use swatch_store::{MaterialInput, ObjectError, PatternImageRef, StoreError, pattern_image_key};

use super::{MaterialView, blob::BLOB_CONTENT_TYPE, material_url};
use crate::auth::Tenant;
use crate::problem::Problem;
use crate::state::AppState;

/// Why an import was refused.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// Not `application/octet-stream`.
    #[error("expected Content-Type application/octet-stream, got {0}")]
    ContentType(String),
    /// Over the size bound.
    #[error("the blob exceeds {0} bytes")]
    TooLarge(usize),
    /// The body could not be read.
    #[error("cannot read the body: {0}")]
    Body(String),
    /// Not a valid blob.
    #[error("invalid material blob: {0}")]
    Blob(#[from] BlobError),
    /// It uses an image this tenant never uploaded.
    #[error("the blob uses pattern image {0}, which this tenant has not uploaded")]
    MissingImage(String),
    /// Object storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
    /// The database failed.
    #[error(transparent)]
    Store(#[from] StoreError),
}

impl ImportError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        let detail = self.to_string();
        match self {
            Self::ContentType(_) => Problem::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                detail,
            ),
            Self::TooLarge(_) => Problem::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "too-large",
                "Blob too large",
                detail,
            ),
            Self::Body(_) => Problem::malformed(detail),
            Self::Blob(BlobError::TooLarge) => Problem::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "too-large",
                "Blob too large",
                detail,
            ),
            Self::Blob(_) | Self::MissingImage(_) => Problem::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid-blob",
                "Invalid material blob",
                detail,
            ),
            Self::Storage(e) => Problem::internal(e),
            Self::Store(e) => Problem::store(e),
        }
    }
}

crate::problem_response!(ImportError);

fn check_content_type(headers: &HeaderMap) -> Result<(), ImportError> {
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    let essence = ct.split(';').next().unwrap_or("").trim();
    if essence.eq_ignore_ascii_case(BLOB_CONTENT_TYPE) {
        Ok(())
    } else {
        Err(ImportError::ContentType(if ct.is_empty() {
            "none".into()
        } else {
            ct.chars().take(64).collect()
        }))
    }
}

/// Imports a blob: 201 with the material and `Location`.
#[tracing::instrument(name = "import_material", skip_all, fields(tenant = %tenant.0))]
pub async fn import(
    State(state): State<AppState>,
    tenant: Tenant,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ImportError> {
    check_content_type(&headers)?;
    let max = state.limits.max_blob_bytes;
    let body = body.map_err(|e| match e.status() {
        StatusCode::PAYLOAD_TOO_LARGE => ImportError::TooLarge(max),
        _ => ImportError::Body(e.body_text()),
    })?;
    if body.len() > max {
        return Err(ImportError::TooLarge(max));
    }
    let material = blob::decode(&body)?;
    let mut refs = Vec::new();
    for digest in patterns::image_digests(&material.patterns) {
        let hex = patterns::hex(&digest);
        let key = pattern_image_key(tenant.0, &hex);
        if !state.objects.exists(&key).await? {
            return Err(ImportError::MissingImage(hex));
        }
        refs.push(PatternImageRef {
            sha256: hex,
            object_key: key,
        });
    }
    // `pattern_images` as capture workers write it, so renderers find the images.
    let input = MaterialInput {
        blob: body.to_vec(),
        metadata: serde_json::json!({"source": "import", "pattern_images": refs}),
        loss: None,
        parent: None,
    };
    let id = state.store.insert_material(tenant.0, &input).await?;
    let record = state.store.get_material(id, tenant.0).await?;
    tracing::info!(material = %id, "material imported");
    let mut response = (
        StatusCode::CREATED,
        Json(MaterialView::of(&record, &material, &state.signer)),
    )
        .into_response();
    if let Ok(v) = HeaderValue::from_str(&material_url(id)) {
        response.headers_mut().insert(header::LOCATION, v);
    }
    Ok(response)
}
