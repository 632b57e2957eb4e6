//! The store's behaviour, run against SQLite (a temporary file) and PostgreSQL (a fresh database
//! per test on 127.0.0.1:5432), plus object storage on local disk and on an S3 endpoint served by
//! `moto_server`. Without PostgreSQL or `moto_server` those tests print `skipped: …` and pass,
//! or fail where CI demands them (`swatch_testkit`: `CI=true`, `SWATCH_REQUIRE=postgres,s3`).

use std::collections::HashSet;
use std::time::Duration;

use swatch_store::*;
use swatch_testkit::Need;

mod harness {
    use std::future::Future;
    use std::time::Duration;

    use sqlx::{AssertSqlSafe, Connection, Row};
    use swatch_store::{Store, StoreConfig};
    use swatch_testkit::Need;

    /// Which database a test runs on.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Db {
        Sqlite,
        Postgres,
    }

    /// A test's database: its URL and what keeps it alive.
    pub struct Ctx {
        pub db: Db,
        pub url: String,
        _dir: Option<tempfile::TempDir>,
    }

    impl Ctx {
        /// Opens the store with the default configuration.
        pub async fn open(&self) -> Store {
            Store::open(&self.url).await.expect("open store")
        }

        /// Opens the store with `config`.
        pub async fn open_with(&self, config: StoreConfig) -> Store {
            Store::open_with(&self.url, config)
                .await
                .expect("open store")
        }

        /// The first column (text) of every row of `sql`, read behind the store's back.
        pub async fn texts(&self, sql: &'static str) -> Vec<String> {
            match self.db {
                Db::Sqlite => {
                    let p = sqlx::SqlitePool::connect(&self.url).await.unwrap();
                    let rows = sqlx::query(sql).fetch_all(&p).await.unwrap();
                    p.close().await;
                    rows.iter().map(|r| r.get::<String, _>(0)).collect()
                }
                Db::Postgres => {
                    let p = sqlx::PgPool::connect(&self.url).await.unwrap();
                    let rows = sqlx::query(sql).fetch_all(&p).await.unwrap();
                    p.close().await;
                    rows.iter().map(|r| r.get::<String, _>(0)).collect()
                }
            }
        }

        /// The single BIGINT of `sql`.
        pub async fn count(&self, sql: &'static str) -> i64 {
            match self.db {
                Db::Sqlite => {
                    let p = sqlx::SqlitePool::connect(&self.url).await.unwrap();
                    let n = sqlx::query(sql)
                        .fetch_one(&p)
                        .await
                        .unwrap()
                        .get::<i64, _>(0);
                    p.close().await;
                    n
                }
                Db::Postgres => {
                    let p = sqlx::PgPool::connect(&self.url).await.unwrap();
                    let n = sqlx::query(sql)
                        .fetch_one(&p)
                        .await
                        .unwrap()
                        .get::<i64, _>(0);
                    p.close().await;
                    n
                }
            }
        }

        /// Applies only the first migration (`0001_init`), as a database made before later
        /// migrations existed, then runs `statements` on it, behind the store's back.
        pub async fn at_first_migration(&self, statements: &[String]) {
            use sqlx::SqlSafeStr;
            use sqlx::migrate::{Migration, MigrationType, Migrator};
            let sql = match self.db {
                Db::Sqlite => include_str!("../../migrations/sqlite/0001_init.sql"),
                Db::Postgres => include_str!("../../migrations/postgres/0001_init.sql"),
            };
            let m = Migrator::with_migrations(vec![Migration::new(
                1,
                "init".into(),
                MigrationType::Simple,
                sql.into_sql_str(),
                false,
            )]);
            match self.db {
                Db::Sqlite => {
                    let p = sqlx::SqlitePool::connect(&self.url).await.unwrap();
                    m.run(&p).await.unwrap();
                    for s in statements {
                        sqlx::query(AssertSqlSafe(s.clone()))
                            .execute(&p)
                            .await
                            .unwrap();
                    }
                    p.close().await;
                }
                Db::Postgres => {
                    let p = sqlx::PgPool::connect(&self.url).await.unwrap();
                    m.run(&p).await.unwrap();
                    for s in statements {
                        sqlx::query(AssertSqlSafe(s.clone()))
                            .execute(&p)
                            .await
                            .unwrap();
                    }
                    p.close().await;
                }
            }
        }

        /// The SQLite file (for byte-level checks); `None` on PostgreSQL.
        pub fn sqlite_dir(&self) -> Option<&std::path::Path> {
            self._dir.as_ref().map(|d| d.path())
        }
    }

    /// The maintenance database URL (override with `SWATCH_TEST_POSTGRES_URL`).
    fn admin_url() -> String {
        std::env::var("SWATCH_TEST_POSTGRES_URL")
            .unwrap_or_else(|_| "postgres://postgres@127.0.0.1:5432/postgres".into())
    }

    /// `url` with its database name replaced by `name`.
    fn with_database(url: &str, name: &str) -> String {
        let (base, query) = url
            .split_once('?')
            .map_or((url, None), |(b, q)| (b, Some(q)));
        let base = base.rsplit_once('/').map_or(base, |(b, _)| b);
        match query {
            Some(q) => format!("{base}/{name}?{q}"),
            None => format!("{base}/{name}"),
        }
    }

    /// Runs `test` on a fresh database of kind `db`, then removes the database (even when
    /// the test panics, whose panic is then re-raised).
    pub async fn run<F, Fut>(db: Db, test: F)
    where
        F: FnOnce(Ctx) -> Fut,
        Fut: Future<Output = ()> + Send + 'static,
    {
        match db {
            Db::Sqlite => {
                let dir = tempfile::tempdir().unwrap();
                let url = format!("sqlite://{}/swatch.db?mode=rwc", dir.path().display());
                let ctx = Ctx {
                    db,
                    url,
                    _dir: Some(dir),
                };
                if let Err(e) = tokio::spawn(test(ctx)).await {
                    std::panic::resume_unwind(e.into_panic());
                }
            }
            Db::Postgres => {
                let admin = admin_url();
                // One direct connection (a pool would keep retrying a refused port).
                let connect = sqlx::postgres::PgConnection::connect(&admin);
                let mut conn = match tokio::time::timeout(Duration::from_secs(5), connect).await {
                    Ok(Ok(c)) => c,
                    Ok(Err(e)) => {
                        let why = format!("PostgreSQL not reachable at {admin}: {e}");
                        swatch_testkit::unavailable(Need::Postgres, why);
                        return;
                    }
                    Err(_) => {
                        let why = format!("PostgreSQL not reachable at {admin}: timed out");
                        swatch_testkit::unavailable(Need::Postgres, why);
                        return;
                    }
                };
                let name = format!("swatch_test_{}", uuid::Uuid::new_v4().simple());
                sqlx::query(AssertSqlSafe(format!("CREATE DATABASE {name}")))
                    .execute(&mut conn)
                    .await
                    .expect("create test database");
                let ctx = Ctx {
                    db,
                    url: with_database(&admin, &name),
                    _dir: None,
                };
                let outcome = tokio::spawn(test(ctx)).await;
                let dropped = sqlx::query(AssertSqlSafe(format!(
                    "DROP DATABASE IF EXISTS {name} WITH (FORCE)"
                )))
                .execute(&mut conn)
                .await;
                let _ = conn.close().await;
                if let Err(e) = outcome {
                    std::panic::resume_unwind(e.into_panic());
                }
                dropped.expect("drop test database");
            }
        }
    }

    #[test]
    fn database_names_are_swapped_in_urls() {
        assert_eq!(
            with_database("postgres://u@h:5432/postgres", "t1"),
            "postgres://u@h:5432/t1"
        );
        assert_eq!(
            with_database("postgres://u@h/db?sslmode=disable", "t2"),
            "postgres://u@h/t2?sslmode=disable"
        );
    }
}

use harness::Ctx;

/// Turns one `async fn name(ctx: Ctx)` into the tests `name::sqlite` and `name::postgres`.
macro_rules! dual_test {
    ($(#[$m:meta])* async fn $name:ident($ctx:ident: Ctx) $body:block) => {
        $(#[$m])*
        async fn $name($ctx: Ctx) $body

        mod $name {
            #[tokio::test(flavor = "multi_thread", worker_threads = 4)]
            async fn sqlite() {
                crate::harness::run(crate::harness::Db::Sqlite, super::$name).await;
            }

            #[tokio::test(flavor = "multi_thread", worker_threads = 4)]
            async fn postgres() {
                crate::harness::run(crate::harness::Db::Postgres, super::$name).await;
            }
        }
    };
}

const LEASE: Duration = Duration::from_secs(30);

fn capture(tenant: TenantId, n: u32) -> NewJob {
    NewJob::new(
        tenant,
        JobKind::Capture,
        serde_json::json!({"photo": format!("uploads/{n}.jpg"), "iterations": 20}),
    )
}

fn material(tag: u8) -> MaterialInput {
    MaterialInput {
        blob: vec![tag; 1000],
        metadata: serde_json::json!({"class": "wood", "tag": tag}),
        loss: Some(0.125),
        parent: None,
    }
}

async fn tenant(store: &Store, name: &str) -> TenantId {
    store.ensure_tenant(name).await.unwrap()
}

mod schema {
    use super::*;

    dual_test! {
        async fn migrations_are_idempotent(ctx: Ctx) {
            let first = ctx.open().await;
            let key = first.create_key("acme").await.unwrap();
            first.close().await;
            // Opening again re-runs the migrator over an up-to-date schema.
            let second = ctx.open().await;
            let third = ctx.open().await;
            assert_eq!(second.authenticate(&key.key).await.unwrap(), Some(key.tenant));
            assert_eq!(third.authenticate(&key.key).await.unwrap(), Some(key.tenant));
            assert_eq!(
                ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM _sqlx_migrations").await,
                3
            );
            second.ping().await.unwrap();
            let backend = second.backend();
            assert_eq!(
                backend == Backend::Sqlite,
                ctx.db == crate::harness::Db::Sqlite
            );
        }
    }

    dual_test! {
        async fn a_first_migration_database_keeps_its_jobs_and_idempotency_keys(ctx: Ctx) {
            // A database of 0001 with a tenant, a material, a finished capture holding an
            // idempotency key and a live render with a dedupe key.
            let (t, m, done, live) = (TenantId::new(), MaterialId::new(), JobId::new(), JobId::new());
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap()
                .as_millis() as i64;
            let hash = request_hash(&[b"photo"]);
            let blob = match ctx.db {
                crate::harness::Db::Sqlite => "x'0102'",
                crate::harness::Db::Postgres => "'\\x0102'::bytea",
            };
            ctx.at_first_migration(&[
                format!("INSERT INTO tenants (id, name, created_at) VALUES ('{t}', 'acme', {now})"),
                format!(
                    "INSERT INTO materials (id, tenant_id, blob, metadata, loss, source_job, created_at) \
                     VALUES ('{m}', '{t}', {blob}, '{{}}', 0.5, '{done}', {now})"
                ),
                format!(
                    "INSERT INTO jobs (id, tenant_id, kind, state, payload, max_attempts, run_after, \
                     result_material, created_at, updated_at, finished_at) VALUES ('{done}', '{t}', \
                     'capture', 'succeeded', '{{\"iterations\":20}}', 3, {now}, '{m}', {now}, {now}, {now})"
                ),
                format!(
                    "INSERT INTO jobs (id, tenant_id, kind, state, payload, dedupe_key, max_attempts, \
                     run_after, created_at, updated_at) VALUES ('{live}', '{t}', 'render', 'queued', \
                     '{{}}', 'render:x', 3, {now}, {now}, {now})"
                ),
                format!(
                    "INSERT INTO idempotency_keys (tenant_id, key, request_hash, job_id, created_at) \
                     VALUES ('{t}', 'order-1', '{hash}', '{done}', {now})"
                ),
            ])
            .await;

            let store = ctx.open().await;
            assert_eq!(
                ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM _sqlx_migrations").await,
                3
            );
            assert_eq!(ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM idempotency_keys").await, 1);
            let job = store.get(done, t).await.unwrap();
            assert_eq!((job.kind, job.state), (JobKind::Capture, JobState::Succeeded));
            assert_eq!(job.output, Some(JobOutput::Material(m)));
            assert_eq!(job.payload["iterations"], 20);
            let material = store.get_material(m, t).await.unwrap();
            assert_eq!((material.blob, material.parent), (vec![1, 2], None));
            // The key still answers with its job.
            let again = store.enqueue_idempotent(&capture(t, 1), "order-1", &hash).await.unwrap();
            assert_eq!(again, Enqueued { id: done, replayed: true });
            // The dedupe index is back: the live render is joined, not duplicated.
            let mut render = NewJob::new(t, JobKind::Render, serde_json::json!({}));
            render.dedupe_key = Some("render:x".into());
            assert_eq!(store.enqueue(&render).await.unwrap(), live);
            // Edit jobs are now allowed, and the key still cascades with its job.
            let edit = store.enqueue(&NewJob::new(t, JobKind::Edit, serde_json::json!({}))).await.unwrap();
            assert_eq!(store.get(edit, t).await.unwrap().kind, JobKind::Edit);
            assert_eq!(
                ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM jobs").await,
                3
            );
        }
    }
}

mod urls {
    use super::*;

    #[tokio::test]
    async fn in_memory_sqlite_keeps_its_data_across_queries() {
        let store = Store::open("sqlite::memory:").await.unwrap();
        let key = store.create_key("dev").await.unwrap();
        for _ in 0..5 {
            assert_eq!(
                store.authenticate(&key.key).await.unwrap(),
                Some(key.tenant)
            );
        }
    }

    #[tokio::test]
    async fn a_plain_path_opens_a_sqlite_file_in_a_created_folder() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("data/sub/swatch.db");
        let store = Store::open(file.to_str().unwrap()).await.unwrap();
        assert_eq!(store.backend(), Backend::Sqlite);
        store.create_key("dev").await.unwrap();
        store.close().await;
        assert!(file.exists());
        let again = Store::open(&format!("sqlite://{}", file.display()))
            .await
            .unwrap();
        assert!(again.has_any_key().await.unwrap());
    }

    #[tokio::test]
    async fn unknown_database_schemes_are_refused() {
        assert!(matches!(
            Store::open("mysql://localhost/db").await,
            Err(StoreError::InvalidUrl(_))
        ));
    }
}

mod keys {
    use super::*;

    dual_test! {
        async fn keys_authenticate_and_only_their_hashes_are_stored(ctx: Ctx) {
            let store = ctx.open().await;
            assert!(!store.has_any_key().await.unwrap());
            let a = store.create_key("acme").await.unwrap();
            let a2 = store.create_key("acme").await.unwrap();
            let b = store.create_key("globex").await.unwrap();
            assert!(store.has_any_key().await.unwrap());
            assert!(is_well_formed_key(&a.key) && a.key.starts_with("swk_"));
            assert_ne!(a.key, a2.key);
            assert_eq!(a.tenant, a2.tenant, "one tenant per name");
            assert_ne!(a.tenant, b.tenant);
            assert_eq!(store.authenticate(&a.key).await.unwrap(), Some(a.tenant));
            assert_eq!(store.authenticate(&a2.key).await.unwrap(), Some(a.tenant));
            assert_eq!(store.authenticate(&b.key).await.unwrap(), Some(b.tenant));
            // A well-formed but unknown key, and junk.
            let mut forged = a.key.clone();
            forged.pop();
            forged.push(if a.key.ends_with('x') { 'y' } else { 'x' });
            assert_eq!(store.authenticate(&forged).await.unwrap(), None);
            assert_eq!(store.authenticate("Bearer nonsense").await.unwrap(), None);
            assert_eq!(store.authenticate("").await.unwrap(), None);

            // The stored rows hold the hash and a short prefix, never the key.
            let stored = ctx.texts("SELECT key_hash || ' ' || prefix FROM api_keys").await;
            assert_eq!(stored.len(), 3);
            for k in [&a.key, &a2.key, &b.key] {
                assert!(stored.iter().all(|row| !row.contains(k.as_str())));
                assert!(stored.iter().any(|row| row.starts_with(&hash_key(k))));
            }
            if let Some(dir) = ctx.sqlite_dir() {
                store.close().await;
                for entry in std::fs::read_dir(dir).unwrap() {
                    let bytes = std::fs::read(entry.unwrap().path()).unwrap();
                    let needle = a.key.as_bytes();
                    assert!(!bytes.windows(needle.len()).any(|w| w == needle));
                }
            }
            let store = ctx.open().await;

            let listed = store.list_keys().await.unwrap();
            assert_eq!(listed.len(), 3);
            assert!(listed.iter().all(|k| k.prefix.len() == 8 && k.revoked_at.is_none()));
            assert!(store.revoke_key(a.id).await.unwrap());
            assert!(!store.revoke_key(a.id).await.unwrap());
            assert_eq!(store.authenticate(&a.key).await.unwrap(), None);
            assert_eq!(store.authenticate(&a2.key).await.unwrap(), Some(a.tenant));
            for id in [a2.id, b.id] {
                store.revoke_key(id).await.unwrap();
            }
            assert!(!store.has_any_key().await.unwrap());
            assert!(matches!(
                store.create_key("bad name!").await,
                Err(StoreError::Invalid(_))
            ));
        }
    }
}

mod queue {
    use super::*;

    dual_test! {
        async fn a_job_is_enqueued_claimed_and_completed(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            let job = store.get(id, t).await.unwrap();
            assert_eq!((job.state, job.attempts, job.max_attempts), (JobState::Queued, 0, 3));
            assert_eq!(job.payload["photo"], "uploads/1.jpg");
            // Trusted callers find a job without its tenant.
            assert_eq!(store.get_unscoped(id).await.unwrap(), job);
            assert!(matches!(store.get_unscoped(JobId::new()).await, Err(StoreError::NotFound)));
            assert_eq!(
                store.queue_depth().await.unwrap(),
                QueueDepth { queued: 1, running: 0 }
            );

            assert!(store.claim("w1", &[JobKind::Render], LEASE).await.unwrap().is_none());
            let c = store.claim("w1", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            assert_eq!((c.id, c.tenant, c.kind, c.attempt), (id, t, JobKind::Capture, 1));
            assert_eq!(c.payload["iterations"], 20);
            assert!(c.checkpoint_key.is_none());
            let running = store.get(id, t).await.unwrap();
            assert_eq!(running.state, JobState::Running);
            assert_eq!(running.lease_owner.as_deref(), Some("w1"));
            assert!(running.lease_expires_at.unwrap() > running.created_at);
            assert!(store.claim("w2", &[JobKind::Capture], LEASE).await.unwrap().is_none());
            assert_eq!(
                store.queue_depth().await.unwrap(),
                QueueDepth { queued: 0, running: 1 }
            );

            let progress = Progress { iteration: 7, total: 20, loss: Some(0.5), eta_seconds: Some(3.0), preview: None };
            let beat = store.heartbeat(id, "w1", Some(&progress)).await.unwrap();
            let HeartbeatOutcome::Renewed { lease_expires_at } = beat else {
                panic!("heartbeat refused: {beat:?}");
            };
            assert!(lease_expires_at >= c.lease_expires_at);
            assert_eq!(store.get(id, t).await.unwrap().progress, Some(progress));
            // A heartbeat without progress keeps the last one.
            store.heartbeat(id, "w1", None).await.unwrap();
            assert_eq!(store.get(id, t).await.unwrap().progress, Some(progress));

            let done = store.complete(id, "w1", &JobResult::Material(material(3))).await.unwrap();
            let CompleteOutcome::Stored(JobOutput::Material(mid)) = done else {
                panic!("not stored: {done:?}");
            };
            let job = store.get(id, t).await.unwrap();
            assert_eq!(job.state, JobState::Succeeded);
            assert_eq!(job.output, Some(JobOutput::Material(mid)));
            assert!(job.finished_at.is_some() && job.error.is_none());
            let m = store.get_material(mid, t).await.unwrap();
            assert_eq!((m.blob, m.loss, m.source_job), (vec![3; 1000], Some(0.125), Some(id)));
            assert_eq!(m.metadata["tag"], 3);
            // The job's progress now tells the material's final loss at the planned end, not
            // the last report (iteration 7, loss 0.5).
            let end = Progress { iteration: 20, total: 20, loss: Some(0.125), eta_seconds: None, preview: None };
            assert_eq!(job.progress, Some(end));
            assert!(store.claim("w1", &[JobKind::Capture], LEASE).await.unwrap().is_none());
            assert_eq!(store.queue_depth().await.unwrap(), QueueDepth::default());
            assert!(matches!(
                store.get(JobId::new(), t).await,
                Err(StoreError::NotFound)
            ));
        }
    }

    dual_test! {
        async fn concurrent_workers_never_claim_the_same_job(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            const JOBS: u32 = 60;
            let mut queued = HashSet::new();
            for n in 0..JOBS {
                queued.insert(store.enqueue(&capture(t, n)).await.unwrap());
            }
            let mut workers = Vec::new();
            for w in 0..16 {
                let store = store.clone();
                workers.push(tokio::spawn(async move {
                    let worker = format!("worker-{w}");
                    let mut mine = Vec::new();
                    while let Some(c) =
                        store.claim(&worker, &[JobKind::Capture], LEASE).await.unwrap()
                    {
                        mine.push(c.id);
                    }
                    (worker, mine)
                }));
            }
            let mut seen = HashSet::new();
            for w in workers {
                let (worker, mine) = w.await.unwrap();
                for id in mine {
                    assert!(seen.insert(id), "{id} claimed twice");
                    let job = store.get(id, t).await.unwrap();
                    assert_eq!(job.lease_owner.as_deref(), Some(worker.as_str()));
                    assert_eq!(job.attempts, 1);
                }
            }
            assert_eq!(seen, queued, "every job claimed exactly once");
            assert_eq!(store.queue_depth().await.unwrap().running, u64::from(JOBS));
        }
    }

    dual_test! {
        async fn an_expired_lease_is_reclaimed_and_the_old_worker_is_refused(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            let short = Duration::from_millis(600);
            store.claim("w1", &[JobKind::Capture], short).await.unwrap().unwrap();
            assert!(store.claim("w2", &[JobKind::Capture], LEASE).await.unwrap().is_none());
            tokio::time::sleep(Duration::from_millis(800)).await;
            // Expired but not yet reclaimed: still w1's, so its heartbeat renews it.
            assert!(matches!(
                store.heartbeat(id, "w1", None).await.unwrap(),
                HeartbeatOutcome::Renewed { .. }
            ));
            assert!(store.claim("w2", &[JobKind::Capture], LEASE).await.unwrap().is_none());
            tokio::time::sleep(Duration::from_millis(800)).await;

            let c = store.claim("w2", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            assert_eq!((c.id, c.attempt), (id, 2));
            assert_eq!(store.heartbeat(id, "w1", None).await.unwrap(), HeartbeatOutcome::LeaseLost);
            assert_eq!(
                store.save_checkpoint(id, "w1", "checkpoints/x").await.unwrap(),
                LeaseOutcome::LeaseLost
            );
            assert_eq!(store.release(id, "w1").await.unwrap(), LeaseOutcome::LeaseLost);
            assert_eq!(store.fail(id, "w1", "late").await.unwrap(), FailOutcome::LeaseLost);
            assert_eq!(
                store.complete(id, "w1", &JobResult::Material(material(1))).await.unwrap(),
                CompleteOutcome::LeaseLost
            );
            assert!(store.get(id, t).await.unwrap().checkpoint_key.is_none());
            let done = store.complete(id, "w2", &JobResult::Material(material(2))).await.unwrap();
            assert!(matches!(done, CompleteOutcome::Stored(_)));
            // w1 finishing after w2 learns the job is done, and nothing more is stored.
            let late = store.complete(id, "w1", &JobResult::Material(material(1))).await.unwrap();
            assert!(matches!(late, CompleteOutcome::AlreadyDone(_)));
            assert_eq!(
                ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM materials").await,
                1
            );
        }
    }

    dual_test! {
        async fn a_lease_lost_on_the_last_attempt_fails_the_job(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let mut job = capture(t, 1);
            job.max_attempts = Some(1);
            let id = store.enqueue(&job).await.unwrap();
            store
                .claim("w1", &[JobKind::Capture], Duration::from_millis(100))
                .await
                .unwrap()
                .unwrap();
            tokio::time::sleep(Duration::from_millis(250)).await;
            assert!(store.claim("w2", &[JobKind::Capture], LEASE).await.unwrap().is_none());
            let j = store.get(id, t).await.unwrap();
            assert_eq!(j.state, JobState::Failed);
            assert!(j.error.unwrap().contains("lease expired on attempt 1 of 1"));
            assert_eq!(store.heartbeat(id, "w1", None).await.unwrap(), HeartbeatOutcome::LeaseLost);
        }
    }

    dual_test! {
        async fn failures_retry_with_backoff_then_fail_with_the_reason(ctx: Ctx) {
            let store = ctx
                .open_with(StoreConfig {
                    retry_base: Duration::from_millis(500),
                    retry_cap: Duration::from_millis(700),
                    ..StoreConfig::default()
                })
                .await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            let kinds = [JobKind::Capture];

            store.claim("w1", &kinds, LEASE).await.unwrap().unwrap();
            let first = store.fail(id, "w1", "boom 1").await.unwrap();
            assert_eq!(first, FailOutcome::Retrying { attempts: 1, delay: Duration::from_millis(500) });
            let j = store.get(id, t).await.unwrap();
            assert_eq!((j.state, j.error.as_deref(), j.lease_owner), (JobState::Queued, Some("boom 1"), None));
            let wait = j.run_after - j.updated_at;
            assert!((450..=550).contains(&wait.num_milliseconds()), "backoff {wait}");
            assert!(store.claim("w2", &kinds, LEASE).await.unwrap().is_none(), "claimed during backoff");
            tokio::time::sleep(Duration::from_millis(650)).await;

            let c = store.claim("w2", &kinds, LEASE).await.unwrap().unwrap();
            assert_eq!(c.attempt, 2);
            let second = store.fail(id, "w2", "boom 2").await.unwrap();
            // 500 ms · 2 = 1000 ms, capped at 700 ms.
            assert_eq!(second, FailOutcome::Retrying { attempts: 2, delay: Duration::from_millis(700) });
            assert!(store.claim("w3", &kinds, LEASE).await.unwrap().is_none());
            tokio::time::sleep(Duration::from_millis(850)).await;

            let c = store.claim("w3", &kinds, LEASE).await.unwrap().unwrap();
            assert_eq!(c.attempt, 3);
            assert_eq!(store.fail(id, "w3", "boom 3: out of memory").await.unwrap(), FailOutcome::Failed);
            let j = store.get(id, t).await.unwrap();
            assert_eq!(j.state, JobState::Failed);
            assert_eq!(j.error.as_deref(), Some("boom 3: out of memory"));
            assert_eq!(j.attempts, 3);
            assert!(j.finished_at.is_some());
            tokio::time::sleep(Duration::from_millis(500)).await;
            assert!(store.claim("w3", &kinds, LEASE).await.unwrap().is_none());

            // A permanent failure does not retry, and long reasons are bounded.
            let id2 = store.enqueue(&capture(t, 2)).await.unwrap();
            store.claim("w1", &kinds, LEASE).await.unwrap().unwrap();
            let long = "x".repeat(10 * MAX_ERROR_LEN);
            assert_eq!(store.fail_permanently(id2, "w1", &long).await.unwrap(), FailOutcome::Failed);
            let j2 = store.get(id2, t).await.unwrap();
            assert_eq!(j2.state, JobState::Failed);
            assert!(j2.error.unwrap().len() < 2 * MAX_ERROR_LEN);
        }
    }

    dual_test! {
        async fn cancellation_is_seen_by_the_heartbeat(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let other = tenant(&store, "globex").await;
            let kinds = [JobKind::Capture];
            let running = store.enqueue(&capture(t, 1)).await.unwrap();
            store.claim("w1", &kinds, LEASE).await.unwrap().unwrap();
            assert!(matches!(store.cancel(running, other).await, Err(StoreError::NotFound)));
            assert_eq!(store.cancel(running, t).await.unwrap(), CancelOutcome::Cancelled);
            assert_eq!(store.heartbeat(running, "w1", None).await.unwrap(), HeartbeatOutcome::Cancelled);
            assert_eq!(
                store.complete(running, "w1", &JobResult::Material(material(1))).await.unwrap(),
                CompleteOutcome::Cancelled
            );
            assert_eq!(store.fail(running, "w1", "stopped").await.unwrap(), FailOutcome::Cancelled);
            assert_eq!(store.get(running, t).await.unwrap().state, JobState::Cancelled);
            assert_eq!(
                store.cancel(running, t).await.unwrap(),
                CancelOutcome::AlreadyFinished(JobState::Cancelled)
            );
            assert_eq!(ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM materials").await, 0);

            // A queued job cancelled before any worker saw it is never claimed.
            let queued = store.enqueue(&capture(t, 2)).await.unwrap();
            assert_eq!(store.cancel(queued, t).await.unwrap(), CancelOutcome::Cancelled);
            assert!(store.claim("w2", &kinds, LEASE).await.unwrap().is_none());
            assert_eq!(store.queue_depth().await.unwrap(), QueueDepth::default());

            // Cancelling a finished job changes nothing.
            let done = store.enqueue(&capture(t, 3)).await.unwrap();
            store.claim("w3", &kinds, LEASE).await.unwrap().unwrap();
            store.complete(done, "w3", &JobResult::Object("renders/x.png".into())).await.unwrap();
            assert_eq!(
                store.cancel(done, t).await.unwrap(),
                CancelOutcome::AlreadyFinished(JobState::Succeeded)
            );
        }
    }

    dual_test! {
        async fn completing_twice_stores_one_result(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            store.claim("w1", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            // Many completions at once (a retried RPC, a duplicate message): one wins.
            let mut tasks = Vec::new();
            for n in 0..8u8 {
                let store = store.clone();
                tasks.push(tokio::spawn(async move {
                    store.complete(id, "w1", &JobResult::Material(material(n))).await.unwrap()
                }));
            }
            let mut stored = Vec::new();
            let mut already = Vec::new();
            for task in tasks {
                match task.await.unwrap() {
                    CompleteOutcome::Stored(out) => stored.push(out),
                    CompleteOutcome::AlreadyDone(out) => already.push(out),
                    other => panic!("unexpected {other:?}"),
                }
            }
            assert_eq!(stored.len(), 1, "exactly one completion stores");
            assert_eq!(already.len(), 7);
            assert!(already.iter().all(|o| *o == stored[0]));
            assert_eq!(store.get(id, t).await.unwrap().output, Some(stored[0].clone()));
            assert_eq!(ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM materials").await, 1);
            assert_eq!(
                store.complete(id, "w1", &JobResult::Material(material(9))).await.unwrap(),
                CompleteOutcome::AlreadyDone(stored[0].clone())
            );
        }
    }

    dual_test! {
        async fn a_full_queue_refuses_with_a_typed_error(ctx: Ctx) {
            let store = ctx
                .open_with(StoreConfig {
                    max_queue_len: 5,
                    max_tenant_queue_len: 3,
                    ..StoreConfig::default()
                })
                .await;
            let a = tenant(&store, "acme").await;
            let b = tenant(&store, "globex").await;
            for n in 0..3 {
                store.enqueue(&capture(a, n)).await.unwrap();
            }
            assert!(matches!(
                store.enqueue(&capture(a, 9)).await,
                Err(StoreError::QueueFull { scope: QueueScope::Tenant, limit: 3 })
            ));
            store.enqueue(&capture(b, 0)).await.unwrap();
            store.enqueue(&capture(b, 1)).await.unwrap();
            assert!(matches!(
                store.enqueue(&capture(b, 2)).await,
                Err(StoreError::QueueFull { scope: QueueScope::Global, limit: 5 })
            ));
            // Finishing a job makes room.
            let c = store.claim("w", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            store.complete(c.id, "w", &JobResult::Material(material(1))).await.unwrap();
            store.enqueue(&capture(b, 3)).await.unwrap();

            // Under concurrency the limit still holds exactly.
            let fresh = ctx
                .open_with(StoreConfig { max_queue_len: 12, ..StoreConfig::default() })
                .await;
            let mut tasks = Vec::new();
            for n in 0..30 {
                let store = fresh.clone();
                tasks.push(tokio::spawn(async move { store.enqueue(&capture(b, n)).await }));
            }
            let (mut ok, mut full) = (0, 0);
            for task in tasks {
                match task.await.unwrap() {
                    Ok(_) => ok += 1,
                    Err(StoreError::QueueFull { .. }) => full += 1,
                    Err(e) => panic!("unexpected {e}"),
                }
            }
            // 5 live jobs before, so 7 more fit.
            assert_eq!((ok, full), (7, 23));
            let depth = fresh.queue_depth().await.unwrap();
            assert_eq!(depth.queued + depth.running, 12);
        }
    }

    dual_test! {
        async fn a_checkpoint_is_visible_to_the_next_claimer(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            let kinds = [JobKind::Capture];
            store.claim("w1", &kinds, Duration::from_millis(200)).await.unwrap().unwrap();
            let progress = Progress { iteration: 10, total: 20, loss: Some(0.3), eta_seconds: None, preview: None };
            store.heartbeat(id, "w1", Some(&progress)).await.unwrap();
            assert_eq!(
                store.save_checkpoint(id, "w1", "checkpoints/job/10").await.unwrap(),
                LeaseOutcome::Applied
            );
            // w1 dies; after its lease w2 resumes from the checkpoint.
            tokio::time::sleep(Duration::from_millis(350)).await;
            let c = store.claim("w2", &kinds, LEASE).await.unwrap().unwrap();
            assert_eq!(c.checkpoint_key.as_deref(), Some("checkpoints/job/10"));
            assert_eq!(c.progress, Some(progress));
            assert_eq!(c.attempt, 2);

            // Graceful shutdown hands it back without spending an attempt.
            assert_eq!(store.release(id, "w2").await.unwrap(), LeaseOutcome::Applied);
            let j = store.get(id, t).await.unwrap();
            assert_eq!((j.state, j.attempts, j.lease_owner), (JobState::Queued, 1, None));
            let c = store.claim("w3", &kinds, LEASE).await.unwrap().unwrap();
            assert_eq!(c.attempt, 2);
            assert_eq!(c.checkpoint_key.as_deref(), Some("checkpoints/job/10"));
            assert!(matches!(
                store.save_checkpoint(id, "w3", "").await,
                Err(StoreError::Invalid(_))
            ));
        }
    }

    dual_test! {
        async fn previews_are_stored_only_for_the_holder_shown_at_once_and_trimmed(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let id = store.enqueue(&capture(t, 1)).await.unwrap();
            store.claim("w1", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            let progress = Progress { iteration: 5, total: 20, loss: Some(0.5), eta_seconds: None, preview: None };
            let preview = |i: u32| NewPreview { material: material(i as u8), level: 0, resolution: 64, iteration: i };
            // Not the holder: nothing stored.
            assert_eq!(store.publish_preview(id, "w2", &preview(1), progress).await.unwrap(), None);
            assert!(store.list_previews(id, t).await.unwrap().is_empty());
            let p = store.publish_preview(id, "w1", &preview(5), progress).await.unwrap().unwrap();
            assert_eq!((p.level, p.resolution, p.iteration), (0, 64, 5));
            // The job shows it without a heartbeat; the material is readable, a preview.
            assert_eq!(store.get(id, t).await.unwrap().progress.and_then(|p| p.preview), Some(p));
            let m = store.get_material(p.material, t).await.unwrap();
            assert_eq!((m.preview_of, m.source_job), (Some(id), None));
            assert_eq!(m.blob, material(5).blob);
            // A later heartbeat without one keeps what the worker sends (the worker resends it).
            let with = Progress { preview: Some(p), ..progress };
            store.heartbeat(id, "w1", Some(&with)).await.unwrap();
            assert_eq!(store.get(id, t).await.unwrap().progress, Some(with));
            // At most MAX_PREVIEWS_PER_JOB are kept: the newest.
            for i in 0..MAX_PREVIEWS_PER_JOB + 3 {
                store.publish_preview(id, "w1", &preview(10 + i), progress).await.unwrap().unwrap();
            }
            let kept = store.list_previews(id, t).await.unwrap();
            assert_eq!(kept.len(), MAX_PREVIEWS_PER_JOB as usize);
            assert!(kept.iter().all(|m| m.blob[0] >= 13), "the oldest went first");
            let other = tenant(&store, "other").await;
            assert!(store.list_previews(id, other).await.unwrap().is_empty());
            // A preview with a parent is refused; after the job ends none are stored.
            let bad = NewPreview { material: MaterialInput { parent: Some(p.material), ..material(1) }, ..preview(1) };
            assert!(matches!(store.publish_preview(id, "w1", &bad, progress).await, Err(StoreError::Invalid(_))));
            store.complete(id, "w1", &JobResult::Material(material(9))).await.unwrap();
            assert_eq!(store.publish_preview(id, "w1", &preview(99), progress).await.unwrap(), None);
            assert_eq!(store.list_previews(id, t).await.unwrap().len(), MAX_PREVIEWS_PER_JOB as usize);
        }
    }

    dual_test! {
        async fn dedupe_keys_join_the_live_job(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let other = tenant(&store, "globex").await;
            let render = |tenant| NewJob {
                dedupe_key: Some("render:m1:albedo-4096-png".into()),
                ..NewJob::new(tenant, JobKind::Render, serde_json::json!({"size": 4096}))
            };
            let first = store.enqueue(&render(t)).await.unwrap();
            assert_eq!(store.enqueue(&render(t)).await.unwrap(), first);
            assert_ne!(store.enqueue(&render(other)).await.unwrap(), first);
            let c = store.claim("gpu", &[JobKind::Render], LEASE).await.unwrap().unwrap();
            assert_eq!(c.id, first);
            assert_eq!(store.enqueue(&render(t)).await.unwrap(), first, "running counts as live");
            store.complete(first, "gpu", &JobResult::Object("renders/m1/a.png".into())).await.unwrap();
            assert_eq!(
                store.get(first, t).await.unwrap().output,
                Some(JobOutput::Object("renders/m1/a.png".into()))
            );
            assert_ne!(store.enqueue(&render(t)).await.unwrap(), first, "a finished job is not joined");
        }
    }

    dual_test! {
        async fn bad_queue_input_is_refused(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let mut big = capture(t, 1);
            big.payload = serde_json::json!({"x": "y".repeat(MAX_PAYLOAD_BYTES)});
            assert!(matches!(store.enqueue(&big).await, Err(StoreError::Invalid(_))));
            let mut zero = capture(t, 1);
            zero.max_attempts = Some(0);
            assert!(matches!(store.enqueue(&zero).await, Err(StoreError::Invalid(_))));
            let kinds = [JobKind::Capture];
            assert!(store.claim("", &kinds, LEASE).await.is_err());
            assert!(store.claim("w", &[], LEASE).await.is_err());
            assert!(store.claim("w", &kinds, Duration::ZERO).await.is_err());
            assert!(store.claim("w", &kinds, MAX_LEASE * 2).await.is_err());
            let p = Progress { iteration: 1, total: 1, loss: Some(f64::NAN), eta_seconds: None, preview: None };
            assert!(store.heartbeat(JobId::new(), "w", Some(&p)).await.is_err());
            assert!(matches!(
                store.heartbeat(JobId::new(), "w", None).await,
                Err(StoreError::NotFound)
            ));
            assert!(matches!(
                store.complete(JobId::new(), "w", &JobResult::Object("k".into())).await,
                Err(StoreError::NotFound)
            ));
            assert_eq!(store.queue_depth().await.unwrap(), QueueDepth::default());
        }
    }

    dual_test! {
        async fn finished_jobs_are_purged_after_their_age(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let done = store.enqueue(&capture(t, 1)).await.unwrap();
            store.claim("w", &[JobKind::Capture], LEASE).await.unwrap().unwrap();
            let CompleteOutcome::Stored(JobOutput::Material(m)) =
                store.complete(done, "w", &JobResult::Material(material(1))).await.unwrap()
            else {
                panic!("not stored");
            };
            let live = store.enqueue(&capture(t, 2)).await.unwrap();
            assert_eq!(store.purge_finished(Duration::from_secs(3600)).await.unwrap(), 0);
            tokio::time::sleep(Duration::from_millis(50)).await;
            assert_eq!(store.purge_finished(Duration::from_millis(10)).await.unwrap(), 1);
            assert!(matches!(store.get(done, t).await, Err(StoreError::NotFound)));
            assert!(store.get(live, t).await.is_ok());
            assert!(store.get_material(m, t).await.is_ok(), "materials outlive their jobs");
        }
    }
}

mod tenancy {
    use super::*;

    dual_test! {
        async fn other_tenants_see_not_found(ctx: Ctx) {
            let store = ctx.open().await;
            let a = tenant(&store, "acme").await;
            let b = tenant(&store, "globex").await;
            let job = store.enqueue(&capture(a, 1)).await.unwrap();
            assert!(matches!(store.get(job, b).await, Err(StoreError::NotFound)));
            assert!(matches!(store.cancel(job, b).await, Err(StoreError::NotFound)));
            assert_eq!(store.get(job, a).await.unwrap().state, JobState::Queued);

            let m = store.insert_material(a, &material(5)).await.unwrap();
            assert!(matches!(store.get_material(m, b).await, Err(StoreError::NotFound)));
            assert!(matches!(store.delete_material(m, b).await, Err(StoreError::NotFound)));
            let render = NewRender {
                variant: "albedo-512-png".into(),
                object_key: "renders/x.png".into(),
                etag: "abc".into(),
                content_type: "image/png".into(),
                bytes: 10,
            };
            assert!(matches!(store.put_render(b, m, &render).await, Err(StoreError::NotFound)));
            store.put_render(a, m, &render).await.unwrap();
            assert!(store.get_render(b, m, "albedo-512-png").await.unwrap().is_none());
            assert!(store.list_renders(b, m).await.unwrap().is_empty());
            assert_eq!(store.get_material(m, a).await.unwrap().blob, vec![5; 1000]);
        }
    }
}

mod materials {
    use super::*;

    dual_test! {
        async fn materials_and_their_render_index_round_trip(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let max = MaterialInput { blob: vec![1; MAX_MATERIAL_BLOB_BYTES], ..material(0) };
            let m = store.insert_material(t, &max).await.unwrap();
            let got = store.get_material(m, t).await.unwrap();
            assert_eq!(got.blob.len(), MAX_MATERIAL_BLOB_BYTES);
            assert_eq!(got.source_job, None);
            let too_big = MaterialInput { blob: vec![1; MAX_MATERIAL_BLOB_BYTES + 1], ..material(0) };
            assert!(matches!(
                store.insert_material(t, &too_big).await,
                Err(StoreError::BlobTooLarge { .. })
            ));

            let mut render = NewRender {
                variant: "normal-4096-png16-gl".into(),
                object_key: "renders/a".into(),
                etag: "e1".into(),
                content_type: "image/png".into(),
                bytes: 123,
            };
            assert!(store.get_render(t, m, &render.variant).await.unwrap().is_none());
            store.put_render(t, m, &render).await.unwrap();
            render.object_key = "renders/b".into();
            render.etag = "e2".into();
            store.put_render(t, m, &render).await.unwrap();
            let entry = store.get_render(t, m, &render.variant).await.unwrap().unwrap();
            assert_eq!((entry.material, &entry.render), (m, &render));
            assert_eq!(store.list_renders(t, m).await.unwrap().len(), 1);

            store.delete_material(m, t).await.unwrap();
            assert!(matches!(store.get_material(m, t).await, Err(StoreError::NotFound)));
            assert_eq!(ctx.count("SELECT CAST(COUNT(*) AS BIGINT) FROM renders").await, 0);
        }
    }
}

mod lineage {
    use super::*;

    fn edit(tenant: TenantId, parent: MaterialId) -> NewJob {
        let payload = EditJob {
            parent,
            photo_key: photo_key(tenant, &"ab".repeat(32)),
            edits: vec!["2=bricks:rows=8".into()],
            pattern_images: vec![],
            guides: vec![GuideRef {
                map: "albedo".into(),
                sha256: "cd".repeat(32),
                object_key: guide_key(tenant, &"cd".repeat(32)),
            }],
            iterations: 50,
        };
        NewJob::new(
            tenant,
            JobKind::Edit,
            serde_json::to_value(payload).unwrap(),
        )
    }

    fn child(tag: u8, parent: MaterialId) -> MaterialInput {
        MaterialInput {
            parent: Some(parent),
            ..material(tag)
        }
    }

    dual_test! {
        async fn an_edit_job_runs_like_a_capture_and_its_material_names_the_parent(ctx: Ctx) {
            let store = ctx.open().await;
            let t = tenant(&store, "acme").await;
            let parent = store.insert_material(t, &material(1)).await.unwrap();
            let id = store.enqueue(&edit(t, parent)).await.unwrap();
            let job = store.get(id, t).await.unwrap();
            assert_eq!(job.kind, JobKind::Edit);
            let payload: EditJob = serde_json::from_value(job.payload).unwrap();
            assert_eq!((payload.parent, payload.iterations), (parent, 50));

            // Claimed only by workers that take edits.
            assert!(store.claim("w1", &[JobKind::Capture, JobKind::Render], LEASE).await.unwrap().is_none());
            let c = store.claim("w1", &[JobKind::Capture, JobKind::Edit], LEASE).await.unwrap().unwrap();
            assert_eq!((c.id, c.kind, c.attempt), (id, JobKind::Edit, 1));
            let progress = Progress { iteration: 10, total: 50, loss: Some(0.3), eta_seconds: Some(1.0), preview: None };
            assert!(matches!(
                store.heartbeat(id, "w1", Some(&progress)).await.unwrap(),
                HeartbeatOutcome::Renewed { .. }
            ));
            assert_eq!(store.get(id, t).await.unwrap().progress, Some(progress));
            assert_eq!(
                store.save_checkpoint(id, "w1", "checkpoints/edit-1").await.unwrap(),
                LeaseOutcome::Applied
            );
            // A released edit resumes from its checkpoint.
            assert_eq!(store.release(id, "w1").await.unwrap(), LeaseOutcome::Applied);
            let c = store.claim("w2", &[JobKind::Edit], LEASE).await.unwrap().unwrap();
            assert_eq!(c.checkpoint_key.as_deref(), Some("checkpoints/edit-1"));

            let done = store.complete(id, "w2", &JobResult::Material(child(2, parent))).await.unwrap();
            let CompleteOutcome::Stored(JobOutput::Material(mid)) = done else {
                panic!("not stored: {done:?}");
            };
            let m = store.get_material(mid, t).await.unwrap();
            assert_eq!((m.parent, m.source_job), (Some(parent), Some(id)));
            // The parent never changes.
            let p = store.get_material(parent, t).await.unwrap();
            assert_eq!((p.parent, p.blob), (None, vec![1; 1000]));
            let kids = store.list_children(parent, t, 10).await.unwrap();
            assert_eq!(kids.iter().map(|k| k.id).collect::<Vec<_>>(), vec![mid]);

            // Cancelling a queued edit works as for captures.
            let other = store.enqueue(&edit(t, parent)).await.unwrap();
            assert_eq!(store.cancel(other, t).await.unwrap(), CancelOutcome::Cancelled);
            assert!(store.claim("w1", &[JobKind::Edit], LEASE).await.unwrap().is_none());
        }
    }

    dual_test! {
        async fn children_are_listed_oldest_first_per_tenant(ctx: Ctx) {
            let store = ctx.open().await;
            let a = tenant(&store, "acme").await;
            let b = tenant(&store, "globex").await;
            let parent = store.insert_material(a, &material(1)).await.unwrap();
            assert!(store.list_children(parent, a, 100).await.unwrap().is_empty());
            let mut kids = Vec::new();
            for tag in 2..6 {
                kids.push(store.insert_material(a, &child(tag, parent)).await.unwrap());
            }
            // A grandchild is its own parent's child, not the root's.
            let grandchild = store.insert_material(a, &child(9, kids[0])).await.unwrap();
            let listed: Vec<MaterialId> = store
                .list_children(parent, a, 100)
                .await
                .unwrap()
                .iter()
                .map(|m| m.id)
                .collect();
            assert_eq!(listed, kids);
            let first_two = store.list_children(parent, a, 2).await.unwrap();
            assert_eq!(first_two.iter().map(|m| m.id).collect::<Vec<_>>(), kids[..2]);
            assert_eq!(first_two[0].parent, Some(parent));
            assert_eq!(store.list_children(kids[0], a, 100).await.unwrap()[0].id, grandchild);

            // Another tenant sees neither the parent nor its children, and cannot adopt it.
            assert!(matches!(store.list_children(parent, b, 100).await, Err(StoreError::NotFound)));
            assert!(matches!(
                store.list_children(MaterialId::new(), a, 100).await,
                Err(StoreError::NotFound)
            ));
            assert!(matches!(
                store.insert_material(b, &child(7, parent)).await,
                Err(StoreError::NotFound)
            ));
            assert!(matches!(
                store.insert_material(a, &child(7, MaterialId::new())).await,
                Err(StoreError::NotFound)
            ));
            for limit in [0, MAX_LIST_LIMIT + 1] {
                assert!(matches!(
                    store.list_children(parent, a, limit).await,
                    Err(StoreError::Invalid(_))
                ));
            }

            // Deleting the parent leaves its children, without a parent.
            store.delete_material(parent, a).await.unwrap();
            assert_eq!(store.get_material(kids[1], a).await.unwrap().parent, None);
            assert_eq!(store.get_material(grandchild, a).await.unwrap().parent, Some(kids[0]));
        }
    }

    dual_test! {
        async fn an_edit_result_keeps_to_its_tenant(ctx: Ctx) {
            let store = ctx.open().await;
            let a = tenant(&store, "acme").await;
            let b = tenant(&store, "globex").await;
            let theirs = store.insert_material(b, &material(1)).await.unwrap();
            let mine = store.insert_material(a, &material(1)).await.unwrap();
            // A job of tenant a whose result names b's material is refused and stores nothing.
            let id = store.enqueue(&edit(a, mine)).await.unwrap();
            store.claim("w", &[JobKind::Edit], LEASE).await.unwrap().unwrap();
            assert!(matches!(
                store.complete(id, "w", &JobResult::Material(child(2, theirs))).await,
                Err(StoreError::Invalid(_))
            ));
            assert!(store.list_children(theirs, b, 10).await.unwrap().is_empty());
            // A parent deleted while the edit ran leaves the result without one.
            store.delete_material(mine, a).await.unwrap();
            let done = store.complete(id, "w", &JobResult::Material(child(2, mine))).await.unwrap();
            let CompleteOutcome::Stored(JobOutput::Material(mid)) = done else {
                panic!("not stored: {done:?}");
            };
            assert_eq!(store.get_material(mid, a).await.unwrap().parent, None);
        }
    }
}

mod idempotency {
    use super::*;

    dual_test! {
        async fn an_idempotency_key_returns_the_same_job_or_a_conflict(ctx: Ctx) {
            let store = ctx.open().await;
            let a = tenant(&store, "acme").await;
            let b = tenant(&store, "globex").await;
            let h1 = request_hash(&[b"photo bytes", b"{\"iterations\":20}"]);
            let h2 = request_hash(&[b"other photo", b"{\"iterations\":20}"]);
            let first = store.enqueue_idempotent(&capture(a, 1), "key-1", &h1).await.unwrap();
            assert!(!first.replayed);
            let again = store.enqueue_idempotent(&capture(a, 1), "key-1", &h1).await.unwrap();
            assert_eq!(again, Enqueued { id: first.id, replayed: true });
            match store.enqueue_idempotent(&capture(a, 2), "key-1", &h2).await {
                Err(StoreError::IdempotencyConflict { job }) => assert_eq!(job, first.id),
                other => panic!("expected a conflict, got {other:?}"),
            }
            // Keys are per tenant.
            let theirs = store.enqueue_idempotent(&capture(b, 1), "key-1", &h1).await.unwrap();
            assert!(!theirs.replayed && theirs.id != first.id);
            assert_eq!(store.queue_depth().await.unwrap().queued, 2);

            // Concurrent duplicates resolve to one job.
            let mut tasks = Vec::new();
            for _ in 0..12 {
                let store = store.clone();
                let h = h2.clone();
                tasks.push(tokio::spawn(async move {
                    store.enqueue_idempotent(&capture(a, 3), "key-2", &h).await.unwrap()
                }));
            }
            let mut ids = HashSet::new();
            let mut fresh = 0;
            for task in tasks {
                let e = task.await.unwrap();
                ids.insert(e.id);
                fresh += usize::from(!e.replayed);
            }
            assert_eq!((ids.len(), fresh), (1, 1));
            assert_eq!(store.queue_depth().await.unwrap().queued, 3);
            assert!(matches!(
                store.enqueue_idempotent(&capture(a, 1), "", &h1).await,
                Err(StoreError::Invalid(_))
            ));
        }
    }

    dual_test! {
        async fn idempotency_keys_expire(ctx: Ctx) {
            let store = ctx
                .open_with(StoreConfig {
                    idempotency_ttl: Duration::from_millis(200),
                    ..StoreConfig::default()
                })
                .await;
            let t = tenant(&store, "acme").await;
            let h = request_hash(&[b"x"]);
            let first = store.enqueue_idempotent(&capture(t, 1), "k", &h).await.unwrap();
            tokio::time::sleep(Duration::from_millis(300)).await;
            let later = store.enqueue_idempotent(&capture(t, 1), "k", &h).await.unwrap();
            assert!(!later.replayed);
            assert_ne!(later.id, first.id);
        }
    }
}

mod objects {
    use super::*;

    async fn round_trip(storage: &ObjectStorage) {
        let photo: Vec<u8> = (0..200_000u32).map(|i| (i * 7 % 251) as u8).collect();
        assert!(!storage.exists("uploads/a/photo.jpg").await.unwrap());
        storage
            .put("uploads/a/photo.jpg", photo.clone())
            .await
            .unwrap();
        assert!(storage.exists("uploads/a/photo.jpg").await.unwrap());
        assert_eq!(
            storage.size("uploads/a/photo.jpg").await.unwrap(),
            Some(photo.len() as u64)
        );
        assert_eq!(storage.get("uploads/a/photo.jpg").await.unwrap(), photo);
        assert!(matches!(
            storage.get_bounded("uploads/a/photo.jpg", 1000).await,
            Err(ObjectError::TooLarge { .. })
        ));
        storage
            .put("uploads/a/photo.jpg", b"replaced".to_vec())
            .await
            .unwrap();
        assert_eq!(
            storage.get("uploads/a/photo.jpg").await.unwrap(),
            b"replaced"
        );
        storage.delete("uploads/a/photo.jpg").await.unwrap();
        storage.delete("uploads/a/photo.jpg").await.unwrap();
        assert!(matches!(
            storage.get("uploads/a/photo.jpg").await,
            Err(ObjectError::NotFound(_))
        ));
        assert!(matches!(
            storage.put("../escape", vec![1]).await,
            Err(ObjectError::InvalidKey { .. })
        ));
    }

    #[tokio::test]
    async fn local_storage_round_trips_in_a_created_folder() {
        let dir = tempfile::tempdir().unwrap();
        let folder = dir.path().join("not/yet/there");
        let plain = ObjectStorage::open(folder.to_str().unwrap()).unwrap();
        round_trip(&plain).await;
        plain.put("k/v", b"on disk".to_vec()).await.unwrap();
        assert_eq!(std::fs::read(folder.join("k/v")).unwrap(), b"on disk");
        let url = ObjectStorage::open(&format!("file://{}", folder.display())).unwrap();
        assert_eq!(url.get("k/v").await.unwrap(), b"on disk");
        assert!(url.describe().starts_with("file://"));
    }

    /// A `moto_server` child process, killed when dropped.
    struct Moto(std::process::Child);

    impl Drop for Moto {
        fn drop(&mut self) {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }

    /// Creates `bucket` with a raw unsigned HTTP request (moto does not check signatures).
    async fn create_bucket(port: u16, bucket: &str) -> std::io::Result<String> {
        use tokio::io::{AsyncReadExt, AsyncWriteExt};
        let mut s = tokio::net::TcpStream::connect(("127.0.0.1", port)).await?;
        let req = format!(
            "PUT /{bucket} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"
        );
        s.write_all(req.as_bytes()).await?;
        let mut answer = String::new();
        s.read_to_string(&mut answer).await?;
        Ok(answer)
    }

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn s3_storage_round_trips_against_moto() {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .unwrap();
        let child = std::process::Command::new("moto_server")
            .args(["-H", "127.0.0.1", "-p", &port.to_string()])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn();
        let _moto = match child {
            Ok(c) => Moto(c),
            Err(e) => {
                let why = format!("cannot start moto_server ({e}); pip install 'moto[server]'");
                swatch_testkit::unavailable(Need::S3, why);
                return;
            }
        };
        let mut up = false;
        for _ in 0..100 {
            if tokio::net::TcpStream::connect(("127.0.0.1", port))
                .await
                .is_ok()
            {
                up = true;
                break;
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        if !up {
            let why = format!("moto_server did not listen on port {port} within 10 s");
            swatch_testkit::unavailable(Need::S3, why);
            return;
        }
        let answer = create_bucket(port, "swatch-test").await.unwrap();
        assert!(
            answer.starts_with("HTTP/1.1 200"),
            "bucket creation: {answer}"
        );
        let config = S3Config {
            endpoint: Some(format!("http://127.0.0.1:{port}")),
            access_key_id: Some("testing".into()),
            secret_access_key: Some("testing".into()),
            region: Some("us-east-1".into()),
            ..S3Config::default()
        };
        let storage = match ObjectStorage::open_with("s3://swatch-test", &config) {
            Err(ObjectError::S3Disabled) => {
                swatch_testkit::unavailable(Need::S3, "built without the `s3` feature");
                return;
            }
            other => other.unwrap(),
        };
        round_trip(&storage).await;
        // A prefix keeps objects under it.
        let prefixed = ObjectStorage::open_with("s3://swatch-test/tenant-a", &config).unwrap();
        prefixed.put("x", b"1".to_vec()).await.unwrap();
        assert_eq!(storage.get("tenant-a/x").await.unwrap(), b"1");
        assert!(!storage.exists("x").await.unwrap());
    }
}
