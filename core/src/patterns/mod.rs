//! Procedural patterns and noises: pure, exactly tileable functions of (kind, parameters,
//! seed) that can be sampled at any resolution.
//!
//! Each generator is a continuous function on the unit torus with values in [0, 1]; a map of
//! resolution R samples it at pixel centres `((j + ½)/R, (i + ½)/R)` (column j, row i), so a
//! map at 2R is the same pattern, finer. Periodicity comes from integer lattice frequencies
//! (every cell count and octave frequency is whole, lattice indices are hashed modulo the
//! period) and from measuring strokes to their nearest periodic copy. Randomness is a
//! SplitMix-style hash of (wrapped lattice index, seed), and floats only go through IEEE-exact
//! operations, so the same spec gives the same bytes on every platform and thread count.
//! Outputs are normalised by fixed, analytic remaps, never by statistics of the sampled image,
//! so normalisation does not depend on resolution.
//!
//! Entry points: [`generate`] (one map), [`generate_inputs`] (the prior's `N × R × R` stack),
//! [`generate_inputs_fitted`] (the stack above a material's fitted resolution, its noises'
//! detail continued: see [`Continuation`]),
//! [`parse_list`] / [`format_spec`] (the `--patterns` syntax), [`class_defaults`] and
//! [`adapt_to_photo`] (the defaults turned and counted to match a photo),
//! [`catalogue`], [`preview_png`], user images through [`decode_gray`] and [`sha256`], and
//! [`fit_amplitudes`] (the `spectrum` kind's band weights from a photo's own spectrum).
//!
//! # The `--patterns` syntax
//!
//! ```text
//! list  := item ( ";" item )*                      at most 16 items
//! item  := kind [ ":" pair ( "," pair )* ]
//!        | "image" ":" "sha256=" HEX64             a user image, by the SHA-256 of its file
//! pair  := key "=" value
//! kind  := value | fbm | worley | voronoi | bricks | wood | fibres | weave
//!        | scratches | grunge | clouds | spectrum
//! ```
//!
//! * `key` is one of the kind's parameter names (see [`PatternKind::params`] or
//!   [`catalogue`]) or `seed`. Parameters not given take their defaults; `seed` is a decimal
//!   `u64` and defaults to the item's position in the list (0, 1, …), so repeated kinds differ.
//! * Values are decimal numbers (`5`, `0.25`, `1e-3`); they must be finite, within the
//!   parameter's range, and whole for integer parameters.
//! * Whitespace around names, keys, values and separators is ignored. Empty items (`a;;b`, a
//!   trailing `;`), unknown kinds or keys, repeated keys and bad numbers are errors that name
//!   the item.
//!
//! Example: `fbm:octaves=5,seed=3;bricks:rows=8,cols=4,seed=1`. [`format_spec`] writes every
//! parameter and the seed, and parses back to an equal spec.

mod adapt;
mod bricks;
mod catalogue;
mod cellular;
mod choice;
mod classes;
mod continuation;
mod edit;
mod error;
mod flakes;
mod generate;
mod hash;
mod herringbone;
mod hexagons;
mod image_input;
mod noise;
mod parse;
mod perforations;
mod planks;
mod proposals;
mod spec;
mod spectral;
mod strokes;
mod structure_fit;
mod treadplate;
mod weave;
mod wood;

pub use adapt::{PhotoStructure, adapt_to_photo, measure};
pub use catalogue::{KindInfo, Role, catalogue};
pub use choice::{AUTO, CLASS, PatternChoice};
pub use classes::{MaterialClass, UnknownClass, class_defaults};
pub use continuation::Continuation;
pub use edit::{EditError, PatternEdit, apply_edits};
pub use error::PatternError;
pub use generate::{
    InputSampler, MAX_PATTERNS, MAX_PREVIEW, MAX_RES, generate, generate_inputs,
    generate_inputs_fitted, preview_png, preview_png_with, validate,
};
pub use image_input::{
    GrayImage, ImageInputs, MAX_DECODE_ALLOC, MAX_IMAGE_SIDE, decode_gray, hex, image_digests,
    parse_hex, sha256,
};
pub use parse::{format_list, format_spec, parse_list};
pub use proposals::{Proposal, STRUCTURE_CANDIDATES, propose};
pub use spec::{ParamDef, PatternKind, PatternSpec};
#[cfg(test)]
pub(crate) use spectral::fft_2d;
pub use spectral::{BAND_CELLS, fit_amplitudes, radial_power};
pub(crate) use spectral::{hann_windowed, power_2d, signed_frequency};
pub use structure_fit::{DetailSpectrum, FittedStructure, STRUCTURE_KINDS, fit_structure};
