//! What a pattern is: its kind, its parameters and its seed. Pure data, shared by the
//! generators, the `--patterns` parser and the blob format.

/// One documented numeric parameter of a pattern kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamDef {
    /// Name used in `--patterns` lists (`octaves`, `rows`, ...).
    pub name: &'static str,
    /// One-line meaning.
    pub doc: &'static str,
    /// Value used when the list does not set it.
    pub default: f32,
    /// Smallest accepted value.
    pub min: f32,
    /// Largest accepted value.
    pub max: f32,
    /// Whether only whole numbers are accepted.
    pub integer: bool,
}

/// The procedural generators we ship. The numeric `code` is stored in blobs: never reuse one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PatternKind {
    /// Value noise with fBm octaves.
    Value,
    /// Gradient (Perlin-style) noise with fBm octaves.
    Fbm,
    /// Cellular noise: Worley F1 or F2 − F1.
    Worley,
    /// Voronoi crystals: a flat random value per cell.
    Voronoi,
    /// Bricks / tiles with mortar, row offset, bevel and per-tile variation.
    Bricks,
    /// Wood: growth rings plus grain.
    Wood,
    /// Fibres: long thin directional strands.
    Fibres,
    /// Weave: interlaced warp and weft threads (fabric).
    Weave,
    /// Scratches: thin random line segments.
    Scratches,
    /// Grunge and stains: thresholded, warped blotches.
    Grunge,
    /// Clouds: soft low-frequency turbulence.
    Clouds,
}

impl PatternKind {
    /// Every kind, in code order.
    pub const ALL: [PatternKind; 11] = [
        PatternKind::Value,
        PatternKind::Fbm,
        PatternKind::Worley,
        PatternKind::Voronoi,
        PatternKind::Bricks,
        PatternKind::Wood,
        PatternKind::Fibres,
        PatternKind::Weave,
        PatternKind::Scratches,
        PatternKind::Grunge,
        PatternKind::Clouds,
    ];

    /// The name used on the command line and in the API.
    pub fn name(self) -> &'static str {
        match self {
            PatternKind::Value => "value",
            PatternKind::Fbm => "fbm",
            PatternKind::Worley => "worley",
            PatternKind::Voronoi => "voronoi",
            PatternKind::Bricks => "bricks",
            PatternKind::Wood => "wood",
            PatternKind::Fibres => "fibres",
            PatternKind::Weave => "weave",
            PatternKind::Scratches => "scratches",
            PatternKind::Grunge => "grunge",
            PatternKind::Clouds => "clouds",
        }
    }

    /// The stable code stored in blobs.
    pub fn code(self) -> u8 {
        self as u8 + 1
    }

    /// The kind stored under `code`, if any.
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.code() == code)
    }

    /// The kind called `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.name() == name)
    }
}

/// One input map of the prior.
#[derive(Clone, Debug, PartialEq)]
pub enum PatternSpec {
    /// A procedural generator; `params` holds one value per [`ParamDef`] of the kind, in order.
    Procedural {
        /// Which generator.
        kind: PatternKind,
        /// Every parameter, defaults filled in.
        params: Vec<f32>,
        /// The seed.
        seed: u64,
    },
    /// A user-supplied grayscale image, referred to by the SHA-256 of its file bytes.
    Image {
        /// SHA-256 of the uploaded file.
        sha256: [u8; 32],
    },
}
