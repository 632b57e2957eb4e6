//! Watching over a job while its compute task runs: heartbeats that renew the lease and report
//! progress, checkpoints handed over by the compute task, and the stop signal back to it.

use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, Ordering};
use std::time::Instant;

use swatch_optim::capture::Control;
use swatch_store::{HeartbeatOutcome, JobId, LeaseOutcome, Preview, Progress};
use tokio::sync::{mpsc, oneshot};
use tokio::task::JoinHandle;

use crate::Inner;
use crate::checkpoint::{Checkpoint, checkpoint_key};

/// Why the compute task was told to stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StopReason {
    /// The tenant cancelled the job.
    Cancelled,
    /// The lease was lost (expired and taken, or unrenewable for longer than the lease).
    LeaseLost,
    /// The crash-simulation hook fired: walk away without a word.
    #[cfg(feature = "test-hooks")]
    Abandon,
}

impl StopReason {
    fn code(self) -> u8 {
        match self {
            StopReason::Cancelled => 1,
            StopReason::LeaseLost => 2,
            #[cfg(feature = "test-hooks")]
            StopReason::Abandon => 3,
        }
    }

    fn from_code(c: u8) -> Option<Self> {
        match c {
            1 => Some(StopReason::Cancelled),
            2 => Some(StopReason::LeaseLost),
            #[cfg(feature = "test-hooks")]
            3 => Some(StopReason::Abandon),
            _ => None,
        }
    }
}

/// State shared between the supervisor (async) and the compute task (a blocking thread).
#[derive(Default)]
pub(crate) struct Shared {
    stop: AtomicU8,
    progress: Mutex<Option<Progress>>,
    /// The latest preview published, reported with every later progress.
    preview: Mutex<Option<Preview>>,
}

impl Shared {
    /// Asks the compute task to stop; the first reason wins.
    pub(crate) fn stop(&self, reason: StopReason) {
        let _ = self
            .stop
            .compare_exchange(0, reason.code(), Ordering::SeqCst, Ordering::SeqCst);
    }

    /// Why it was told to stop, if it was.
    pub(crate) fn stopped(&self) -> Option<StopReason> {
        StopReason::from_code(self.stop.load(Ordering::SeqCst))
    }

    /// Records the latest progress for the next heartbeat.
    pub(crate) fn set_progress(&self, p: Progress) {
        if let Ok(mut g) = self.progress.lock() {
            *g = Some(p);
        }
    }

    /// The latest loss reported, if any.
    pub(crate) fn progress_loss(&self) -> Option<f64> {
        self.progress
            .lock()
            .ok()
            .and_then(|g| g.and_then(|p| p.loss))
    }

    /// Records a published preview: the heartbeats report it from now on.
    pub(crate) fn set_preview(&self, p: Preview) {
        if let Ok(mut g) = self.preview.lock() {
            *g = Some(p);
        }
    }

    /// The progress the next heartbeat reports (with the latest preview).
    pub(crate) fn progress(&self) -> Option<Progress> {
        let preview = self.preview.lock().ok().and_then(|g| *g);
        let mut p = self.progress.lock().ok().and_then(|g| *g)?;
        p.preview = preview.or(p.preview);
        Some(p)
    }
}

/// A checkpoint from the compute task; it waits for the answer (carry on or stop), so that a
/// checkpoint is durable before the optimisation moves past it.
pub(crate) struct CheckpointMsg {
    /// What to store.
    pub(crate) checkpoint: Checkpoint,
    /// Where to answer.
    pub(crate) reply: oneshot::Sender<Control>,
}

/// Writes `checkpoint` to storage and records it on the job; `LeaseLost` if the job is no
/// longer this worker's. Storage or database errors are returned to the caller.
pub(crate) async fn store_checkpoint(
    inner: &Inner,
    checkpoint: &Checkpoint,
) -> Result<LeaseOutcome, String> {
    let key = checkpoint_key(checkpoint.job);
    let bytes = checkpoint.encode().map_err(|e| e.to_string())?;
    inner
        .storage
        .put(&key, bytes)
        .await
        .map_err(|e| format!("writing checkpoint: {e}"))?;
    inner
        .store
        .save_checkpoint(checkpoint.job, &inner.config.worker_id, &key)
        .await
        .map_err(|e| format!("recording checkpoint: {e}"))
}

/// After a lease-guarded update found the job no longer held: was it cancelled, or taken over?
/// (A heartbeat tells them apart without changing anything when the job is not held.)
pub(crate) async fn why_lost(inner: &Inner, job: JobId) -> StopReason {
    match inner
        .store
        .heartbeat(job, &inner.config.worker_id, None)
        .await
    {
        Ok(HeartbeatOutcome::Cancelled) => StopReason::Cancelled,
        _ => StopReason::LeaseLost,
    }
}

/// Runs heartbeats and serves checkpoints until `task` ends; returns its result.
pub(crate) async fn supervise<T>(
    inner: &Inner,
    job: JobId,
    shared: &Shared,
    mut checkpoints: mpsc::Receiver<CheckpointMsg>,
    mut task: JoinHandle<T>,
) -> Result<T, tokio::task::JoinError> {
    let cfg = &inner.config;
    let start = tokio::time::Instant::now() + cfg.heartbeat;
    let mut ticker = tokio::time::interval_at(start, cfg.heartbeat);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut renewed = Instant::now();
    let mut saved = 0u32;
    let mut channel_open = true;
    loop {
        tokio::select! {
            biased;
            msg = checkpoints.recv(), if channel_open => {
                let Some(CheckpointMsg { checkpoint, reply }) = msg else {
                    channel_open = false;
                    continue;
                };
                // The progress goes out before the checkpoint, so the job never shows an
                // iteration behind the state it would resume from.
                beat(inner, job, shared, &mut renewed).await;
                let control = if shared.stopped().is_some() {
                    Control::Stop
                } else {
                    match store_checkpoint(inner, &checkpoint).await {
                    Ok(LeaseOutcome::Applied) => {
                        saved += 1;
                        tracing::debug!(iteration = checkpoint.state.iteration(), saved, "checkpoint saved");
                        #[cfg(feature = "test-hooks")]
                        if inner.abandon_after().is_some_and(|n| saved >= n) {
                            tracing::warn!("crash simulation: abandoning the job after a checkpoint");
                            shared.stop(StopReason::Abandon);
                        }
                        Control::Continue
                    }
                    Ok(LeaseOutcome::LeaseLost) => {
                        shared.stop(why_lost(inner, job).await);
                        Control::Stop
                    }
                    // A failed checkpoint only costs rework after a crash: carry on.
                    Err(e) => {
                        tracing::warn!(error = %e, "checkpoint failed");
                        Control::Continue
                    }
                    }
                };
                let control = if shared.stopped().is_some() { Control::Stop } else { control };
                let _ = reply.send(control);
            }
            res = &mut task => return res,
            _ = ticker.tick() => {
                #[cfg(feature = "test-hooks")]
                if shared.stopped() == Some(StopReason::Abandon) {
                    continue; // a crashed worker sends no more heartbeats
                }
                beat(inner, job, shared, &mut renewed).await;
            }
        }
    }
}

/// One heartbeat with the latest progress: renews the lease, or tells the compute task to
/// stop when the job was cancelled or lost.
async fn beat(inner: &Inner, job: JobId, shared: &Shared, renewed: &mut Instant) {
    let cfg = &inner.config;
    let progress = shared.progress();
    match inner
        .store
        .heartbeat(job, &cfg.worker_id, progress.as_ref())
        .await
    {
        Ok(HeartbeatOutcome::Renewed { .. }) => *renewed = Instant::now(),
        Ok(HeartbeatOutcome::Cancelled) => {
            tracing::info!("job cancelled by its tenant; stopping");
            shared.stop(StopReason::Cancelled);
        }
        Ok(HeartbeatOutcome::LeaseLost) => {
            tracing::warn!("lease lost; stopping");
            shared.stop(StopReason::LeaseLost);
        }
        Err(e) => {
            tracing::warn!(error = %e, "heartbeat failed");
            // Past the lease another worker may have taken the job over.
            if renewed.elapsed() > cfg.lease {
                shared.stop(StopReason::LeaseLost);
            }
        }
    }
}
