//! `GET /v1/materials/{id}/blob`: the material blob itself, with a strong ETag.

use axum::extract::{Path, State};
use axum::http::HeaderMap;
use axum::response::Response;

use super::{LookupError, find};
use crate::auth::Tenant;
use crate::http_cache::{PRIVATE_IMMUTABLE, cached_bytes, strong_etag};
use crate::state::AppState;

/// The media type of material blobs.
pub const BLOB_CONTENT_TYPE: &str = "application/octet-stream";

/// Sends the blob (304 when `If-None-Match` matches).
#[tracing::instrument(name = "download_blob", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn download(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Result<Response, LookupError> {
    let (record, _) = find(&state.store, tenant.0, &id).await?;
    let etag = strong_etag(&record.blob);
    Ok(cached_bytes(
        &headers,
        record.blob,
        BLOB_CONTENT_TYPE,
        &etag,
        PRIVATE_IMMUTABLE,
    ))
}
