//! Materials: the small blob (prior weights and pattern seeds) plus JSON metadata and the loss.
//! Maps are rendered from the blob on request, so the blob is all that is kept.

use chrono::{DateTime, Utc};

use crate::db::{BEGIN_WRITE, Col, Sql, from_ms, on_pool};
use crate::{JobId, MaterialId, Store, StoreError, TenantId};

/// Largest material blob accepted (the schema enforces it too).
pub const MAX_MATERIAL_BLOB_BYTES: usize = 64 * 1024;
/// Largest serialised metadata accepted.
pub const MAX_METADATA_BYTES: usize = 64 * 1024;

/// A material to store: from a finished capture or an import.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialInput {
    /// The blob (at most [`MAX_MATERIAL_BLOB_BYTES`]); validated by the caller's decoder.
    pub blob: Vec<u8>,
    /// Free-form JSON metadata (class, patterns, resolution...), at most [`MAX_METADATA_BYTES`].
    pub metadata: serde_json::Value,
    /// The final loss of the capture, if any; must be finite.
    pub loss: Option<f64>,
    /// The material an edit started from (`None` for captures and imports); it must be the
    /// same tenant's.
    pub parent: Option<MaterialId>,
}

impl MaterialInput {
    /// Checks the bounds and returns the metadata as stored text.
    pub(crate) fn validate(&self) -> Result<String, StoreError> {
        if self.blob.len() > MAX_MATERIAL_BLOB_BYTES {
            return Err(StoreError::BlobTooLarge {
                len: self.blob.len(),
                max: MAX_MATERIAL_BLOB_BYTES,
            });
        }
        if self.blob.is_empty() {
            return Err(StoreError::Invalid("material blob is empty".into()));
        }
        if self.loss.is_some_and(|l| !l.is_finite()) {
            return Err(StoreError::Invalid("material loss must be finite".into()));
        }
        let metadata = self.metadata.to_string();
        if metadata.len() > MAX_METADATA_BYTES {
            return Err(StoreError::Invalid(format!(
                "material metadata exceeds {MAX_METADATA_BYTES} bytes"
            )));
        }
        Ok(metadata)
    }
}

/// A stored material.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialRecord {
    /// Its id.
    pub id: MaterialId,
    /// Its owner.
    pub tenant: TenantId,
    /// The blob.
    pub blob: Vec<u8>,
    /// The metadata.
    pub metadata: serde_json::Value,
    /// The final loss, if recorded.
    pub loss: Option<f64>,
    /// The capture job that produced it (`None` for imports).
    pub source_job: Option<JobId>,
    /// The material it was edited from (`None` for captures and imports, and once that
    /// material is deleted).
    pub parent: Option<MaterialId>,
    /// The running (or finished) capture it is a preview of; `None` for every result.
    pub preview_of: Option<JobId>,
    /// When it was stored.
    pub created_at: DateTime<Utc>,
}

/// Most materials one listing returns ([`Store::list_children`]).
pub const MAX_LIST_LIMIT: u32 = 1000;

/// Insert shared by imports and by job completion (which runs it inside its transaction).
/// The parent `$7` is kept only when it is the same tenant's material (a scalar subquery,
/// `NULL` otherwise); callers check beforehand with [`PARENT_TENANT`] which case applies.
pub(crate) static INSERT_MATERIAL: Sql = Sql::both(
    "INSERT INTO materials (id, tenant_id, blob, metadata, loss, source_job, parent_id, \
     created_at) VALUES ($1, $2, $3, $4, $5, $6, \
     (SELECT m.id FROM materials m WHERE m.id = $7 AND m.tenant_id = $2), NOW_MS)",
);
/// The tenant of material `$1`, if it exists.
pub(crate) static PARENT_TENANT: Sql = Sql::both("SELECT tenant_id FROM materials WHERE id = $1");
static GET_MATERIAL: Sql = Sql::both(
    "SELECT id, tenant_id, blob, metadata, loss, source_job, parent_id, preview_of, created_at \
     FROM materials WHERE id = $1 AND tenant_id = $2",
);
static EXISTS_MATERIAL: Sql =
    Sql::both("SELECT id FROM materials WHERE id = $1 AND tenant_id = $2");
static LIST_CHILDREN: Sql = Sql::both(
    "SELECT id, tenant_id, blob, metadata, loss, source_job, parent_id, preview_of, created_at \
     FROM materials WHERE parent_id = $1 AND tenant_id = $2 \
     ORDER BY created_at, id LIMIT $3",
);
static LIST_PREVIEWS: Sql = Sql::both(
    "SELECT id, tenant_id, blob, metadata, loss, source_job, parent_id, preview_of, created_at \
     FROM materials WHERE preview_of = $1 AND tenant_id = $2 ORDER BY created_at, id",
);
static DELETE_MATERIAL: Sql = Sql::both("DELETE FROM materials WHERE id = $1 AND tenant_id = $2");

fn decode(r: &impl Col) -> Result<MaterialRecord, StoreError> {
    let metadata = r.text("metadata")?;
    Ok(MaterialRecord {
        id: MaterialId::from_db(&r.text("id")?)?,
        tenant: TenantId::from_db(&r.text("tenant_id")?)?,
        blob: r.bytes("blob")?,
        metadata: serde_json::from_str(&metadata)
            .map_err(|e| StoreError::Corrupt(format!("material metadata: {e}")))?,
        loss: r.real_opt("loss")?,
        source_job: r
            .text_opt("source_job")?
            .map(|s| JobId::from_db(&s))
            .transpose()?,
        parent: r
            .text_opt("parent_id")?
            .map(|s| MaterialId::from_db(&s))
            .transpose()?,
        preview_of: r
            .text_opt("preview_of")?
            .map(|s| JobId::from_db(&s))
            .transpose()?,
        created_at: from_ms(r.int("created_at")?)?,
    })
}

/// Where a new material's parent stands, read by [`PARENT_TENANT`].
pub(crate) enum ParentCheck {
    /// No parent given, or the parent is `tenant`'s: insert as asked.
    Fine,
    /// The parent does not exist (any more).
    Missing,
    /// The parent is another tenant's.
    Foreign,
}

impl ParentCheck {
    /// Reads the answer of [`PARENT_TENANT`] for a material of `tenant`.
    pub(crate) fn of(row: Option<&impl Col>, tenant: TenantId) -> Result<Self, StoreError> {
        Ok(match row {
            None => ParentCheck::Missing,
            Some(r) if r.text("tenant_id")? == tenant.to_string() => ParentCheck::Fine,
            Some(_) => ParentCheck::Foreign,
        })
    }
}

impl Store {
    /// Stores an imported material for `tenant` (or, in tests and tools, an edit's result
    /// with its `parent`); [`StoreError::NotFound`] when the parent is not one of `tenant`'s
    /// materials.
    pub async fn insert_material(
        &self,
        tenant: TenantId,
        material: &MaterialInput,
    ) -> Result<MaterialId, StoreError> {
        let metadata = material.validate()?;
        let id = MaterialId::new();
        let parent = material.parent.map(|m| m.to_string());
        on_pool!(self, p, b => {
            let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
            if let Some(parent) = &parent {
                let row = sqlx::query(PARENT_TENANT.get(b))
                    .bind(parent)
                    .fetch_optional(&mut *tx)
                    .await?;
                if !matches!(ParentCheck::of(row.as_ref(), tenant)?, ParentCheck::Fine) {
                    return Err(StoreError::NotFound);
                }
            }
            sqlx::query(INSERT_MATERIAL.get(b))
                .bind(id.to_string())
                .bind(tenant.to_string())
                .bind(material.blob.as_slice())
                .bind(metadata)
                .bind(material.loss)
                .bind(None::<String>)
                .bind(parent)
                .execute(&mut *tx)
                .await?;
            tx.commit().await?;
        });
        Ok(id)
    }

    /// The materials edited from `parent` (its children), oldest first, at most `limit`
    /// (1 ..= [`MAX_LIST_LIMIT`]); [`StoreError::NotFound`] when `parent` is not `tenant`'s.
    pub async fn list_children(
        &self,
        parent: MaterialId,
        tenant: TenantId,
        limit: u32,
    ) -> Result<Vec<MaterialRecord>, StoreError> {
        if !(1..=MAX_LIST_LIMIT).contains(&limit) {
            return Err(StoreError::Invalid(format!(
                "limit must be 1 ..= {MAX_LIST_LIMIT} (got {limit})"
            )));
        }
        on_pool!(self, p, b => {
            sqlx::query(EXISTS_MATERIAL.get(b))
                .bind(parent.to_string())
                .bind(tenant.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            let rows = sqlx::query(LIST_CHILDREN.get(b))
                .bind(parent.to_string())
                .bind(tenant.to_string())
                .bind(i64::from(limit))
                .fetch_all(p)
                .await?;
            rows.iter().map(decode).collect()
        })
    }

    /// The preview materials of `tenant`'s job `job`, oldest first (at most
    /// [`crate::MAX_PREVIEWS_PER_JOB`]; none for another tenant's job).
    pub async fn list_previews(
        &self,
        job: JobId,
        tenant: TenantId,
    ) -> Result<Vec<MaterialRecord>, StoreError> {
        on_pool!(self, p, b => {
            let rows = sqlx::query(LIST_PREVIEWS.get(b))
                .bind(job.to_string())
                .bind(tenant.to_string())
                .fetch_all(p)
                .await?;
            rows.iter().map(decode).collect()
        })
    }

    /// The material `id` of `tenant`; [`StoreError::NotFound`] for another tenant's.
    pub async fn get_material(
        &self,
        id: MaterialId,
        tenant: TenantId,
    ) -> Result<MaterialRecord, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(GET_MATERIAL.get(b))
                .bind(id.to_string())
                .bind(tenant.to_string())
                .fetch_optional(p)
                .await?
                .ok_or(StoreError::NotFound)?;
            decode(&row)
        })
    }

    /// Deletes the material (and its render index rows); [`StoreError::NotFound`] if absent.
    pub async fn delete_material(
        &self,
        id: MaterialId,
        tenant: TenantId,
    ) -> Result<(), StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(DELETE_MATERIAL.get(b))
                .bind(id.to_string())
                .bind(tenant.to_string())
                .execute(p)
                .await?;
            if done.rows_affected() == 0 {
                return Err(StoreError::NotFound);
            }
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(len: usize) -> MaterialInput {
        MaterialInput {
            blob: vec![7; len],
            metadata: serde_json::json!({"class": "wood"}),
            loss: Some(0.25),
            parent: None,
        }
    }

    #[test]
    fn blobs_up_to_the_limit_are_accepted() {
        assert!(input(MAX_MATERIAL_BLOB_BYTES).validate().is_ok());
    }

    #[test]
    fn oversized_or_empty_blobs_are_refused() {
        assert!(matches!(
            input(MAX_MATERIAL_BLOB_BYTES + 1).validate(),
            Err(StoreError::BlobTooLarge { .. })
        ));
        assert!(matches!(input(0).validate(), Err(StoreError::Invalid(_))));
    }

    #[test]
    fn non_finite_losses_are_refused() {
        let mut m = input(10);
        m.loss = Some(f64::NAN);
        assert!(m.validate().is_err());
    }

    #[test]
    fn huge_metadata_is_refused() {
        let mut m = input(10);
        m.metadata = serde_json::json!({"x": "y".repeat(MAX_METADATA_BYTES)});
        assert!(m.validate().is_err());
    }
}
