//! What a pattern is: its kind, its parameters and its seed. Pure data, shared by the
//! generators, the `--patterns` parser and the blob format.

use serde::Serialize;

/// One documented numeric parameter of a pattern kind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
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
    /// Spectrum-shaped noise: gradient-noise bands weighted to follow a radial spectrum.
    Spectrum,
    /// Flakes: a fine mosaic of small tilted facets (metal flakes, glitter, sparkle).
    Flakes,
    /// Hexagonal tiles with mortar, bevel and per-tile variation.
    Hexagons,
    /// Herringbone: 2:1 bricks laid flat and upright in diagonal staircases.
    Herringbone,
    /// Planks and boards: long boards in rows with random end joints.
    Planks,
    /// Perforations: round holes on a square or staggered grid.
    Perforations,
    /// Tread plate: raised lozenges, each turned a right angle from its neighbours.
    Treadplate,
}

impl PatternKind {
    /// Every kind, in code order.
    pub const ALL: [PatternKind; 18] = [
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
        PatternKind::Spectrum,
        PatternKind::Flakes,
        PatternKind::Hexagons,
        PatternKind::Herringbone,
        PatternKind::Planks,
        PatternKind::Perforations,
        PatternKind::Treadplate,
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
            PatternKind::Spectrum => "spectrum",
            PatternKind::Flakes => "flakes",
            PatternKind::Hexagons => "hexagons",
            PatternKind::Herringbone => "herringbone",
            PatternKind::Planks => "planks",
            PatternKind::Perforations => "perforations",
            PatternKind::Treadplate => "treadplate",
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

    /// The kind's parameters, in the order [`PatternSpec::Procedural`] stores them.
    pub fn params(self) -> &'static [ParamDef] {
        match self {
            PatternKind::Value => VALUE_PARAMS,
            PatternKind::Fbm => FBM_PARAMS,
            PatternKind::Worley => WORLEY_PARAMS,
            PatternKind::Voronoi => VORONOI_PARAMS,
            PatternKind::Bricks => BRICKS_PARAMS,
            PatternKind::Wood => WOOD_PARAMS,
            PatternKind::Fibres => FIBRES_PARAMS,
            PatternKind::Weave => WEAVE_PARAMS,
            PatternKind::Scratches => SCRATCHES_PARAMS,
            PatternKind::Grunge => GRUNGE_PARAMS,
            PatternKind::Clouds => CLOUDS_PARAMS,
            PatternKind::Spectrum => SPECTRUM_PARAMS,
            PatternKind::Flakes => FLAKES_PARAMS,
            PatternKind::Hexagons => HEXAGONS_PARAMS,
            PatternKind::Herringbone => HERRINGBONE_PARAMS,
            PatternKind::Planks => PLANKS_PARAMS,
            PatternKind::Perforations => PERFORATIONS_PARAMS,
            PatternKind::Treadplate => TREADPLATE_PARAMS,
        }
    }

    /// Every parameter at its default, in order.
    pub fn default_params(self) -> Vec<f32> {
        self.params().iter().map(|p| p.default).collect()
    }

    /// Index of the parameter called `name`, if the kind has one.
    pub fn param_index(self, name: &str) -> Option<usize> {
        self.params().iter().position(|p| p.name == name)
    }

    /// One line saying what the kind draws.
    pub fn description(self) -> &'static str {
        match self {
            PatternKind::Value => "value noise: smooth interpolated random values, fBm octaves",
            PatternKind::Fbm => "gradient (Perlin-style) noise, fBm octaves",
            PatternKind::Worley => {
                "cellular noise: distance to the nearest feature point (F1) or F2-F1"
            }
            PatternKind::Voronoi => "Voronoi crystals: a flat random value per cell",
            PatternKind::Bricks => {
                "bricks or tiles with mortar, row offset, bevel and per-tile variation"
            }
            PatternKind::Wood => "wood: warped growth rings plus fine grain",
            PatternKind::Fibres => "long thin strands along one direction (hair, brushing, grain)",
            PatternKind::Weave => "woven fabric: interlaced warp and weft threads, plain or twill",
            PatternKind::Scratches => "thin random scratches, wrapping around the tile",
            PatternKind::Grunge => "stains and blotches: thresholded, domain-warped fBm",
            PatternKind::Clouds => "soft low-frequency clouds: fBm mixed with turbulence",
            PatternKind::Spectrum => {
                "noise shaped to a radial spectrum: gradient-noise bands of 2 to 128 cells, \
                 half an octave apart, each with its weight (fitted to a photo's own spectrum)"
            }
            PatternKind::Flakes => {
                "flakes: a fine mosaic of small tilted facets, each with its own slope and level \
                 (metal flakes, glitter, galvanised sparkle)"
            }
            PatternKind::Hexagons => {
                "hexagonal tiles in offset rows, with mortar, bevel and per-tile variation"
            }
            PatternKind::Herringbone => {
                "herringbone: 2:1 bricks laid flat and upright in diagonal staircases"
            }
            PatternKind::Planks => {
                "planks and boards: long boards in rows, end joints at random along each row"
            }
            PatternKind::Perforations => {
                "perforated sheet: round holes on a square or staggered grid"
            }
            PatternKind::Treadplate => {
                "tread (diamond) plate: raised lozenges on a grid, each turned a right angle \
                 from its neighbours"
            }
        }
    }

    /// Whether the kind is a generic noise (as opposed to a structured pattern).
    pub fn is_noise(self) -> bool {
        matches!(
            self,
            PatternKind::Value
                | PatternKind::Fbm
                | PatternKind::Worley
                | PatternKind::Clouds
                | PatternKind::Spectrum
                | PatternKind::Flakes
        )
    }
}

/// An integer parameter.
const fn int(name: &'static str, doc: &'static str, default: f32, min: f32, max: f32) -> ParamDef {
    ParamDef {
        name,
        doc,
        default,
        min,
        max,
        integer: true,
    }
}

/// A real parameter.
const fn real(name: &'static str, doc: &'static str, default: f32, min: f32, max: f32) -> ParamDef {
    ParamDef {
        name,
        doc,
        default,
        min,
        max,
        integer: false,
    }
}

const OCTAVES: ParamDef = int("octaves", "number of fBm octaves", 5.0, 1.0, 10.0);
const PERSISTENCE: ParamDef = real(
    "persistence",
    "amplitude ratio between octaves (gain)",
    0.5,
    0.0,
    1.0,
);
const LACUNARITY: ParamDef = int(
    "lacunarity",
    "frequency ratio between octaves (integer so every octave tiles)",
    2.0,
    2.0,
    4.0,
);

const VALUE_PARAMS: &[ParamDef] = &[
    OCTAVES,
    int(
        "scale",
        "lattice cells across the tile in the first octave",
        4.0,
        2.0,
        64.0,
    ),
    PERSISTENCE,
    LACUNARITY,
];

const FBM_PARAMS: &[ParamDef] = &[
    OCTAVES,
    int(
        "scale",
        "lattice cells across the tile in the first octave",
        4.0,
        1.0,
        64.0,
    ),
    PERSISTENCE,
    LACUNARITY,
];

const WORLEY_PARAMS: &[ParamDef] = &[
    int(
        "cells",
        "feature-point cells across the tile",
        8.0,
        1.0,
        64.0,
    ),
    real(
        "jitter",
        "how far points stray from their cell centre (0 = regular grid)",
        0.9,
        0.0,
        1.0,
    ),
    int(
        "mode",
        "0 = F1 (distance to nearest point), 1 = F2 - F1 (cell borders)",
        0.0,
        0.0,
        1.0,
    ),
];

const VORONOI_PARAMS: &[ParamDef] = &[
    int("cells", "crystal cells across the tile", 8.0, 2.0, 64.0),
    real(
        "jitter",
        "how far cell sites stray from a regular grid",
        0.9,
        0.0,
        1.0,
    ),
];

const BRICKS_PARAMS: &[ParamDef] = &[
    int("rows", "brick rows across the tile", 8.0, 1.0, 64.0),
    int("cols", "bricks per row across the tile", 4.0, 1.0, 64.0),
    real(
        "mortar",
        "mortar width, as a fraction of the smaller brick side",
        0.08,
        0.0,
        0.45,
    ),
    real(
        "offset",
        "horizontal shift of every other row, in bricks (0.5 = running bond)",
        0.5,
        0.0,
        1.0,
    ),
    real(
        "bevel",
        "width of the rounded brick edge, as a fraction of the smaller brick side",
        0.1,
        0.0,
        0.5,
    ),
    real(
        "variation",
        "random brightness variation between bricks",
        0.3,
        0.0,
        1.0,
    ),
];

const WOOD_PARAMS: &[ParamDef] = &[
    int("rings", "growth rings across the tile", 12.0, 1.0, 64.0),
    real(
        "warp",
        "ring distortion (cathedral arches), in tile widths",
        0.12,
        0.0,
        0.5,
    ),
    real(
        "grain",
        "strength of the fine grain streaks",
        0.35,
        0.0,
        1.0,
    ),
    int(
        "grain_freq",
        "grain streaks across the tile",
        64.0,
        8.0,
        512.0,
    ),
    int(
        "vertical",
        "0 = grain runs horizontally, 1 = vertically",
        0.0,
        0.0,
        1.0,
    ),
];

const FIBRES_PARAMS: &[ParamDef] = &[
    int(
        "density",
        "number of strands in the tile",
        400.0,
        1.0,
        3000.0,
    ),
    real("length", "strand length, in tile widths", 0.3, 0.01, 1.0),
    real("width", "strand width, in tile widths", 0.006, 0.0005, 0.01),
    real(
        "angle",
        "mean strand direction in degrees (0 = horizontal)",
        0.0,
        0.0,
        180.0,
    ),
    real(
        "spread",
        "random deviation of each strand from the mean direction, in degrees",
        5.0,
        0.0,
        90.0,
    ),
];

const WEAVE_PARAMS: &[ParamDef] = &[
    int(
        "threads",
        "threads across the tile each way (rounded up to a multiple of 2 x twill)",
        32.0,
        2.0,
        256.0,
    ),
    int(
        "twill",
        "threads each float passes over: 1 = plain weave, 2..4 = twill",
        1.0,
        1.0,
        4.0,
    ),
    real(
        "width",
        "thread width as a fraction of the thread spacing",
        0.85,
        0.3,
        1.0,
    ),
    real(
        "variation",
        "random brightness variation between threads",
        0.3,
        0.0,
        1.0,
    ),
];

const SCRATCHES_PARAMS: &[ParamDef] = &[
    int(
        "count",
        "number of scratches in the tile",
        60.0,
        1.0,
        1000.0,
    ),
    real("length", "scratch length, in tile widths", 0.2, 0.01, 1.0),
    real(
        "width",
        "scratch width, in tile widths",
        0.004,
        0.0005,
        0.01,
    ),
    real(
        "angle",
        "mean scratch direction in degrees (0 = horizontal)",
        30.0,
        0.0,
        180.0,
    ),
    real(
        "spread",
        "random deviation from the mean direction, in degrees (90 = any)",
        90.0,
        0.0,
        90.0,
    ),
];

const GRUNGE_PARAMS: &[ParamDef] = &[
    int("scale", "blotch cells across the tile", 3.0, 1.0, 32.0),
    int("octaves", "fBm octaves of the blotch edges", 6.0, 1.0, 8.0),
    real(
        "coverage",
        "fraction of the tile the stains cover, roughly",
        0.4,
        0.0,
        1.0,
    ),
    real(
        "softness",
        "width of the stain edges (0 = hard)",
        0.3,
        0.0,
        1.0,
    ),
    real(
        "warp",
        "domain warp of the stains, in tile widths",
        0.3,
        0.0,
        1.0,
    ),
];

const CLOUDS_PARAMS: &[ParamDef] = &[
    int(
        "scale",
        "cloud cells across the tile in the first octave",
        2.0,
        1.0,
        16.0,
    ),
    OCTAVES,
    PERSISTENCE,
    real(
        "turbulence",
        "mix from smooth fBm (0) to billowy turbulence (1)",
        0.5,
        0.0,
        1.0,
    ),
];

/// One weight per band of `spectral::BAND_CELLS`; the defaults fall as 1/√cells.
const SPECTRUM_PARAMS: &[ParamDef] = &[
    real(
        "a2",
        "weight of the band with 2 cells across the tile",
        1.0,
        0.0,
        1.0,
    ),
    real(
        "a3",
        "weight of the band with 3 cells across the tile",
        0.816,
        0.0,
        1.0,
    ),
    real(
        "a4",
        "weight of the band with 4 cells across the tile",
        0.707,
        0.0,
        1.0,
    ),
    real(
        "a6",
        "weight of the band with 6 cells across the tile",
        0.577,
        0.0,
        1.0,
    ),
    real(
        "a8",
        "weight of the band with 8 cells across the tile",
        0.5,
        0.0,
        1.0,
    ),
    real(
        "a11",
        "weight of the band with 11 cells across the tile",
        0.426,
        0.0,
        1.0,
    ),
    real(
        "a16",
        "weight of the band with 16 cells across the tile",
        0.354,
        0.0,
        1.0,
    ),
    real(
        "a23",
        "weight of the band with 23 cells across the tile",
        0.295,
        0.0,
        1.0,
    ),
    real(
        "a32",
        "weight of the band with 32 cells across the tile",
        0.25,
        0.0,
        1.0,
    ),
    real(
        "a45",
        "weight of the band with 45 cells across the tile",
        0.211,
        0.0,
        1.0,
    ),
    real(
        "a64",
        "weight of the band with 64 cells across the tile",
        0.177,
        0.0,
        1.0,
    ),
    real(
        "a91",
        "weight of the band with 91 cells across the tile",
        0.148,
        0.0,
        1.0,
    ),
    real(
        "a128",
        "weight of the band with 128 cells across the tile",
        0.125,
        0.0,
        1.0,
    ),
];

const FLAKES_PARAMS: &[ParamDef] = &[
    int("cells", "flakes across the tile", 96.0, 8.0, 512.0),
    real(
        "jitter",
        "how far flake sites stray from a regular grid",
        1.0,
        0.0,
        1.0,
    ),
    real(
        "tilt",
        "largest slope of a flake's facet (0 = flat flakes)",
        0.7,
        0.0,
        1.0,
    ),
    real("level", "random brightness of each flake", 0.3, 0.0, 1.0),
    real(
        "coverage",
        "fraction of cells that are flakes; the rest stay flat at 0.5",
        1.0,
        0.0,
        1.0,
    ),
];

const MORTAR: ParamDef = real(
    "mortar",
    "mortar width, as a fraction of the tile's short side",
    0.08,
    0.0,
    0.45,
);
const BEVEL: ParamDef = real(
    "bevel",
    "width of the rounded tile edge, as a fraction of the tile's short side",
    0.1,
    0.0,
    0.5,
);
const VARIATION: ParamDef = real(
    "variation",
    "random brightness variation between tiles",
    0.3,
    0.0,
    1.0,
);

const HEXAGONS_PARAMS: &[ParamDef] = &[
    int(
        "cells",
        "hexagons across the tile (rows follow, even and near regular)",
        8.0,
        2.0,
        64.0,
    ),
    MORTAR,
    BEVEL,
    VARIATION,
];

const HERRINGBONE_PARAMS: &[ParamDef] = &[
    int(
        "repeats",
        "pattern repeats across the tile (each four brick widths)",
        3.0,
        1.0,
        16.0,
    ),
    MORTAR,
    BEVEL,
    VARIATION,
];

const PLANKS_PARAMS: &[ParamDef] = &[
    int("rows", "rows of boards across the tile", 6.0, 1.0, 64.0),
    int("boards", "boards per row across the tile", 2.0, 1.0, 16.0),
    real(
        "gap",
        "gap between boards, as a fraction of the board width",
        0.04,
        0.0,
        0.45,
    ),
    real(
        "bevel",
        "width of the rounded board edge, as a fraction of the board width",
        0.05,
        0.0,
        0.5,
    ),
    real(
        "variation",
        "random brightness variation between boards",
        0.4,
        0.0,
        1.0,
    ),
    real(
        "stagger",
        "how far each row's joints shift at random, in boards (0 = aligned)",
        1.0,
        0.0,
        1.0,
    ),
    int(
        "vertical",
        "0 = rows run horizontally, 1 = vertically",
        0.0,
        0.0,
        1.0,
    ),
];

const PERFORATIONS_PARAMS: &[ParamDef] = &[
    int("cells", "holes across the tile", 16.0, 2.0, 128.0),
    real(
        "radius",
        "hole radius, as a fraction of the hole spacing",
        0.3,
        0.05,
        0.49,
    ),
    int(
        "stagger",
        "0 = square grid, 1 = every other row shifted by half (rows rounded up to even)",
        1.0,
        0.0,
        1.0,
    ),
    real(
        "softness",
        "width of the hole edge, as a fraction of the radius",
        0.2,
        0.0,
        1.0,
    ),
];

const TREADPLATE_PARAMS: &[ParamDef] = &[
    int(
        "cells",
        "lozenges across the tile (rounded up to even so the turns wrap)",
        8.0,
        2.0,
        64.0,
    ),
    real(
        "length",
        "lozenge length, as a fraction of the cell diagonal",
        0.8,
        0.2,
        1.0,
    ),
    real(
        "width",
        "lozenge width, as a fraction of the cell diagonal",
        0.18,
        0.05,
        0.5,
    ),
    real(
        "softness",
        "rounded shoulder, as a fraction of the lozenge's half-width (0 = sharp)",
        0.5,
        0.0,
        1.0,
    ),
];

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

impl PatternSpec {
    /// A procedural spec of `kind` with every parameter at its default.
    pub fn with_defaults(kind: PatternKind, seed: u64) -> Self {
        PatternSpec::Procedural {
            kind,
            params: kind.default_params(),
            seed,
        }
    }

    /// A procedural spec of `kind` at its defaults with the named parameters of `set` changed;
    /// names the kind lacks are ignored (callers pass their own, tested, settings).
    pub fn with_params(kind: PatternKind, seed: u64, set: &[(&str, f32)]) -> Self {
        let mut params = kind.default_params();
        for &(name, v) in set {
            if let Some(i) = kind.param_index(name) {
                params[i] = v;
            }
        }
        PatternSpec::Procedural { kind, params, seed }
    }

    /// Sets the parameter called `name` of a procedural spec; returns `None` for an image
    /// spec or a name the kind does not have. Ranges are checked when generating.
    pub fn set(mut self, name: &str, value: f32) -> Option<Self> {
        match &mut self {
            PatternSpec::Procedural { kind, params, .. } => {
                let i = kind.param_index(name)?;
                *params.get_mut(i)? = value;
            }
            PatternSpec::Image { .. } => return None,
        }
        Some(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_valid_documented_parameters() {
        for kind in PatternKind::ALL {
            let params = kind.params();
            assert!(!params.is_empty(), "{kind:?}");
            for (i, p) in params.iter().enumerate() {
                assert!(
                    p.min <= p.default && p.default <= p.max,
                    "{kind:?}.{}",
                    p.name
                );
                assert!(!p.doc.is_empty() && p.name != "seed", "{kind:?}.{}", p.name);
                if p.integer {
                    for v in [p.min, p.default, p.max] {
                        assert_eq!(v, v.round(), "{kind:?}.{}", p.name);
                    }
                }
                assert_eq!(
                    kind.param_index(p.name),
                    Some(i),
                    "duplicate name {}",
                    p.name
                );
            }
        }
    }

    #[test]
    fn codes_and_names_round_trip() {
        for kind in PatternKind::ALL {
            assert_eq!(PatternKind::from_code(kind.code()), Some(kind));
            assert_eq!(PatternKind::from_name(kind.name()), Some(kind));
        }
        assert_eq!(PatternKind::from_code(0), None);
    }
}
