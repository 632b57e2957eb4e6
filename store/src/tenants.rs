//! Tenants and their API keys. A key is `swk_` followed by 32 letters and digits; only its
//! SHA-256 is stored, so a leaked database does not leak usable keys.

use chrono::{DateTime, Utc};
use rand::Rng;
use sha2::{Digest, Sha256};

use crate::db::{Col, Sql, from_ms, on_pool};
use crate::{KeyId, Store, StoreError, TenantId};

/// The fixed start of every API key.
pub const KEY_PREFIX: &str = "swk_";
/// Letters and digits after the prefix (62^32, about 190 bits of entropy).
pub const KEY_RANDOM_LEN: usize = 32;
/// Longest tenant name.
pub const MAX_TENANT_NAME_LEN: usize = 64;
/// Characters of a key kept in clear to tell keys apart (`swk_` and four more).
const SHOWN_PREFIX_LEN: usize = 8;

/// A freshly made key; `key` is shown once and cannot be recovered later.
#[derive(Debug, Clone)]
pub struct NewKey {
    /// The plain key, `swk_...`.
    pub key: String,
    /// Its row id (for revocation).
    pub id: KeyId,
    /// The tenant it authenticates as.
    pub tenant: TenantId,
}

/// A key as listed: never the secret, only its first characters.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyInfo {
    /// Its row id.
    pub id: KeyId,
    /// Its tenant.
    pub tenant: TenantId,
    /// The tenant's name.
    pub tenant_name: String,
    /// `swk_` and the next four characters.
    pub prefix: String,
    /// When it was made.
    pub created_at: DateTime<Utc>,
    /// When it was revoked, if it was.
    pub revoked_at: Option<DateTime<Utc>>,
}

/// True when `key` has the shape of an API key (checked before hashing, to refuse junk cheaply).
pub fn is_well_formed_key(key: &str) -> bool {
    key.strip_prefix(KEY_PREFIX).is_some_and(|rest| {
        rest.len() == KEY_RANDOM_LEN && rest.bytes().all(|b| b.is_ascii_alphanumeric())
    })
}

/// The stored form of a key: lower-case hex SHA-256.
pub fn hash_key(key: &str) -> String {
    hex(&Sha256::digest(key.as_bytes()))
}

/// Lower-case hex of `bytes`.
pub(crate) fn hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    bytes
        .iter()
        .fold(String::with_capacity(bytes.len() * 2), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

/// A new random key from the thread-local CSPRNG (ChaCha, seeded by the OS).
fn generate_key() -> String {
    let random: String = rand::rng()
        .sample_iter(rand::distr::Alphanumeric)
        .take(KEY_RANDOM_LEN)
        .map(char::from)
        .collect();
    format!("{KEY_PREFIX}{random}")
}

/// Tenant names are short identifiers: letters, digits, `.`, `_`, `-`.
fn validate_tenant_name(name: &str) -> Result<(), StoreError> {
    let ok = !name.is_empty()
        && name.len() <= MAX_TENANT_NAME_LEN
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-'));
    if ok {
        Ok(())
    } else {
        Err(StoreError::Invalid(format!(
            "tenant name must be 1..={MAX_TENANT_NAME_LEN} letters, digits, '.', '_' or '-'"
        )))
    }
}

static INSERT_TENANT: Sql = Sql::both(
    "INSERT INTO tenants (id, name, created_at) VALUES ($1, $2, NOW_MS) \
     ON CONFLICT (name) DO NOTHING",
);
static TENANT_BY_NAME: Sql = Sql::both("SELECT id FROM tenants WHERE name = $1");
static INSERT_KEY: Sql = Sql::both(
    "INSERT INTO api_keys (id, tenant_id, key_hash, prefix, created_at) \
     VALUES ($1, $2, $3, $4, NOW_MS)",
);
static AUTHENTICATE: Sql =
    Sql::both("SELECT tenant_id FROM api_keys WHERE key_hash = $1 AND revoked_at IS NULL");
static ANY_KEY: Sql = Sql::both(
    "SELECT CAST(CASE WHEN EXISTS (SELECT 1 FROM api_keys WHERE revoked_at IS NULL) \
     THEN 1 ELSE 0 END AS BIGINT) AS any_key",
);
static REVOKE_KEY: Sql =
    Sql::both("UPDATE api_keys SET revoked_at = NOW_MS WHERE id = $1 AND revoked_at IS NULL");
static LIST_KEYS: Sql = Sql::both(
    "SELECT k.id, k.tenant_id, t.name, k.prefix, k.created_at, k.revoked_at \
     FROM api_keys k JOIN tenants t ON t.id = k.tenant_id ORDER BY k.created_at, k.id",
);

impl Store {
    /// The tenant called `name`, created if missing (concurrent calls agree on one id).
    pub async fn ensure_tenant(&self, name: &str) -> Result<TenantId, StoreError> {
        validate_tenant_name(name)?;
        on_pool!(self, p, b => {
            sqlx::query(INSERT_TENANT.get(b))
                .bind(TenantId::new().to_string())
                .bind(name)
                .execute(p)
                .await?;
            let row = sqlx::query(TENANT_BY_NAME.get(b)).bind(name).fetch_one(p).await?;
            TenantId::from_db(&row.text("id")?)
        })
    }

    /// The tenant called `name`, if it exists.
    pub async fn tenant_by_name(&self, name: &str) -> Result<Option<TenantId>, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(TENANT_BY_NAME.get(b)).bind(name).fetch_optional(p).await?;
            row.map(|r| TenantId::from_db(&r.text("id")?)).transpose()
        })
    }

    /// Makes a key for the tenant `tenant_name` (created if missing); the plain key is returned
    /// once and only its hash is stored.
    pub async fn create_key(&self, tenant_name: &str) -> Result<NewKey, StoreError> {
        let tenant = self.ensure_tenant(tenant_name).await?;
        let key = generate_key();
        let id = KeyId::new();
        on_pool!(self, p, b => {
            sqlx::query(INSERT_KEY.get(b))
                .bind(id.to_string())
                .bind(tenant.to_string())
                .bind(hash_key(&key))
                .bind(&key[..SHOWN_PREFIX_LEN])
                .execute(p)
                .await?;
        });
        Ok(NewKey { key, id, tenant })
    }

    /// The tenant a plain key authenticates as; `None` for unknown, revoked or malformed keys.
    pub async fn authenticate(&self, key: &str) -> Result<Option<TenantId>, StoreError> {
        if !is_well_formed_key(key) {
            return Ok(None);
        }
        // Looked up by hash: the comparison happens on a digest, so timing reveals nothing
        // about the stored keys.
        on_pool!(self, p, b => {
            let row = sqlx::query(AUTHENTICATE.get(b))
                .bind(hash_key(key))
                .fetch_optional(p)
                .await?;
            row.map(|r| TenantId::from_db(&r.text("tenant_id")?)).transpose()
        })
    }

    /// True when at least one unrevoked key exists (else the server makes a development key).
    pub async fn has_any_key(&self) -> Result<bool, StoreError> {
        on_pool!(self, p, b => {
            let row = sqlx::query(ANY_KEY.get(b)).fetch_one(p).await?;
            Ok(row.int("any_key")? != 0)
        })
    }

    /// Revokes a key; false when it was unknown or already revoked.
    pub async fn revoke_key(&self, id: KeyId) -> Result<bool, StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(REVOKE_KEY.get(b)).bind(id.to_string()).execute(p).await?;
            Ok(done.rows_affected() == 1)
        })
    }

    /// Every key (revoked ones too), oldest first, without secrets.
    pub async fn list_keys(&self) -> Result<Vec<KeyInfo>, StoreError> {
        on_pool!(self, p, b => {
            let rows = sqlx::query(LIST_KEYS.get(b)).fetch_all(p).await?;
            rows.iter()
                .map(|r| {
                    Ok(KeyInfo {
                        id: KeyId::from_db(&r.text("id")?)?,
                        tenant: TenantId::from_db(&r.text("tenant_id")?)?,
                        tenant_name: r.text("name")?,
                        prefix: r.text("prefix")?,
                        created_at: from_ms(r.int("created_at")?)?,
                        revoked_at: r.int_opt("revoked_at")?.map(from_ms).transpose()?,
                    })
                })
                .collect()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_keys_are_well_formed_and_distinct() {
        let a = generate_key();
        let b = generate_key();
        assert!(is_well_formed_key(&a), "{a}");
        assert_ne!(a, b);
    }

    #[test]
    fn malformed_keys_are_recognised() {
        assert!(!is_well_formed_key(""));
        assert!(!is_well_formed_key("swk_short"));
        assert!(!is_well_formed_key(&format!(
            "swk_{}",
            "a".repeat(31) + "!"
        )));
        assert!(!is_well_formed_key(&format!("xyz_{}", "a".repeat(32))));
        assert!(is_well_formed_key(&format!(
            "swk_{}",
            "aZ9".repeat(10) + "qq"
        )));
    }

    #[test]
    fn key_hashes_are_hex_sha256() {
        let h = hash_key("swk_abc");
        assert_eq!(h.len(), 64);
        assert!(
            h.bytes()
                .all(|b| b.is_ascii_hexdigit() && !b.is_ascii_uppercase())
        );
        assert_ne!(h, hash_key("swk_abd"));
        // The well-known digest of the empty string pins the encoding.
        assert!(hash_key("").starts_with("e3b0c44298fc1c14"));
    }

    #[test]
    fn tenant_names_are_bounded_identifiers() {
        assert!(validate_tenant_name("dev").is_ok());
        assert!(validate_tenant_name("acme-co.eu_1").is_ok());
        assert!(validate_tenant_name("").is_err());
        assert!(validate_tenant_name("a b").is_err());
        assert!(validate_tenant_name(&"x".repeat(MAX_TENANT_NAME_LEN + 1)).is_err());
    }
}
