//! `GET /v1/materials/{id}/children`: the materials edited from this one, oldest first.

use std::collections::HashMap;

use axum::Json;
use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use serde::Serialize;
use swatch_core::blob as blob_format;
use swatch_store::{MAX_LIST_LIMIT, StoreError};

use super::{LookupError, MaterialView, find, material_url};
use crate::auth::Tenant;
use crate::problem::Problem;
use crate::state::AppState;

/// Children listed when the request names no `limit`.
pub const DEFAULT_CHILDREN_LIMIT: u32 = 100;

/// A material's children.
#[derive(Debug, Clone, Serialize)]
pub struct ChildrenView {
    /// The parent's URL.
    pub material: String,
    /// Its children (materials whose `parent` it is), oldest first, at most `limit`.
    pub children: Vec<MaterialView>,
}

/// Why the children could not be listed.
#[derive(Debug, thiserror::Error)]
pub enum ChildrenError {
    /// No such material, or an unreadable child.
    #[error(transparent)]
    Lookup(#[from] LookupError),
    /// A bad `limit`.
    #[error("limit must be an integer from 1 to {MAX_LIST_LIMIT}")]
    Limit,
    /// The query string does not parse.
    #[error("malformed query: {0}")]
    Query(String),
}

impl ChildrenError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        match self {
            Self::Lookup(e) => e.problem(),
            Self::Limit => Problem::invalid_parameters(self.to_string()),
            Self::Query(_) => Problem::malformed(self.to_string()),
        }
    }
}

crate::problem_response!(ChildrenError);

/// The `limit` of the query: [`DEFAULT_CHILDREN_LIMIT`] when absent, at most
/// [`MAX_LIST_LIMIT`].
fn limit(query: &HashMap<String, String>) -> Result<u32, ChildrenError> {
    match query.get("limit") {
        None => Ok(DEFAULT_CHILDREN_LIMIT),
        Some(v) => v
            .parse::<u32>()
            .ok()
            .filter(|n| (1..=MAX_LIST_LIMIT).contains(n))
            .ok_or(ChildrenError::Limit),
    }
}

/// Lists the children of the tenant's material.
#[tracing::instrument(name = "material_children", skip_all, fields(tenant = %tenant.0, material = %id))]
pub async fn list(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
    query: Result<Query<HashMap<String, String>>, QueryRejection>,
) -> Result<Json<ChildrenView>, ChildrenError> {
    let Query(query) = query.map_err(|e| ChildrenError::Query(e.body_text()))?;
    let limit = limit(&query)?;
    let (record, _) = find(&state.store, tenant.0, &id).await?;
    let records = match state.store.list_children(record.id, tenant.0, limit).await {
        Ok(r) => r,
        Err(StoreError::NotFound) => return Err(LookupError::NotFound(id).into()),
        Err(e) => return Err(LookupError::Store(e).into()),
    };
    let mut children = Vec::with_capacity(records.len());
    for child in &records {
        let material = blob_format::decode(&child.blob).map_err(|e| LookupError::Corrupt {
            id: child.id.to_string(),
            reason: e.to_string(),
        })?;
        children.push(MaterialView::of(child, &material, &state.signer));
    }
    Ok(Json(ChildrenView {
        material: material_url(record.id),
        children,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_default_and_are_bounded() {
        let q = |v: &str| HashMap::from([("limit".to_owned(), v.to_owned())]);
        assert_eq!(limit(&HashMap::new()).unwrap(), DEFAULT_CHILDREN_LIMIT);
        assert_eq!(limit(&q("1")).unwrap(), 1);
        assert_eq!(limit(&q("1000")).unwrap(), 1000);
        for bad in ["0", "1001", "-1", "x", ""] {
            assert!(limit(&q(bad)).is_err(), "{bad}");
        }
    }
}
