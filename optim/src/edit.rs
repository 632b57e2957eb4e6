//! An edit of a captured material (the paper's §3.4; issue 10): pattern edits on its inputs
//! and/or guide maps, then a short fine-tune that starts from the parent's weights against the
//! photo it was captured from, so that the edited material keeps the photo's look.
//!
//! [`prepare`] turns a parent and an [`EditSpec`] into a capture [`Prepared`] whose start is
//! the parent's parameters (fresh Adam moments) and which carries the guides; from there the
//! capture recipe ([`crate::capture::run`]) runs it unchanged, so edits get progress,
//! cancellation, checkpoints and both engines exactly as captures do.

use swatch_core::guide::{Guide, GuideMap};
use swatch_core::image_io::ImageIoError;
use swatch_core::limits::{self, LimitError};
use swatch_core::patterns::{self, EditError as PatternEditError, ImageInputs, PatternEdit};
use swatch_core::{Architecture, Material};

use crate::capture::{
    self, CaptureError, CaptureSpec, PhotoSource, Prepared, ScheduleKind, Starts,
};

/// What an edit asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct EditSpec {
    /// Pattern edits on the parent's inputs.
    pub edits: Vec<PatternEdit>,
    /// Iterations of the fine-tune.
    pub iterations: u32,
}

impl EditSpec {
    /// The given pattern edits with the default fine-tune length (SPEC.md: 50 iterations).
    pub fn new(edits: Vec<PatternEdit>) -> Self {
        Self {
            edits,
            iterations: limits::DEFAULT_EDIT_ITERATIONS,
        }
    }
}

/// A guide file of an edit, not yet decoded.
#[derive(Clone, Copy, Debug)]
pub struct GuideFile<'a> {
    /// The map it steers.
    pub map: GuideMap,
    /// The image file (JPEG or PNG).
    pub bytes: &'a [u8],
}

/// Why an edit could not be prepared.
#[derive(Debug, thiserror::Error)]
pub enum EditError {
    /// Neither a pattern edit nor a guide.
    #[error("an edit needs at least one pattern edit or guide map")]
    Nothing,
    /// A pattern edit does not fit the parent's inputs.
    #[error(transparent)]
    Pattern(#[from] PatternEditError),
    /// Two guides for one map.
    #[error("the {0} map is guided twice")]
    GuideTwice(GuideMap),
    /// A guide file could not be read.
    #[error("{map} guide: {source}")]
    Guide {
        /// The map it was for.
        map: GuideMap,
        /// Why.
        source: ImageIoError,
    },
    /// The parent's architecture is not the one the optimiser fits.
    #[error("the material's prior ({0}) cannot be fine-tuned: only the standard architecture can")]
    Architecture(String),
    /// The photo, the limits or the pattern generation refused it.
    #[error(transparent)]
    Capture(#[from] CaptureError),
}

impl EditError {
    /// True when trying again cannot help (everything but a failed file read).
    pub fn is_permanent(&self) -> bool {
        match self {
            EditError::Capture(e) => e.is_permanent(),
            EditError::Guide {
                source: ImageIoError::Io(_),
                ..
            } => false,
            _ => true,
        }
    }
}

impl From<LimitError> for EditError {
    fn from(e: LimitError) -> Self {
        EditError::Capture(e.into())
    }
}

/// The capture problem of an edit of `parent`: its inputs edited, the photo at the parent's
/// R0, the guides decoded at R0, the start at the parent's parameters. `images` holds the
/// user pattern images of the parent and of the edits.
pub fn prepare(
    parent: &Material,
    photo: PhotoSource<'_>,
    spec: &EditSpec,
    guides: &[GuideFile<'_>],
    images: &ImageInputs,
) -> Result<Prepared, EditError> {
    if spec.edits.is_empty() && guides.is_empty() {
        return Err(EditError::Nothing);
    }
    let standard = Architecture {
        inputs: parent.arch.inputs,
        ..Architecture::default()
    };
    if parent.arch != standard {
        return Err(EditError::Architecture(format!("{:?}", parent.arch)));
    }
    limits::check_iterations(spec.iterations)?;
    let mut seen = Vec::new();
    for g in guides {
        if seen.contains(&g.map) {
            return Err(EditError::GuideTwice(g.map));
        }
        seen.push(g.map);
    }
    let edited = patterns::apply_edits(&parent.patterns, &spec.edits)?;
    let capture_spec = CaptureSpec {
        patterns: patterns::PatternChoice::Explicit(edited),
        resolution: parent.r0,
        iterations: spec.iterations,
        seed: 0,
        // No choice of starts: the start is the parent.
        starts: Starts {
            count: 1,
            ..Starts::default()
        },
        // A fine-tune of a few dozen iterations at the parent's R0: nothing to climb to, and
        // too short for a plateau.
        schedule: ScheduleKind::Paper,
        // Unused with explicit patterns.
        ..CaptureSpec::new(patterns::MaterialClass::Stone)
    };
    let mut prepared = capture::prepare(photo, capture_spec, images)?;
    prepared.guides = guides
        .iter()
        .map(|g| {
            Guide::decode(g.map, g.bytes, parent.r0)
                .map_err(|source| EditError::Guide { map: g.map, source })
        })
        .collect::<Result<_, _>>()?;
    let mut start = parent.weights.clone();
    start.push(parent.height_scale);
    start.push(parent.light_scale);
    start.push(crate::pipeline::specular_param(parent.specular));
    prepared.start = Some(start);
    // An edit changes the pattern, not the finish: the parent's specular level stays.
    prepared.specular = capture::SpecularFit::Held(parent.specular);
    Ok(prepared)
}
