//! Opening the database (SQLite or PostgreSQL behind one API) and applying the migrations.
//!
//! Why an enum over the two concrete pools rather than `sqlx::Any`: `Any` offers only the
//! types common to every driver and hides the dialect, while the queue needs dialect-specific
//! SQL (`FOR UPDATE SKIP LOCKED`, advisory locks, `BEGIN IMMEDIATE`, the clock). The enum keeps
//! full driver types; [`on_pool!`] expands one body for each pool so the logic is written once.

use std::str::FromStr;
use std::sync::OnceLock;
use std::time::Duration;

use chrono::{DateTime, Utc};
use sqlx::migrate::{Migration, MigrationType, Migrator};
use sqlx::postgres::{PgPool, PgPoolOptions, PgRow};
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteRow,
    SqliteSynchronous,
};
use sqlx::{Row, SqlSafeStr};

use crate::StoreError;

/// The database engine behind a [`Store`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    /// One embedded SQLite file (the default).
    Sqlite,
    /// A PostgreSQL server.
    Postgres,
}

/// Tunables of a [`Store`]; [`StoreConfig::default`] suits the embedded default.
#[derive(Debug, Clone)]
pub struct StoreConfig {
    /// Pool size; `None` picks 8 for SQLite and 16 for PostgreSQL.
    pub max_connections: Option<u32>,
    /// How long a query waits for a pooled connection before failing as unavailable.
    pub acquire_timeout: Duration,
    /// How long SQLite waits for the write lock before failing with "database is locked".
    pub busy_timeout: Duration,
    /// Most live (queued or running) jobs in the whole queue; more is [`StoreError::QueueFull`].
    pub max_queue_len: u64,
    /// Most live jobs of one tenant.
    pub max_tenant_queue_len: u64,
    /// First retry delay after a failed attempt; doubles with every further attempt.
    pub retry_base: Duration,
    /// Largest retry delay.
    pub retry_cap: Duration,
    /// Attempts of a job whose [`crate::NewJob::max_attempts`] is `None`.
    pub default_max_attempts: u32,
    /// How long an idempotency key stays bound to its job.
    pub idempotency_ttl: Duration,
}

impl Default for StoreConfig {
    fn default() -> Self {
        Self {
            max_connections: None,
            acquire_timeout: Duration::from_secs(10),
            busy_timeout: Duration::from_secs(10),
            max_queue_len: 1000,
            max_tenant_queue_len: 1000,
            retry_base: Duration::from_secs(5),
            retry_cap: Duration::from_secs(600),
            default_max_attempts: 3,
            idempotency_ttl: Duration::from_secs(24 * 3600),
        }
    }
}

/// The connection pool of either backend.
#[derive(Debug, Clone)]
pub(crate) enum Pool {
    /// SQLite (WAL, busy timeout, foreign keys on).
    Sqlite(SqlitePool),
    /// PostgreSQL.
    Postgres(PgPool),
}

/// Runs `$body` with `$p` bound to the concrete pool and `$b` to its [`Backend`]; the body is
/// compiled once per backend, so generic sqlx calls resolve to each driver's types.
macro_rules! on_pool {
    ($store:expr, $p:ident, $b:ident => $body:expr) => {
        match &$store.pool {
            $crate::db::Pool::Sqlite($p) => {
                let $b = $crate::db::Backend::Sqlite;
                let _ = $b;
                $body
            }
            $crate::db::Pool::Postgres($p) => {
                let $b = $crate::db::Backend::Postgres;
                let _ = $b;
                $body
            }
        }
    };
}
pub(crate) use on_pool;

/// A statement with per-dialect text. `NOW_MS` expands to the database clock in milliseconds
/// since the epoch (the database's clock, so that workers on skewed machines agree on leases),
/// `FOR_UPDATE` to a row lock on PostgreSQL and nothing on SQLite (whose writers are serialised).
pub(crate) struct Sql {
    sqlite: &'static str,
    postgres: &'static str,
    expanded: [OnceLock<String>; 2],
}

impl Sql {
    /// The same text for both dialects (tokens still expand per dialect).
    pub(crate) const fn both(text: &'static str) -> Self {
        Self::split(text, text)
    }

    /// Different text per dialect.
    pub(crate) const fn split(sqlite: &'static str, postgres: &'static str) -> Self {
        Self {
            sqlite,
            postgres,
            expanded: [OnceLock::new(), OnceLock::new()],
        }
    }

    /// The statement for `backend`, tokens expanded (once, then cached for the process).
    pub(crate) fn get(&'static self, backend: Backend) -> &'static str {
        let (i, text, now, lock) = match backend {
            Backend::Sqlite => (
                0,
                self.sqlite,
                "CAST((julianday('now') - 2440587.5) * 86400000.0 AS INTEGER)",
                "",
            ),
            Backend::Postgres => (
                1,
                self.postgres,
                "CAST(FLOOR(EXTRACT(EPOCH FROM clock_timestamp()) * 1000) AS BIGINT)",
                "FOR UPDATE",
            ),
        };
        self.expanded[i]
            .get_or_init(|| text.replace("NOW_MS", now).replace("FOR_UPDATE", lock))
            .as_str()
    }
}

/// `BEGIN IMMEDIATE` on SQLite takes the write lock up front: a deferred transaction that reads
/// and then writes could fail with SQLITE_BUSY instead of waiting for the busy timeout.
pub(crate) static BEGIN_WRITE: Sql = Sql::split("BEGIN IMMEDIATE", "BEGIN");

/// Serialises enqueues on PostgreSQL so that the queue-length check and the idempotency lookup
/// cannot race (SQLite's write lock already does this).
pub(crate) static ENQUEUE_LOCK: Sql =
    Sql::split("SELECT 1", "SELECT pg_advisory_xact_lock(7349211400518201)");

/// Typed column access implemented for both drivers' rows, so row decoding is written once.
pub(crate) trait Col {
    /// A non-null text column.
    fn text(&self, c: &str) -> Result<String, StoreError>;
    /// A nullable text column.
    fn text_opt(&self, c: &str) -> Result<Option<String>, StoreError>;
    /// A non-null integer column.
    fn int(&self, c: &str) -> Result<i64, StoreError>;
    /// A nullable integer column.
    fn int_opt(&self, c: &str) -> Result<Option<i64>, StoreError>;
    /// A nullable floating-point column.
    fn real_opt(&self, c: &str) -> Result<Option<f64>, StoreError>;
    /// A non-null binary column.
    fn bytes(&self, c: &str) -> Result<Vec<u8>, StoreError>;
}

macro_rules! impl_col {
    ($row:ty) => {
        impl Col for $row {
            fn text(&self, c: &str) -> Result<String, StoreError> {
                Ok(self.try_get::<String, _>(c)?)
            }
            fn text_opt(&self, c: &str) -> Result<Option<String>, StoreError> {
                Ok(self.try_get::<Option<String>, _>(c)?)
            }
            fn int(&self, c: &str) -> Result<i64, StoreError> {
                Ok(self.try_get::<i64, _>(c)?)
            }
            fn int_opt(&self, c: &str) -> Result<Option<i64>, StoreError> {
                Ok(self.try_get::<Option<i64>, _>(c)?)
            }
            fn real_opt(&self, c: &str) -> Result<Option<f64>, StoreError> {
                Ok(self.try_get::<Option<f64>, _>(c)?)
            }
            fn bytes(&self, c: &str) -> Result<Vec<u8>, StoreError> {
                Ok(self.try_get::<Vec<u8>, _>(c)?)
            }
        }
    };
}
impl_col!(SqliteRow);
impl_col!(PgRow);

/// A stored millisecond timestamp as a UTC date-time.
pub(crate) fn from_ms(ms: i64) -> Result<DateTime<Utc>, StoreError> {
    DateTime::from_timestamp_millis(ms)
        .ok_or_else(|| StoreError::Corrupt(format!("timestamp {ms}")))
}

/// A duration in whole milliseconds, saturated to the `i64` range used by the columns.
pub(crate) fn ms(d: Duration) -> i64 {
    i64::try_from(d.as_millis()).unwrap_or(i64::MAX)
}

/// The embedded migrations of each dialect: (version, description, SQL). The files under
/// `migrations/` are the source; `migration_files_are_all_embedded` keeps this list complete.
const SQLITE_MIGRATIONS: &[(i64, &str, &str)] = &[
    (
        1,
        "init",
        include_str!("../../migrations/sqlite/0001_init.sql"),
    ),
    (
        2,
        "edits",
        include_str!("../../migrations/sqlite/0002_edits.sql"),
    ),
    (
        3,
        "previews",
        include_str!("../../migrations/sqlite/0003_previews.sql"),
    ),
];
const POSTGRES_MIGRATIONS: &[(i64, &str, &str)] = &[
    (
        1,
        "init",
        include_str!("../../migrations/postgres/0001_init.sql"),
    ),
    (
        2,
        "edits",
        include_str!("../../migrations/postgres/0002_edits.sql"),
    ),
    (
        3,
        "previews",
        include_str!("../../migrations/postgres/0003_previews.sql"),
    ),
];

/// A migrator over one dialect's embedded files (built in, so binaries need no files at run time).
fn migrator(list: &'static [(i64, &'static str, &'static str)]) -> Migrator {
    Migrator::with_migrations(
        list.iter()
            .map(|&(version, description, sql)| {
                Migration::new(
                    version,
                    description.into(),
                    MigrationType::Simple,
                    sql.into_sql_str(),
                    false,
                )
            })
            .collect(),
    )
}

/// The persistence layer: tenants and API keys, the job queue, materials, idempotency keys and
/// the render cache index. Cheap to clone (the pool is shared).
#[derive(Debug, Clone)]
pub struct Store {
    pub(crate) pool: Pool,
    pub(crate) config: StoreConfig,
}

impl Store {
    /// Opens `url` with the default [`StoreConfig`] and applies the migrations.
    pub async fn open(url: &str) -> Result<Self, StoreError> {
        Self::open_with(url, StoreConfig::default()).await
    }

    /// Opens `url` (`sqlite://path?mode=rwc`, `sqlite::memory:`, a plain file path, or
    /// `postgres://...`) and applies the migrations (idempotent: opening twice is fine).
    pub async fn open_with(url: &str, config: StoreConfig) -> Result<Self, StoreError> {
        validate_config(&config)?;
        let pool = if url.starts_with("postgres://") || url.starts_with("postgresql://") {
            Pool::Postgres(open_postgres(url, &config).await?)
        } else if url.starts_with("sqlite:") || !url.contains("://") {
            Pool::Sqlite(open_sqlite(url, &config).await?)
        } else {
            return Err(StoreError::InvalidUrl(
                "expected sqlite:..., postgres://... or a file path".into(),
            ));
        };
        let store = Self { pool, config };
        store.migrate().await?;
        tracing::info!(backend = ?store.backend(), "store opened and migrated");
        Ok(store)
    }

    /// Which database engine this store uses.
    pub fn backend(&self) -> Backend {
        match self.pool {
            Pool::Sqlite(_) => Backend::Sqlite,
            Pool::Postgres(_) => Backend::Postgres,
        }
    }

    /// The configuration it was opened with.
    pub fn config(&self) -> &StoreConfig {
        &self.config
    }

    /// Checks that the database answers (for `/readyz`).
    pub async fn ping(&self) -> Result<(), StoreError> {
        on_pool!(self, p, _b => {
            sqlx::query("SELECT 1").execute(p).await?;
        });
        Ok(())
    }

    /// Closes the pool, waiting for connections in use to be returned.
    pub async fn close(&self) {
        on_pool!(self, p, _b => p.close().await)
    }

    /// Applies the embedded migrations that are not applied yet.
    async fn migrate(&self) -> Result<(), StoreError> {
        match &self.pool {
            Pool::Postgres(p) => {
                // sqlx takes an advisory lock, so concurrent start-ups migrate once.
                migrator(POSTGRES_MIGRATIONS).run(p).await?;
            }
            Pool::Sqlite(p) => {
                let m = migrator(SQLITE_MIGRATIONS);
                // Two processes starting on a fresh file can race; the loser sees the
                // winner's tables, so one retry after the winner commits settles it.
                if let Err(first) = m.run(p).await {
                    tracing::warn!(error = %first, "SQLite migration failed once; retrying");
                    tokio::time::sleep(Duration::from_millis(200)).await;
                    m.run(p).await?;
                }
            }
        }
        Ok(())
    }
}

/// Refuses configurations that would make the queue misbehave.
fn validate_config(c: &StoreConfig) -> Result<(), StoreError> {
    if c.default_max_attempts == 0 || c.max_queue_len == 0 || c.max_tenant_queue_len == 0 {
        return Err(StoreError::Invalid(
            "default_max_attempts and queue limits must be at least 1".into(),
        ));
    }
    if c.max_connections == Some(0) {
        return Err(StoreError::Invalid(
            "max_connections must be at least 1".into(),
        ));
    }
    Ok(())
}

async fn open_postgres(url: &str, c: &StoreConfig) -> Result<PgPool, StoreError> {
    let options = sqlx::postgres::PgConnectOptions::from_str(url)
        .map_err(|e| StoreError::InvalidUrl(e.to_string()))?;
    Ok(PgPoolOptions::new()
        .max_connections(c.max_connections.unwrap_or(16))
        .acquire_timeout(c.acquire_timeout)
        .connect_with(options)
        .await?)
}

async fn open_sqlite(url: &str, c: &StoreConfig) -> Result<SqlitePool, StoreError> {
    let url_form = if url.starts_with("sqlite:") {
        url.to_owned()
    } else {
        format!("sqlite://{url}")
    };
    let in_memory = url_form.contains(":memory:") || url_form.contains("mode=memory");
    let mut options = SqliteConnectOptions::from_str(&url_form)
        .map_err(|e| StoreError::InvalidUrl(e.to_string()))?
        .foreign_keys(true)
        .busy_timeout(c.busy_timeout);
    if !url_form.contains("mode=") {
        options = options.create_if_missing(true);
    }
    if !in_memory {
        // WAL lets readers proceed while the single writer commits; FULL makes each commit
        // durable (a job acknowledged with 202 survives a power cut), at a cost of one fsync.
        options = options
            .journal_mode(SqliteJournalMode::Wal)
            .synchronous(SqliteSynchronous::Full);
        let file = options.get_filename();
        if let Some(parent) = file.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|e| {
                StoreError::InvalidUrl(format!("cannot create {}: {e}", parent.display()))
            })?;
        }
    }
    let mut pool = SqlitePoolOptions::new().acquire_timeout(c.acquire_timeout);
    pool = if in_memory {
        // Every connection to `:memory:` is a separate database: keep exactly one, forever.
        pool.max_connections(1)
            .min_connections(1)
            .idle_timeout(None)
            .max_lifetime(None)
    } else {
        pool.max_connections(c.max_connections.unwrap_or(8))
    };
    Ok(pool.connect_with(options).await?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_expand_per_dialect() {
        static Q: Sql = Sql::both("SELECT NOW_MS FROM jobs FOR_UPDATE");
        assert!(Q.get(Backend::Sqlite).contains("julianday"));
        assert!(!Q.get(Backend::Sqlite).contains("FOR UPDATE"));
        assert!(Q.get(Backend::Postgres).contains("clock_timestamp"));
        assert!(Q.get(Backend::Postgres).ends_with("FOR UPDATE"));
    }

    #[test]
    fn migration_files_are_all_embedded() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../migrations");
        for (dialect, list) in [
            ("sqlite", SQLITE_MIGRATIONS),
            ("postgres", POSTGRES_MIGRATIONS),
        ] {
            let mut files: Vec<String> = std::fs::read_dir(format!("{root}/{dialect}"))
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".sql"))
                .collect();
            files.sort();
            let embedded: Vec<String> = list
                .iter()
                .map(|(v, d, _)| format!("{v:04}_{d}.sql"))
                .collect();
            assert_eq!(files, embedded, "{dialect} migrations on disk vs embedded");
        }
    }

    #[test]
    fn both_dialects_have_the_same_migration_versions() {
        let v = |l: &[(i64, &str, &str)]| l.iter().map(|m| m.0).collect::<Vec<_>>();
        assert_eq!(v(SQLITE_MIGRATIONS), v(POSTGRES_MIGRATIONS));
    }

    #[test]
    fn durations_become_saturated_milliseconds() {
        assert_eq!(ms(Duration::from_millis(1500)), 1500);
        assert_eq!(ms(Duration::MAX), i64::MAX);
    }

    #[test]
    fn zero_limits_are_refused() {
        let c = StoreConfig {
            max_queue_len: 0,
            ..StoreConfig::default()
        };
        assert!(matches!(validate_config(&c), Err(StoreError::Invalid(_))));
    }
}
