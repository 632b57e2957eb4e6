//! `GET /v1/materials/{id}/history`: the capture's loss history, kept out of the material's
//! own resource so that stays small for phones.

use axum::Json;
use axum::extract::{Path, State};
use serde::Serialize;

use super::{HISTORY_KEY, LookupError, find, material_url};
use crate::auth::Tenant;
use crate::state::AppState;

/// A material's loss history.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryView {
    /// The material's URL.
    pub material: String,
    /// The recorded points (at most the worker's cap, evenly spread, the last one included),
    /// oldest first; empty for imported materials.
    pub points: Vec<serde_json::Value>,
}

/// Shows the history of the tenant's material.
#[tracing::instrument(name = "material_history", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn show(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
) -> Result<Json<HistoryView>, LookupError> {
    let (record, _) = find(&state.store, tenant.0, &id).await?;
    let points = record
        .metadata
        .get(HISTORY_KEY)
        .and_then(|h| h.as_array())
        .cloned()
        .unwrap_or_default();
    Ok(Json(HistoryView {
        material: material_url(record.id),
        points,
    }))
}
