//! Capture jobs: photo and patterns in, a fitted material out, with checkpoints on the way so
//! that another worker can finish a job whose worker died, exactly as it would have.

use std::sync::Arc;
use std::time::Instant;

use serde_json::json;
use swatch_core::image_io::{ImageIoError, PhotoLimits, load_photo};
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternSpec};
use swatch_core::{Architecture, blob};
use swatch_optim::capture::{self, Control};
use swatch_optim::engine::{EngineError, LossRecord, OptimState, initial_state};
use swatch_store::{CaptureJob, ClaimedJob, JobResult, MaterialInput, ObjectError, Progress};
use tokio::sync::{mpsc, oneshot};

use crate::checkpoint::{Checkpoint, MAX_CHECKPOINT_BYTES};
use crate::engine::{MakeEngineError, Problem, make_engine_with};
use crate::error::JobError;
use crate::rendering::fetch_pattern_images;
use crate::supervise::{CheckpointMsg, Shared, supervise};
use crate::{Inner, Step};

/// Iterations between progress reports (and stop checks).
const REPORT_EVERY: u32 = 10;
/// Most loss-history points kept in a material's metadata.
pub const MAX_HISTORY_POINTS: usize = 200;

/// A validated capture job, with everything fetched that the compute task needs.
struct Prepared {
    job: CaptureJob,
    specs: Vec<PatternSpec>,
    images: ImageInputs,
    photo: Vec<u8>,
    resume: Option<Checkpoint>,
}

/// What the compute task hands back.
struct Finished {
    state: OptimState,
    /// The patterns optimised against: the job's, or the class defaults fitted to the photo.
    specs: Vec<PatternSpec>,
    arch: Architecture,
    history: Vec<LossRecord>,
    engine: &'static str,
    seconds: f64,
    resumed_from: Option<u64>,
}

/// Parses and checks the payload, then fetches the photo, the user images and the checkpoint.
async fn prepare(inner: &Inner, claimed: &ClaimedJob) -> Result<Prepared, JobError> {
    let job: CaptureJob = serde_json::from_value(claimed.payload.clone())
        .map_err(|e| JobError::permanent(format!("invalid capture job: {e}")))?;
    capture::check_resolution(job.resolution).map_err(|e| JobError::permanent(e.to_string()))?;
    capture::check_iterations(job.iterations).map_err(|e| JobError::permanent(e.to_string()))?;
    let class = MaterialClass::from_name(&job.class).ok_or_else(|| {
        let names: Vec<_> = MaterialClass::ALL.iter().map(|c| c.name()).collect();
        JobError::permanent(format!(
            "unknown class {:?}: expected one of {}",
            job.class.chars().take(32).collect::<String>(),
            names.join(", ")
        ))
    })?;
    let specs = match &job.patterns {
        None => patterns::class_defaults(class, job.seed),
        Some(list) => {
            patterns::parse_list(list).map_err(|e| JobError::permanent(format!("patterns: {e}")))?
        }
    };
    let images = fetch_pattern_images(&inner.storage, &specs, &job.pattern_images)
        .await
        .map_err(JobError::from_images)?;
    let max_photo = PhotoLimits::default().max_bytes as u64;
    let photo = inner
        .storage
        .get_bounded(&job.photo_key, max_photo)
        .await
        .map_err(|e| JobError::from_object("photo", e))?;
    let resume = match &claimed.checkpoint_key {
        Some(key) => load_checkpoint(inner, claimed, key, job.iterations).await?,
        None => None,
    };
    Ok(Prepared {
        job,
        specs,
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

/// Builds the problem and optimises, on the calling (blocking) thread.
fn optimise_blocking(
    inner: &Inner,
    id: swatch_store::JobId,
    mut p: Prepared,
    shared: &Shared,
    checkpoints: mpsc::Sender<CheckpointMsg>,
) -> Result<Finished, JobError> {
    let res = p.job.resolution;
    let photo = load_photo(&p.photo, res, &PhotoLimits::default()).map_err(|e| match e {
        ImageIoError::Io(_) => JobError::transient(format!("photo: {e}")),
        _ => JobError::permanent(format!("photo: {e}")),
    })?;
    if p.job.patterns.is_none() {
        // Deterministic in the photo, so a resumed attempt fits the same patterns.
        let (_, changes) = patterns::adapt_to_photo(&mut p.specs, &photo);
        if !changes.is_empty() {
            tracing::info!(changes = %changes.join(", "), "class defaults fitted to the photo");
        }
    }
    let inputs = patterns::generate_inputs(&p.specs, res as usize, &p.images)
        .map_err(|e| JobError::permanent(format!("patterns: {e}")))?;
    let arch = Architecture {
        inputs: p.specs.len() as u16,
        ..Architecture::default()
    };
    let problem = Problem {
        arch,
        inputs,
        photo,
        vgg: inner.vgg.clone(),
        state: initial_state(&arch, p.job.seed),
    };
    let mut engine = make_engine_with(inner.config.device, inner.config.gpu_precision, problem)
        .map_err(|e| match e {
            MakeEngineError::Loss(_) => JobError::permanent(e.to_string()),
            MakeEngineError::GpuUnavailable(_) => JobError::transient(e.to_string()),
            MakeEngineError::Gpu(
                swatch_gpu::GpuError::Shape(_) | swatch_gpu::GpuError::Invalid(_),
            ) => JobError::permanent(e.to_string()),
            MakeEngineError::Gpu(_) => JobError::transient(e.to_string()),
        })?;
    let mut history = Vec::new();
    let mut resumed_from = None;
    let mut prior_seconds = 0.0;
    if let Some(c) = p.resume {
        let step = c.state.iteration();
        match engine.set_state(c.state) {
            Ok(()) => {
                tracing::info!(iteration = step, "resuming from checkpoint");
                history = c.history;
                resumed_from = Some(step);
                prior_seconds = c.seconds;
            }
            Err(e) => tracing::warn!(error = %e, "checkpoint does not fit the job; starting over"),
        }
    }
    let total = u64::from(p.job.iterations);
    // A fresh capture first tries a few initialisations (a resumed one has already chosen).
    let chosen = capture::choose_start(
        engine.as_mut(),
        &arch,
        p.job.seed,
        total,
        inner.config.starts,
        &mut history,
        |_, loss| {
            shared.set_progress(Progress {
                iteration: 0,
                total: p.job.iterations,
                loss: Some(loss).filter(|l| l.is_finite()),
                eta_seconds: None,
            });
            if shared.stopped().is_some() || inner.shutting_down() {
                Control::Stop
            } else {
                Control::Continue
            }
        },
    )
    .map_err(|e| JobError::permanent(format!("optimisation failed: {e}")))?;
    if let Some(k) = chosen {
        tracing::info!(start = k, "initialisation chosen");
    }
    let every = u64::from(inner.config.checkpoint_every);
    let mut last_checkpoint = engine.state().iteration();
    shared.set_progress(Progress {
        iteration: last_checkpoint as u32,
        total: p.job.iterations,
        loss: None,
        eta_seconds: None,
    });
    let started = Instant::now();
    let report = REPORT_EVERY.min(inner.config.checkpoint_every);
    // Stopped while choosing: hand back the fresh state, so a resumed job chooses again.
    let interrupted = shared.stopped().is_some() || inner.shutting_down();
    let run = if interrupted {
        Ok(())
    } else {
        capture::optimise_into(
            engine.as_mut(),
            total,
            report,
            &mut history,
            |prog, eng, hist| {
                shared.set_progress(Progress {
                    iteration: prog.iteration as u32,
                    total: p.job.iterations,
                    loss: Some(prog.loss.total).filter(|l| l.is_finite()),
                    eta_seconds: Some(prog.eta.as_secs_f64()).filter(|e| e.is_finite()),
                });
                if shared.stopped().is_some() || inner.shutting_down() {
                    return Control::Stop;
                }
                if prog.iteration < total && prog.iteration >= last_checkpoint + every {
                    last_checkpoint = prog.iteration;
                    let checkpoint = Checkpoint {
                        job: id,
                        state: eng.state(),
                        history: hist.to_vec(),
                        seconds: prior_seconds + started.elapsed().as_secs_f64(),
                    };
                    let (reply, answer) = oneshot::channel();
                    if checkpoints
                        .blocking_send(CheckpointMsg { checkpoint, reply })
                        .is_err()
                    {
                        return Control::Stop;
                    }
                    return answer.blocking_recv().unwrap_or(Control::Stop);
                }
                Control::Continue
            },
        )
    };
    run.map_err(|e| match e {
        EngineError::StateMismatch { .. } => JobError::transient(e.to_string()),
        _ => JobError::permanent(format!("optimisation failed: {e}")),
    })?;
    Ok(Finished {
        state: engine.state(),
        specs: p.specs,
        arch,
        history,
        engine: engine.name(),
        seconds: prior_seconds + started.elapsed().as_secs_f64(),
        resumed_from,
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
    let prepared = prepare(inner, claimed).await?;
    let job = prepared.job.clone();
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
            inner.in_pool(|| optimise_blocking(&inner, id, prepared, &shared, tx))
        })
    };
    let finished = supervise(inner, claimed.id, &shared, rx, task)
        .await
        .map_err(|e| JobError::transient(format!("capture task failed: {e}")))??;
    if let Some(reason) = shared.stopped() {
        return Ok(Step::Stopped(reason));
    }
    let total = u64::from(job.iterations);
    if finished.state.iteration() < total {
        if inner.shutting_down() {
            return Ok(Step::Release(Some(Checkpoint {
                job: claimed.id,
                state: finished.state,
                history: finished.history,
                seconds: finished.seconds,
            })));
        }
        return Err(JobError::transient("optimisation stopped early"));
    }
    let specs = finished.specs.clone();
    let material = capture::material(
        finished.arch,
        job.resolution,
        &finished.state,
        specs.clone(),
    );
    let blob = blob::encode(&material)
        .map_err(|e| JobError::permanent(format!("encoding the material: {e}")))?;
    let last = finished.history.last().map(|r| r.terms);
    let loss = last.map(|t| t.total).filter(|l| l.is_finite());
    let metadata = json!({
        "class": job.class,
        "patterns": patterns::format_list(&specs),
        "pattern_images": job.pattern_images,
        "resolution": job.resolution,
        "iterations": job.iterations,
        "seed": job.seed,
        "loss": last,
        "engine": finished.engine,
        "seconds": finished.seconds,
        "resumed_from": finished.resumed_from,
        "attempt": claimed.attempt,
        "history": subsample(&finished.history, MAX_HISTORY_POINTS),
        "blob_bytes": blob.len(),
    });
    Ok(Step::Complete(JobResult::Material(MaterialInput {
        blob,
        metadata,
        loss,
    })))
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
