//! Typed errors of the store and of object storage.

use crate::ids::JobId;

/// Which limit a full queue hit; the API answers 503 for `Global` and 429 for `Tenant`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QueueScope {
    /// The whole queue holds its maximum of live (queued or running) jobs.
    Global,
    /// This tenant holds its maximum of live jobs.
    Tenant,
}

/// Errors of [`crate::Store`].
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// The database URL is not `sqlite:...`, `postgres://...` or a file path, or is malformed.
    #[error("invalid database URL: {0}")]
    InvalidUrl(String),
    /// The database (connection, query, constraint) failed.
    #[error("database error: {0}")]
    Database(#[from] sqlx::Error),
    /// Applying the embedded migrations failed.
    #[error("migration failed: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
    /// The row does not exist or belongs to another tenant.
    #[error("not found")]
    NotFound,
    /// The queue holds `limit` live jobs already; retry later.
    #[error("queue full ({scope:?} limit of {limit} live jobs)")]
    QueueFull {
        /// Which limit was hit.
        scope: QueueScope,
        /// The limit.
        limit: u64,
    },
    /// The idempotency key was used before with a different request.
    #[error("idempotency key already used for a different request (job {job})")]
    IdempotencyConflict {
        /// The job the key is bound to.
        job: JobId,
    },
    /// A caller-supplied value is out of bounds or malformed.
    #[error("invalid input: {0}")]
    Invalid(String),
    /// A material blob is larger than [`crate::MAX_MATERIAL_BLOB_BYTES`].
    #[error("material blob of {len} bytes exceeds the {max}-byte limit")]
    BlobTooLarge {
        /// The blob's length.
        len: usize,
        /// The limit.
        max: usize,
    },
    /// A stored row could not be decoded (written by an incompatible version?).
    #[error("corrupt row: {0}")]
    Corrupt(String),
}

impl StoreError {
    /// True when the database could not be reached or was too busy: worth retrying, or a 503.
    pub fn is_unavailable(&self) -> bool {
        matches!(
            self,
            StoreError::Database(
                sqlx::Error::PoolTimedOut
                    | sqlx::Error::PoolClosed
                    | sqlx::Error::Io(_)
                    | sqlx::Error::Tls(_)
                    | sqlx::Error::WorkerCrashed
            )
        ) || self.is_busy()
    }

    /// True for a unique-constraint violation (used to resolve insert races).
    pub(crate) fn is_unique_violation(&self) -> bool {
        match self {
            StoreError::Database(e) => e
                .as_database_error()
                .is_some_and(|d| d.is_unique_violation()),
            _ => false,
        }
    }

    /// True when SQLite gave up waiting for its write lock (SQLITE_BUSY or SQLITE_LOCKED).
    fn is_busy(&self) -> bool {
        match self {
            StoreError::Database(e) => e.as_database_error().is_some_and(|d| {
                d.try_downcast_ref::<sqlx::sqlite::SqliteError>().is_some()
                    && d.code()
                        .and_then(|c| c.parse::<i32>().ok())
                        .is_some_and(|c| matches!(c & 0xff, 5 | 6))
            }),
            _ => false,
        }
    }
}

/// Errors of [`crate::ObjectStorage`].
#[derive(Debug, thiserror::Error)]
pub enum ObjectError {
    /// The storage URL is not `file://`, `s3://`, `memory://` or a path, or is malformed.
    #[error("invalid storage URL: {0}")]
    InvalidUrl(String),
    /// The object key is empty, too long, absolute or contains `..` or control characters.
    #[error("invalid object key {key:?}: {reason}")]
    InvalidKey {
        /// The key as given (truncated).
        key: String,
        /// Why it was refused.
        reason: &'static str,
    },
    /// No object under this key.
    #[error("object {0} not found")]
    NotFound(String),
    /// The object is larger than the caller's bound.
    #[error("object {key} has {len} bytes, more than the {max}-byte limit")]
    TooLarge {
        /// The key.
        key: String,
        /// Its size.
        len: u64,
        /// The bound.
        max: u64,
    },
    /// S3 support was not compiled in (the `s3` feature is off).
    #[error("S3 storage is not supported by this build (feature `s3` is off)")]
    S3Disabled,
    /// Creating the local storage folder failed.
    #[error("cannot create storage folder {path}: {source}")]
    Folder {
        /// The folder.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The storage backend failed (I/O, network, credentials).
    #[error("object storage error: {0}")]
    Backend(#[from] object_store::Error),
}
