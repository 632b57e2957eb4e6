//! # swatch-worker
//!
//! Queue workers of the Swatch service. A [`Worker`] claims jobs from the durable queue of
//! [`swatch_store::Store`] under a lease, runs them and stores exactly one result:
//!
//! * **capture** jobs ([`swatch_store::CaptureJob`]): the photo and any user pattern images
//!   are read from object storage, the optimiser's capture recipe
//!   ([`swatch_optim::capture::run`]) fits the prior on the engine the device choice gives
//!   ([`swatch_gpu::engines::EngineChoice`]), and the material blob plus metadata is stored with
//!   [`swatch_store::Store::complete`]. Every [`WorkerConfig::checkpoint_every`] iterations the
//!   optimisation state goes to `checkpoints/<job id>.json` ([`checkpoint_key`]); a job
//!   claimed with a checkpoint resumes from it and ends bit-identical to an uninterrupted run
//!   (same thread count).
//! * **render** jobs ([`swatch_store::RenderJob`]): one map of a stored material, synthesised
//!   on the worker's device and encoded ([`swatch_gpu::engines::draw_on`], the same
//!   [`swatch_core::maps::MapRequest`] the API parses), written to the job's object key and
//!   indexed with a strong ETag.
//!
//! The optimisation is CPU-bound and runs on a blocking thread (inside the worker's rayon
//! pool when [`WorkerConfig::threads`] is set). A supervisor renews the lease every
//! [`WorkerConfig::heartbeat`] with the progress, writes the checkpoints the compute task
//! hands over, and stops the task when the job is cancelled or the lease is lost.
//!
//! # Use
//!
//! ```no_run
//! # async fn demo() -> Result<(), swatch_worker::WorkerError> {
//! use swatch_worker::{VggSource, Worker, WorkerConfig};
//! let config = WorkerConfig::new("sqlite://swatch.db", "/var/lib/swatch/objects",
//!     VggSource::File("vgg16-hed.safetensors".into()));
//! let worker = Worker::new(config).await?;
//! worker.run(async { let _ = tokio::signal::ctrl_c().await; }).await?;
//! # Ok(()) }
//! ```
//!
//! An embedding server shares its store: [`Worker::with_store`], and hears of every job's end
//! through [`Worker::set_observer`] (its metrics). Tests drain the queue one job at a time
//! with [`Worker::try_execute_one`].
//!
//! # API
//!
//! * [`WorkerConfig::new`]`(database_url, storage_url, VggSource)` with public fields
//!   `worker_id`, `device` ([`Device`]: `Auto | Cpu | Gpu`), `kinds`, `lease`, `heartbeat`,
//!   `checkpoint_every`, `poll_interval`, `vgg` ([`VggSource`]: `File(PathBuf) | Random {
//!   seed, widths }`), `threads`, `starts`, `gpu_precision`; [`WorkerConfig::validate`];
//!   [`default_worker_id`].
//! * [`Worker::new`]`(config).await`, [`Worker::with_store`]`(config, store, storage).await`,
//!   [`Worker::set_observer`], [`Worker::run`]`(self, shutdown: impl Future).await`,
//!   [`Worker::try_execute_one`]`(&self).await -> Result<`[`ExecutionOutcome`]`, `[`WorkerError`]`>`,
//!   [`Worker::request_shutdown`], [`Worker::is_shutting_down`], [`Worker::id`],
//!   [`Worker::store`], [`Worker::storage`], [`Worker::config`].
//! * Checkpoints: [`checkpoint_key`]`(job) = "checkpoints/<job id>.json"`, [`Checkpoint`].
//! * With the `test-hooks` feature (this crate's tests only): crash simulation,
//!   `Worker::simulate_crash_after_checkpoints` and `ExecutionOutcome::Abandoned`.
//!
//! Material metadata written by captures: `class`, `patterns` (the `--patterns` syntax),
//! `pattern_images`, `resolution`, `iterations`, `seed`, `loss` (`{total, td, l1}`), `engine`,
//! `seconds`, `resumed_from`, `attempt`, `history` (at most [`MAX_HISTORY_POINTS`] records
//! `{iteration, total, td, l1}`), `blob_bytes`.
//!
//! # Shutdown
//!
//! When the future given to [`Worker::run`] completes (or [`Worker::request_shutdown`] is
//! called) the worker stops claiming; a running capture stops at its next progress report,
//! writes a checkpoint and [`swatch_store::Store::release`]s the job (no attempt burnt); a
//! running render, which cannot be interrupted, finishes first.
//!
//! # Failures
//!
//! A job whose input can never succeed (bad photo, parameters, patterns, missing objects) is
//! failed permanently with a reason; environment failures (database, storage, a crashed task)
//! are failed with retry and backoff, up to the job's attempts.
#![deny(missing_docs)]

mod capture;
mod checkpoint;
mod config;
mod edit_job;
mod error;
mod observer;
mod render_job;
mod supervise;

use std::future::Future;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};

use swatch_optim::Vgg;
use swatch_optim::vgg::VggArch;
use swatch_store::{
    ClaimedJob, CompleteOutcome, FailOutcome, JobId, JobKind, JobOutput, LeaseOutcome,
    ObjectStorage, Store,
};
use tokio::sync::Notify;
use tracing::Instrument;

pub use capture::{MAX_HISTORY_POINTS, subsample};
pub use checkpoint::{Checkpoint, CheckpointError, MAX_CHECKPOINT_BYTES, checkpoint_key};
pub use config::{
    DEFAULT_CHECKPOINT_EVERY, DEFAULT_HEARTBEAT, DEFAULT_LEASE, DEFAULT_POLL_INTERVAL,
    DEFAULT_PREVIEW_EVERY, MAX_THREADS, VggSource, WorkerConfig, default_worker_id,
};
pub use error::WorkerError;
pub use observer::{JobObserver, JobReport};
/// The device choice of [`WorkerConfig::device`] (the one the optimiser crate defines).
pub use swatch_optim::engine::Device;

use error::JobError;
use supervise::StopReason;

/// How one claimed job ended, as [`Worker::try_execute_one`] reports it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExecutionOutcome {
    /// Nothing was claimable (or the worker is shutting down and claims nothing).
    Idle,
    /// The job succeeded and this is its stored result (possibly stored by an earlier run).
    Succeeded {
        /// The job.
        job: JobId,
        /// Its result.
        output: JobOutput,
    },
    /// The attempt failed; `retrying` says whether the job went back to the queue.
    Failed {
        /// The job.
        job: JobId,
        /// Why.
        reason: String,
        /// True when it will be retried after a backoff.
        retrying: bool,
    },
    /// The tenant cancelled the job while it ran; nothing stored.
    Cancelled {
        /// The job.
        job: JobId,
    },
    /// Another worker holds the job now (this one's lease expired); nothing stored.
    LeaseLost {
        /// The job.
        job: JobId,
    },
    /// Shutdown: the job was handed back to the queue (with a checkpoint for captures).
    Released {
        /// The job.
        job: JobId,
    },
    /// Crash simulation (`Worker::simulate_crash_after_checkpoints`): the worker walked away
    /// after a checkpoint, leaving the job to its lease.
    #[cfg(feature = "test-hooks")]
    Abandoned {
        /// The job.
        job: JobId,
    },
}

impl ExecutionOutcome {
    /// The job it concerns (none when idle).
    pub fn job(&self) -> Option<JobId> {
        match self {
            ExecutionOutcome::Idle => None,
            ExecutionOutcome::Succeeded { job, .. }
            | ExecutionOutcome::Failed { job, .. }
            | ExecutionOutcome::Cancelled { job }
            | ExecutionOutcome::LeaseLost { job }
            | ExecutionOutcome::Released { job } => Some(*job),
            #[cfg(feature = "test-hooks")]
            ExecutionOutcome::Abandoned { job } => Some(*job),
        }
    }

    /// A short name for logs and metrics: `idle`, `succeeded`, `retrying`, `failed`,
    /// `cancelled`, `lease_lost`, `released`.
    pub fn name(&self) -> &'static str {
        match self {
            ExecutionOutcome::Idle => "idle",
            ExecutionOutcome::Succeeded { .. } => "succeeded",
            ExecutionOutcome::Failed { retrying: true, .. } => "retrying",
            ExecutionOutcome::Failed { .. } => "failed",
            ExecutionOutcome::Cancelled { .. } => "cancelled",
            ExecutionOutcome::LeaseLost { .. } => "lease_lost",
            ExecutionOutcome::Released { .. } => "released",
            #[cfg(feature = "test-hooks")]
            ExecutionOutcome::Abandoned { .. } => "abandoned",
        }
    }
}

/// How a job module ended, before the queue is told.
pub(crate) enum Step {
    /// Store this result (a capture also says how fast it ran).
    Complete {
        /// The result.
        result: swatch_store::JobResult,
        /// Optimisation iterations per second, for captures.
        iterations_per_second: Option<f64>,
    },
    /// Stopped from outside (cancelled, lease lost, crash simulation).
    Stopped(StopReason),
    /// Shutdown: write this checkpoint (captures) and hand the job back.
    Release(Option<Box<Checkpoint>>),
}

/// What the worker's tasks share.
pub(crate) struct Inner {
    pub(crate) config: WorkerConfig,
    pub(crate) store: Store,
    pub(crate) storage: ObjectStorage,
    pub(crate) vgg: Arc<Vgg<f32>>,
    pool: Option<rayon::ThreadPool>,
    shutdown: AtomicBool,
    wake: Notify,
    /// Who hears of every job's end (the embedding server's metrics), once set.
    observer: OnceLock<Arc<dyn JobObserver>>,
    /// Crash simulation: abandon a capture after this many checkpoints (0 = never).
    #[cfg(feature = "test-hooks")]
    abandon_after: std::sync::atomic::AtomicU32,
}

impl Inner {
    /// True once shutdown was requested.
    pub(crate) fn shutting_down(&self) -> bool {
        self.shutdown.load(Ordering::SeqCst)
    }

    /// The crash-simulation threshold, if set.
    #[cfg(feature = "test-hooks")]
    pub(crate) fn abandon_after(&self) -> Option<u32> {
        Some(self.abandon_after.load(Ordering::SeqCst)).filter(|&n| n > 0)
    }

    /// Runs `f` in the worker's compute pool (or the global one).
    pub(crate) fn in_pool<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(p) => p.install(f),
            None => f(),
        }
    }
}

/// A queue worker. Cheap to clone (clones share the store, the VGG and the shutdown flag).
#[derive(Clone)]
pub struct Worker {
    inner: Arc<Inner>,
}

impl std::fmt::Debug for Worker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Worker")
            .field("id", &self.inner.config.worker_id)
            .field("device", &self.inner.config.device)
            .field("kinds", &self.inner.config.kinds)
            .finish()
    }
}

/// Loads the VGG the configuration names (on a blocking thread: the file is tens of MB).
async fn load_vgg(source: &VggSource) -> Result<Arc<Vgg<f32>>, WorkerError> {
    match source.clone() {
        VggSource::Random { seed, widths } => {
            Ok(Arc::new(Vgg::random(VggArch::Vgg16, seed, widths)))
        }
        VggSource::File(path) => {
            let shown = path.display().to_string();
            tokio::task::spawn_blocking(move || Vgg::<f32>::load_safetensors(&path))
                .await
                .map_err(|e| WorkerError::Task(e.to_string()))?
                .map(Arc::new)
                .map_err(|source| WorkerError::Weights {
                    path: shown,
                    source,
                })
        }
    }
}

impl Worker {
    /// Opens the database (applying migrations) and object storage the configuration names,
    /// loads the VGG and starts the compute pool.
    pub async fn new(config: WorkerConfig) -> Result<Self, WorkerError> {
        config.validate()?;
        if !swatch_gpu::engines::device_available(config.device) {
            return Err(WorkerError::GpuUnavailable);
        }
        let store = Store::open(&config.database_url).await?;
        let storage = ObjectStorage::open(&config.storage_url)?;
        Self::with_store(config, store, storage).await
    }

    /// A worker over an already open store and storage (the server's in-process worker);
    /// `database_url` and `storage_url` of `config` are then only shown in logs.
    pub async fn with_store(
        config: WorkerConfig,
        store: Store,
        storage: ObjectStorage,
    ) -> Result<Self, WorkerError> {
        config.validate()?;
        if !swatch_gpu::engines::device_available(config.device) {
            return Err(WorkerError::GpuUnavailable);
        }
        let vgg = load_vgg(&config.vgg).await?;
        let pool = match config.threads {
            Some(n) => Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .thread_name(|i| format!("swatch-compute-{i}"))
                    .build()
                    .map_err(|e| WorkerError::ThreadPool(e.to_string()))?,
            ),
            None => None,
        };
        tracing::info!(
            worker = %config.worker_id,
            device = %config.device,
            kinds = ?config.kinds,
            storage = storage.describe(),
            "worker ready"
        );
        Ok(Self {
            inner: Arc::new(Inner {
                config,
                store,
                storage,
                vgg,
                pool,
                shutdown: AtomicBool::new(false),
                wake: Notify::new(),
                observer: OnceLock::new(),
                #[cfg(feature = "test-hooks")]
                abandon_after: std::sync::atomic::AtomicU32::new(0),
            }),
        })
    }

    /// This worker's lease-owner id.
    pub fn id(&self) -> &str {
        &self.inner.config.worker_id
    }

    /// Its configuration.
    pub fn config(&self) -> &WorkerConfig {
        &self.inner.config
    }

    /// The store it works on.
    pub fn store(&self) -> &Store {
        &self.inner.store
    }

    /// The object storage it reads and writes.
    pub fn storage(&self) -> &ObjectStorage {
        &self.inner.storage
    }

    /// Asks the worker (and every clone) to stop claiming and hand back a running capture.
    pub fn request_shutdown(&self) {
        self.inner.shutdown.store(true, Ordering::SeqCst);
        self.inner.wake.notify_waiters();
    }

    /// True once shutdown was requested.
    pub fn is_shutting_down(&self) -> bool {
        self.inner.shutting_down()
    }

    /// Sets who hears of every job's end, on this worker and its clones; `false` when one was
    /// set before (it stays).
    pub fn set_observer(&self, observer: Arc<dyn JobObserver>) -> bool {
        self.inner.observer.set(observer).is_ok()
    }

    /// Testing aid for crash recovery: after its `n`-th saved checkpoint a capture stops and
    /// the worker walks away (no heartbeat, result, failure or release), as a killed process
    /// would; the job comes back when its lease expires. `0` turns it off.
    #[cfg(feature = "test-hooks")]
    pub fn simulate_crash_after_checkpoints(&self, n: u32) {
        self.inner.abandon_after.store(n, Ordering::SeqCst);
    }

    /// Claims jobs and runs them until `shutdown` completes, then stops claiming, hands a
    /// running capture back with a checkpoint and returns. Sleeps
    /// [`WorkerConfig::poll_interval`] while the queue is empty and backs off (up to 30 s)
    /// while the database is unavailable.
    pub async fn run<F: Future>(self, shutdown: F) -> Result<(), WorkerError> {
        let mut shutdown = std::pin::pin!(shutdown);
        let mut fired = false;
        let mut backoff = Duration::ZERO;
        tracing::info!(worker = %self.id(), "worker running");
        while !self.is_shutting_down() {
            let outcome = {
                let exec = self.try_execute_one();
                let mut exec = std::pin::pin!(exec);
                loop {
                    tokio::select! {
                        r = &mut exec => break r,
                        _ = &mut shutdown, if !fired => {
                            fired = true;
                            tracing::info!("shutdown requested");
                            self.request_shutdown();
                        }
                    }
                }
            };
            let pause = match outcome {
                Ok(ExecutionOutcome::Idle) => {
                    backoff = Duration::ZERO;
                    self.inner.config.poll_interval
                }
                Ok(_) => {
                    backoff = Duration::ZERO;
                    continue;
                }
                Err(e) => {
                    backoff =
                        (backoff * 2).clamp(Duration::from_millis(500), Duration::from_secs(30));
                    tracing::error!(error = %e, retry_in = ?backoff, "worker step failed");
                    backoff
                }
            };
            // Registered before the flag is read, so a shutdown request cannot slip between.
            let mut woken = std::pin::pin!(self.inner.wake.notified());
            woken.as_mut().enable();
            if self.is_shutting_down() {
                break;
            }
            tokio::select! {
                _ = tokio::time::sleep(pause) => {}
                _ = woken => {}
                _ = &mut shutdown, if !fired => {
                    fired = true;
                    tracing::info!("shutdown requested");
                    self.request_shutdown();
                }
            }
        }
        tracing::info!(worker = %self.id(), "worker stopped");
        Ok(())
    }

    /// Claims one job and runs it to its end; [`ExecutionOutcome::Idle`] when none is
    /// claimable or shutdown was requested. `Err` only when the queue itself failed (claim,
    /// or recording the outcome); the job's own failures are in the outcome.
    pub async fn try_execute_one(&self) -> Result<ExecutionOutcome, WorkerError> {
        if self.is_shutting_down() {
            return Ok(ExecutionOutcome::Idle);
        }
        let cfg = &self.inner.config;
        let Some(claimed) = self
            .inner
            .store
            .claim(&cfg.worker_id, &cfg.kinds, cfg.lease)
            .await?
        else {
            return Ok(ExecutionOutcome::Idle);
        };
        let span = tracing::info_span!(
            "job",
            job_id = %claimed.id,
            kind = claimed.kind.as_str(),
            attempt = claimed.attempt
        );
        self.execute(claimed).instrument(span).await
    }

    async fn execute(&self, claimed: ClaimedJob) -> Result<ExecutionOutcome, WorkerError> {
        let started = Instant::now();
        tracing::info!(resume = claimed.checkpoint_key.is_some(), "job claimed");
        let step = match claimed.kind {
            JobKind::Capture => capture::execute(&self.inner, &claimed).await,
            JobKind::Edit => edit_job::execute(&self.inner, &claimed).await,
            JobKind::Render => render_job::execute(&self.inner, &claimed).await,
        };
        let rate = match &step {
            Ok(Step::Complete {
                iterations_per_second,
                ..
            }) => *iterations_per_second,
            _ => None,
        };
        let outcome = self.finish(&claimed, step).await;
        let seconds = started.elapsed().as_secs_f64();
        match &outcome {
            Ok(o) => {
                tracing::info!(outcome = ?o, seconds, "job ended");
                if let Some(observer) = self.inner.observer.get() {
                    let succeeded = matches!(o, ExecutionOutcome::Succeeded { .. });
                    observer.job_finished(&JobReport {
                        kind: claimed.kind,
                        outcome: o,
                        seconds,
                        iterations_per_second: rate.filter(|_| succeeded),
                    });
                }
            }
            Err(e) => tracing::error!(error = %e, "could not record the job's outcome"),
        }
        outcome
    }

    /// Tells the queue how the job ended.
    async fn finish(
        &self,
        claimed: &ClaimedJob,
        step: Result<Step, JobError>,
    ) -> Result<ExecutionOutcome, WorkerError> {
        let (inner, job) = (&self.inner, claimed.id);
        let worker = inner.config.worker_id.as_str();
        // Captures and edits checkpoint; renders do not.
        let is_capture = claimed.kind.optimises();
        match step {
            Ok(Step::Complete { result, .. }) => {
                match inner.store.complete(job, worker, &result).await {
                    Ok(CompleteOutcome::Stored(output) | CompleteOutcome::AlreadyDone(output)) => {
                        if is_capture {
                            self.drop_checkpoint(job).await;
                        }
                        Ok(ExecutionOutcome::Succeeded { job, output })
                    }
                    Ok(CompleteOutcome::Cancelled) => Ok(ExecutionOutcome::Cancelled { job }),
                    Ok(CompleteOutcome::LeaseLost) => Ok(ExecutionOutcome::LeaseLost { job }),
                    Err(e) => {
                        self.record_failure(claimed, JobError::from_store("storing the result", e))
                            .await
                    }
                }
            }
            Ok(Step::Stopped(StopReason::Cancelled)) => {
                if is_capture {
                    self.drop_checkpoint(job).await;
                }
                Ok(ExecutionOutcome::Cancelled { job })
            }
            Ok(Step::Stopped(StopReason::LeaseLost)) => Ok(ExecutionOutcome::LeaseLost { job }),
            #[cfg(feature = "test-hooks")]
            Ok(Step::Stopped(StopReason::Abandon)) => Ok(ExecutionOutcome::Abandoned { job }),
            Ok(Step::Release(checkpoint)) => {
                if let Some(c) = checkpoint {
                    match supervise::store_checkpoint(inner, &c).await {
                        Ok(LeaseOutcome::Applied) => {
                            tracing::info!(
                                iteration = c.state.iteration(),
                                "checkpoint saved for hand-back"
                            );
                        }
                        Ok(LeaseOutcome::LeaseLost) => return Ok(self.lost(job).await),
                        // The last periodic checkpoint (if any) still stands.
                        Err(e) => tracing::warn!(error = %e, "final checkpoint failed"),
                    }
                }
                match inner.store.release(job, worker).await? {
                    LeaseOutcome::Applied => Ok(ExecutionOutcome::Released { job }),
                    LeaseOutcome::LeaseLost => Ok(self.lost(job).await),
                }
            }
            Err(e) => self.record_failure(claimed, e).await,
        }
    }

    /// Records a failed attempt: permanent failures end the job, transient ones retry.
    async fn record_failure(
        &self,
        claimed: &ClaimedJob,
        error: JobError,
    ) -> Result<ExecutionOutcome, WorkerError> {
        let (inner, job) = (&self.inner, claimed.id);
        let worker = inner.config.worker_id.as_str();
        match error {
            JobError::Permanent(reason) => {
                tracing::warn!(%reason, "job failed permanently");
                let outcome = inner.store.fail_permanently(job, worker, &reason).await?;
                if claimed.kind.optimises() && outcome == FailOutcome::Failed {
                    self.drop_checkpoint(job).await;
                }
                Ok(failed(job, reason, outcome))
            }
            JobError::Transient(reason) => {
                tracing::warn!(%reason, "job attempt failed");
                let outcome = inner.store.fail(job, worker, &reason).await?;
                Ok(failed(job, reason, outcome))
            }
        }
    }

    /// The outcome for a job this worker found it no longer holds.
    async fn lost(&self, job: JobId) -> ExecutionOutcome {
        match supervise::why_lost(&self.inner, job).await {
            StopReason::Cancelled => {
                self.drop_checkpoint(job).await;
                ExecutionOutcome::Cancelled { job }
            }
            _ => ExecutionOutcome::LeaseLost { job },
        }
    }

    /// Deletes a finished capture's checkpoint; a leftover one only wastes space.
    async fn drop_checkpoint(&self, job: JobId) {
        if let Err(e) = self.inner.storage.delete(&checkpoint_key(job)).await {
            tracing::warn!(error = %e, "could not delete the checkpoint");
        }
    }
}

fn failed(job: JobId, reason: String, outcome: FailOutcome) -> ExecutionOutcome {
    match outcome {
        FailOutcome::Retrying { .. } => ExecutionOutcome::Failed {
            job,
            reason,
            retrying: true,
        },
        FailOutcome::Failed => ExecutionOutcome::Failed {
            job,
            reason,
            retrying: false,
        },
        FailOutcome::Cancelled => ExecutionOutcome::Cancelled { job },
        FailOutcome::LeaseLost => ExecutionOutcome::LeaseLost { job },
    }
}
