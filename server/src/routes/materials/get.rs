//! `GET /v1/materials/{id}`: metadata, blob size, patterns, loss and links.

use axum::Json;
use axum::extract::{Path, State};

use super::{LookupError, MaterialView, find};
use crate::auth::Tenant;
use crate::state::AppState;

/// Shows the tenant's material.
#[tracing::instrument(name = "show_material", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn show(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
) -> Result<Json<MaterialView>, LookupError> {
    let (record, material) = find(&state.store, tenant.0, &id).await?;
    Ok(Json(MaterialView::of(&record, &material, &state.signer)))
}
