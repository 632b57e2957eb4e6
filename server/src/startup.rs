//! Building and running the server: [`Application::build`] opens the store and storage, makes
//! the development key on a first start, and binds the listener (so tests pass port 0 and read
//! the port back); [`Application::run_until_stopped`] serves until the shutdown token fires,
//! lets in-flight requests finish, and stops the in-process worker (built only with the
//! `embedded-worker` feature, on by default).

use std::net::SocketAddr;

use axum::Router;
use swatch_store::{ObjectError, ObjectStorage, Store, StoreError};
use tokio::net::TcpListener;
use tokio_util::sync::CancellationToken;

use crate::config::Settings;
use crate::metrics::Metrics;
use crate::state::AppState;

/// The tenant of the development key made on a first start.
pub const DEV_TENANT: &str = "dev";

/// Why the server could not start.
#[derive(Debug, thiserror::Error)]
pub enum StartupError {
    /// The database could not be opened or migrated.
    #[error("database: {0}")]
    Store(#[from] StoreError),
    /// Object storage could not be opened.
    #[error("storage: {0}")]
    Storage(#[from] ObjectError),
    /// The listener could not be bound.
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        /// The address.
        addr: SocketAddr,
        /// Why.
        source: std::io::Error,
    },
    /// The signing key is unusable.
    #[error("signing key: {0}")]
    SigningKey(#[from] crate::signing::WeakKey),
    /// The metrics registry refused a family.
    #[error("metrics: {0}")]
    Metrics(#[from] prometheus::Error),
}

/// A built server, bound and ready to run.
pub struct Application {
    addr: SocketAddr,
    listener: TcpListener,
    router: Router,
    state: AppState,
    dev_key: Option<String>,
    #[cfg(feature = "embedded-worker")]
    worker: Option<swatch_worker::Worker>,
}

/// Every route, with the common layers.
pub fn app(state: AppState) -> Router {
    crate::middleware::wrap(crate::routes::router(state.clone()), state)
}

impl Application {
    /// Opens the database and storage named in `settings`, then [`Application::build_with`].
    pub async fn build(settings: Settings) -> Result<Self, StartupError> {
        let store = Store::open_with(&settings.database_url, settings.store.clone()).await?;
        let objects = ObjectStorage::open(&settings.storage)?;
        tracing::info!(storage = objects.describe(), "object storage opened");
        Self::build_with(settings, store, objects).await
    }

    /// Builds on an open store and storage: makes the development key if no key exists yet,
    /// builds the in-process worker when `settings.worker` is on (a worker that cannot start,
    /// e.g. without VGG weights, is logged and left out: the API still serves and queues), and
    /// binds `settings.listen`.
    pub async fn build_with(
        settings: Settings,
        store: Store,
        objects: ObjectStorage,
    ) -> Result<Self, StartupError> {
        let signer = settings.signing.signer()?;
        if settings.signing.key.is_none() {
            tracing::warn!(
                "no --signing-key (SWATCH_SIGNING_KEY): signed URLs use a random key of this process and stop working on a restart or on another server"
            );
        }
        let dev_key = if store.has_any_key().await? {
            None
        } else {
            Some(store.create_key(DEV_TENANT).await?.key)
        };
        let listener =
            TcpListener::bind(settings.listen)
                .await
                .map_err(|source| StartupError::Bind {
                    addr: settings.listen,
                    source,
                })?;
        let addr = listener.local_addr().map_err(|source| StartupError::Bind {
            addr: settings.listen,
            source,
        })?;
        #[cfg(feature = "embedded-worker")]
        let worker = if settings.worker {
            match crate::embedded::build(&settings, &store, &objects).await {
                Ok(w) => Some(w),
                Err(e) => {
                    tracing::error!(
                        error = %e,
                        "the in-process worker cannot start; captures wait for a swatch-worker"
                    );
                    None
                }
            }
        } else {
            None
        };
        #[cfg(not(feature = "embedded-worker"))]
        if settings.worker {
            tracing::warn!(
                "this build has no in-process worker (feature `embedded-worker`); captures wait for a swatch-worker"
            );
        }
        let state = AppState::new(
            store,
            objects,
            Metrics::new()?,
            settings.limits.clone(),
            signer,
            CancellationToken::new(),
        );
        Ok(Self {
            addr,
            listener,
            router: app(state.clone()),
            state,
            dev_key,
            #[cfg(feature = "embedded-worker")]
            worker,
        })
    }

    /// The bound address.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The bound port.
    pub fn port(&self) -> u16 {
        self.addr.port()
    }

    /// The development key made by this start, if it made one (print it once).
    pub fn dev_key(&self) -> Option<&str> {
        self.dev_key.as_deref()
    }

    /// The shared state (tests reach the store and storage through it).
    pub fn state(&self) -> &AppState {
        &self.state
    }

    /// Cancel it to shut the server down gracefully.
    pub fn shutdown_token(&self) -> CancellationToken {
        self.state.shutdown.clone()
    }

    /// Serves until the shutdown token is cancelled, then waits for in-flight requests (event
    /// streams end on the same signal) and for the in-process worker to hand back its job.
    pub async fn run_until_stopped(self) -> std::io::Result<()> {
        let token = self.state.shutdown.clone();
        #[cfg(feature = "embedded-worker")]
        let worker = self
            .worker
            .map(|w| crate::embedded::spawn(w, &self.state.metrics, token.child_token()));
        #[cfg(not(feature = "embedded-worker"))]
        let worker: Option<tokio::task::JoinHandle<()>> = None;
        tracing::info!(addr = %self.addr, worker = worker.is_some(), "serving");
        let served = axum::serve(self.listener, self.router)
            .with_graceful_shutdown(token.clone().cancelled_owned())
            .await;
        token.cancel();
        if let Some(worker) = worker
            && let Err(e) = worker.await
        {
            tracing::error!(error = %e, "in-process worker task failed");
        }
        self.state.store.close().await;
        tracing::info!("server stopped");
        served
    }
}
