//! `GET /metrics`: the Prometheus text exposition.

use axum::extract::State;
use axum::http::header;
use axum::response::IntoResponse;

use crate::metrics::METRICS_CONTENT_TYPE;
use crate::state::AppState;

/// The metrics, with the queue depth read now (left out if the database does not answer).
#[tracing::instrument(name = "metrics", skip_all)]
pub async fn metrics(State(state): State<AppState>) -> impl IntoResponse {
    let depth = match state.store.queue_depth().await {
        Ok(d) => Some(d),
        Err(e) => {
            tracing::warn!(error = %e, "queue depth unavailable for metrics");
            None
        }
    };
    (
        [(header::CONTENT_TYPE, METRICS_CONTENT_TYPE)],
        state.metrics.render(depth),
    )
}
