//! Capture jobs: the optimiser crate's capture recipe ([`swatch_optim::capture`]) run on a
//! queued job, with checkpoints on the way so that another worker can finish a job whose
//! worker died, exactly as it would have.

use std::sync::Arc;
use std::time::Instant;

use serde_json::json;
use swatch_core::blob;
use swatch_core::limits::MAX_PHOTO_BYTES;
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternChoice};
use swatch_gpu::engines::EngineChoice;
use swatch_optim::capture::{
    self, CaptureError, CaptureSpec, Captured, Control, LevelMaterials, Observer, PhotoSource,
    Prepared, RaceRecord, RaceStep, Resume, ScheduleKind,
};
use swatch_optim::engine::{Engine, EngineError, LossRecord, OptimState};
use swatch_store::{
    CaptureJob, ClaimedJob, JobResult, MaterialInput, NewPreview, ObjectError, Progress,
    fetch_pattern_images,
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
    // Jobs queued before the race carry no choice: they meant the class defaults.
    let patterns = match &job.patterns {
        None => PatternChoice::Class,
        Some(text) => {
            PatternChoice::parse(text).map_err(|e| JobError::permanent(format!("patterns: {e}")))?
        }
    };
    let spec = CaptureSpec {
        class,
        patterns,
        resolution: job.resolution,
        iterations: job.iterations,
        seed: job.seed,
        starts: inner.config.starts,
        schedule: job.schedule.unwrap_or(ScheduleKind::Paper),
    };
    spec.check()
        .map_err(|e| JobError::permanent(e.to_string()))?;
    let images = fetch_pattern_images(
        &inner.storage,
        spec.patterns.explicit().unwrap_or_default(),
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
pub(crate) async fn load_checkpoint(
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
    /// The race's outcome, once decided, for the checkpoints.
    race: Option<RaceRecord>,
    /// Publishes preview materials (captures only).
    previews: Option<Previews>,
}

/// A capture's previews: the material of each finished level, then a snapshot every
/// `every` iterations of the last level, stored as materials the routes can serve.
struct Previews {
    /// Runs the store's futures from the compute thread.
    runtime: tokio::runtime::Handle,
    every: u64,
    last: u64,
    /// How states become materials, known once the inputs are chosen.
    materials: Option<LevelMaterials>,
    /// The next progress report publishes, whatever `every` says: the first report of the
    /// optimisation proper (the first material when the start choice showed none, else the
    /// chosen start's).
    first_report: bool,
}

impl CaptureObserver<'_> {
    /// Publishes the material `state` describes at `level` as a preview (a failure only
    /// costs the preview: it is logged).
    fn publish(&mut self, level: usize, state: &OptimState, iteration: u64, loss: Option<f64>) {
        let Some(previews) = &mut self.previews else {
            return;
        };
        let Some(materials) = &previews.materials else {
            return;
        };
        previews.last = iteration;
        previews.first_report = false;
        let material = materials.material(level, state);
        let blob = match blob::encode(&material) {
            Ok(b) => b,
            Err(e) => {
                tracing::warn!(error = %e, "preview not encodable");
                return;
            }
        };
        let preview = NewPreview {
            material: MaterialInput {
                blob,
                metadata: json!({
                    "preview": true,
                    "level": level,
                    "resolution": material.r0,
                    "iteration": iteration,
                    "patterns": patterns::format_list(&material.patterns),
                }),
                loss: loss.filter(|l| l.is_finite()),
                parent: None,
            },
            level: level as u32,
            resolution: material.r0,
            iteration: iteration as u32,
        };
        let progress = self.shared.progress().unwrap_or(Progress {
            iteration: iteration as u32,
            total: self.total as u32,
            loss: preview.material.loss,
            eta_seconds: None,
            preview: None,
        });
        let stored = previews.runtime.block_on(self.inner.store.publish_preview(
            self.id,
            &self.inner.config.worker_id,
            &preview,
            progress,
        ));
        match stored {
            Ok(Some(published)) => {
                tracing::info!(level, iteration, material = %published.material, "preview published");
                self.shared.set_preview(published);
            }
            // No longer this worker's job: the next heartbeat stops the run.
            Ok(None) => {}
            Err(e) => tracing::warn!(error = %e, "preview not stored"),
        }
    }
}

impl CaptureObserver<'_> {
    fn stop_asked(&self) -> bool {
        self.shared.stopped().is_some() || self.inner.shutting_down()
    }

    /// A report from inside the start choice: the bar stays at 0 with the latest loss; stops
    /// when asked to.
    fn choosing(&mut self, loss: f64) -> Control {
        self.shared.set_progress(Progress {
            iteration: 0,
            total: self.total as u32,
            loss: Some(loss).filter(|l| l.is_finite()),
            eta_seconds: None,
            preview: None,
        });
        if self.stop_asked() {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

impl Observer for CaptureObserver<'_> {
    fn race_ran(&mut self, step: &RaceStep, name: &str) -> Control {
        tracing::debug!(
            round = step.round,
            candidate = name,
            score = step.score,
            "race candidate ran"
        );
        // The race's work counts toward the capture's iterations, as the bar shows them.
        let shown = step.work.min(self.total.saturating_sub(1));
        self.shared.set_progress(Progress {
            iteration: shown as u32,
            total: self.total as u32,
            loss: Some(step.score).filter(|l| l.is_finite()),
            eta_seconds: None,
            preview: None,
        });
        if self.stop_asked() {
            Control::Stop
        } else {
            Control::Continue
        }
    }

    fn race_decided(&mut self, record: &RaceRecord) {
        tracing::info!(
            winner = record.winner_name(),
            candidates = record.entries.len(),
            "inputs chosen by the race"
        );
        self.race = Some(record.clone());
    }

    fn level_finished(
        &mut self,
        index: usize,
        _: &capture::Level,
        engine: &dyn Engine,
        iteration: u64,
    ) -> Result<(), EngineError> {
        // Unless the report at the level's end just published the same state.
        if self.previews.as_ref().is_some_and(|v| v.last != iteration) {
            let loss = self.shared.progress_loss();
            self.publish(index, &engine.state()?, iteration, loss);
        }
        Ok(())
    }

    fn start_tried(&mut self, k: u32, count: u32, loss: f64) -> Control {
        tracing::debug!(start = k, of = count, loss, "start tried");
        self.choosing(loss)
    }

    fn start_looked(
        &mut self,
        engine: &dyn Engine,
        iteration: u64,
        loss: f64,
        materials: &LevelMaterials,
    ) -> Control {
        let control = self.choosing(loss);
        if let Some(p) = &mut self.previews {
            p.materials = Some(materials.clone());
            // Only the preview is lost when the state cannot be read.
            match engine.state() {
                Ok(state) => self.publish(0, &state, iteration, Some(loss)),
                Err(e) => tracing::warn!(error = %e, "start not shown"),
            }
        }
        control
    }

    fn optimise_from(&mut self, iteration: u64, loss: Option<f64>, prepared: &Prepared) {
        self.last_checkpoint = iteration;
        if let Some(p) = &mut self.previews {
            p.materials = Some(prepared.level_materials());
            p.last = iteration;
            p.first_report = true;
        }
        self.shared.set_progress(Progress {
            iteration: iteration as u32,
            total: self.total as u32,
            loss: loss.filter(|l| l.is_finite()),
            eta_seconds: None,
            preview: None,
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
            preview: None,
        });
        if self.stop_asked() {
            return Ok(Control::Stop);
        }
        // The first report gives a preview (the first material, or the chosen start's after
        // the start choice's look); then one every `every` iterations, at any level.
        let snapshot = self.previews.as_ref().is_some_and(|v| {
            p.iteration < self.total
                && (v.first_report || (v.every > 0 && p.iteration >= v.last + v.every))
        });
        if snapshot {
            self.publish(p.level, &engine.state()?, p.iteration, Some(p.loss.total));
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
            race: self.race.clone(),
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
pub(crate) struct Finished {
    pub(crate) prepared: Prepared,
    pub(crate) captured: Captured,
    /// Seconds of every attempt so far.
    pub(crate) seconds: f64,
}

/// Runs a prepared optimisation (a capture, or an edit's fine-tune) on the calling (blocking)
/// thread, from `resume` when given.
fn optimise_blocking(
    inner: &Inner,
    id: swatch_store::JobId,
    mut prepared: Prepared,
    resume: Option<Checkpoint>,
    shared: &Shared,
    checkpoints: mpsc::Sender<CheckpointMsg>,
    previews: Option<tokio::runtime::Handle>,
) -> Result<Finished, JobError> {
    let prior_seconds = resume.as_ref().map_or(0.0, |c| c.seconds);
    let resume = resume.map(|c| Resume {
        state: c.state,
        history: c.history,
        race: c.race,
    });
    let mut observer = CaptureObserver {
        inner,
        id,
        shared,
        checkpoints,
        total: prepared.schedule.total(),
        every: u64::from(inner.config.checkpoint_every),
        last_checkpoint: 0,
        prior_seconds,
        started: Instant::now(),
        race: None,
        previews: previews.map(|runtime| Previews {
            runtime,
            every: u64::from(inner.config.preview_every),
            last: 0,
            materials: None,
            first_report: false,
        }),
    };
    let maker = EngineChoice {
        device: inner.config.device,
        precision: inner.config.gpu_precision,
    };
    let report = capture::REPORT_EVERY.min(inner.config.checkpoint_every);
    let captured = capture::run(
        &mut prepared,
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

/// How a supervised optimisation ended.
pub(crate) enum Ran {
    /// Every iteration done.
    Done(Box<Finished>),
    /// Stopped early: what the job does next.
    Step(Step),
}

/// Prepares (with `prepare`, on the compute pool) and runs an optimisation job under the
/// supervisor: heartbeats with progress, checkpoints, cancellation and shutdown.
pub(crate) async fn supervised(
    inner: &Arc<Inner>,
    claimed: &ClaimedJob,
    resume: Option<Checkpoint>,
    prepare: impl FnOnce() -> Result<Prepared, JobError> + Send + 'static,
    previews: bool,
) -> Result<Ran, JobError> {
    let shared = Arc::new(Shared::default());
    let (tx, rx) = mpsc::channel(1);
    let previews = previews.then(tokio::runtime::Handle::current);
    let task = {
        let (inner, shared, span, id) = (
            inner.clone(),
            shared.clone(),
            tracing::Span::current(),
            claimed.id,
        );
        tokio::task::spawn_blocking(move || {
            let _entered = span.enter();
            inner.in_pool(|| {
                let prepared = prepare()?;
                optimise_blocking(&inner, id, prepared, resume, &shared, tx, previews)
            })
        })
    };
    let finished = supervise(inner, claimed.id, &shared, rx, task)
        .await
        .map_err(|e| JobError::transient(format!("optimisation task failed: {e}")))??;
    if let Some(reason) = shared.stopped() {
        return Ok(Ran::Step(Step::Stopped(reason)));
    }
    if !finished.captured.complete {
        if inner.shutting_down() {
            return Ok(Ran::Step(Step::Release(Some(Box::new(Checkpoint {
                job: claimed.id,
                state: finished.captured.state,
                history: finished.captured.history,
                seconds: finished.seconds,
                race: finished.captured.race,
            })))));
        }
        return Err(JobError::transient("optimisation stopped early"));
    }
    Ok(Ran::Done(Box::new(finished)))
}

/// The parts of a finished optimisation's metadata that captures and edits share.
pub(crate) fn run_metadata(f: &Finished, blob_bytes: usize, attempt: u32) -> serde_json::Value {
    json!({
        "patterns": patterns::format_list(&f.prepared.patterns),
        "resolution": f.prepared.spec.resolution,
        "iterations": f.prepared.spec.iterations,
        "loss": f.captured.loss,
        "engine": f.captured.engine,
        "seconds": f.seconds,
        "resumed_from": f.captured.resumed_from,
        "attempt": attempt,
        "history": subsample(&f.captured.history, MAX_HISTORY_POINTS),
        "blob_bytes": blob_bytes,
        "patterns_choice": match &f.prepared.spec.patterns {
            PatternChoice::Auto => "auto",
            PatternChoice::Class => "class",
            PatternChoice::Explicit(_) => "explicit",
        },
        "race": f.captured.race,
        "schedule": f.prepared.schedule,
        "tap_balance": f.prepared.photo_term().tap_balance,
        "spectrum_weight": f.prepared.photo_term().spectrum_weight,
        "stop": f.captured.stop,
        // The photo's detail above R0 that maps rendered larger continue (also in the blob).
        "detail_law": f.prepared.detail.as_ref().map(|l| json!({
            "from_radius": l.at,
            "band_levels": l.levels,
        })),
    })
}

/// Iterations per second over every attempt, when it is a number.
pub(crate) fn rate(iterations: u32, seconds: f64) -> Option<f64> {
    Some(f64::from(iterations) / seconds).filter(|r| r.is_finite() && seconds > 0.0)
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
    let Fetched {
        job,
        spec,
        images,
        photo,
        resume,
    } = fetch(inner, claimed).await?;
    let finished = match supervised(inner, claimed, resume, move || {
        let prepared =
            capture::prepare(PhotoSource::Bytes(&photo), spec, &images).map_err(job_error)?;
        if !prepared.adapted.is_empty() {
            tracing::info!(changes = %prepared.adapted.join(", "), "class defaults fitted to the photo");
        }
        Ok(prepared)
    }, true)
    .await?
    {
        Ran::Done(f) => f,
        Ran::Step(step) => return Ok(step),
    };
    let material = finished.prepared.material(&finished.captured.state);
    let blob = blob::encode(&material)
        .map_err(|e| JobError::permanent(format!("encoding the material: {e}")))?;
    let loss = finished
        .captured
        .loss
        .map(|l| l.total)
        .filter(|l| l.is_finite());
    let mut metadata = run_metadata(&finished, blob.len(), claimed.attempt);
    let extra = json!({
        "class": job.class,
        "pattern_images": job.pattern_images,
        "seed": job.seed,
        "photo_key": job.photo_key,
    });
    merge(&mut metadata, extra);
    Ok(Step::Complete {
        result: JobResult::Material(MaterialInput {
            blob,
            metadata,
            loss,
            parent: None,
        }),
        iterations_per_second: rate(job.iterations, finished.seconds),
    })
}

/// Adds `extra`'s fields to the object `into`.
pub(crate) fn merge(into: &mut serde_json::Value, extra: serde_json::Value) {
    if let (Some(a), serde_json::Value::Object(b)) = (into.as_object_mut(), extra) {
        a.extend(b);
    }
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
                    spectrum: 0.0,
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
