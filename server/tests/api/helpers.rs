//! `spawn_app()` and typed request helpers and fixtures shared by the API tests.

use std::io::Cursor;
use std::time::Duration;

use reqwest::multipart::Form;
use reqwest::{Client, RequestBuilder, Response, StatusCode};
use swatch_core::patterns::{MaterialClass, class_defaults};
use swatch_core::{Architecture, Material, blob};
use swatch_server::config::{Limits, Settings};
use swatch_server::{AppState, Application, ProblemBody};
use swatch_store::{MaterialId, MaterialInput, StoreConfig, TenantId};
use swatch_worker::{VggSource, Worker, WorkerConfig};
use tempfile::TempDir;
use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;

/// A running server and what tests need to talk to it.
pub struct TestApp {
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    /// The HTTP client.
    pub client: Client,
    /// The development key (tenant `dev`), made at start-up.
    pub key: String,
    /// A key of another tenant.
    pub other_key: String,
    /// The `dev` tenant.
    pub tenant: TenantId,
    /// The server's shared state (store, storage, metrics).
    pub state: AppState,
    /// Cancel to shut the server down.
    pub shutdown: CancellationToken,
    /// The serving task.
    pub server: Option<JoinHandle<std::io::Result<()>>>,
    /// Database and storage folder; removed when the test ends.
    pub _dir: TempDir,
}

/// A server with the default limits and queue sizes.
pub async fn spawn_app() -> TestApp {
    spawn_app_with(StoreConfig::default(), Limits::default()).await
}

/// A server with the given queue configuration and limits.
pub async fn spawn_app_with(store: StoreConfig, limits: Limits) -> TestApp {
    swatch_service::init_logging();
    let dir = tempfile::tempdir().expect("temp dir");
    let settings = Settings {
        listen: "127.0.0.1:0".parse().unwrap(),
        database_url: dir.path().join("swatch.db").display().to_string(),
        storage: dir.path().join("objects").display().to_string(),
        worker: false,
        weights: None,
        store,
        limits,
        signing: Default::default(),
    };
    let app = Application::build(settings).await.expect("server starts");
    let key = app
        .dev_key()
        .expect("a first start makes a development key")
        .to_owned();
    let state = app.state().clone();
    let other_key = state.store.create_key("other").await.unwrap().key;
    let tenant = state.store.authenticate(&key).await.unwrap().unwrap();
    let addr = app.addr();
    let shutdown = app.shutdown_token();
    let server = tokio::spawn(app.run_until_stopped());
    TestApp {
        base: format!("http://{addr}"),
        client: Client::builder()
            .timeout(Duration::from_secs(120))
            .build()
            .unwrap(),
        key,
        other_key,
        tenant,
        state,
        shutdown,
        server: Some(server),
        _dir: dir,
    }
}

impl TestApp {
    /// `GET path` with the development key.
    pub fn get(&self, path: &str) -> RequestBuilder {
        self.client
            .get(format!("{}{path}", self.base))
            .bearer_auth(&self.key)
    }

    /// The JSON body of `GET path` with the development key (whatever the status).
    pub async fn get_json(&self, path: &str) -> serde_json::Value {
        let r = self.get(path).send().await.expect("request sent");
        r.json().await.expect("a JSON body")
    }

    /// `GET path` without a key.
    pub fn get_anonymous(&self, path: &str) -> RequestBuilder {
        self.client.get(format!("{}{path}", self.base))
    }

    /// A request with the development key.
    pub fn request(&self, method: reqwest::Method, path: &str) -> RequestBuilder {
        self.client
            .request(method, format!("{}{path}", self.base))
            .bearer_auth(&self.key)
    }

    /// `POST /v1/captures` of `form` with the development key.
    pub async fn submit(&self, form: Form) -> Response {
        self.request(reqwest::Method::POST, "/v1/captures")
            .multipart(form)
            .send()
            .await
            .expect("request sent")
    }

    /// Submits a small capture of a valid photo and returns its id.
    pub async fn submit_small(&self) -> String {
        let r = self
            .submit(capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS))
            .await;
        assert_eq!(
            r.status(),
            StatusCode::ACCEPTED,
            "{}",
            r.text().await.unwrap()
        );
        let body: serde_json::Value = r.json().await.unwrap();
        body["id"].as_str().unwrap().to_owned()
    }

    /// Stores `material` for the development tenant, as a finished capture would.
    pub async fn insert_material(&self, material: &Material) -> MaterialId {
        let input = MaterialInput {
            blob: blob::encode(material).unwrap(),
            metadata: serde_json::json!({"class": "stone"}),
            loss: Some(0.5),
            parent: None,
        };
        self.state
            .store
            .insert_material(self.tenant, &input)
            .await
            .unwrap()
    }

    /// A worker over the server's store and storage with a tiny random VGG (fast, no weights),
    /// feeding the server's metrics as the in-process worker does (when this build has one).
    pub async fn worker(&self) -> Worker {
        let mut config = WorkerConfig::new(
            "test",
            "test",
            VggSource::Random {
                seed: 1,
                widths: [4; 5],
            },
        );
        config.checkpoint_every = 10;
        let worker =
            Worker::with_store(config, self.state.store.clone(), self.state.objects.clone())
                .await
                .expect("worker starts");
        #[cfg(feature = "embedded-worker")]
        swatch_server::embedded::attach_metrics(&worker, &self.state.metrics);
        worker
    }

    /// The text of `GET /metrics`.
    pub async fn metrics(&self) -> String {
        self.get_anonymous("/metrics")
            .send()
            .await
            .unwrap()
            .text()
            .await
            .unwrap()
    }

    /// Shuts the server down and waits for it to stop.
    pub async fn stop(&mut self) {
        self.shutdown.cancel();
        if let Some(server) = self.server.take() {
            tokio::time::timeout(Duration::from_secs(30), server)
                .await
                .expect("the server stops within 30 s")
                .expect("server task")
                .expect("server ran");
        }
    }
}

/// Options of a job that runs in a second: resolution 64, 20 iterations.
pub const SMALL_OPTIONS: &str = r#"{"class":"stone","resolution":64,"iterations":20,"seed":3}"#;

/// A multipart form with a JPEG photo and options (the end-to-end harness's form).
pub fn capture_form(photo: &[u8], options: &str) -> Form {
    swatch_e2e::capture_form(photo, "image/jpeg", options)
}

/// A `w × h` 8-bit grayscale PNG.
pub fn gray_png(w: u32, h: u32, seed: u8) -> Vec<u8> {
    let img = image::GrayImage::from_fn(w, h, |x, y| image::Luma([(x + y) as u8 ^ seed]));
    let mut out = Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

/// Test photos made as the end-to-end harness makes them: a flash-lit JPEG, and a PNG whose
/// header claims `w × h` RGB pixels.
pub use swatch_e2e::{flash_jpeg, png_claiming};

/// A valid material: the optimiser's seeded initial weights with the stone class defaults.
pub fn test_material() -> Material {
    let arch = Architecture::default();
    let state = swatch_optim::engine::initial_state(&arch, 7);
    swatch_optim::capture::material(arch, 64, &state, class_defaults(MaterialClass::Stone, 0))
}

/// Reads a problem body, checking the media type.
pub async fn problem(r: Response) -> ProblemBody {
    let ct = r
        .headers()
        .get("content-type")
        .map(|v| v.to_str().unwrap().to_owned())
        .unwrap_or_default();
    assert_eq!(ct, "application/problem+json", "status {}", r.status());
    let status = r.status().as_u16();
    let body: ProblemBody = r.json().await.expect("a problem body");
    assert_eq!(body.status, status);
    assert!(!body.title.is_empty() && !body.detail.is_empty());
    body
}

/// Asserts the status and that the answer is a problem; returns it.
pub async fn expect_problem(r: Response, status: StatusCode) -> ProblemBody {
    assert_eq!(r.status(), status, "unexpected status");
    problem(r).await
}
