//! `GET /healthz` (the process answers) and `GET /readyz` (and its database does).

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use serde_json::{Value, json};
use swatch_store::StoreError;

use crate::problem::Problem;
use crate::state::AppState;

/// Liveness: always 200 while the process serves.
pub async fn healthz() -> Json<Value> {
    Json(json!({"status": "ok"}))
}

/// Why the server is not ready.
#[derive(Debug, thiserror::Error)]
pub enum ReadyError {
    /// The database does not answer.
    #[error("the database does not answer: {0}")]
    Database(#[from] StoreError),
    /// The server is shutting down.
    #[error("the server is shutting down")]
    ShuttingDown,
}

impl ReadyError {
    /// The answer: always 503.
    pub fn problem(&self) -> Problem {
        tracing::warn!(error = %self, "not ready");
        Problem::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "not-ready",
            "Not ready",
            self.to_string(),
        )
        .retry_after(5)
    }
}

crate::problem_response!(ReadyError);

/// Readiness: 200 when the database answers a ping, else 503.
#[tracing::instrument(name = "readyz", skip_all)]
pub async fn readyz(State(state): State<AppState>) -> Result<Json<Value>, ReadyError> {
    if state.shutdown.is_cancelled() {
        return Err(ReadyError::ShuttingDown);
    }
    state.store.ping().await?;
    Ok(Json(json!({"status": "ready"})))
}
