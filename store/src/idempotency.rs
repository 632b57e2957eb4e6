//! `Idempotency-Key` support: the same key with the same request returns the job made the first
//! time; the same key with a different request is a conflict (422 / 409 at the API).

use sha2::{Digest, Sha256};

use crate::db::{BEGIN_WRITE, Backend, Col, ENQUEUE_LOCK, Sql, ms, on_pool};
use crate::queue::{MAX_KEY_LEN, insert_job_tx, validate_key};
use crate::tenants::hex;
use crate::{JobId, NewJob, Store, StoreError};

/// Longest idempotency key accepted.
pub const MAX_IDEMPOTENCY_KEY_LEN: usize = 255;

/// The job an idempotent enqueue resolved to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Enqueued {
    /// The job.
    pub id: JobId,
    /// True when the key was seen before and this is the original job (a replay).
    pub replayed: bool,
}

/// A request fingerprint for [`Store::enqueue_idempotent`]: SHA-256 (hex) over the parts, each
/// prefixed by its length so that different splits of the same bytes differ.
pub fn request_hash(parts: &[&[u8]]) -> String {
    let mut h = Sha256::new();
    for part in parts {
        h.update((part.len() as u64).to_le_bytes());
        h.update(part);
    }
    hex(&h.finalize())
}

static EXPIRE_KEY: Sql = Sql::both(
    "DELETE FROM idempotency_keys WHERE tenant_id = $1 AND key = $2 AND created_at < NOW_MS - $3",
);
static FIND_KEY: Sql = Sql::both(
    "SELECT request_hash, job_id FROM idempotency_keys WHERE tenant_id = $1 AND key = $2",
);
static INSERT_KEY: Sql = Sql::both(
    "INSERT INTO idempotency_keys (tenant_id, key, request_hash, job_id, created_at) \
     VALUES ($1, $2, $3, $4, NOW_MS)",
);

impl Store {
    /// Enqueues `job` under the tenant's idempotency `key`: the first call queues it; later
    /// calls with the same `request_hash` return the same job (`replayed`), and with another
    /// hash fail with [`StoreError::IdempotencyConflict`]. Keys expire after
    /// [`crate::StoreConfig::idempotency_ttl`].
    pub async fn enqueue_idempotent(
        &self,
        job: &NewJob,
        key: &str,
        request_hash: &str,
    ) -> Result<Enqueued, StoreError> {
        validate_key(key, "idempotency key", MAX_IDEMPOTENCY_KEY_LEN)?;
        validate_key(request_hash, "request hash", MAX_KEY_LEN)?;
        let prepared = self.prepare_job(job)?;
        // The enqueue lock (PostgreSQL) or write lock (SQLite) serialises this whole
        // transaction, so two requests with one key cannot both insert; should one still slip
        // through (another writer without the lock), the primary key refuses it and the retry
        // finds the winner.
        for round in 0..2 {
            let attempt: Result<Enqueued, StoreError> = on_pool!(self, p, b => {
                let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
                if b == Backend::Postgres {
                    sqlx::query(ENQUEUE_LOCK.get(b)).execute(&mut *tx).await?;
                }
                sqlx::query(EXPIRE_KEY.get(b))
                    .bind(job.tenant.to_string())
                    .bind(key)
                    .bind(ms(self.config.idempotency_ttl))
                    .execute(&mut *tx)
                    .await?;
                let found = sqlx::query(FIND_KEY.get(b))
                    .bind(job.tenant.to_string())
                    .bind(key)
                    .fetch_optional(&mut *tx)
                    .await?;
                if let Some(row) = found {
                    let id = JobId::from_db(&row.text("job_id")?)?;
                    if row.text("request_hash")? != request_hash {
                        return Err(StoreError::IdempotencyConflict { job: id });
                    }
                    tx.commit().await?;
                    return Ok(Enqueued { id, replayed: true });
                }
                let (id, _existed) = insert_job_tx!(self, tx, b, job, prepared);
                let inserted = sqlx::query(INSERT_KEY.get(b))
                    .bind(job.tenant.to_string())
                    .bind(key)
                    .bind(request_hash)
                    .bind(id.to_string())
                    .execute(&mut *tx)
                    .await;
                match inserted {
                    Ok(_) => {
                        tx.commit().await?;
                        Ok(Enqueued { id, replayed: false })
                    }
                    Err(e) => Err(StoreError::from(e)),
                }
            });
            match attempt {
                Err(e) if round == 0 && e.is_unique_violation() => continue,
                other => return other,
            }
        }
        Err(StoreError::Invalid("idempotency key contention".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_hashes_depend_on_every_part_and_on_the_split() {
        let a = request_hash(&[b"ab", b"c"]);
        assert_eq!(a, request_hash(&[b"ab", b"c"]));
        assert_ne!(a, request_hash(&[b"a", b"bc"]));
        assert_ne!(a, request_hash(&[b"ab", b"d"]));
        assert_eq!(a.len(), 64);
    }
}
