//! The render cache index: which object holds a material's map in a given variant (map, size,
//! format, normal convention), with its strong ETag. Entries go with their material.

use chrono::{DateTime, Utc};

use crate::db::{Col, Sql, from_ms, on_pool};
use crate::queue::{MAX_KEY_LEN, validate_key};
use crate::{MaterialId, Store, StoreError, TenantId};

/// Longest variant name (e.g. `normal-4096-png16-gl`).
pub const MAX_VARIANT_LEN: usize = 128;

/// A cached render to record.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NewRender {
    /// The variant name, chosen by the server (e.g. `albedo-2048-png`).
    pub variant: String,
    /// Where the bytes are in object storage.
    pub object_key: String,
    /// The strong ETag (without quotes), e.g. a hash of the bytes.
    pub etag: String,
    /// The MIME type served.
    pub content_type: String,
    /// The size of the object.
    pub bytes: u64,
}

/// A recorded render.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RenderEntry {
    /// The material rendered.
    pub material: MaterialId,
    /// What was recorded.
    pub render: NewRender,
    /// When.
    pub created_at: DateTime<Utc>,
}

/// Records only when the material belongs to the tenant; a re-render replaces the entry.
static PUT_RENDER: Sql = Sql::both(
    "INSERT INTO renders (material_id, variant, object_key, etag, content_type, bytes, \
     created_at) SELECT id, $3, $4, $5, $6, $7, NOW_MS FROM materials \
     WHERE id = $1 AND tenant_id = $2 \
     ON CONFLICT (material_id, variant) DO UPDATE SET object_key = excluded.object_key, \
     etag = excluded.etag, content_type = excluded.content_type, bytes = excluded.bytes, \
     created_at = excluded.created_at",
);
static GET_RENDER: Sql = Sql::both(
    "SELECT r.material_id, r.variant, r.object_key, r.etag, r.content_type, r.bytes, \
     r.created_at FROM renders r JOIN materials m ON m.id = r.material_id \
     WHERE r.material_id = $1 AND m.tenant_id = $2 AND r.variant = $3",
);
static LIST_RENDERS: Sql = Sql::both(
    "SELECT r.material_id, r.variant, r.object_key, r.etag, r.content_type, r.bytes, \
     r.created_at FROM renders r JOIN materials m ON m.id = r.material_id \
     WHERE r.material_id = $1 AND m.tenant_id = $2 ORDER BY r.variant",
);

fn decode(r: &impl Col) -> Result<RenderEntry, StoreError> {
    let bytes = r.int("bytes")?;
    Ok(RenderEntry {
        material: MaterialId::from_db(&r.text("material_id")?)?,
        render: NewRender {
            variant: r.text("variant")?,
            object_key: r.text("object_key")?,
            etag: r.text("etag")?,
            content_type: r.text("content_type")?,
            bytes: u64::try_from(bytes)
                .map_err(|_| StoreError::Corrupt(format!("render size {bytes}")))?,
        },
        created_at: from_ms(r.int("created_at")?)?,
    })
}

impl Store {
    /// Records (or replaces) a cached render of `tenant`'s `material`;
    /// [`StoreError::NotFound`] when the material is not the tenant's.
    pub async fn put_render(
        &self,
        tenant: TenantId,
        material: MaterialId,
        render: &NewRender,
    ) -> Result<(), StoreError> {
        validate_key(&render.variant, "render variant", MAX_VARIANT_LEN)?;
        validate_key(&render.object_key, "render object key", MAX_KEY_LEN)?;
        validate_key(&render.etag, "render ETag", MAX_VARIANT_LEN)?;
        validate_key(&render.content_type, "render content type", MAX_VARIANT_LEN)?;
        let bytes = i64::try_from(render.bytes)
            .map_err(|_| StoreError::Invalid("render size out of range".into()))?;
        on_pool!(self, p, b => {
            let done = sqlx::query(PUT_RENDER.get(b))
                .bind(material.to_string())
                .bind(tenant.to_string())
                .bind(render.variant.as_str())
                .bind(render.object_key.as_str())
                .bind(render.etag.as_str())
                .bind(render.content_type.as_str())
                .bind(bytes)
                .execute(p)
                .await?;
            if done.rows_affected() == 0 {
                return Err(StoreError::NotFound);
            }
        });
        Ok(())
    }

    /// The cached render `variant` of `tenant`'s `material`, if recorded.
    pub async fn get_render(
        &self,
        tenant: TenantId,
        material: MaterialId,
        variant: &str,
    ) -> Result<Option<RenderEntry>, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(GET_RENDER.get(b))
                .bind(material.to_string())
                .bind(tenant.to_string())
                .bind(variant)
                .fetch_optional(p)
                .await?;
            row.map(|r| decode(&r)).transpose()
        })
    }

    /// Every cached render of `tenant`'s `material` (to delete their objects with it).
    pub async fn list_renders(
        &self,
        tenant: TenantId,
        material: MaterialId,
    ) -> Result<Vec<RenderEntry>, StoreError> {
        on_pool!(self, p, b => {
            let rows = sqlx::query(LIST_RENDERS.get(b))
                .bind(material.to_string())
                .bind(tenant.to_string())
                .fetch_all(p)
                .await?;
            rows.iter().map(decode).collect()
        })
    }
}
