//! Capture jobs: the optimiser crate's capture recipe ([`swatch_optim::capture`]) run on a
//! queued job, with checkpoints on the way so that another worker can finish a job whose
//! worker died, exactly as it would have.

use std::sync::Arc;
use std::time::Instant;

use serde_json::json;
use swatch_core::blob;
use swatch_core::limits::MAX_PHOTO_BYTES;
use swatch_core::patterns::{self, ImageInputs, MaterialClass};
use swatch_gpu::engines::EngineChoice;
use swatch_optim::capture::{
    self, CaptureError, CaptureSpec, Captured, Control, Observer, PhotoSource, Prepared, Resume,
};
use swatch_optim::engine::{Engine, EngineError, LossRecord};
use swatch_store::{
    CaptureJob, ClaimedJob, JobResult, MaterialInput, ObjectError, Progress, fetch_pattern_images,
};
use tokio::sync::{mpsc, oneshot};

use crate::checkpoint::{Checkpoint, MAX_CHECKPOINT_BYTES};
use crate::error::JobError;
use crate::supervise::{CheckpointMsg, Shared, supervise};
use crate::{Inner, Step};

/// Most loss-history points kept in a material's metadata.
pub const MAX_HISTORY_POINTS: usize = 200;

/// A validated capture job, with everything fetched that the compute task needs.
struct Fetched {
    job: CaptureJob,
    spec: CaptureSpec,
    images: ImageInputs,
    photo: Vec<u8>,
    resume: Option<Checkpoint>,
}

/// Parses and checks the payload, then fetches the photo, the user images and the checkpoint.
async fn fetch(inner: &Inner, claimed: &ClaimedJob) -> Result<Fetched, JobError> {
    let job: CaptureJob = serde_json::from_value(claimed.payload.clone())
        .map_err(|e| JobError::permanent(format!("invalid capture job: {e}")))?;
    let class: MaterialClass = job
        .class
        .parse()
        .map_err(|e: patterns::UnknownClass| JobError::permanent(e.to_string()))?;
    let patterns = match &job.patterns {
        None => None,
        Some(list) => Some(
            patterns::parse_list(list)
                .map_err(|e| JobError::permanent(format!("patterns: {e}")))?,
        ),
    };
    let spec = CaptureSpec {
        class,
        patterns,
        resolution: job.resolution,
        iterations: job.iterations,
        seed: job.seed,
        starts: inner.config.starts,
    };
    spec.check()
        .map_err(|e| JobError::permanent(e.to_string()))?;
    let images = fetch_pattern_images(
        &inner.storage,
        spec.patterns.as_deref().unwrap_or_default(),
        &job.pattern_images,
    )
    .await
    .map_err(JobError::from_images)?;
    let photo = inner
        .storage
        .get_bounded(&job.photo_key, MAX_PHOTO_BYTES as u64)
        .await
        .map_err(|e| JobError::from_object("photo", e))?;
    let resume = match &claimed.checkpoint_key {
        Some(key) => load_checkpoint(inner, claimed, key, job.iterations).await?,
        None => None,
    };
    Ok(Fetched {
        job,
        spec,
        images,
        photo,
        resume,
    })
}

/// The checkpoint a previous attempt left, if it is usable. An unusable one is not an error:
/// starting over gives the same result, only later.
async fn load_checkpoint(
    inner: &Inner,
    claimed: &ClaimedJob,
    key: &str,
    iterations: u32,
) -> Result<Option<Checkpoint>, JobError> {
    let bytes = match inner.storage.get_bounded(key, MAX_CHECKPOINT_BYTES).await {
        Ok(b) => b,
        Err(
            e @ (ObjectError::NotFound(_)
            | ObjectError::InvalidKey { .. }
            | ObjectError::TooLarge { .. }),
        ) => {
            tracing::warn!(error = %e, "checkpoint unusable; starting over");
            return Ok(None);
        }
        Err(e) => return Err(JobError::transient(format!("reading checkpoint: {e}"))),
    };
    match Checkpoint::decode(&bytes, claimed.id) {
        Ok(c) if c.state.iteration() < u64::from(iterations) => Ok(Some(c)),
        Ok(c) => {
            tracing::warn!(
                step = c.state.iteration(),
                "checkpoint beyond the job's iterations; starting over"
            );
            Ok(None)
        }
        Err(e) => {
            tracing::warn!(error = %e, "checkpoint unusable; starting over");
            Ok(None)
        }
    }
}

fn job_error(e: CaptureError) -> JobError {
    if e.is_permanent() {
        JobError::permanent(e.to_string())
    } else {
        JobError::transient(e.to_string())
    }
}

/// The worker's side of a running capture: progress for the heartbeats, checkpoints handed
/// to the supervisor (which answers once they are durable), and stops from outside.
struct CaptureObserver<'a> {
    inner: &'a Inner,
    id: swatch_store::JobId,
    shared: &'a Shared,
    checkpoints: mpsc::Sender<CheckpointMsg>,
    total: u64,
    every: u64,
    last_checkpoint: u64,
    /// Seconds spent by earlier attempts (a resumed checkpoint's).
    prior_seconds: f64,
    started: Instant,
}

impl CaptureObserver<'_> {
    fn stop_asked(&self) -> bool {
        self.shared.stopped().is_some() || self.inner.shutting_down()
    }
}

impl Observer for CaptureObserver<'_> {
    fn start_tried(&mut self, k: u32, count: u32, loss: f64) -> Control {
        tracing::debug!(start = k, of = count, loss, "start tried");
        self.shared.set_progress(Progress {
            iteration: 0,
            total: self.total as u32,
            loss: Some(loss).filter(|l| l.is_finite()),
            eta_seconds: None,
        });
        if self.stop_asked() {
            Control::Stop
        } else {
            Control::Continue
        }
    }

    fn optimise_from(&mut self, iteration: u64, loss: Option<f64>) {
        self.last_checkpoint = iteration;
        self.shared.set_progress(Progress {
            iteration: iteration as u32,
            total: self.total as u32,
            loss: loss.filter(|l| l.is_finite()),
            eta_seconds: None,
        });
    }

    fn progress(
        &mut self,
        p: &capture::Progress,
        engine: &dyn Engine,
        history: &[LossRecord],
    ) -> Result<Control, EngineError> {
        self.shared.set_progress(Progress {
            iteration: p.iteration as u32,
            total: self.total as u32,
            loss: Some(p.loss.total).filter(|l| l.is_finite()),
            eta_seconds: Some(p.eta.as_secs_f64()).filter(|e| e.is_finite()),
        });
        if self.stop_asked() {
            return Ok(Control::Stop);
        }
        if p.iteration >= self.total || p.iteration < self.last_checkpoint + self.every {
            return Ok(Control::Continue);
        }
        self.last_checkpoint = p.iteration;
        // A state that cannot be read is an error, never an older one: a checkpoint must not
        // go backwards.
        let checkpoint = Checkpoint {
            job: self.id,
            state: engine.state()?,
            history: history.to_vec(),
            seconds: self.prior_seconds + self.started.elapsed().as_secs_f64(),
        };
        let (reply, answer) = oneshot::channel();
        if self
            .checkpoints
            .blocking_send(CheckpointMsg { checkpoint, reply })
            .is_err()
        {
            return Ok(Control::Stop);
        }
        Ok(answer.blocking_recv().unwrap_or(Control::Stop))
    }
}

/// What the compute task hands back.
struct Finished {
    prepared: Prepared,
    captured: Captured,
    /// Seconds of every attempt so far.
    seconds: f64,
}

/// Prepares and runs the capture on the calling (blocking) thread.
fn optimise_blocking(
    inner: &Inner,
    id: swatch_store::JobId,
    f: Fetched,
    shared: &Shared,
    checkpoints: mpsc::Sender<CheckpointMsg>,
) -> Result<Finished, JobError> {
    let prepared =
        capture::prepare(PhotoSource::Bytes(&f.photo), f.spec, &f.images).map_err(job_error)?;
    if !prepared.adapted.is_empty() {
        tracing::info!(changes = %prepared.adapted.join(", "), "class defaults fitted to the photo");
    }
    let prior_seconds = f.resume.as_ref().map_or(0.0, |c| c.seconds);
    let resume = f.resume.map(|c| Resume {
        state: c.state,
        history: c.history,
    });
    let mut observer = CaptureObserver {
        inner,
        id,
        shared,
        checkpoints,
        total: u64::from(prepared.spec.iterations),
        every: u64::from(inner.config.checkpoint_every),
        last_checkpoint: 0,
        prior_seconds,
        started: Instant::now(),
    };
    let maker = EngineChoice {
        device: inner.config.device,
        precision: inner.config.gpu_precision,
    };
    let report = capture::REPORT_EVERY.min(inner.config.checkpoint_every);
    let captured = capture::run(
        &prepared,
        inner.vgg.clone(),
        &maker,
        resume,
        report,
        &mut observer,
    )
    .map_err(|e| match e {
        // A state that did not fit or could not be read: another attempt starts afresh.
        CaptureError::Engine(EngineError::StateMismatch { .. }) => {
            JobError::transient(e.to_string())
        }
        _ if e.is_permanent() => JobError::permanent(format!("optimisation failed: {e}")),
        _ => JobError::transient(format!("optimisation failed: {e}")),
    })?;
    if let Some(e) = &captured.resume_refused {
        tracing::warn!(error = %e, "checkpoint does not fit the job; started over");
    }
    if let Some(step) = captured.resumed_from {
        tracing::info!(iteration = step, "resumed from checkpoint");
    }
    if let Some(k) = captured.chosen_start {
        tracing::info!(start = k, "initialisation chosen");
    }
    let seconds = prior_seconds + captured.seconds;
    Ok(Finished {
        prepared,
        captured,
        seconds,
    })
}

/// Every `len / max`-th record, first and last included, at most `max` of them.
pub fn subsample(history: &[LossRecord], max: usize) -> Vec<LossRecord> {
    if history.len() <= max {
        return history.to_vec();
    }
    if max < 2 {
        return history.iter().take(max).copied().collect();
    }
    let last = history.len() - 1;
    (0..max)
        .map(|i| history[(i * last + (max - 1) / 2) / (max - 1)])
        .collect()
}

/// Runs a claimed capture job to its end (or to a stop).
pub(crate) async fn execute(inner: &Arc<Inner>, claimed: &ClaimedJob) -> Result<Step, JobError> {
    let fetched = fetch(inner, claimed).await?;
    let job = fetched.job.clone();
    let shared = Arc::new(Shared::default());
    let (tx, rx) = mpsc::channel(1);
    let task = {
        let (inner, shared, span, id) = (
            inner.clone(),
            shared.clone(),
            tracing::Span::current(),
            claimed.id,
        );
        tokio::task::spawn_blocking(move || {
            let _entered = span.enter();
            inner.in_pool(|| optimise_blocking(&inner, id, fetched, &shared, tx))
        })
    };
    let finished = supervise(inner, claimed.id, &shared, rx, task)
        .await
        .map_err(|e| JobError::transient(format!("capture task failed: {e}")))??;
    if let Some(reason) = shared.stopped() {
        return Ok(Step::Stopped(reason));
    }
    let Finished {
        prepared,
        captured,
        seconds,
    } = finished;
    if !captured.complete {
        if inner.shutting_down() {
            return Ok(Step::Release(Some(Checkpoint {
                job: claimed.id,
                state: captured.state,
                history: captured.history,
                seconds,
            })));
        }
        return Err(JobError::transient("optimisation stopped early"));
    }
    let material = prepared.material(&captured.state);
    let blob = blob::encode(&material)
        .map_err(|e| JobError::permanent(format!("encoding the material: {e}")))?;
    let last = captured.history.last().map(|r| r.terms);
    let loss = last.map(|t| t.total).filter(|l| l.is_finite());
    let metadata = json!({
        "class": job.class,
        "patterns": patterns::format_list(&prepared.patterns),
        "pattern_images": job.pattern_images,
        "resolution": job.resolution,
        "iterations": job.iterations,
        "seed": job.seed,
        "loss": last,
        "engine": captured.engine,
        "seconds": seconds,
        "resumed_from": captured.resumed_from,
        "attempt": claimed.attempt,
        "history": subsample(&captured.history, MAX_HISTORY_POINTS),
        "blob_bytes": blob.len(),
    });
    let rate = Some(f64::from(job.iterations) / seconds).filter(|r| r.is_finite() && seconds > 0.0);
    Ok(Step::Complete {
        result: JobResult::Material(MaterialInput {
            blob,
            metadata,
            loss,
        }),
        iterations_per_second: rate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use swatch_optim::pipeline::LossTerms;

    fn history(n: u64) -> Vec<LossRecord> {
        (1..=n)
            .map(|iteration| LossRecord {
                iteration,
                terms: LossTerms {
                    total: iteration as f64,
                    td: 0.0,
                    l1: 0.0,
                },
            })
            .collect()
    }

    #[test]
    fn short_histories_are_kept_whole() {
        assert_eq!(subsample(&history(20), 200), history(20));
        assert!(subsample(&[], 200).is_empty());
    }

    #[test]
    fn long_histories_keep_first_last_and_at_most_the_limit() {
        for n in [201, 1000, 2000, 100_000] {
            let s = subsample(&history(n), 200);
            assert_eq!(s.len(), 200, "{n}");
            assert_eq!(s[0].iteration, 1);
            assert_eq!(s[199].iteration, n);
            assert!(s.windows(2).all(|w| w[0].iteration < w[1].iteration));
        }
    }
}
