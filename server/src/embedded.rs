//! The in-process worker of the embedded default configuration (feature `embedded-worker`):
//! a [`Worker`] over the server's own store and storage, run by [`Worker::run`], whose jobs
//! feed this server's metrics (job durations and the capture iteration rate) through its
//! observer hook.

use std::sync::Arc;

use swatch_store::{JobKind, ObjectStorage, Store};
use swatch_worker::{JobObserver, JobReport, VggSource, Worker, WorkerConfig, WorkerError};
use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;

use crate::config::Settings;
use crate::metrics::Metrics;

/// Builds the in-process worker over the server's store and storage (it loads the VGG weights
/// named by `settings.weights`, else the data directory's default).
pub async fn build(
    settings: &Settings,
    store: &Store,
    objects: &ObjectStorage,
) -> Result<Worker, WorkerError> {
    let weights = settings
        .weights
        .clone()
        .unwrap_or_else(swatch_core::paths::default_weights);
    let config = WorkerConfig::new(
        settings.database_url.clone(),
        settings.storage.clone(),
        VggSource::File(weights),
    );
    Worker::with_store(config, store.clone(), objects.clone()).await
}

/// Feeds a worker's finished jobs into a server's metrics.
struct MetricsObserver(Metrics);

impl JobObserver for MetricsObserver {
    fn job_finished(&self, r: &JobReport<'_>) {
        let kind = match r.kind {
            JobKind::Capture => "capture",
            JobKind::Render => "render",
            JobKind::Edit => "edit",
        };
        self.0
            .observe_job(kind, r.outcome.name(), r.seconds, r.iterations_per_second);
    }
}

/// Makes `worker`'s jobs feed `metrics`; `false` when the worker already reports elsewhere.
pub fn attach_metrics(worker: &Worker, metrics: &Metrics) -> bool {
    worker.set_observer(Arc::new(MetricsObserver(metrics.clone())))
}

/// Runs `worker` with [`Worker::run`] until `shutdown` fires, its jobs feeding `metrics`; on
/// shutdown a running capture is handed back with a checkpoint before the task ends.
pub fn spawn(worker: Worker, metrics: &Metrics, shutdown: CancellationToken) -> JoinHandle<()> {
    attach_metrics(&worker, metrics);
    tokio::spawn(async move {
        if let Err(e) = worker.run(shutdown.cancelled_owned()).await {
            tracing::error!(error = %e, "in-process worker failed");
        }
        tracing::info!("in-process worker stopped");
    })
}
