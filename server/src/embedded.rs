//! The in-process worker of the embedded default configuration, driven here rather than by
//! [`Worker::run`] so that every job it runs feeds this server's metrics (job durations and the
//! capture iteration rate).

use std::time::{Duration, Instant};

use swatch_store::{JobKind, JobOutput, ObjectStorage, Store};
use swatch_worker::{ExecutionOutcome, VggSource, Worker, WorkerConfig, WorkerError};
use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;

use crate::config::Settings;
use crate::metrics::Metrics;

/// Longest pause after the queue failed, doubling from half a second.
const MAX_BACKOFF: Duration = Duration::from_secs(30);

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

/// Runs one job on `worker` (if one is claimable) and records it in `metrics`.
pub async fn execute_one(
    worker: &Worker,
    metrics: &Metrics,
) -> Result<ExecutionOutcome, WorkerError> {
    let started = Instant::now();
    let outcome = worker.try_execute_one().await?;
    record(worker.store(), metrics, &outcome, started.elapsed()).await;
    Ok(outcome)
}

/// Job duration by kind and outcome; for a stored capture, its iterations per second.
async fn record(store: &Store, metrics: &Metrics, outcome: &ExecutionOutcome, took: Duration) {
    let (job, name) = match outcome {
        ExecutionOutcome::Idle => return,
        ExecutionOutcome::Succeeded { job, .. } => (*job, "succeeded"),
        ExecutionOutcome::Failed { job, retrying, .. } => {
            (*job, if *retrying { "retrying" } else { "failed" })
        }
        ExecutionOutcome::Cancelled { job } => (*job, "cancelled"),
        ExecutionOutcome::LeaseLost { job } => (*job, "lease_lost"),
        ExecutionOutcome::Released { job } => (*job, "released"),
        ExecutionOutcome::Abandoned { job } => (*job, "abandoned"),
    };
    let Ok(info) = store.get_unscoped(job).await else {
        metrics.observe_job("unknown", name, took.as_secs_f64(), None);
        return;
    };
    let mut rate = None;
    if let ExecutionOutcome::Succeeded {
        output: JobOutput::Material(m),
        ..
    } = outcome
        && let Ok(material) = store.get_material(*m, info.tenant).await
    {
        // The worker records the optimisation's own time, summed over resumed attempts.
        let meta = &material.metadata;
        let iterations = meta.get("iterations").and_then(|v| v.as_f64());
        let seconds = meta.get("seconds").and_then(|v| v.as_f64());
        if let (Some(i), Some(s)) = (iterations, seconds)
            && s > 0.0
        {
            rate = Some(i / s);
        }
    }
    let kind = match info.kind {
        JobKind::Capture => "capture",
        JobKind::Render => "render",
    };
    metrics.observe_job(kind, name, took.as_secs_f64(), rate);
}

/// Runs `worker` until `shutdown` fires: claims and runs jobs, polls while the queue is empty
/// and backs off while it fails. On shutdown a running capture is handed back with a
/// checkpoint (the worker's own shutdown path) before the task ends.
pub fn spawn(worker: Worker, metrics: Metrics, shutdown: CancellationToken) -> JoinHandle<()> {
    tokio::spawn(async move {
        let poll = worker.config().poll_interval;
        let mut backoff = Duration::ZERO;
        while !worker.is_shutting_down() {
            let outcome = {
                let exec = execute_one(&worker, &metrics);
                let mut exec = std::pin::pin!(exec);
                let mut asked = false;
                loop {
                    tokio::select! {
                        r = &mut exec => break r,
                        _ = shutdown.cancelled(), if !asked => {
                            asked = true;
                            worker.request_shutdown();
                        }
                    }
                }
            };
            let pause = match outcome {
                Ok(ExecutionOutcome::Idle) => {
                    backoff = Duration::ZERO;
                    poll
                }
                Ok(_) => {
                    backoff = Duration::ZERO;
                    continue;
                }
                Err(e) => {
                    backoff = (backoff * 2).clamp(Duration::from_millis(500), MAX_BACKOFF);
                    tracing::error!(error = %e, retry_in = ?backoff, "in-process worker step failed");
                    backoff
                }
            };
            tokio::select! {
                _ = tokio::time::sleep(pause) => {}
                _ = shutdown.cancelled() => worker.request_shutdown(),
            }
        }
        tracing::info!("in-process worker stopped");
    })
}
