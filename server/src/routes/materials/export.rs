//! `GET /v1/materials/{id}/export?format=gltf|glb|mtlx|zip&size=&preset=`: the material as a
//! file for 3D tools (see [`swatch_core::package`]), drawn in the request under the CPU gate
//! and cached like maps (object storage plus the render index, strong ETag, immutable), and
//! answered as an attachment.

use std::collections::HashMap;
use std::time::Instant;

use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::Response;
use swatch_core::Material;
use swatch_core::maps::{MapSet, MapsError, maps_at, strong_etag};
use swatch_core::package::{self, ExportRequest, ExportRequestError, PackageError};
use swatch_store::{MaterialRecord, TenantId, load_material_images};

use super::find;
use super::maps::{MapError, cached, store_cached};
use crate::auth::Tenant;
use crate::http_cache::{IMMUTABLE, cached_bytes};
use crate::problem::Problem;
use crate::state::AppState;

/// Why an export could not be served.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// What maps and exports share: lookup, query, images, storage, the task.
    #[error(transparent)]
    Map(#[from] MapError),
    /// No `format`.
    #[error("the query must name a format: gltf, glb, mtlx or zip")]
    MissingFormat,
    /// Bad format, size or preset.
    #[error(transparent)]
    Request(#[from] ExportRequestError),
    /// The maps could not be synthesised.
    #[error(transparent)]
    Maps(#[from] MapsError),
    /// The package could not be written.
    #[error(transparent)]
    Package(#[from] PackageError),
}

impl ExportError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        match self {
            Self::Map(e) => e.problem(),
            Self::MissingFormat | Self::Request(_) => Problem::invalid_parameters(self.to_string()),
            Self::Maps(_) | Self::Package(_) => Problem::internal(self),
        }
    }
}

crate::problem_response!(ExportError);

/// The material exported as the query asks.
#[tracing::instrument(name = "material_export", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn export(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
    query: Result<Query<HashMap<String, String>>, QueryRejection>,
    headers: HeaderMap,
) -> Result<Response, ExportError> {
    let (record, material) = find(&state.store, tenant.0, &id)
        .await
        .map_err(MapError::from)?;
    let Query(query) = query.map_err(|e| MapError::Query(e.body_text()))?;
    let get = |k: &str| query.get(k).map(String::as_str);
    let format = get("format").ok_or(ExportError::MissingFormat)?;
    let req = ExportRequest::parse(format, get("size"), get("preset"))?;
    let name = record.id.to_string();
    let variant = req.variant();
    if let Some(r) = cached(&state, tenant.0, record.id, &variant, &headers).await? {
        return Ok(attachment(r, &req.file_name(&name)));
    }
    let guard = state
        .render_locks
        .lock(&format!("{}/{variant}", record.id))
        .await;
    if let Some(r) = cached(&state, tenant.0, record.id, &variant, &headers).await? {
        return Ok(attachment(r, &req.file_name(&name)));
    }
    // Its own task, so that a request that times out still leaves the export cached.
    let task = {
        let state = state.clone();
        tokio::spawn(async move {
            let _guard = guard;
            build_and_cache(&state, tenant.0, record, material, req).await
        })
    };
    let (bytes, etag) = task.await.map_err(|e| MapError::Task(e.to_string()))??;
    state.metrics.count_render("miss");
    let r = cached_bytes(&headers, bytes, req.content_type(), &etag, IMMUTABLE);
    Ok(attachment(r, &req.file_name(&name)))
}

/// Marks `r` as a download called `file_name` (already safe: ASCII letters, digits, `-_.`).
fn attachment(mut r: Response, file_name: &str) -> Response {
    if let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"{file_name}\"")) {
        r.headers_mut().insert(header::CONTENT_DISPOSITION, v);
    }
    r
}

/// Synthesises the maps at the request's size, builds the package, caches it; returns the
/// bytes and their ETag.
async fn build_and_cache(
    state: &AppState,
    tenant: TenantId,
    record: MaterialRecord,
    material: Material,
    req: ExportRequest,
) -> Result<(Vec<u8>, String), ExportError> {
    let images = load_material_images(&state.objects, &record.metadata, &material.patterns)
        .await
        .map_err(MapError::from)?;
    let permit = state
        .cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| MapError::Task(e.to_string()))?;
    let started = Instant::now();
    let name = record.id.to_string();
    let built = tokio::task::spawn_blocking(move || -> Result<package::Package, ExportError> {
        let _permit = permit;
        let maps = maps_at(&material, req.size as usize, &images)?;
        let set = MapSet::new(&material, &maps);
        Ok(package::build(&material, &set, &req, &name)?)
    })
    .await
    .map_err(|e| MapError::Task(e.to_string()))??;
    state
        .metrics
        .observe_render("export", started.elapsed().as_secs_f64());
    let etag = strong_etag(&built.bytes);
    store_cached(
        state,
        tenant,
        record.id,
        req.variant(),
        built.content_type,
        &built.bytes,
        &etag,
    )
    .await;
    Ok((built.bytes, etag))
}
