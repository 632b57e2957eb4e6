//! A capture, from a photo to a material: the one recipe that `swatch capture`, the worker's
//! capture jobs and the capture benchmark all run.
//!
//! 1. [`prepare`]: check the request against [`swatch_core::limits`], decode the photo at R0,
//!    take the explicit patterns as given, the class defaults fitted to the photo
//!    ([`swatch_core::patterns::adapt_to_photo`]), or (`auto`) the candidate sets proposed
//!    from the photo ([`swatch_core::patterns::propose`]), and generate the inputs.
//! 2. [`run`]: make the engine (any [`EngineMaker`]), resume a checkpoint's state if one is
//!    given; else [`race`] the candidate sets or [`choose_start`] among seeded
//!    initialisations; then [`optimise_into`] with progress, checkpoints and a stop between
//!    chunks, all through one [`Observer`]; at the end the state takes the mean of the last
//!    level's last iterates ([`Schedule::average_last`]).
//! 3. [`Prepared::material`]: the material the final state describes.

mod drive;
mod plateau;
mod race;
mod schedule;
mod starts;
#[cfg(test)]
pub(crate) mod test_engines;

pub use drive::{Control, Progress, optimise, optimise_into};
pub use plateau::{Plateau, PlateauRule, StopReason};
use race::RaceEvent;
pub use race::{MIN_RACE_TOTAL, MIN_RACE_TOTAL_AT_R0, RaceEntry, RacePlan, RaceRecord, RaceStep};
pub use schedule::{Level, Schedule, ScheduleKind};
pub use starts::{MATTE_START_BELOW, StartEvent, Starts, choose_start, start_state};

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use swatch_core::guide::Guide;
use swatch_core::image_io::{DecodedPhoto, ImageIoError};
use swatch_core::limits::{self, LimitError};
use swatch_core::maps::DetailLaw;
use swatch_core::maps::downsample;
use swatch_core::patterns::{
    self, ImageInputs, MaterialClass, PatternChoice, PatternError, PatternSpec,
};
use swatch_core::{Architecture, Material, Tensor};

use crate::adam::{Adam, AdamConfig};
use crate::engine::{Engine, EngineError, EngineMaker, LossRecord, OptimState, Problem};
use crate::pipeline::{LossTerms, split};
use crate::vgg::Vgg;

/// Iterations between progress reports (and stop checks) unless a caller asks otherwise.
pub const REPORT_EVERY: u32 = 10;

/// What a capture is asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct CaptureSpec {
    /// The material class: its default patterns, when none are given.
    pub class: MaterialClass,
    /// How the input maps are chosen: raced (`Auto`), the class defaults, or as given.
    pub patterns: PatternChoice,
    /// Optimisation resolution R0.
    pub resolution: u32,
    /// Adam iterations in all (the start choice's warm-up included).
    pub iterations: u32,
    /// Seeds the prior's initialisation and the default noises.
    pub seed: u64,
    /// How a fresh capture chooses its initialisation.
    pub starts: Starts,
    /// How the iterations are spread over resolutions, and whether the last level may
    /// stop early.
    pub schedule: ScheduleKind,
}

impl CaptureSpec {
    /// The defaults of `swatch capture` and the API for `class`: 2000 iterations at 256²,
    /// seed 0, the class's patterns, three starts.
    pub fn new(class: MaterialClass) -> Self {
        Self {
            class,
            patterns: PatternChoice::default(),
            resolution: limits::DEFAULT_RESOLUTION,
            iterations: limits::DEFAULT_ITERATIONS,
            seed: 0,
            starts: Starts::default(),
            schedule: ScheduleKind::default(),
        }
    }

    /// Checks resolution, iterations and pattern count against [`swatch_core::limits`].
    pub fn check(&self) -> Result<(), LimitError> {
        limits::check_resolution(self.resolution)?;
        limits::check_iterations(self.iterations)?;
        if let Some(p) = self.patterns.explicit() {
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

/// One candidate input set of a race, ready to optimise.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// Its name (`class`, `detail`, `structure:hexagons`...).
    pub name: String,
    /// Its maps.
    pub patterns: Vec<PatternSpec>,
    /// What was fitted to the photo.
    pub notes: Vec<String>,
    /// The prior's architecture for it.
    pub arch: Architecture,
    /// Its inputs at R0.
    pub inputs: Tensor<f32>,
    /// Its inputs at each level of the schedule below the last.
    pub coarse: Vec<Tensor<f32>>,
}

/// A capture ready to optimise: everything derived from the photo and the request.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The request.
    pub spec: CaptureSpec,
    /// The patterns optimised against: the explicit ones, the class defaults as fitted, or
    /// the race's winner (the first candidate until the race has run).
    pub patterns: Vec<PatternSpec>,
    /// What fitting the patterns to the photo changed (empty for explicit patterns).
    pub adapted: Vec<String>,
    /// The candidate sets a race chooses among (none without a race).
    pub candidates: Vec<Candidate>,
    /// The race's outcome, once it has run (or was read back from a checkpoint).
    pub race: Option<RaceRecord>,
    /// The prior's architecture.
    pub arch: Architecture,
    /// The inputs at R0, `N × R0 × R0`.
    pub inputs: Tensor<f32>,
    /// The inputs at each level of the schedule below the last.
    pub coarse: Vec<Tensor<f32>>,
    /// The photo at R0, `3 × R0 × R0` in [0, 1].
    pub photo: Tensor<f32>,
    /// The photo at each level of the schedule below the last (area-averaged from R0).
    pub coarse_photos: Vec<Tensor<f32>>,
    /// The photo's detail law above R0, stored with every material the capture makes.
    pub detail: Option<DetailLaw>,
    /// The levels the optimisation climbs through.
    pub schedule: Schedule,
    /// The parameters to start from instead of a seeded initialisation (an edit starts from
    /// its parent's weights, H and S), with fresh Adam moments.
    pub start: Option<Vec<f32>>,
    /// Guide maps (edits only).
    pub guides: Vec<Guide>,
    /// Whether the specular level is fitted or held ([`SpecularFit::for_capture`]); an edit
    /// holds its parent's.
    pub specular: SpecularFit,
}

/// What a capture does with the specular level F0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpecularFit {
    /// Optimised with H and S, from the start's level.
    Fitted,
    /// Held at this level, which the material records exactly (the optimiser's parameter
    /// `u = ln(F0/0.04)` does not round-trip every f32).
    Held(f32),
}

impl SpecularFit {
    /// A capture's of `iterations`: [`SpecularFit::Fitted`] where [`fits_specular`], else
    /// SPEC.md's level held.
    pub fn for_capture(iterations: u64) -> Self {
        if fits_specular(iterations) {
            SpecularFit::Fitted
        } else {
            SpecularFit::Held(swatch_core::render::DEFAULT_SPECULAR)
        }
    }

    /// Whether the optimiser moves the level.
    pub fn is_fitted(self) -> bool {
        self == SpecularFit::Fitted
    }

    /// `m`, made from an optimised state by [`material`], as this capture describes it: with
    /// the capture's detail law, and a held level as it was given.
    fn finish(self, m: Material, detail: &Option<DetailLaw>) -> Material {
        Material {
            detail: detail.clone(),
            specular: match self {
                SpecularFit::Fitted => m.specular,
                SpecularFit::Held(v) => v,
            },
            ..m
        }
    }
}

/// Whether a capture of `iterations` fits the specular level F0 beside H and S, or keeps
/// SPEC.md's 0.04: fitted below [`MATTE_START_BELOW`], the short captures that also start
/// matte. Measured (release, 256², seed 1): at 300 iterations a fitted level is even on the
/// metric over the ten photos (TD x0.99, spectrum x1.00), lifts the worst one against the
/// reference (bricks_red_2, TD x1.26 to x1.09) and takes book_brown's lavender blotches away,
/// which a fixed 0.04 makes the fit paint into the albedo; at 2000 the albedo has time to
/// settle and the fitted level costs the leathers TD (x1.19 and x1.50), so SPEC's stays.
pub fn fits_specular(iterations: u64) -> bool {
    iterations < MATTE_START_BELOW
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
    let decoded = match photo {
        PhotoSource::Bytes(b) => DecodedPhoto::decode(b, &limits)?,
        PhotoSource::File(p) => DecodedPhoto::read_file(p, &limits)?,
    };
    let photo = decoded.square(spec.resolution)?;
    let detail = DetailLaw::of_photo(&decoded, spec.resolution)?;
    let res = spec.resolution as usize;
    let schedule = Schedule::plan(spec.schedule, spec.resolution, u64::from(spec.iterations));
    let coarse_res: Vec<usize> = schedule.levels[..schedule.levels.len() - 1]
        .iter()
        .map(|l| l.resolution as usize)
        .collect();
    let at_levels = |p: &[PatternSpec]| -> Result<Vec<Tensor<f32>>, PatternError> {
        coarse_res
            .iter()
            .map(|&r| patterns::generate_inputs(p, r, images))
            .collect()
    };
    let raced = matches!(spec.patterns, PatternChoice::Auto)
        && schedule.first_iterations() >= RacePlan::min_total(schedule.starts_coarse());
    let mut candidates = Vec::new();
    let (patterns, adapted) = match &spec.patterns {
        PatternChoice::Explicit(p) => (p.clone(), Vec::new()),
        _ if raced => {
            for p in patterns::propose(
                spec.class,
                spec.seed,
                &photo,
                patterns::STRUCTURE_CANDIDATES,
            ) {
                candidates.push(Candidate {
                    inputs: patterns::generate_inputs(&p.patterns, res, images)?,
                    coarse: at_levels(&p.patterns)?,
                    arch: arch_for(&p.patterns),
                    name: p.name,
                    patterns: p.patterns,
                    notes: p.notes,
                });
            }
            (candidates[0].patterns.clone(), candidates[0].notes.clone())
        }
        _ => {
            let mut p = patterns::class_defaults(spec.class, spec.seed);
            let (_, changes) = patterns::adapt_to_photo(&mut p, &photo);
            (p, changes)
        }
    };
    let (inputs, coarse) = match candidates.first() {
        Some(c) => (c.inputs.clone(), c.coarse.clone()),
        None => (
            patterns::generate_inputs(&patterns, res, images)?,
            at_levels(&patterns)?,
        ),
    };
    let coarse_photos = coarse_res.iter().map(|&r| downsample(&photo, r)).collect();
    if candidates.len() < 2 {
        candidates.clear();
    }
    Ok(Prepared {
        specular: SpecularFit::for_capture(u64::from(spec.iterations)),
        spec,
        arch: arch_for(&patterns),
        patterns,
        adapted,
        candidates,
        race: None,
        inputs,
        coarse,
        photo,
        coarse_photos,
        detail,
        schedule,
        start: None,
        guides: Vec::new(),
    })
}

/// The prior's architecture for `patterns`.
fn arch_for(patterns: &[PatternSpec]) -> Architecture {
    Architecture {
        inputs: patterns.len() as u16,
        ..Architecture::default()
    }
}

impl Prepared {
    /// The race's plan for this capture (`None` when it has no candidates to race).
    pub fn race_plan(&self) -> Option<RacePlan> {
        RacePlan::for_capture(
            self.schedule.first_iterations(),
            self.candidates.len(),
            self.schedule.starts_coarse(),
        )
    }

    /// Iterations taken off the winner's for the race: at the capture's own resolution, the
    /// losers' beyond what the start choice the race replaces would have spent; 0 at a coarser
    /// first level, until a race is decided, and without one.
    pub fn race_offset(&self) -> u64 {
        let Some(record) = &self.race else {
            return 0;
        };
        // A pyramid's winner keeps every iteration of its first level: taking the losers' off
        // cut the level where the layout is learnt (black leather's class defaults won, then
        // ran 251 of the 500 at 64² and ended x1.10 worse in TD than a class capture; left
        // whole, x0.90 of that). The losers cost little there: a 64² iteration about an
        // eighth of a 256² one.
        if self.schedule.starts_coarse() {
            return 0;
        }
        let plan = &record.plan;
        let s = self.spec.starts;
        let total = u64::from(self.spec.iterations);
        let starts = if s.count > 1 && total >= s.min_total.max(u64::from(s.warmup)) {
            u64::from(s.count - 1) * u64::from(s.warmup)
        } else {
            0
        };
        record.losers_work.saturating_sub(starts).min(
            self.schedule
                .first_iterations()
                .saturating_sub(plan.winner_iterations() + 1),
        )
    }

    /// Makes candidate `index` the capture's patterns and inputs; `false` (nothing changed)
    /// when there is no such candidate.
    fn choose(&mut self, index: usize) -> bool {
        let Some(c) = self.candidates.get(index) else {
            return false;
        };
        self.patterns = c.patterns.clone();
        self.adapted = c.notes.clone();
        self.arch = c.arch;
        self.inputs = c.inputs.clone();
        self.coarse = c.coarse.clone();
        true
    }

    /// Takes a checkpoint's race outcome: the winner it names must be this capture's
    /// candidate of that name and patterns (a resumed job prepares the same candidates).
    fn adopt(&mut self, record: &RaceRecord) -> Result<(), EngineError> {
        let fits =
            record.entries.len() == self.candidates.len()
                && record.entries.iter().zip(&self.candidates).all(|(e, c)| {
                    e.name == c.name && e.patterns == patterns::format_list(&c.patterns)
                });
        if !fits || !self.choose(record.winner) {
            return Err(EngineError::Invalid(
                "the checkpoint's race names other candidates than this capture's".into(),
            ));
        }
        self.race = Some(record.clone());
        Ok(())
    }

    /// The state a run starts from: the given start's parameters, or the seed's own
    /// initialisation (matte for a short capture); Adam's moments fresh either way.
    pub fn fresh_state(&self) -> OptimState {
        match &self.start {
            Some(params) => OptimState {
                adam: Adam::new(params.len(), AdamConfig::default()),
                params: params.clone(),
            },
            None => start_state(
                &self.arch,
                self.spec.seed,
                0,
                u64::from(self.spec.iterations),
            ),
        }
    }

    /// The engine's problem for candidate `index` of the race (which runs at the schedule's
    /// first level), starting from `state`.
    fn candidate_problem(&self, index: usize, vgg: Arc<Vgg<f32>>, state: OptimState) -> Problem {
        let c = &self.candidates[index];
        Problem {
            arch: c.arch,
            inputs: c.coarse.first().unwrap_or(&c.inputs).clone(),
            photo: self.coarse_photos.first().unwrap_or(&self.photo).clone(),
            vgg,
            state,
            guides: self.guides.clone(),
            photo_term: self.photo_term(),
            fit_specular: self.specular.is_fitted(),
        }
    }

    /// The engine's problem at level `level` of the schedule (R0 at the last), starting from
    /// `state` with that level's learning rate.
    pub fn level_problem(
        &self,
        level: usize,
        vgg: Arc<Vgg<f32>>,
        mut state: OptimState,
    ) -> Problem {
        if let Some(l) = self.schedule.levels.get(level) {
            state.adam.config.lr = l.lr;
        }
        Problem {
            arch: self.arch,
            inputs: self.coarse.get(level).unwrap_or(&self.inputs).clone(),
            photo: self.coarse_photos.get(level).unwrap_or(&self.photo).clone(),
            vgg,
            state,
            // Guides are maps at R0; edits, the only users, run one level.
            guides: if level + 1 >= self.schedule.levels.len() {
                self.guides.clone()
            } else {
                Vec::new()
            },
            photo_term: self.photo_term(),
            fit_specular: self.specular.is_fitted(),
        }
    }

    /// How the photo term weighs its parts, every level and every problem alike (see
    /// [`crate::loss::PhotoTerm::CAPTURE`]).
    pub fn photo_term(&self) -> crate::loss::PhotoTerm {
        crate::loss::PhotoTerm::CAPTURE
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
            photo_term: self.photo_term(),
            fit_specular: self.specular.is_fitted(),
        }
    }

    /// How this capture's states become materials at each level (for previews).
    pub fn level_materials(&self) -> LevelMaterials {
        LevelMaterials {
            arch: self.arch,
            patterns: self.patterns.clone(),
            resolutions: self.schedule.levels.iter().map(|l| l.resolution).collect(),
            detail: self.detail.clone(),
            specular: self.specular,
        }
    }

    /// The material an optimisation state of this capture describes.
    pub fn material(&self, state: &OptimState) -> Material {
        let m = material(
            self.arch,
            self.spec.resolution,
            state,
            self.patterns.clone(),
        );
        self.specular.finish(m, &self.detail)
    }
}

/// What turns a state reached at some level of a capture into a material: the capture's
/// (chosen) patterns and architecture, and each level's resolution.
#[derive(Clone, Debug)]
pub struct LevelMaterials {
    arch: Architecture,
    patterns: Vec<PatternSpec>,
    resolutions: Vec<u32>,
    detail: Option<DetailLaw>,
    specular: SpecularFit,
}

impl LevelMaterials {
    /// The material `state` describes at `level`: optimised at that level's resolution, so
    /// rendered larger by the kernel rule like any material (the last level's is R0).
    pub fn material(&self, level: usize, state: &OptimState) -> Material {
        let last = self.resolutions.last().copied().unwrap_or(0);
        let r0 = self.resolutions.get(level).copied().unwrap_or(last);
        let m = material(self.arch, r0, state, self.patterns.clone());
        self.specular.finish(m, &self.detail)
    }
}

/// The material described by an optimisation state (with no detail law).
pub fn material(
    arch: Architecture,
    r0: u32,
    state: &OptimState,
    patterns: Vec<PatternSpec>,
) -> Material {
    let (w, h, s, f0) = split(&state.params);
    let (lo, hi) = swatch_core::render::SPECULAR_RANGE;
    Material {
        arch,
        r0,
        weights: w.to_vec(),
        height_scale: h,
        light_scale: s,
        // As the renderer used it: the optimised value may sit past a bound.
        specular: f0.clamp(lo, hi),
        patterns,
        detail: None,
    }
}

/// What a running capture tells its caller, and how the caller stops it.
pub trait Observer {
    /// Candidate `name` finished its run in a round of the race.
    fn race_ran(&mut self, _step: &RaceStep, _name: &str) -> Control {
        Control::Continue
    }

    /// The race is decided (or its outcome was read back from a checkpoint): checkpoints
    /// from now on must carry it.
    fn race_decided(&mut self, _record: &RaceRecord) {}

    /// Start `k` of `count` finished its warm-up with `loss`.
    fn start_tried(&mut self, _k: u32, _count: u32, _loss: f64) -> Control {
        Control::Continue
    }

    /// The start choice's first start (or the race's first candidate) has run
    /// [`Starts::look`] iterations, to capture iteration `iteration` with `loss`, its state in
    /// `engine`; `materials` turns it into a material: a first one to show while the choice
    /// (or the race) goes on.
    fn start_looked(
        &mut self,
        _engine: &dyn Engine,
        _iteration: u64,
        _loss: f64,
        _materials: &LevelMaterials,
    ) -> Control {
        Control::Continue
    }

    /// The optimisation proper starts (after the start choice, or from a resumed state) at
    /// `iteration`, where the last recorded loss was `loss`; `prepared` now holds the inputs
    /// it optimises.
    fn optimise_from(&mut self, _iteration: u64, _loss: Option<f64>, _prepared: &Prepared) {}

    /// Level `index` of the schedule ended at capture iteration `iteration`, its state in
    /// `engine` (the next level's engine is made after this returns). An error (a state that
    /// could not be read back) ends the capture with that error.
    fn level_finished(
        &mut self,
        _index: usize,
        _level: &Level,
        _engine: &dyn Engine,
        _iteration: u64,
    ) -> Result<(), EngineError> {
        Ok(())
    }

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
    /// The race's outcome, when the capture raced its candidates.
    pub race: Option<RaceRecord>,
}

/// How a run of [`run`] ended.
#[derive(Debug)]
pub struct Captured {
    /// The final state (all iterations done when `complete`).
    pub state: OptimState,
    /// The loss history, a resumed checkpoint's included.
    pub history: Vec<LossRecord>,
    /// True when every iteration asked for is done, or the loss reached a plateau; false
    /// when the observer stopped it.
    pub complete: bool,
    /// Why it ended, when it is complete.
    pub stop: Option<StopReason>,
    /// The material's loss: that of the weights in `state`, evaluated once more, when the run
    /// is complete; else the last iteration's record (none before any iteration).
    pub loss: Option<LossTerms>,
    /// The start the choice picked, when there was one.
    pub chosen_start: Option<u32>,
    /// The race's outcome, when there was one (also in [`Prepared::race`]).
    pub race: Option<RaceRecord>,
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
/// start: the race among its candidates (after which `prepared` holds the winner), or the
/// choice among [`CaptureSpec::starts`]; progress every `report_every` iterations, counted
/// in the capture's iterations (the race's included). A stop during the race or the start
/// choice hands back the seed's fresh state (so a resumed job chooses again), a stop later
/// the state reached.
pub fn run(
    prepared: &mut Prepared,
    vgg: Arc<Vgg<f32>>,
    maker: &dyn EngineMaker,
    resume: Option<Resume>,
    report_every: u32,
    observer: &mut dyn Observer,
) -> Result<Captured, CaptureError> {
    let started = Instant::now();
    // The iterations asked for decide whether starts are tried; those planned are shown.
    let total = u64::from(prepared.spec.iterations);
    let planned = prepared.schedule.total();
    let (mut resumed_from, mut resume_refused) = (None, None);
    let mut history = Vec::new();
    let mut resume_state = None;
    if let Some(r) = resume {
        let adopted = match (&r.race, prepared.candidates.is_empty()) {
            (Some(record), false) => prepared.adopt(record),
            (None, true) => Ok(()),
            (Some(_), true) => Err(EngineError::Invalid(
                "the checkpoint raced candidates this capture does not have".into(),
            )),
            // Stopped before the race ended: the race runs again, to the same result.
            (None, false) => Err(EngineError::Invalid(
                "the checkpoint has no race outcome".into(),
            )),
        };
        match adopted {
            Ok(()) => resume_state = Some((r.state, r.history)),
            Err(e) => resume_refused = Some(e),
        }
    }
    if let Some(record) = &prepared.race {
        observer.race_decided(record);
    }
    // One engine at a time: the race makes its own, so the capture's is made only when used.
    let at_level = |p: &Prepared, level: usize, state: OptimState| {
        maker.make(p.level_problem(level, vgg.clone(), state))
    };
    let mut engine = None;
    if let Some((state, h)) = resume_state {
        let step = state.iteration();
        let level = prepared.schedule.level_at(step, prepared.race_offset());
        let mut e = at_level(prepared, level, prepared.fresh_state())?;
        match e.set_state(state) {
            Ok(()) => {
                history = h;
                resumed_from = Some(step + prepared.race_offset());
                engine = Some(e);
            }
            Err(err) => {
                if prepared.race.take().is_some() {
                    prepared.choose(0);
                } else if level == 0 {
                    engine = Some(e);
                }
                resume_refused = Some(err);
            }
        }
    }
    let mut stopped = false;
    let mut chosen_start = None;
    if resumed_from.is_none() {
        if let Some(plan) = prepared.race_plan() {
            let won = {
                let p = &*prepared;
                // The first candidate is the capture's patterns until the race is decided.
                let materials = p.level_materials();
                race::race(
                    p.candidates.len(),
                    &plan,
                    p.spec.starts.look,
                    |i, state| {
                        let state = state.unwrap_or_else(|| {
                            start_state(&p.candidates[i].arch, p.spec.seed, i as u32, total)
                        });
                        maker.make(p.candidate_problem(i, vgg.clone(), state))
                    },
                    |event| {
                        let c = match event {
                            RaceEvent::Look { engine, loss } => {
                                observer.start_looked(engine, engine.iteration(), loss, &materials)
                            }
                            RaceEvent::Ran(step) => {
                                observer.race_ran(step, &p.candidates[step.candidate].name)
                            }
                        };
                        stopped = c == Control::Stop;
                        c
                    },
                )?
            };
            if let Some(won) = won {
                let record = RaceRecord {
                    losers_work: won.work - plan.winner_iterations(),
                    entries: prepared
                        .candidates
                        .iter()
                        .zip(won.scores)
                        .map(|(c, scores)| RaceEntry {
                            name: c.name.clone(),
                            patterns: patterns::format_list(&c.patterns),
                            notes: c.notes.clone(),
                            scores,
                        })
                        .collect(),
                    winner: won.index,
                    plan,
                };
                prepared.choose(won.index);
                observer.race_decided(&record);
                prepared.race = Some(record);
                engine = Some(at_level(prepared, 0, won.state)?);
                history = won.history;
            } else {
                stopped = true;
            }
        } else {
            let e = match engine.take() {
                Some(e) => e,
                None => at_level(prepared, 0, prepared.fresh_state())?,
            };
            let engine = engine.insert(e);
            // A given start (an edit's parent) is kept, never replaced by a seeded one.
            let starts = match prepared.start {
                Some(_) => Starts {
                    count: 1,
                    ..prepared.spec.starts
                },
                None => prepared.spec.starts,
            };
            let materials = prepared.level_materials();
            chosen_start = choose_start(
                engine.as_mut(),
                &prepared.arch,
                prepared.spec.seed,
                total,
                starts,
                &mut history,
                |event| {
                    let c = match event {
                        StartEvent::Look { engine, loss } => {
                            observer.start_looked(engine, engine.iteration(), loss, &materials)
                        }
                        StartEvent::Tried { k, loss } => {
                            observer.start_tried(k, starts.count, loss)
                        }
                    };
                    stopped = c == Control::Stop;
                    c
                },
            )?;
        }
    }
    // A stop in the race leaves the seed's fresh state: the race runs again on resume.
    let mut engine = match engine {
        Some(e) => e,
        None => at_level(prepared, 0, prepared.fresh_state())?,
    };
    // The winner's own iterations: the capture's, less the race's cost (taken off the first
    // level, where the race ran).
    let offset = prepared.race_offset();
    let ends = prepared.schedule.ends(offset);
    let last = ends.len() - 1;
    let own_total = ends[last];
    let mut plateaued = None;
    if !stopped {
        observer.optimise_from(
            engine.iteration() + offset,
            history.last().map(|r| r.terms.total),
            prepared,
        );
        let mut failure = None;
        // The detector watches the last level and replays the history so far, so a resumed
        // capture stops where an uninterrupted one does.
        let origin = if last > 0 { ends[last - 1] } else { 0 };
        let mut plateau = prepared
            .schedule
            .stop
            .map(|rule| (Plateau::new(rule, origin, &history), history.len()));
        let mut level = prepared.schedule.level_at(engine.iteration(), offset);
        // A checkpoint taken where the plateau was reached resumes finished.
        plateaued = plateau.as_ref().and_then(|(d, _)| d.reached());
        // Stopped by the observer (at a level's end too, where the iteration says nothing).
        let mut halted = false;
        // The start choice and the race ran at SPEC.md's rate; the level's own goes on.
        let mut state = engine.state()?;
        let lr = prepared.schedule.levels[level].lr;
        if state.adam.config.lr != lr {
            state.adam.config.lr = lr;
            engine.set_state(state)?;
        }
        loop {
            // The levels still to come, in iterations of this one (cost grows with pixels).
            let here = f64::from(prepared.schedule.levels[level].resolution);
            let later: f64 = prepared.schedule.levels[level + 1..]
                .iter()
                .map(|l| l.iterations as f64 * (f64::from(l.resolution) / here).powi(2))
                .sum();
            let first = engine.iteration();
            // The material averages the last level's last iterates; the levels below end on
            // their last (their weights carry on).
            let average_last = match level == last {
                true => prepared.schedule.average_last,
                false => 1,
            };
            if plateaued.is_none() {
                optimise_into(
                    engine.as_mut(),
                    ends[level],
                    report_every,
                    average_last,
                    &mut history,
                    |p, e, h, mean| {
                        if let Some((detector, seen)) = &mut plateau {
                            h[*seen..].iter().for_each(|r| detector.push(r));
                            *seen = h.len();
                            plateaued = plateaued.or(detector.reached());
                        }
                        // The run ends here: its state takes the mean before the observer
                        // sees it, so a checkpoint taken now holds the material's weights.
                        let ends_here = plateaued.is_some() || p.iteration >= ends[last];
                        if let (true, Some(mean)) = (level == last && ends_here, mean) {
                            let averaged = e.state().and_then(|mut s| {
                                s.params = mean.to_vec();
                                e.set_state(s)
                            });
                            if let Err(err) = averaged {
                                failure = Some(err);
                                return Control::Stop;
                            }
                        }
                        let per = p.elapsed.as_secs_f64() / (p.iteration - first).max(1) as f64;
                        let shown = Progress {
                            iteration: p.iteration + offset,
                            total: planned,
                            level,
                            eta: p.eta + std::time::Duration::from_secs_f64(per * later),
                            ..*p
                        };
                        match observer.progress(&shown, &*e, h) {
                            Ok(Control::Continue) => {}
                            Ok(Control::Stop) => {
                                halted = true;
                                return Control::Stop;
                            }
                            Err(err) => {
                                failure = Some(err);
                                return Control::Stop;
                            }
                        }
                        match plateaued {
                            Some(_) => Control::Stop,
                            None => Control::Continue,
                        }
                    },
                )?;
            }
            if let Some(e) = failure {
                return Err(e.into());
            }
            if halted || plateaued.is_some() || level == last {
                break;
            }
            // The level's material, at its own resolution, to whoever shows previews.
            observer.level_finished(
                level,
                &prepared.schedule.levels[level],
                engine.as_ref(),
                engine.iteration() + offset,
            )?;
            // Up a level: the weights and Adam's moments carry over; the new engine
            // computes the photo's Gram matrices at its resolution.
            level += 1;
            let state = engine.state()?;
            engine = at_level(prepared, level, state)?;
        }
    }
    let state = engine.state()?;
    let stop = if plateaued.is_some() {
        plateaued
    } else if !stopped && state.iteration() >= own_total {
        Some(StopReason::Budget {
            iteration: state.iteration(),
        })
    } else {
        None
    };
    // No iteration recorded the loss of a finished run's weights: each records the loss before
    // its update, and the weights may be a mean of iterates ([`Schedule::average_last`]).
    let loss = match stop {
        Some(_) => Some(engine.evaluate()?),
        None => history.last().map(|r| r.terms),
    };
    Ok(Captured {
        complete: stop.is_some(),
        stop,
        loss,
        state,
        history,
        chosen_start,
        race: prepared.race.clone(),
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

    /// A 64² capture of `iterations`, every one run (the pyramid's tests ask for it).
    fn spec(iterations: u32) -> CaptureSpec {
        CaptureSpec {
            resolution: 64,
            iterations,
            schedule: ScheduleKind::Paper,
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
            // Progress counts the capture's iterations; a race's winner ran fewer of its own.
            assert!(engine.iteration() <= p.iteration);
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
                patterns: PatternChoice::Explicit(Vec::new()),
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
            patterns: PatternChoice::Explicit(one.clone()),
            ..spec(5)
        };
        let p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
        assert_eq!((p.patterns, p.arch.inputs), (one, 1));
        assert!(p.adapted.is_empty());
    }

    #[test]
    fn a_run_goes_to_its_end_and_its_material_is_the_final_state() {
        let png = photo_png();
        let mut p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let mut seen = Vec::new();
        let mut watch = Watch(|pr: &Progress| {
            seen.push(pr.iteration);
            Control::Continue
        });
        let out = run(&mut p, vgg(), &CpuMaker, None, 5, &mut watch).unwrap();
        assert!(out.complete);
        assert_eq!(out.state.iteration(), 12);
        assert_eq!(out.history.len(), 12);
        assert_eq!(seen, [5, 10, 12]);
        assert_eq!(out.engine, "cpu");
        let m = p.material(&out.state);
        assert_eq!(m.patterns, p.patterns);
        assert_eq!(
            m.weights.len() + crate::pipeline::SCALAR_COUNT,
            out.state.params.len()
        );
        // The specular level is fitted with the rest: it has left SPEC.md's, and the
        // material holds the level the last render used.
        let (_, h, s, f0) = crate::pipeline::split(&out.state.params);
        assert_eq!((m.height_scale, m.light_scale, m.specular), (h, s, f0));
        assert_ne!(m.specular, swatch_core::render::DEFAULT_SPECULAR);
        // A 64 px photo at R0 = 64 has no pixels above the grid: no detail law.
        assert_eq!((p.detail, m.detail), (None, None));
    }

    #[test]
    fn short_captures_fit_the_specular_level_and_longer_ones_hold_specs() {
        let png = photo_png();
        let below = MATTE_START_BELOW as u32;
        for (iterations, fitted) in [(below - 1, true), (below, false)] {
            let p = prepare(
                PhotoSource::Bytes(&png),
                spec(iterations),
                &ImageInputs::new(),
            )
            .unwrap();
            assert_eq!(p.specular.is_fitted(), fitted, "{iterations} iterations");
            let start = p.fresh_state();
            let mut engine = CpuMaker
                .make(p.problem(vgg(), start.clone()))
                .expect("engine");
            engine.run(5, &mut Vec::new()).expect("run");
            let level = |s: &OptimState| crate::pipeline::split(&s.params).3;
            let end = level(&engine.state().unwrap());
            assert_eq!(level(&start), swatch_core::render::DEFAULT_SPECULAR);
            if fitted {
                assert_ne!(
                    end,
                    level(&start),
                    "{iterations} iterations: the level stayed"
                );
            } else {
                assert_eq!(
                    end,
                    level(&start),
                    "{iterations} iterations: the level moved"
                );
            }
        }
    }

    #[test]
    fn a_photo_larger_than_r0_gives_every_material_of_the_capture_its_detail_law() {
        let mut t = Tensor::zeros(3, 160, 160);
        for (i, v) in t.data.iter_mut().enumerate() {
            *v = ((i * 7919) % 251) as f32 / 251.0;
        }
        let png = export::png_rgb8(&t).unwrap();
        let q = CaptureSpec {
            schedule: ScheduleKind::Pyramid,
            ..spec(8)
        };
        let p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
        let law = p
            .detail
            .clone()
            .expect("a 160 px photo has detail above a 64 grid");
        assert_eq!(law.at, 32);
        let state = crate::engine::initial_state(&p.arch, 1);
        assert_eq!(p.material(&state).detail, Some(law.clone()));
        assert_eq!(
            p.level_materials().material(0, &state).detail,
            Some(law.clone())
        );
        let m = p.material(&state);
        let back = swatch_core::blob::decode(&swatch_core::blob::encode(&m).unwrap()).unwrap();
        assert_eq!(back.detail, Some(law));
    }

    #[test]
    fn a_stopped_run_resumes_to_the_same_result() {
        let png = photo_png();
        let mut p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let whole = run(
            &mut p,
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
        let half = run(&mut p, vgg(), &CpuMaker, None, 4, &mut stop).unwrap();
        assert!(!half.complete);
        assert_eq!(half.state.iteration(), 4);
        let resume = Resume {
            state: half.state,
            history: half.history,
            race: half.race,
        };
        let rest = run(
            &mut p,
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
        let mut p = prepare(PhotoSource::Bytes(&png), spec(3), &ImageInputs::new()).unwrap();
        let mut bad = p.fresh_state();
        bad.adam.v.pop();
        let resume = Resume {
            state: bad,
            history: Vec::new(),
            race: None,
        };
        let out = run(
            &mut p,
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
        let mut p = prepare(PhotoSource::Bytes(&png), spec(12), &ImageInputs::new()).unwrap();
        let mut failing = StopAfter {
            after: 2,
            seen: Vec::new(),
            fail: true,
        };
        let e = run(&mut p, vgg(), &CpuMaker, None, 4, &mut failing).unwrap_err();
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
            look: 0,
        };
        let mut p = prepare(
            PhotoSource::Bytes(&png),
            CaptureSpec { starts, ..spec(6) },
            &ImageInputs::new(),
        )
        .unwrap();
        let out = run(&mut p, vgg(), &CpuMaker, None, 2, &mut StopAtStart).unwrap();
        assert!(!out.complete);
        assert_eq!(out.state, p.fresh_state());
        assert!(out.history.is_empty());
    }

    /// The shortest capture on one level that races.
    const RACED: u32 = MIN_RACE_TOTAL_AT_R0 as u32;

    /// An auto capture long enough to race, on the 64² test photo.
    fn raced(iterations: u32) -> Prepared {
        let png = photo_png();
        let q = CaptureSpec {
            patterns: PatternChoice::Auto,
            ..spec(iterations)
        };
        prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap()
    }

    #[test]
    fn only_auto_captures_long_enough_have_candidates() {
        let p = raced(RACED);
        assert!(p.candidates.len() >= 2, "{}", p.candidates.len());
        assert_eq!(p.candidates[0].name, "class");
        assert_eq!(p.patterns, p.candidates[0].patterns);
        assert_eq!(p.inputs, p.candidates[0].inputs);
        assert!(raced(RACED - 1).candidates.is_empty());
        let png = photo_png();
        for choice in [
            PatternChoice::Class,
            PatternChoice::Explicit(vec![PatternSpec::with_defaults(
                patterns::PatternKind::Fbm,
                1,
            )]),
        ] {
            let q = CaptureSpec {
                patterns: choice,
                ..spec(RACED)
            };
            let p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
            assert!(p.candidates.is_empty());
            assert!(p.race_plan().is_none());
        }
    }

    #[test]
    fn a_race_keeps_the_best_candidate_and_its_cost_comes_out_of_the_iterations() {
        let mut p = raced(RACED);
        // Inside the first round's unscored part (rounds of 41 here).
        p.spec.starts.look = 4;
        let plan = p.race_plan().unwrap();
        let count = p.candidates.len();
        let mut ran = Vec::new();
        struct Record<'a>(
            &'a mut Vec<(usize, String, u64)>,
            Vec<u64>,
            Vec<(u64, String)>,
        );
        impl Observer for Record<'_> {
            fn race_ran(&mut self, step: &RaceStep, name: &str) -> Control {
                self.0.push((step.round, name.to_string(), step.work));
                Control::Continue
            }
            fn start_looked(
                &mut self,
                engine: &dyn Engine,
                iteration: u64,
                _: f64,
                materials: &LevelMaterials,
            ) -> Control {
                let m = materials.material(0, &engine.state().unwrap());
                self.2.push((iteration, patterns::format_list(&m.patterns)));
                Control::Continue
            }
            fn progress(
                &mut self,
                p: &Progress,
                _: &dyn Engine,
                _: &[LossRecord],
            ) -> Result<Control, EngineError> {
                assert_eq!(p.total, u64::from(RACED));
                self.1.push(p.iteration);
                Ok(Control::Continue)
            }
        }
        let first = patterns::format_list(&p.candidates[0].patterns);
        let mut obs = Record(&mut ran, Vec::new(), Vec::new());
        let out = run(&mut p, vgg(), &CpuMaker, None, 20, &mut obs).unwrap();
        let shown = obs.1;
        // A first material while the race goes on: the first candidate's, at its look.
        assert_eq!(obs.2, vec![(4, first)]);
        assert!(out.complete);
        assert_eq!(
            shown.last(),
            Some(&u64::from(RACED)),
            "progress ends at the capture's iterations"
        );
        let record = out.race.clone().unwrap();
        assert_eq!(Some(&record), p.race.as_ref());
        // The losers' work is taken off beyond the start choice's the race replaces.
        let offset = p.race_offset();
        let s = p.spec.starts;
        let replaced = u64::from(s.count - 1) * u64::from(s.warmup);
        assert_eq!(offset, record.losers_work.saturating_sub(replaced));
        assert!(offset + replaced >= plan.losers_work(count));
        assert_eq!(record.entries.len(), count);
        assert_eq!(p.patterns, p.candidates[record.winner].patterns);
        assert_eq!(p.arch.inputs as usize, p.patterns.len());
        assert_eq!(out.state.iteration(), u64::from(RACED) - offset);
        assert_eq!(out.history.len() as u64, u64::from(RACED) - offset);
        // Every candidate ran the first round; the winner every round, best in the last.
        let runs: usize = record.entries.iter().map(|e| e.scores.len()).sum();
        assert_eq!(ran.len(), runs);
        assert!(
            runs as u64
                >= (0..plan.rounds.len())
                    .map(|r| plan.running(count, r) as u64)
                    .sum::<u64>()
        );
        assert!(record.entries.iter().all(|e| !e.scores.is_empty()));
        let w = &record.entries[record.winner];
        assert_eq!(w.scores.len(), plan.rounds.len());
        let last = plan.rounds.len() - 1;
        for e in &record.entries {
            if e.scores.len() == plan.rounds.len() {
                // The class defaults keep the win unless beaten by the margin.
                let bar = if record.winner == 0 {
                    1.0 - race::CHALLENGE_MARGIN
                } else {
                    1.0
                };
                assert!(bar * w.scores[last].unwrap() <= e.scores[last].unwrap());
            }
        }
        assert_eq!(ran.last().map(|r| r.2), Some(plan.work(count)));
        let m = p.material(&out.state);
        assert_eq!(m.patterns, p.patterns);
    }

    #[test]
    fn a_raced_capture_stopped_after_the_race_resumes_to_the_same_result() {
        let whole = {
            let mut p = raced(RACED);
            run(
                &mut p,
                vgg(),
                &CpuMaker,
                None,
                20,
                &mut Watch(|_: &Progress| Control::Continue),
            )
            .unwrap()
        };
        let mut first = raced(RACED);
        let mut stop = StopAfter {
            after: 1,
            seen: Vec::new(),
            fail: false,
        };
        let half = run(&mut first, vgg(), &CpuMaker, None, 20, &mut stop).unwrap();
        assert!(!half.complete);
        assert!(half.race.is_some());
        // A new process prepares the same candidates and takes the recorded winner.
        let mut again = raced(RACED);
        let resume = Resume {
            state: half.state,
            history: half.history,
            race: half.race,
        };
        let rest = run(
            &mut again,
            vgg(),
            &CpuMaker,
            Some(resume),
            20,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert!(rest.resume_refused.is_none());
        assert_eq!(rest.state, whole.state);
        assert_eq!(rest.history, whole.history);
        assert_eq!(rest.race, whole.race);
        assert_eq!(again.patterns, first.patterns);
    }

    #[test]
    fn a_stop_in_the_race_hands_back_the_fresh_state_and_a_foreign_race_is_refused() {
        struct StopInRace;
        impl Observer for StopInRace {
            fn race_ran(&mut self, _: &RaceStep, _: &str) -> Control {
                Control::Stop
            }
            fn progress(
                &mut self,
                _: &Progress,
                _: &dyn Engine,
                _: &[LossRecord],
            ) -> Result<Control, EngineError> {
                panic!("no progress after a stop in the race");
            }
        }
        let mut p = raced(RACED);
        let out = run(&mut p, vgg(), &CpuMaker, None, 20, &mut StopInRace).unwrap();
        assert!(!out.complete && out.race.is_none() && out.history.is_empty());
        assert_eq!(out.state, p.fresh_state());
        // A checkpoint whose race names other candidates starts the capture over.
        let mut q = raced(RACED);
        let mut record = {
            let mut r = raced(RACED);
            run(
                &mut r,
                vgg(),
                &CpuMaker,
                None,
                20,
                &mut Watch(|_: &Progress| Control::Continue),
            )
            .unwrap()
            .race
            .unwrap()
        };
        record.entries[0].name = "other".into();
        let resume = Resume {
            state: q.fresh_state(),
            history: Vec::new(),
            race: Some(record),
        };
        let out = run(
            &mut q,
            vgg(),
            &CpuMaker,
            Some(resume),
            20,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert!(matches!(out.resume_refused, Some(EngineError::Invalid(_))));
        assert!(out.complete && out.race.is_some() && out.resumed_from.is_none());
    }

    #[test]
    fn a_plateau_ends_a_run_complete_and_a_resumed_run_stops_at_the_same_iteration() {
        let png = photo_png();
        // Any gain under 1000% is a plateau: the run stops at the floor's report.
        let rule = PlateauRule {
            floor: 12,
            half_life: 2.0,
            window: 4,
            min_gain: 10.0,
        };
        let mut p = prepare(PhotoSource::Bytes(&png), spec(40), &ImageInputs::new()).unwrap();
        p.schedule.stop = Some(rule);
        let whole = run(
            &mut p,
            vgg(),
            &CpuMaker,
            None,
            4,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert!(whole.complete);
        assert!(
            matches!(whole.stop, Some(StopReason::Plateau { iteration: 12, .. })),
            "{:?}",
            whole.stop
        );
        assert_eq!(whole.state.iteration(), 12);
        // Stopped by its observer at 8, resumed: the replayed history stops it at 12 again.
        let mut stop = StopAfter {
            after: 2,
            seen: Vec::new(),
            fail: false,
        };
        let half = run(&mut p, vgg(), &CpuMaker, None, 4, &mut stop).unwrap();
        assert!(!half.complete && half.stop.is_none());
        let resume = checkpoint_of(&half);
        let rest = run(
            &mut p,
            vgg(),
            &CpuMaker,
            Some(resume),
            4,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert_eq!(rest.stop, whole.stop);
        assert_eq!(rest.state, whole.state);
        // Checkpointed where it stopped, resumed: finished, with nothing run.
        let resume = checkpoint_of(&whole);
        let mut seen = 0;
        let again = run(
            &mut p,
            vgg(),
            &CpuMaker,
            Some(resume),
            4,
            &mut Watch(|_: &Progress| {
                seen += 1;
                Control::Continue
            }),
        )
        .unwrap();
        assert_eq!((again.stop, seen), (whole.stop, 0));
        assert_eq!(again.state, whole.state);
        // Without a rule every iteration runs.
        let mut p = prepare(PhotoSource::Bytes(&png), spec(16), &ImageInputs::new()).unwrap();
        let out = run(
            &mut p,
            vgg(),
            &CpuMaker,
            None,
            4,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .unwrap();
        assert_eq!(out.stop, Some(StopReason::Budget { iteration: 16 }));
    }

    /// Records the levels a run climbs to and the iterations it reports.
    #[derive(Default)]
    struct Climb {
        levels: Vec<(usize, u32)>,
        seen: Vec<u64>,
        stop_after: Option<usize>,
    }

    impl Observer for Climb {
        fn level_finished(
            &mut self,
            index: usize,
            level: &Level,
            engine: &dyn Engine,
            iteration: u64,
        ) -> Result<(), EngineError> {
            assert_eq!(engine.iteration(), iteration);
            self.levels.push((index, level.resolution));
            Ok(())
        }

        fn progress(
            &mut self,
            p: &Progress,
            _: &dyn Engine,
            _: &[LossRecord],
        ) -> Result<Control, EngineError> {
            self.seen.push(p.iteration);
            Ok(match self.stop_after {
                Some(n) if self.seen.len() >= n => Control::Stop,
                _ => Control::Continue,
            })
        }
    }

    #[test]
    fn a_pyramid_climbs_its_levels_and_resumes_at_any_level_to_the_same_state() {
        let png = photo_png();
        let q = CaptureSpec {
            resolution: 128,
            schedule: ScheduleKind::Pyramid,
            ..spec(40)
        };
        let mut p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
        let res: Vec<u32> = p.schedule.levels.iter().map(|l| l.resolution).collect();
        assert_eq!(res, [64, 128]);
        assert_eq!((p.coarse.len(), p.coarse[0].h, p.coarse[0].c), (1, 64, 5));
        assert_eq!(
            (p.coarse_photos[0].h, p.inputs.h, p.photo.h),
            (64, 128, 128)
        );
        p.schedule.stop = None;
        let mut climb = Climb::default();
        let whole = run(&mut p, vgg(), &CpuMaker, None, 4, &mut climb).unwrap();
        assert!(whole.complete);
        // A quarter of the 40 iterations at 64², at 128² the 30 they left (a fifth is below the
        // plateau's floor).
        assert_eq!(whole.state.iteration(), 40);
        assert_eq!(whole.stop, Some(StopReason::Budget { iteration: 40 }));
        assert_eq!(climb.levels, [(0, 64)]);
        let m = p.level_materials();
        assert_eq!(m.material(0, &whole.state).r0, 64);
        assert_eq!(m.material(1, &whole.state), p.material(&whole.state));
        // The last chunk takes in the 10 iterates the material averages.
        assert_eq!(p.schedule.average_last, 10);
        assert_eq!(climb.seen, [4, 8, 10, 14, 18, 22, 26, 30, 40]);
        assert_eq!(p.material(&whole.state).r0, 128);
        // Its weights are the mean of the last 10 iterates, which a run keeping the last
        // iterate shows one by one; Adam's state and the history are that run's.
        let mut plain = p.clone();
        plain.schedule.average_last = 1;
        let mut each = Iterates::default();
        let last = run(&mut plain, vgg(), &CpuMaker, None, 1, &mut each).unwrap();
        assert_eq!(last.state.adam, whole.state.adam);
        assert_eq!(last.history, whole.history);
        let tail = &each.0[each.0.len() - 10..];
        let mean: Vec<f32> = (0..tail[0].len())
            .map(|j| (tail.iter().map(|p| f64::from(p[j])).sum::<f64>() / 10.0) as f32)
            .collect();
        assert_eq!(whole.state.params, mean);
        assert_ne!(whole.state.params, last.state.params);
        // The recorded loss is the final weights' own, which no iteration saw (each records
        // the loss before its update), with or without averaging.
        let own = |state: &OptimState| {
            let mut judge = CpuMaker
                .make(p.level_problem(1, vgg(), state.clone()))
                .unwrap();
            judge.run(1, &mut Vec::new()).unwrap()
        };
        assert_eq!(whole.loss, Some(own(&whole.state)));
        assert_ne!(whole.loss, whole.history.last().map(|r| r.terms));
        assert_eq!(last.loss, Some(own(&last.state)));
        assert_ne!(last.loss, last.history.last().map(|r| r.terms));
        // Stopped in the first level (at 4), at its end (10), in the second (14) or just
        // before the averaged chunk (30), resumed: the same state.
        for reports in [1, 3, 4, 8] {
            let mut stop = Climb {
                stop_after: Some(reports),
                ..Climb::default()
            };
            let half = run(&mut p, vgg(), &CpuMaker, None, 4, &mut stop).unwrap();
            assert!(!half.complete);
            let want = climb.seen[reports - 1];
            assert_eq!(
                half.state.iteration(),
                want,
                "stopped after {reports} reports"
            );
            let resume = checkpoint_of(&half);
            let mut rest = Climb::default();
            let out = run(&mut p, vgg(), &CpuMaker, Some(resume), 4, &mut rest).unwrap();
            assert!(out.resume_refused.is_none());
            assert_eq!(out.state, whole.state, "stopped after {reports} reports");
            assert_eq!(out.history, whole.history);
            assert_eq!(rest.levels.len(), usize::from(reports < 3));
        }
        // Stopped at the last report (a checkpoint of the finished run), resumed: nothing
        // left to run, the averaged state as it was.
        let mut stop = Climb {
            stop_after: Some(climb.seen.len()),
            ..Climb::default()
        };
        let end = run(&mut p, vgg(), &CpuMaker, None, 4, &mut stop).unwrap();
        assert!(end.complete);
        assert_eq!(end.state, whole.state);
        let resume = checkpoint_of(&end);
        let mut rest = Climb::default();
        let out = run(&mut p, vgg(), &CpuMaker, Some(resume), 4, &mut rest).unwrap();
        assert!(out.complete && rest.seen.is_empty());
        assert_eq!(out.state, whole.state);
        assert_eq!(out.loss, whole.loss);
    }

    /// The checkpoint a run's end makes: its state, history and race.
    fn checkpoint_of(c: &Captured) -> Resume {
        Resume {
            state: c.state.clone(),
            history: c.history.clone(),
            race: c.race.clone(),
        }
    }

    /// Records the parameters at every report.
    #[derive(Default)]
    struct Iterates(Vec<Vec<f32>>);

    impl Observer for Iterates {
        fn progress(
            &mut self,
            _: &Progress,
            engine: &dyn Engine,
            _: &[LossRecord],
        ) -> Result<Control, EngineError> {
            self.0.push(engine.params()?);
            Ok(Control::Continue)
        }
    }

    #[test]
    fn a_pyramids_race_leaves_the_winner_its_whole_first_level() {
        let png = photo_png();
        let q = CaptureSpec {
            resolution: 128,
            schedule: ScheduleKind::Pyramid,
            patterns: PatternChoice::Auto,
            ..spec(600)
        };
        let mut p = prepare(PhotoSource::Bytes(&png), q, &ImageInputs::new()).unwrap();
        p.schedule.stop = None;
        let its: Vec<u64> = p.schedule.levels.iter().map(|l| l.iterations).collect();
        assert_eq!(its, [150, 200]);
        let plan = p.race_plan().expect("a 150-iteration first level races");
        let mut climb = Climb::default();
        let out = run(&mut p, vgg(), &CpuMaker, None, 30, &mut climb).unwrap();
        assert!(out.complete);
        let record = out.race.expect("a race outcome");
        assert!(record.losers_work >= plan.losers_work(p.candidates.len()));
        // The losers ran on top: the winner's engine ran the schedule's every iteration, and
        // its first level ended at the first level's length.
        assert_eq!(p.race_offset(), 0);
        assert_eq!(out.state.iteration(), p.schedule.total());
        assert_eq!(out.history.len() as u64, p.schedule.total());
        assert_eq!(climb.levels, [(0, 64)]);
        assert_eq!(climb.seen.last(), Some(&p.schedule.total()));
    }
}
