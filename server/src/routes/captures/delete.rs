//! `DELETE /v1/captures/{id}`: cancel a queued or running capture.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use swatch_store::{CancelOutcome, JobState, StoreError};

use super::{CaptureView, find, get::ShowCaptureError};
use crate::auth::Tenant;
use crate::problem::Problem;
use crate::state::AppState;

/// Why a capture could not be cancelled.
#[derive(Debug, thiserror::Error)]
pub enum CancelCaptureError {
    /// No such capture, or the store failed.
    #[error(transparent)]
    Lookup(#[from] ShowCaptureError),
    /// It already ended otherwise.
    #[error("capture {id} already {state}; only queued or running captures can be cancelled")]
    Finished {
        /// The capture.
        id: String,
        /// How it ended.
        state: &'static str,
    },
}

impl CancelCaptureError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        match self {
            Self::Lookup(e) => e.problem(),
            Self::Finished { .. } => Problem::new(
                StatusCode::CONFLICT,
                "already-finished",
                "Capture already finished",
                self.to_string(),
            ),
        }
    }
}

crate::problem_response!(CancelCaptureError);

/// Cancels the capture; cancelling a cancelled capture is fine (200), a finished one is 409.
/// A running worker stops at its next heartbeat.
#[tracing::instrument(name = "cancel_capture", skip_all, fields(tenant = %tenant.0, capture = %id))]
pub async fn cancel(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
) -> Result<Json<CaptureView>, CancelCaptureError> {
    let lookup = |e: StoreError| ShowCaptureError::from_store(e, &id);
    let job = find(&state.store, tenant.0, &id).await.map_err(lookup)?;
    match state.store.cancel(job.id, tenant.0).await.map_err(lookup)? {
        CancelOutcome::Cancelled | CancelOutcome::AlreadyFinished(JobState::Cancelled) => {}
        CancelOutcome::AlreadyFinished(other) => {
            return Err(CancelCaptureError::Finished {
                id: job.id.to_string(),
                state: other.as_str(),
            });
        }
    }
    let job = state.store.get(job.id, tenant.0).await.map_err(lookup)?;
    tracing::info!("capture cancelled");
    Ok(Json(CaptureView::of(&job, &state.signer)))
}
