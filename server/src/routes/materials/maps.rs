//! `GET /v1/materials/{id}/maps/{map}` and `GET /v1/materials/{id}/render`: maps and the flash
//! render at any size up to 8192, from the blob.
//!
//! A cached result (object storage plus the render index) is served with its strong ETag, or
//! 304. Otherwise sizes up to [`crate::config::Limits::inline_render_max`] are drawn here, on a
//! blocking thread under the CPU gate and one render per variant at a time, then cached;
//! larger sizes queue a (deduplicated) render job and answer 202 with `Retry-After` until the
//! worker has cached the result. The drawing runs in its own task, so a request that times out
//! still leaves the result cached for its retry.

use std::collections::HashMap;
use std::time::Instant;

use axum::Json;
use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use swatch_core::Material;
use swatch_core::maps::{DrawError, MapRequest, MapRequestError, Target, draw};
use swatch_core::patterns::{self, PatternEdit};
use swatch_store::{
    JobKind, MaterialId, MaterialRecord, NewJob, NewRender, ObjectError, PatternImageError,
    RenderJob, StoreError, TenantId, load_material_images, render_key,
};

use super::{LookupError, find};
use crate::auth::Tenant;
use crate::domain::pattern_edits::{self, EditsError};
use crate::http_cache::{
    IMMUTABLE, PRIVATE_IMMUTABLE, cached_bytes, not_modified, not_modified_response,
};
use crate::problem::Problem;
use crate::state::AppState;

/// Why a map could not be served.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    /// No such material (or map name).
    #[error(transparent)]
    Lookup(#[from] LookupError),
    /// Unknown map name.
    #[error("unknown map `{0}` (expected albedo, height, roughness or normal)")]
    UnknownMap(String),
    /// Bad size, format or convention.
    #[error(transparent)]
    Request(#[from] MapRequestError),
    /// The query string does not parse.
    #[error("malformed query: {0}")]
    Query(String),
    /// The material's user images are not available.
    #[error(transparent)]
    Images(#[from] PatternImageError),
    /// Drawing failed.
    #[error(transparent)]
    Draw(#[from] DrawError),
    /// Object storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
    /// The database failed (or the queue is full).
    #[error(transparent)]
    Store(#[from] StoreError),
    /// The drawing task failed.
    #[error("render task failed: {0}")]
    Task(String),
    /// A pattern edit that does not parse or apply, or too many.
    #[error(transparent)]
    Edit(#[from] EditsError),
    /// A preview that cannot be drawn as asked.
    #[error("{0}")]
    Preview(String),
}

impl MapError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        let detail = self.to_string();
        match self {
            Self::Lookup(e) => e.problem(),
            Self::UnknownMap(_) => Problem::not_found(detail),
            Self::Request(_) | Self::Edit(_) | Self::Preview(_) => {
                Problem::invalid_parameters(detail)
            }
            Self::Query(_) => Problem::malformed(detail),
            Self::Images(e) if e.is_permanent() => Problem::new(
                StatusCode::CONFLICT,
                "missing-pattern-image",
                "Pattern image missing or damaged",
                detail,
            ),
            Self::Store(e) => Problem::store(e),
            Self::Images(_) | Self::Draw(_) | Self::Storage(_) | Self::Task(_) => {
                Problem::internal(self)
            }
        }
    }
}

crate::problem_response!(MapError);

/// The answer while a large render is queued.
#[derive(Debug, Clone, Serialize)]
pub struct RenderQueued {
    /// Always `queued` (the job may already be running).
    pub state: &'static str,
    /// The render job.
    pub job: String,
    /// Seconds after which to ask again.
    pub retry_after: u64,
}

/// One map of the material.
#[tracing::instrument(name = "material_map", skip_all, fields(tenant = %tenant.0, material = %id, map = %map))]
pub async fn map(
    State(state): State<AppState>,
    tenant: Tenant,
    Path((id, map)): Path<(String, String)>,
    query: Result<Query<HashMap<String, String>>, QueryRejection>,
    headers: HeaderMap,
) -> Result<Response, MapError> {
    let (record, material) = find(&state.store, tenant.0, &id).await?;
    let target = Target::map(&map).ok_or_else(|| MapError::UnknownMap(map.clone()))?;
    let Query(query) = query.map_err(|e| MapError::Query(e.body_text()))?;
    let req = parse(target, &query)?;
    match edits(&query)? {
        Some(edits) => preview(&state, record, material, edits, req, &headers).await,
        None => serve(&state, tenant.0, record, material, req, &headers).await,
    }
}

/// The flash render of the material.
#[tracing::instrument(name = "material_render", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn render(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
    query: Result<Query<HashMap<String, String>>, QueryRejection>,
    headers: HeaderMap,
) -> Result<Response, MapError> {
    let (record, material) = find(&state.store, tenant.0, &id).await?;
    let Query(query) = query.map_err(|e| MapError::Query(e.body_text()))?;
    let req = parse(Target::Render, &query)?;
    match edits(&query)? {
        Some(edits) => preview(&state, record, material, edits, req, &headers).await,
        None => serve(&state, tenant.0, record, material, req, &headers).await,
    }
}

/// The `edits` of the query (`2=bricks:rows=8;1=fbm:seed=3`), if any.
fn edits(query: &HashMap<String, String>) -> Result<Option<Vec<PatternEdit>>, MapError> {
    let Some(text) = query.get("edits") else {
        return Ok(None);
    };
    Ok(Some(pattern_edits::parse_edits(text.split(';'))?))
}

/// An instant preview: the material with its inputs edited and its weights unchanged (no
/// fine-tune), drawn in the request. Not cached on the server (a slider makes a new URL at
/// every step), but deterministic, so browsers may keep it.
async fn preview(
    state: &AppState,
    record: MaterialRecord,
    material: Material,
    edits: Vec<PatternEdit>,
    req: MapRequest,
    headers: &HeaderMap,
) -> Result<Response, MapError> {
    if req.size > state.limits.inline_render_max {
        return Err(MapError::Preview(format!(
            "previews are drawn up to {} pixels",
            state.limits.inline_render_max
        )));
    }
    let edited = pattern_edits::apply(&material.patterns, edits)?;
    // The user images are the material's own: an edit cannot name a new one.
    if let Some(digest) = edited.new_images.first() {
        return Err(MapError::Preview(format!(
            "an edit cannot bring in an image the material does not use (image:sha256={})",
            patterns::hex(digest)
        )));
    }
    let patterns = edited.patterns;
    let images = load_material_images(&state.objects, &record.metadata, &material.patterns).await?;
    let edited = Material {
        patterns,
        ..material
    };
    let permit = state
        .cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| MapError::Task(e.to_string()))?;
    let started = Instant::now();
    let encoded = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        draw(&edited, &images, &req)
    })
    .await
    .map_err(|e| MapError::Task(e.to_string()))??;
    state
        .metrics
        .observe_render("preview", started.elapsed().as_secs_f64());
    Ok(cached_bytes(
        headers,
        encoded.bytes,
        encoded.content_type,
        &encoded.etag,
        PRIVATE_IMMUTABLE,
    ))
}

/// The request's `size`, `format` and `normal` (other query keys are ignored).
fn parse(target: Target, query: &HashMap<String, String>) -> Result<MapRequest, MapRequestError> {
    let get = |k: &str| query.get(k).map(String::as_str);
    MapRequest::parse(target, get("size"), get("format"), get("normal"))
}

/// The cached bytes of `variant`, if the index and the object both have them.
pub(super) async fn cached(
    state: &AppState,
    tenant: TenantId,
    material: MaterialId,
    variant: &str,
    headers: &HeaderMap,
) -> Result<Option<Response>, MapError> {
    let Some(entry) = state.store.get_render(tenant, material, variant).await? else {
        return Ok(None);
    };
    let r = entry.render;
    if not_modified(headers, &r.etag) {
        state.metrics.count_render("not_modified");
        return Ok(Some(not_modified_response(&r.etag, IMMUTABLE)));
    }
    match state.objects.get(&r.object_key).await {
        Ok(bytes) => {
            state.metrics.count_render("hit");
            Ok(Some(cached_bytes(
                headers,
                bytes,
                &r.content_type,
                &r.etag,
                IMMUTABLE,
            )))
        }
        Err(ObjectError::NotFound(_)) => {
            tracing::warn!(
                variant,
                "render index points at a missing object; redrawing"
            );
            Ok(None)
        }
        Err(e) => Err(e.into()),
    }
}

async fn serve(
    state: &AppState,
    tenant: TenantId,
    record: MaterialRecord,
    material: Material,
    req: MapRequest,
    headers: &HeaderMap,
) -> Result<Response, MapError> {
    let id = record.id;
    let variant = req.variant();
    if let Some(r) = cached(state, tenant, id, &variant, headers).await? {
        return Ok(r);
    }
    if req.size > state.limits.inline_render_max {
        return queue(state, tenant, id, &req, variant).await;
    }
    let guard = state.render_locks.lock(&format!("{id}/{variant}")).await;
    // Whoever held the lock before us has probably cached it.
    if let Some(r) = cached(state, tenant, id, &variant, headers).await? {
        return Ok(r);
    }
    let task = {
        let state = state.clone();
        tokio::spawn(async move {
            let _guard = guard;
            draw_and_cache(&state, tenant, &record, material, req).await
        })
    };
    let (bytes, etag) = task.await.map_err(|e| MapError::Task(e.to_string()))??;
    state.metrics.count_render("miss");
    Ok(cached_bytes(
        headers,
        bytes,
        req.content_type(),
        &etag,
        IMMUTABLE,
    ))
}

/// Draws `req`, stores the bytes and records them in the index (caching is best effort: the
/// bytes are answered even if storing them failed); returns the bytes and their ETag.
async fn draw_and_cache(
    state: &AppState,
    tenant: TenantId,
    record: &MaterialRecord,
    material: Material,
    req: MapRequest,
) -> Result<(Vec<u8>, String), MapError> {
    let id = record.id;
    let images = load_material_images(&state.objects, &record.metadata, &material.patterns).await?;
    let permit = state
        .cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| MapError::Task(e.to_string()))?;
    let started = Instant::now();
    let encoded = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        draw(&material, &images, &req)
    })
    .await
    .map_err(|e| MapError::Task(e.to_string()))??;
    let target = match req.target {
        Target::Render => "render",
        Target::Map(_) => "map",
    };
    state
        .metrics
        .observe_render(target, started.elapsed().as_secs_f64());
    store_cached(
        state,
        tenant,
        id,
        req.variant(),
        encoded.content_type,
        &encoded.bytes,
        &encoded.etag,
    )
    .await;
    Ok((encoded.bytes, encoded.etag))
}

/// Stores drawn bytes of `variant` and records them in the render index, best effort: a
/// failure is logged and the bytes are still answered.
pub(super) async fn store_cached(
    state: &AppState,
    tenant: TenantId,
    id: MaterialId,
    variant: String,
    content_type: &str,
    bytes: &[u8],
    etag: &str,
) {
    let key = render_key(id, &variant);
    let entry = NewRender {
        variant,
        object_key: key.clone(),
        etag: etag.to_owned(),
        content_type: content_type.to_owned(),
        bytes: bytes.len() as u64,
    };
    match state.objects.put(&key, bytes.to_vec()).await {
        Ok(()) => {
            if let Err(e) = state.store.put_render(tenant, id, &entry).await {
                tracing::warn!(error = %e, "render not indexed");
            }
        }
        Err(e) => tracing::warn!(error = %e, "render not stored"),
    }
}

/// Queues a render job for a large size (one per material and variant) and answers 202.
async fn queue(
    state: &AppState,
    tenant: TenantId,
    id: MaterialId,
    req: &MapRequest,
    variant: String,
) -> Result<Response, MapError> {
    let job = RenderJob {
        material: id,
        map: req.target.name().to_owned(),
        size: req.size,
        format: req.format_name().to_owned(),
        normal: req.normal_name().to_owned(),
        object_key: render_key(id, &variant),
        variant: variant.clone(),
    };
    let payload = serde_json::to_value(&job).map_err(|e| MapError::Task(e.to_string()))?;
    let mut new = NewJob::new(tenant, JobKind::Render, payload);
    new.dedupe_key = Some(format!("render:{id}:{variant}"));
    let job_id = state.store.enqueue(&new).await?;
    state.metrics.count_render("queued");
    let retry = state.limits.render_retry_after_secs;
    let mut response = (
        StatusCode::ACCEPTED,
        Json(RenderQueued {
            state: "queued",
            job: job_id.to_string(),
            retry_after: retry,
        }),
    )
        .into_response();
    response
        .headers_mut()
        .insert(header::RETRY_AFTER, HeaderValue::from(retry));
    Ok(response)
}
