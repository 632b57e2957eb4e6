//! The JSON payloads of queued jobs: the contract between the API that enqueues them and the
//! workers that run them. Versioned by field presence: add fields with defaults, never rename.

use serde::{Deserialize, Serialize};
use swatch_core::schedule::ScheduleKind;

use crate::MaterialId;

/// A user grayscale image used as a prior input, stored in object storage.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PatternImageRef {
    /// Hex SHA-256 of the uploaded file (what the material blob refers to).
    pub sha256: String,
    /// Object key of the file.
    pub object_key: String,
}

/// Fit a material to an uploaded photo.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaptureJob {
    /// Object key of the uploaded photo.
    pub photo_key: String,
    /// Material class (wood, leather, stone, metal, tiles, fabric): picks default patterns.
    pub class: String,
    /// How the inputs are chosen: `auto` (raced), `class`, or a pattern list in the
    /// `--patterns` syntax (`image:sha256=…` for user images); `None` (jobs queued before the
    /// race existed) means the class defaults.
    #[serde(default)]
    pub patterns: Option<String>,
    /// The user images the pattern list refers to.
    #[serde(default)]
    pub pattern_images: Vec<PatternImageRef>,
    /// How the iterations are spread over resolutions; `None` (jobs queued before there was
    /// a choice) means the paper's schedule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub schedule: Option<ScheduleKind>,
    /// Optimisation resolution R0.
    pub resolution: u32,
    /// Adam iterations.
    pub iterations: u32,
    /// Seed of the prior's initialisation and the default noises.
    pub seed: u64,
}

/// A guide image of an edit: the material map it steers and where the upload is kept.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct GuideRef {
    /// `albedo`, `roughness` or `height`.
    pub map: String,
    /// Hex SHA-256 of the uploaded file.
    pub sha256: String,
    /// Object key of the file.
    pub object_key: String,
}

/// Fine-tune a stored material after pattern edits and/or toward guide maps (issue 10): the
/// result is a new material whose parent is `parent`; the parent never changes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EditJob {
    /// The material edited.
    pub parent: MaterialId,
    /// Object key of the photo the fine-tune's loss is taken against: the parent's own photo,
    /// or one uploaded with the edit (imported materials have none).
    pub photo_key: String,
    /// Pattern edits, each `N=KIND[:key=value,...]` (N from 1).
    #[serde(default)]
    pub edits: Vec<String>,
    /// User images that the edits refer to (`image:sha256=…`), beyond the parent's own.
    #[serde(default)]
    pub pattern_images: Vec<PatternImageRef>,
    /// Guide maps, at most one per map.
    #[serde(default)]
    pub guides: Vec<GuideRef>,
    /// Adam iterations of the fine-tune.
    pub iterations: u32,
}

/// Render one map of a stored material at a size too large for the request path.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RenderJob {
    /// The material.
    pub material: MaterialId,
    /// `albedo`, `height`, `roughness`, `normal` or `render`.
    pub map: String,
    /// Side in pixels.
    pub size: u32,
    /// `png`, `png16` or `exr`.
    pub format: String,
    /// `gl` or `dx` (normal maps only).
    pub normal: String,
    /// Cache variant name under which the result is indexed (see the render cache).
    pub variant: String,
    /// Object key to write the encoded map to.
    pub object_key: String,
}
