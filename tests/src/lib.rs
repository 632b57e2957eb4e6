//! Harness of the end-to-end tests: it builds and starts the real `swatch-server` and
//! `swatch-worker` binaries as child processes on loopback, with a temporary data directory
//! and a fresh database (SQLite file, or a new PostgreSQL database at 127.0.0.1:5432), and
//! kills them when dropped.
//!
//! Binaries: `env!("CARGO_BIN_EXE_...")` only names binaries of the crate under test, so
//! [`binaries`] runs `cargo build -p swatch-server -p swatch-worker` once per test process
//! (cargo no longer holds the build lock while tests run) and takes them from
//! `$CARGO_TARGET_DIR/debug` (else the workspace's `target/debug`). Set
//! `SWATCH_E2E_NO_BUILD=1` to use binaries already built there.
#![deny(missing_docs)]

use std::io::{BufRead, BufReader, Cursor};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use futures_util::StreamExt;
use reqwest::Client;
use reqwest::multipart::{Form, Part};
use sqlx::{AssertSqlSafe, Connection};
use swatch_testkit::Need;
use tempfile::TempDir;

/// The workspace root (this crate's parent folder).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Paths of the two binaries.
#[derive(Debug, Clone)]
pub struct Binaries {
    /// `swatch-server`.
    pub server: PathBuf,
    /// `swatch-worker`.
    pub worker: PathBuf,
}

fn build_binaries() -> Result<Binaries> {
    let root = workspace_root();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    if std::env::var_os("SWATCH_E2E_NO_BUILD").is_none() {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(&root)
            .args(["build", "-q", "-p", "swatch-server", "-p", "swatch-worker"])
            .env("CARGO_TARGET_DIR", &target)
            .status()
            .context("running cargo build")?;
        if !status.success() {
            bail!("cargo build of swatch-server and swatch-worker failed: {status}");
        }
    }
    let bins = Binaries {
        server: target.join("debug").join("swatch-server"),
        worker: target.join("debug").join("swatch-worker"),
    };
    for b in [&bins.server, &bins.worker] {
        if !b.exists() {
            bail!("{} not found", b.display());
        }
    }
    Ok(bins)
}

/// Builds (once per process) and locates the binaries; panics with the reason if it cannot.
pub fn binaries() -> &'static Binaries {
    static BINS: OnceLock<std::result::Result<Binaries, String>> = OnceLock::new();
    match BINS.get_or_init(|| build_binaries().map_err(|e| format!("{e:#}"))) {
        Ok(b) => b,
        Err(e) => panic!("cannot get the binaries: {e}"),
    }
}

/// The VGG weights from `SWATCH_VGG_WEIGHTS`, or `None` when unset or missing: tests that
/// need a worker then skip, with the reason printed, or fail where the weights are demanded
/// ([`swatch_testkit`]: `CI=true`, `SWATCH_REQUIRE=weights`).
pub fn weights() -> Option<PathBuf> {
    match std::env::var_os("SWATCH_VGG_WEIGHTS").map(PathBuf::from) {
        Some(p) if p.is_file() => Some(p),
        Some(p) => {
            let why = format!("SWATCH_VGG_WEIGHTS={} is not a file", p.display());
            swatch_testkit::unavailable(Need::Weights, why);
            None
        }
        None => {
            let why = "SWATCH_VGG_WEIGHTS is unset (run scripts/test.sh)";
            swatch_testkit::unavailable(Need::Weights, why);
            None
        }
    }
}

/// Which database a test runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DbKind {
    /// A SQLite file in the temp dir.
    Sqlite,
    /// A fresh PostgreSQL database.
    Postgres,
}

/// The admin URL of the test PostgreSQL (`SWATCH_TEST_POSTGRES_URL` overrides).
pub fn postgres_admin_url() -> String {
    std::env::var("SWATCH_TEST_POSTGRES_URL")
        .unwrap_or_else(|_| "postgres://postgres@127.0.0.1:5432/postgres".into())
}

/// A temp dir with the storage folder and (for SQLite) the database; a fresh PostgreSQL
/// database dropped with it.
pub struct Env {
    /// The database URL both processes use.
    pub database_url: String,
    /// The storage folder.
    pub storage: PathBuf,
    /// Where logs and the data dir go.
    pub dir: TempDir,
    pg_name: Option<String>,
}

impl Env {
    /// A new environment, or `None` (reason printed) when PostgreSQL is unreachable; panics
    /// instead where PostgreSQL is demanded ([`swatch_testkit`]: `CI=true`,
    /// `SWATCH_REQUIRE=postgres`).
    pub async fn new(kind: DbKind) -> Option<Env> {
        let dir = tempfile::tempdir().expect("temp dir");
        let storage = dir.path().join("objects");
        match kind {
            DbKind::Sqlite => Some(Env {
                database_url: format!("sqlite://{}/swatch.db?mode=rwc", dir.path().display()),
                storage,
                dir,
                pg_name: None,
            }),
            DbKind::Postgres => {
                let admin = postgres_admin_url();
                let connect = sqlx::postgres::PgConnection::connect(&admin);
                let mut conn = match tokio::time::timeout(Duration::from_secs(5), connect).await {
                    Ok(Ok(c)) => c,
                    Ok(Err(e)) => {
                        let why = format!("PostgreSQL not reachable at {admin}: {e}");
                        swatch_testkit::unavailable(Need::Postgres, why);
                        return None;
                    }
                    Err(_) => {
                        let why = format!("PostgreSQL not reachable at {admin}: timed out");
                        swatch_testkit::unavailable(Need::Postgres, why);
                        return None;
                    }
                };
                let name = format!("swatch_e2e_{}", uuid::Uuid::now_v7().simple());
                sqlx::query(AssertSqlSafe(format!("CREATE DATABASE {name}")))
                    .execute(&mut conn)
                    .await
                    .expect("create the test database");
                let _ = conn.close().await;
                let base = admin.rsplit_once('/').map_or(admin.as_str(), |(b, _)| b);
                Some(Env {
                    database_url: format!("{base}/{name}"),
                    storage,
                    dir,
                    pg_name: Some(name),
                })
            }
        }
    }

    /// A log file path in the temp dir.
    pub fn log(&self, name: &str) -> PathBuf {
        self.dir.path().join(format!("{name}.log"))
    }

    /// Makes an API key for `tenant` with `swatch-server keys create`.
    pub fn create_key(&self, tenant: &str) -> String {
        let out = Command::new(&binaries().server)
            .args(["keys", "create", "--tenant", tenant])
            .args(["--database-url", &self.database_url])
            .env("SWATCH_DATA_DIR", self.dir.path())
            .env_remove("DATABASE_URL")
            .output()
            .expect("run keys create");
        assert!(
            out.status.success(),
            "keys create failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let key = String::from_utf8_lossy(&out.stdout).trim().to_owned();
        assert!(key.starts_with("swk_"), "unexpected key {key:?}");
        key
    }
}

impl Drop for Env {
    fn drop(&mut self) {
        let Some(name) = self.pg_name.take() else {
            return;
        };
        // Drop runs inside the test's runtime: a plain thread with its own runtime may block.
        let admin = postgres_admin_url();
        let _ = std::thread::spawn(move || {
            let rt = tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
                .ok()?;
            rt.block_on(async {
                let mut conn = sqlx::postgres::PgConnection::connect(&admin).await.ok()?;
                let q = format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)");
                let _ = sqlx::query(AssertSqlSafe(q)).execute(&mut conn).await;
                let _ = conn.close().await;
                Some(())
            })
        })
        .join();
    }
}

/// A child process killed (SIGKILL) and reaped on drop.
pub struct Proc {
    child: Option<Child>,
    /// Its log file (stderr).
    pub log: PathBuf,
}

impl Proc {
    /// Its process id.
    pub fn pid(&self) -> u32 {
        self.child.as_ref().map_or(0, Child::id)
    }

    /// `kill -9` and reap.
    pub fn kill9(&mut self) {
        if let Some(mut c) = self.child.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }

    /// SIGTERM, then wait up to `grace` for it to exit (SIGKILL after). Returns whether it
    /// exited by itself in time.
    pub fn terminate(&mut self, grace: Duration) -> bool {
        let Some(mut c) = self.child.take() else {
            return true;
        };
        let _ = Command::new("kill")
            .args(["-TERM", &c.id().to_string()])
            .status();
        let deadline = Instant::now() + grace;
        while Instant::now() < deadline {
            if let Ok(Some(_)) = c.try_wait() {
                return true;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let _ = c.kill();
        let _ = c.wait();
        false
    }

    /// Whether it is still running.
    pub fn alive(&mut self) -> bool {
        self.child
            .as_mut()
            .is_some_and(|c| matches!(c.try_wait(), Ok(None)))
    }

    /// The last `n` bytes of its log, for failure messages.
    pub fn log_tail(&self, n: usize) -> String {
        let s = std::fs::read_to_string(&self.log).unwrap_or_default();
        let start = s.len().saturating_sub(n);
        let start = (start..s.len())
            .find(|&i| s.is_char_boundary(i))
            .unwrap_or(0);
        s[start..].to_owned()
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        self.kill9();
    }
}

/// A running `swatch-server`.
pub struct Server {
    /// The process.
    pub proc: Proc,
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    /// The development key, when this start made one.
    pub dev_key: Option<String>,
}

/// Starts `swatch-server --no-worker` on `127.0.0.1:0` over `env`; waits for its
/// `listening on` line (at most 60 s). `extra` flags are appended.
pub fn start_server(env: &Env, name: &str, extra: &[&str]) -> Server {
    let log = env.log(name);
    let stderr = std::fs::File::create(&log).expect("server log");
    let mut child = Command::new(&binaries().server)
        .args(["--listen", "127.0.0.1:0", "--no-worker"])
        .args(["--database-url", &env.database_url])
        .arg("--storage")
        .arg(&env.storage)
        .args(extra)
        .env("SWATCH_DATA_DIR", env.dir.path())
        .env_remove("DATABASE_URL")
        .env_remove("SWATCH_LISTEN")
        .env_remove("SWATCH_NO_WORKER")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(stderr)
        .spawn()
        .expect("spawn swatch-server");
    let stdout = child.stdout.take().expect("piped stdout");
    let proc = Proc {
        child: Some(child),
        log,
    };
    let (tx, rx) = std::sync::mpsc::channel::<String>();
    // Reads the stdout lines (and keeps draining it so the pipe never fills).
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            let _ = tx.send(line);
        }
    });
    let deadline = Instant::now() + Duration::from_secs(60);
    let mut base = None;
    let mut dev_key = None;
    while Instant::now() < deadline {
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(line) => {
                if let Some(addr) = line.strip_prefix("listening on ") {
                    base = Some(format!("http://{}", addr.trim()));
                } else if let Some((_, key)) = line.split_once("(shown once): ") {
                    dev_key = Some(key.trim().to_owned());
                }
                // The key, when there is one, is the next line: wait briefly for it.
                if base.is_some() {
                    if dev_key.is_none()
                        && let Ok(line) = rx.recv_timeout(Duration::from_millis(500))
                        && let Some((_, key)) = line.split_once("(shown once): ")
                    {
                        dev_key = Some(key.trim().to_owned());
                    }
                    break;
                }
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
            Err(_) => break,
        }
    }
    let Some(base) = base else {
        panic!(
            "swatch-server did not print `listening on`:\n{}",
            proc.log_tail(4000)
        );
    };
    Server {
        proc,
        base,
        dev_key,
    }
}

/// Starts `swatch-worker` over `env` with the weights and `extra` flags (e.g. lease).
pub fn start_worker(env: &Env, name: &str, weights: &Path, extra: &[&str]) -> Proc {
    let log = env.log(name);
    let stderr = std::fs::File::create(&log).expect("worker log");
    let child = Command::new(&binaries().worker)
        .args(["--database-url", &env.database_url])
        .arg("--storage")
        .arg(&env.storage)
        .arg("--weights")
        .arg(weights)
        .args([
            "--device",
            "cpu",
            "--poll-interval",
            "0.2",
            "--worker-id",
            name,
        ])
        .args(extra)
        .env("SWATCH_DATA_DIR", env.dir.path())
        .env_remove("SWATCH_DEVICE")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .expect("spawn swatch-worker");
    Proc {
        child: Some(child),
        log,
    }
}

/// An HTTP client for loopback (no proxy), with a per-request timeout.
pub fn client() -> Client {
    Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(60))
        .build()
        .expect("http client")
}

/// A `w × h` JPEG of a synthetic flash photo: a textured surface with a bright centre.
pub fn flash_jpeg(w: u32, h: u32) -> Vec<u8> {
    let (cx, cy) = (w as f32 / 2.0, h as f32 / 2.0);
    let img = image::RgbImage::from_fn(w, h, |x, y| {
        let d = ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt() / (w as f32);
        let flash = (1.0 - 2.0 * d).clamp(0.2, 1.0);
        let grain = (((x * 7 + y * 13) % 31) as f32 / 31.0) * 0.4 + 0.6;
        let stripe = if (x / 6 + y / 17) % 2 == 0 { 1.0 } else { 0.8 };
        let v = flash * grain * stripe;
        image::Rgb([(v * 200.0) as u8, (v * 140.0) as u8, (v * 90.0) as u8])
    });
    let mut out = Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Jpeg)
        .expect("encode jpeg");
    out.into_inner()
}

/// A PNG whose header claims `w × h` RGB pixels, with a tiny bogus image stream.
pub fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32fast::hash(&body).to_be_bytes());
    }
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(
        &mut out,
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    );
    chunk(&mut out, b"IEND", &[]);
    out
}

/// A capture form: `photo` (with `photo_type`) and the `options` JSON.
pub fn capture_form(photo: &[u8], photo_type: &str, options: &str) -> Form {
    Form::new()
        .part(
            "photo",
            Part::bytes(photo.to_vec())
                .file_name("photo.jpg")
                .mime_str(photo_type)
                .expect("mime"),
        )
        .part(
            "options",
            Part::text(options.to_owned())
                .mime_str("application/json")
                .expect("mime"),
        )
}

/// Submits a capture; returns the status and the JSON body (`Null` if none).
pub async fn submit(
    client: &Client,
    base: &str,
    key: &str,
    form: Form,
) -> Result<(u16, serde_json::Value)> {
    let r = client
        .post(format!("{base}/v1/captures"))
        .bearer_auth(key)
        .multipart(form)
        .send()
        .await?;
    let status = r.status().as_u16();
    let body = r.json().await.unwrap_or(serde_json::Value::Null);
    Ok((status, body))
}

/// `GET path` as JSON with `key`.
pub async fn get_json(
    client: &Client,
    base: &str,
    key: &str,
    path: &str,
) -> Result<(u16, serde_json::Value)> {
    let r = client
        .get(format!("{base}{path}"))
        .bearer_auth(key)
        .send()
        .await?;
    let status = r.status().as_u16();
    let body = r.json().await.unwrap_or(serde_json::Value::Null);
    Ok((status, body))
}

/// Opens `GET /v1/captures/{id}/events` (at most `limit`): the response, once it answered 200
/// with an event stream.
async fn open_events(
    client: &Client,
    base: &str,
    key: &str,
    id: &str,
    limit: Duration,
) -> Result<reqwest::Response> {
    let r = client
        .get(format!("{base}/v1/captures/{id}/events"))
        .bearer_auth(key)
        .timeout(limit)
        .send()
        .await?;
    if r.status().as_u16() != 200 {
        bail!("events answered {}", r.status());
    }
    let ct = r
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_owned();
    if !ct.starts_with("text/event-stream") {
        bail!("events content type {ct:?}");
    }
    Ok(r)
}

/// Follows `GET /v1/captures/{id}/events` until the `done` event (at most `limit`); returns
/// the names of the events seen and the last data.
pub async fn follow_events(
    client: &Client,
    base: &str,
    key: &str,
    id: &str,
    limit: Duration,
) -> Result<(Vec<String>, serde_json::Value)> {
    let r = open_events(client, base, key, id, limit).await?;
    let mut stream = r.bytes_stream();
    let mut buf = String::new();
    let mut names = Vec::new();
    let deadline = tokio::time::Instant::now() + limit;
    loop {
        let chunk = tokio::time::timeout_at(deadline, stream.next())
            .await
            .context("events did not finish in time")?;
        let Some(chunk) = chunk else {
            bail!("event stream ended before `done` (seen {names:?})");
        };
        buf.push_str(&String::from_utf8_lossy(&chunk?));
        while let Some((name, last)) = next_event(&mut buf) {
            names.push(name.clone());
            if name == "done" || name == "error" {
                return Ok((names, last));
            }
        }
    }
}

/// Takes the next complete event off the front of `buf`: (name, JSON data); keep-alive
/// comments are skipped, `None` until a whole event is there.
fn next_event(buf: &mut String) -> Option<(String, serde_json::Value)> {
    while let Some(end) = buf.find("\n\n") {
        let block: String = buf.drain(..end + 2).collect();
        let mut name = "message".to_owned();
        let mut data = String::new();
        for line in block.lines() {
            if let Some(v) = line.strip_prefix("event:") {
                name = v.trim().to_owned();
            } else if let Some(v) = line.strip_prefix("data:") {
                data.push_str(v.trim_start());
            }
        }
        if data.is_empty() {
            continue; // a keep-alive comment
        }
        let value = serde_json::from_str(&data).unwrap_or(serde_json::Value::Null);
        return Some((name, value));
    }
    None
}

/// Opens `GET /v1/captures/{id}/events` and hands every event, (name, JSON data), to the
/// returned channel as it arrives; the channel closes after `done` or `error`, when the
/// stream ends, or after `limit`.
pub async fn event_stream(
    client: &Client,
    base: &str,
    key: &str,
    id: &str,
    limit: Duration,
) -> Result<tokio::sync::mpsc::UnboundedReceiver<(String, serde_json::Value)>> {
    let r = open_events(client, base, key, id, limit).await?;
    let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
    tokio::spawn(async move {
        let mut stream = r.bytes_stream();
        let mut buf = String::new();
        while let Some(Ok(chunk)) = stream.next().await {
            buf.push_str(&String::from_utf8_lossy(&chunk));
            while let Some((name, data)) = next_event(&mut buf) {
                let end = name == "done" || name == "error";
                if tx.send((name, data)).is_err() || end {
                    return;
                }
            }
        }
    });
    Ok(rx)
}

/// Polls `GET /v1/captures/{id}` until `pred` holds (at most `limit`); returns the view.
pub async fn wait_capture(
    client: &Client,
    base: &str,
    key: &str,
    id: &str,
    limit: Duration,
    pred: impl Fn(&serde_json::Value) -> bool,
) -> Result<serde_json::Value> {
    let deadline = Instant::now() + limit;
    let mut last = serde_json::Value::Null;
    while Instant::now() < deadline {
        if let Ok((200, v)) = get_json(client, base, key, &format!("/v1/captures/{id}")).await {
            if pred(&v) {
                return Ok(v);
            }
            last = v;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    bail!("capture {id} did not reach the condition in {limit:?}; last {last}")
}

/// Width, height and channel count of an EXR.
pub fn exr_size(bytes: &[u8]) -> Result<(usize, usize, usize)> {
    use exr::prelude::*;
    if !bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
        bail!("no EXR magic");
    }
    let img = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .non_parallel()
        .from_buffered(Cursor::new(bytes))?;
    let layer = &img.layer_data;
    Ok((layer.size.0, layer.size.1, layer.channel_data.list.len()))
}

/// A valid material blob: the optimiser's seeded initial weights with the stone defaults.
pub fn material_blob(seed: u64) -> Vec<u8> {
    use swatch_core::patterns::{MaterialClass, class_defaults};
    use swatch_core::{Architecture, blob};
    let arch = Architecture::default();
    let state = swatch_optim::engine::initial_state(&arch, seed);
    let material =
        swatch_optim::capture::material(arch, 64, &state, class_defaults(MaterialClass::Stone, 0));
    blob::encode(&material).expect("a valid material encodes")
}

/// `POST /v1/materials` of `bytes` as `content_type`; returns the status and JSON body.
pub async fn import_blob(
    client: &Client,
    base: &str,
    key: &str,
    bytes: Vec<u8>,
    content_type: &str,
) -> Result<(u16, serde_json::Value)> {
    let r = client
        .post(format!("{base}/v1/materials"))
        .bearer_auth(key)
        .header("content-type", content_type)
        .body(bytes)
        .send()
        .await?;
    let status = r.status().as_u16();
    let body = r.json().await.unwrap_or(serde_json::Value::Null);
    Ok((status, body))
}

/// Runs `test` within `limit`, after building the binaries (so the build is not counted).
pub async fn bounded<F: std::future::Future<Output = ()>>(limit: Duration, test: F) {
    tokio::task::block_in_place(binaries);
    if tokio::time::timeout(limit, test).await.is_err() {
        panic!("the test did not finish within {limit:?}");
    }
}
