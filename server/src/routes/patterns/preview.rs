//! `GET /v1/patterns/{kind}/preview?seed=&size=`: a grayscale PNG of a kind at its default
//! parameters.

use std::collections::HashMap;

use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use axum::http::HeaderMap;
use axum::response::Response;
use swatch_core::patterns::{self, PatternKind, PatternSpec};

use crate::auth::Tenant;
use crate::http_cache::{IMMUTABLE, cached_bytes, strong_etag};
use crate::problem::Problem;
use crate::state::AppState;

/// Largest preview side (previews are drawn in the request).
pub const MAX_PREVIEW_SIZE: usize = 1024;
/// Default preview side.
pub const DEFAULT_PREVIEW_SIZE: usize = 256;

/// Why a preview could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PreviewError {
    /// Unknown kind.
    #[error("no pattern kind `{0}`")]
    UnknownKind(String),
    /// Bad `size` or `seed`.
    #[error("{0}")]
    Parameters(String),
    /// The query string does not parse.
    #[error("malformed query: {0}")]
    Query(String),
    /// Drawing failed.
    #[error("preview failed: {0}")]
    Draw(String),
}

impl PreviewError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        let detail = self.to_string();
        match self {
            Self::UnknownKind(_) => Problem::not_found(detail),
            Self::Parameters(_) => Problem::invalid_parameters(detail),
            Self::Query(_) => Problem::malformed(detail),
            Self::Draw(_) => Problem::internal(self),
        }
    }
}

crate::problem_response!(PreviewError);

/// Draws the preview (deterministic, so cached as immutable with a strong ETag).
#[tracing::instrument(name = "pattern_preview", skip_all, fields(tenant = %tenant.0, kind = %kind))]
pub async fn preview(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(kind): Path<String>,
    query: Result<Query<HashMap<String, String>>, QueryRejection>,
    headers: HeaderMap,
) -> Result<Response, PreviewError> {
    let k = PatternKind::from_name(&kind)
        .ok_or_else(|| PreviewError::UnknownKind(kind.chars().take(64).collect()))?;
    let Query(query) = query.map_err(|e| PreviewError::Query(e.body_text()))?;
    let size = match query.get("size") {
        None => DEFAULT_PREVIEW_SIZE,
        Some(s) => s
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=MAX_PREVIEW_SIZE).contains(n))
            .ok_or_else(|| {
                PreviewError::Parameters(format!("size must be in 1..={MAX_PREVIEW_SIZE}"))
            })?,
    };
    let seed = match query.get("seed") {
        None => 0,
        Some(s) => s.trim().parse::<u64>().map_err(|_| {
            PreviewError::Parameters(format!(
                "seed must be a whole number in 0..={}, got `{}`",
                u64::MAX,
                s.chars().take(32).collect::<String>()
            ))
        })?,
    };
    let spec = PatternSpec::with_defaults(k, seed);
    let permit = state
        .cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| PreviewError::Draw(e.to_string()))?;
    let png = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        patterns::preview_png(&spec, size)
    })
    .await
    .map_err(|e| PreviewError::Draw(e.to_string()))?
    .map_err(|e| PreviewError::Draw(e.to_string()))?;
    let etag = strong_etag(&png);
    Ok(cached_bytes(&headers, png, "image/png", &etag, IMMUTABLE))
}
