//! `GET /v1/captures/{id}`: state, progress, result and error of a capture.

use axum::Json;
use axum::extract::{Path, State};
use swatch_store::StoreError;

use super::{CaptureView, find};
use crate::auth::Tenant;
use crate::problem::Problem;
use crate::state::AppState;

/// Why a capture could not be shown.
#[derive(Debug, thiserror::Error)]
pub enum ShowCaptureError {
    /// No such capture for this tenant.
    #[error("no capture {0}")]
    NotFound(String),
    /// The store failed.
    #[error(transparent)]
    Store(StoreError),
}

impl ShowCaptureError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        match self {
            Self::NotFound(_) => Problem::not_found(self.to_string()),
            Self::Store(e) => Problem::store(e),
        }
    }

    /// Maps a failed lookup of `id`.
    pub fn from_store(e: StoreError, id: &str) -> Self {
        match e {
            StoreError::NotFound => Self::NotFound(id.chars().take(64).collect()),
            other => Self::Store(other),
        }
    }
}

crate::problem_response!(ShowCaptureError);

/// Shows the tenant's capture.
#[tracing::instrument(name = "show_capture", skip_all, fields(tenant = %tenant.0, capture = %id))]
pub async fn show(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
) -> Result<Json<CaptureView>, ShowCaptureError> {
    let job = find(&state.store, tenant.0, &id)
        .await
        .map_err(|e| ShowCaptureError::from_store(e, &id))?;
    Ok(Json(CaptureView::of(&job, &state.signer)))
}
