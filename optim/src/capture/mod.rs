//! A capture, from a photo to a material: the one recipe that `swatch capture`, the worker's
//! capture jobs and the capture benchmark all run.
//!
//! 1. [`prepare`]: check the request against [`swatch_core::limits`], decode the photo at R0,
//!    take the explicit patterns as given or the class defaults fitted to the photo
//!    ([`swatch_core::patterns::adapt_to_photo`]), and generate the inputs.
//! 2. [`run`]: make the engine (any [`EngineMaker`]), resume a checkpoint's state if one is
//!    given, [`choose_start`] among seeded initialisations, then [`optimise_into`] with
//!    progress, checkpoints and a stop between chunks, all through one [`Observer`].
//! 3. [`Prepared::material`]: the material the final state describes.

mod drive;
mod starts;
#[cfg(test)]
pub(crate) mod test_engines;

pub use drive::{Control, Progress, optimise, optimise_into};
pub use starts::{Starts, choose_start, start_state};

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use swatch_core::guide::Guide;
use swatch_core::image_io::{ImageIoError, load_photo, load_photo_file};
use swatch_core::limits::{self, LimitError};
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternError, PatternSpec};
use swatch_core::{Architecture, Material, Tensor};

use crate::adam::{Adam, AdamConfig};
use crate::engine::{
    Engine, EngineError, EngineMaker, LossRecord, OptimState, Problem, initial_state,
};
use crate::pipeline::split;
use crate::vgg::Vgg;

/// Iterations between progress reports (and stop checks) unless a caller asks otherwise.
pub const REPORT_EVERY: u32 = 10;

/// What a capture is asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct CaptureSpec {
    /// The material class: its default patterns, when none are given.
    pub class: MaterialClass,
    /// Explicit patterns, used as given; `None` takes the class defaults fitted to the photo.
    pub patterns: Option<Vec<PatternSpec>>,
    /// Optimisation resolution R0.
    pub resolution: u32,
    /// Adam iterations in all (the start choice's warm-up included).
    pub iterations: u32,
    /// Seeds the prior's initialisation and the default noises.
    pub seed: u64,
    /// How a fresh capture chooses its initialisation.
    pub starts: Starts,
}

impl CaptureSpec {
    /// The defaults of `swatch capture` and the API for `class`: 2000 iterations at 256²,
    /// seed 0, class patterns, three starts.
    pub fn new(class: MaterialClass) -> Self {
        Self {
            class,
            patterns: None,
            resolution: limits::DEFAULT_RESOLUTION,
            iterations: limits::DEFAULT_ITERATIONS,
            seed: 0,
            starts: Starts::default(),
        }
    }

    /// Checks resolution, iterations and pattern count against [`swatch_core::limits`].
    pub fn check(&self) -> Result<(), LimitError> {
        limits::check_resolution(self.resolution)?;
        limits::check_iterations(self.iterations)?;
        if let Some(p) = &self.patterns {
            limits::check_pattern_count(p.len())?;
        }
        Ok(())
    }
}

/// Where the photo comes from.
#[derive(Clone, Copy, Debug)]
pub enum PhotoSource<'a> {
    /// The file's bytes (an upload).
    Bytes(&'a [u8]),
    /// A file on disk, read no further than the size limit.
    File(&'a Path),
}

/// Why a capture could not be prepared or run.
#[derive(Debug, thiserror::Error)]
pub enum CaptureError {
    /// The request is outside the product's bounds.
    #[error(transparent)]
    Limit(#[from] LimitError),
    /// The photo could not be read.
    #[error("photo: {0}")]
    Photo(#[from] ImageIoError),
    /// The patterns could not be generated.
    #[error("patterns: {0}")]
    Patterns(#[from] PatternError),
    /// The engine failed.
    #[error(transparent)]
    Engine(#[from] EngineError),
}

impl CaptureError {
    /// True when trying again cannot help (bad input, a diverging fit); false for a failed
    /// device or file system, which another attempt may not meet.
    pub fn is_permanent(&self) -> bool {
        match self {
            CaptureError::Engine(e) => e.is_permanent(),
            CaptureError::Photo(ImageIoError::Io(_)) => false,
            _ => true,
        }
    }
}

/// A capture ready to optimise: everything derived from the photo and the request.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The request.
    pub spec: CaptureSpec,
    /// The patterns optimised against: the explicit ones, or the class defaults as fitted.
    pub patterns: Vec<PatternSpec>,
    /// What fitting the class defaults to the photo changed (empty for explicit patterns).
    pub adapted: Vec<String>,
    /// The prior's architecture.
    pub arch: Architecture,
    /// The inputs at R0, `N × R0 × R0`.
    pub inputs: Tensor<f32>,
    /// The photo at R0, `3 × R0 × R0` in [0, 1].
    pub photo: Tensor<f32>,
    /// The parameters to start from instead of a seeded initialisation (an edit starts from
    /// its parent's weights, H and S), with fresh Adam moments.
    pub start: Option<Vec<f32>>,
    /// Guide maps (edits only).
    pub guides: Vec<Guide>,
}

/// Checks `spec`, decodes the photo at R0 and generates the inputs (user images from
/// `images`). Deterministic in its arguments, so a resumed job prepares the same problem.
pub fn prepare(
    photo: PhotoSource<'_>,
    spec: CaptureSpec,
    images: &ImageInputs,
) -> Result<Prepared, CaptureError> {
    spec.check()?;
    let limits = limits::photo_limits();
    let photo = match photo {
        PhotoSource::Bytes(b) => load_photo(b, spec.resolution, &limits)?,
        PhotoSource::File(p) => load_photo_file(p, spec.resolution, &limits)?,
    };
    let (patterns, adapted) = match &spec.patterns {
        Some(p) => (p.clone(), Vec::new()),
        None => {
            let mut p = patterns::class_defaults(spec.class, spec.seed);
            let (_, changes) = patterns::adapt_to_photo(&mut p, &photo);
            (p, changes)
        }
    };
    let inputs = patterns::generate_inputs(&patterns, spec.resolution as usize, images)?;
    let arch = Architecture {
        inputs: patterns.len() as u16,
        ..Architecture::default()
    };
    Ok(Prepared {
        spec,
        patterns,
        adapted,
        arch,
        inputs,
        photo,
        start: None,
        guides: Vec::new(),
    })
}

impl Prepared {
    /// The state a run starts from: the given start's parameters, or the seed's own
    /// initialisation; Adam's moments fresh either way.
    pub fn fresh_state(&self) -> OptimState {
        match &self.start {
            Some(params) => OptimState {
                adam: Adam::new(params.len(), AdamConfig::default()),
                params: params.clone(),
            },
            None => initial_state(&self.arch, self.spec.seed),
        }
    }

    /// The engine's problem, starting from `state`.
    pub fn problem(&self, vgg: Arc<Vgg<f32>>, state: OptimState) -> Problem {
        Problem {
            arch: self.arch,
            inputs: self.inputs.clone(),
            photo: self.photo.clone(),
            vgg,
            state,
            guides: self.guides.clone(),
        }
    }

    /// The material an optimisation state of this capture describes.
    pub fn material(&self, state: &OptimState) -> Material {
        material(
            self.arch,
            self.spec.resolution,
            state,
            self.patterns.clone(),
        )
    }
}

/// The material described by an optimisation state.
pub fn material(
    arch: Architecture,
    r0: u32,
    state: &OptimState,
    patterns: Vec<PatternSpec>,
) -> Material {
    let (w, h, s) = split(&state.params);
    Material {
        arch,
        r0,
        weights: w.to_vec(),
        height_scale: h,
        light_scale: s,
        patterns,
    }
}

/// What a running capture tells its caller, and how the caller stops it.
pub trait Observer {
    /// Start `k` of `count` finished its warm-up with `loss`.
    fn start_tried(&mut self, _k: u32, _count: u32, _loss: f64) -> Control {
        Control::Continue
    }

    /// The optimisation proper starts (after the start choice, or from a resumed state) at
    /// `iteration`, where the last recorded loss was `loss`.
    fn optimise_from(&mut self, _iteration: u64, _loss: Option<f64>) {}

    /// Called every report interval with the engine and the history so far (to checkpoint).
    /// An error (a state that could not be read back) ends the capture with that error.
    fn progress(
        &mut self,
        progress: &Progress,
        engine: &dyn Engine,
        history: &[LossRecord],
    ) -> Result<Control, EngineError>;
}

/// An observer that only watches progress.
pub struct Watch<F>(pub F);

impl<F: FnMut(&Progress) -> Control> Observer for Watch<F> {
    fn progress(
        &mut self,
        progress: &Progress,
        _: &dyn Engine,
        _: &[LossRecord],
    ) -> Result<Control, EngineError> {
        Ok((self.0)(progress))
    }
}

/// A checkpoint to go on from.
#[derive(Clone, Debug, PartialEq)]
pub struct Resume {
    /// The state saved.
    pub state: OptimState,
    /// The loss history up to it.
    pub history: Vec<LossRecord>,
}

/// How a run of [`run`] ended.
#[derive(Debug)]
pub struct Captured {
    /// The final state (all iterations done when `complete`).
    pub state: OptimState,
    /// The loss history, a resumed checkpoint's included.
    pub history: Vec<LossRecord>,
    /// True when every iteration asked for is done; false when the observer stopped it.
    pub complete: bool,
    /// The start the choice picked, when there was one.
    pub chosen_start: Option<u32>,
    /// The iteration the run went on from, when a resume state was taken.
    pub resumed_from: Option<u64>,
    /// Why a resume state was refused (the run then started over).
    pub resume_refused: Option<EngineError>,
    /// The engine's name.
    pub engine: &'static str,
    /// Seconds this run took.
    pub seconds: f64,
}

/// Runs `prepared` on an engine from `maker`: from `resume` when its state fits, else a fresh
/// start chosen among [`CaptureSpec::starts`]; progress every `report_every` iterations.
/// A stop during the start choice hands back the seed's fresh state (so a resumed job chooses
/// again), a stop later the state reached.
pub fn run(
    prepared: &Prepared,
    vgg: Arc<Vgg<f32>>,
    maker: &dyn EngineMaker,
    resume: Option<Resume>,
    report_every: u32,
    observer: &mut dyn Observer,
) -> Result<Captured, CaptureError> {
    let started = Instant::now();
    let spec = &prepared.spec;
    let total = u64::from(spec.iterations);
    let mut engine = maker.make(prepared.problem(vgg, prepared.fresh_state()))?;
    let mut history = Vec::new();
    let (mut resumed_from, mut resume_refused) = (None, None);
    if let Some(r) = resume {
        let step = r.state.iteration();
        match engine.set_state(r.state) {
            Ok(()) => {
                history = r.history;
                resumed_from = Some(step);
            }
            Err(e) => resume_refused = Some(e),
        }
    }
    let mut stopped = false;
    // A given start (an edit's parent) is kept, never replaced by a seeded one.
    let starts = match prepared.start {
        Some(_) => Starts {
            count: 1,
            ..spec.starts
        },
        None => spec.starts,
    };
    let chosen_start = choose_start(
        engine.as_mut(),
        &prepared.arch,
        spec.seed,
        total,
        starts,
        &mut history,
        |k, loss| {
            let c = observer.start_tried(k, starts.count, loss);
            stopped = c == Control::Stop;
            c
        },
    )?;
    if !stopped {
        observer.optimise_from(engine.iteration(), history.last().map(|r| r.terms.total));
        let mut failure = None;
        optimise_into(
            engine.as_mut(),
            total,
            report_every,
            &mut history,
            |p, e, h| match observer.progress(p, e, h) {
                Ok(c) => c,
                Err(err) => {
                    failure = Some(err);
                    Control::Stop
                }
            },
        )?;
        if let Some(e) = failure {
            return Err(e.into());
        }
    }
    let state = engine.state()?;
    Ok(Captured {
        complete: state.iteration() >= total,
        state,
        history,
        chosen_start,
        resumed_from,
        resume_refused,
        engine: engine.name(),
        seconds: started.elapsed().as_secs_f64(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::CpuMaker;
    use crate::vgg::VggArch;
    use swatch_core::export;

    fn photo_png() -> Vec<u8> {
        let mut t = Tensor::zeros(3, 64, 64);
        for (i, v) in t.data.iter_mut().enumerate() {
            *v = ((i * 7919) % 251) as f32 / 251.0;
        }
        export::png_rgb8(&t).unwrap()
    }

    fn spec(iterations: u32) -> CaptureSpec {
        CaptureSpec {
            resolution: 64,
            iterations,
            ..CaptureSpec::new(MaterialClass::Stone)
        }
    }

    fn vgg() -> Arc<Vgg<f32>> {
        Arc::new(Vgg::random(VggArch::Vgg16, 0, [2; 5]))
    }

    /// Stops after `after` progress reports; `fail` makes the report an error instead.
    struct StopAfter {
        after: usize,
        seen: Vec<u64>,
        fail: bool,
    }

    impl Observer for StopAfter {
        fn progress(
            &mut self,
            p: &Progress,
            engine: &dyn Engine,
            _: &[LossRecord],
        ) -> Result<Control, EngineError> {
            self.seen.push(p.iteration);
            assert_eq!(engine.iteration(), p.iteration);
            if self.seen.len() >= self.after {
                if self.fail {
                    return Err(EngineError::Device("read-back failed".into()));
                }
                return Ok(Control::Stop);
            }
            Ok(Control::Continue)
        }
    }

    #[test]
    fn requests_outside_the_limits_are_refused_before_any_work() {
        let png = photo_png();
        let images = ImageInputs::new();
        for bad in [
            CaptureSpec {
                resolution: 100,
                ..spec(5)
            },
            CaptureSpec {
                iterations: 0,
                ..spec(5)
            },
            CaptureSpec {
                iterations: limits::MAX_ITERATIONS + 1,
                ..spec(5)
            },
            CaptureSpec {
                patterns: Some(Vec::new()),
                ..spec(5)
            },
        ] {
            let e = prepare(PhotoSource::Bytes(&png), bad, &images).unwrap_err();
            assert!(
                matches!(e, CaptureError::Limit(_)) && e.is_permanent(),
                "{e}"
            );
        }
        let e = prepare(PhotoSource::Bytes(b"junk"), spec(5), &images).unwrap_err();
        assert!(
            matches!(e, CaptureError::Photo(_)) && e.is_permanent(),
            "{e}"
        );
    }

    #[test]
    fn class_defaults_are_used_without_patterns_and_explicit_ones_as_given() {
        let png = photo_png();
        let p = prepare(PhotoSource::Bytes(&png), spec(5), &ImageInputs::new()).unwrap();
        assert_eq!(p.patterns.len(), 5);
        assert_eq!((p.inputs.c, p.inputs.h, p.photo.h), (5, 64, 64));
        let one = vec![PatternSpec::with_defaults(patterns::PatternKind::Value, 4)];
        let q = CaptureSpec {
            patterns: Some(one.clone()),
            ..spec(5)
        };
        let p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
        assert_eq!((p.patterns, p.arch.inputs), (one, 1));
        assert!(p.adapted.is_empty());
    }

    #[test]
    fn a_run_goes_to_its_end_and_its_material_is_the_final_state() {
        let png = photo_png();
        let p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let mut seen = Vec::new();
        let mut watch = Watch(|pr: &Progress| {
            seen.push(pr.iteration);
            Control::Continue
        });
        let out = run(&p, vgg(), &CpuMaker, None, 5, &mut watch).unwrap();
        assert!(out.complete);
        assert_eq!(out.state.iteration(), 12);
        assert_eq!(out.history.len(), 12);
        assert_eq!(seen, [5, 10, 12]);
        assert_eq!(out.engine, "cpu");
        let m = p.material(&out.state);
        assert_eq!(m.patterns, p.patterns);
        assert_eq!(m.weights.len() + 2, out.state.params.len());
    }

    #[test]
    fn a_stopped_run_resumes_to_the_same_result() {
        let png = photo_png();
        let p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let whole = run(
            &p,
            vgg(),
            &CpuMaker,
            None,
            4,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        let mut stop = StopAfter {
            after: 1,
            seen: Vec::new(),
            fail: false,
        };
        let half = run(&p, vgg(), &CpuMaker, None, 4, &mut stop).unwrap();
        assert!(!half.complete);
        assert_eq!(half.state.iteration(), 4);
        let resume = Resume {
            state: half.state,
            history: half.history,
        };
        let rest = run(
            &p,
            vgg(),
            &CpuMaker,
            Some(resume),
            4,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert_eq!(rest.resumed_from, Some(4));
        assert_eq!(rest.state, whole.state);
        assert_eq!(rest.history, whole.history);
    }

    #[test]
    fn a_resume_state_that_does_not_fit_is_refused_and_the_run_starts_over() {
        let png = photo_png();
        let p = prepare(PhotoSource::Bytes(&png), spec(3), &ImageInputs::new()).unwrap();
        let mut bad = p.fresh_state();
        bad.adam.v.pop();
        let resume = Resume {
            state: bad,
            history: Vec::new(),
        };
        let out = run(
            &p,
            vgg(),
            &CpuMaker,
            Some(resume),
            10,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert!(matches!(
            out.resume_refused,
            Some(EngineError::StateMismatch { .. })
        ));
        assert_eq!((out.resumed_from, out.state.iteration()), (None, 3));
    }

    #[test]
    fn an_observer_error_ends_the_run_with_that_error() {
        let png = photo_png();
        let p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let mut failing = StopAfter {
            after: 2,
            seen: Vec::new(),
            fail: true,
        };
        let e = run(&p, vgg(), &CpuMaker, None, 4, &mut failing).unwrap_err();
        assert!(
            matches!(e, CaptureError::Engine(EngineError::Device(_))),
            "{e}"
        );
        assert!(!e.is_permanent());
        assert_eq!(failing.seen, [4, 8]);
    }

    #[test]
    fn a_stop_during_the_start_choice_hands_back_the_fresh_state() {
        struct StopAtStart;
        impl Observer for StopAtStart {
            fn start_tried(&mut self, _: u32, _: u32, _: f64) -> Control {
                Control::Stop
            }
            fn progress(
                &mut self,
                _: &Progress,
                _: &dyn Engine,
                _: &[LossRecord],
            ) -> Result<Control, EngineError> {
                panic!("no progress after a stop in the choice");
            }
        }
        let png = photo_png();
        let starts = Starts {
            count: 2,
            warmup: 2,
            min_total: 4,
        };
        let p = prepare(
            PhotoSource::Bytes(&png),
            CaptureSpec { starts, ..spec(6) },
            &ImageInputs::new(),
        )
        .unwrap();
        let out = run(&p, vgg(), &CpuMaker, None, 2, &mut StopAtStart).unwrap();
        assert!(!out.complete);
        assert_eq!(out.state, p.fresh_state());
        assert!(out.history.is_empty());
    }
}
