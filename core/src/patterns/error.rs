//! What can go wrong when parsing, validating, decoding or generating patterns.

use thiserror::Error;

/// An error from the pattern module; every message names the offending item or value.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PatternError {
    /// The requested resolution is outside the supported range.
    #[error("resolution {res} is out of range 1..={max}")]
    Resolution {
        /// Requested side length.
        res: usize,
        /// Largest accepted side length.
        max: usize,
    },
    /// A pattern list has no items or more than the limit.
    #[error("a pattern list needs 1..={max} items, got {count}")]
    Count {
        /// Number of items given.
        count: usize,
        /// Largest accepted number.
        max: usize,
    },
    /// A list item could not be parsed.
    #[error("pattern item {index} (`{item}`): {reason}")]
    Parse {
        /// Position of the item in the list, from 1.
        index: usize,
        /// The item's text.
        item: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A parameter vector does not have one value per parameter of its kind.
    #[error("{kind} takes {expected} parameters, got {got}")]
    ParamCount {
        /// The kind's name.
        kind: &'static str,
        /// Number the kind defines.
        expected: usize,
        /// Number given.
        got: usize,
    },
    /// A parameter is not finite, out of range, or not a whole number where one is needed.
    #[error("{kind}.{name} = {value}: {reason}")]
    Param {
        /// The kind's name.
        kind: &'static str,
        /// The parameter's name.
        name: &'static str,
        /// The rejected value.
        value: f32,
        /// Why it is rejected.
        reason: String,
    },
    /// A spec refers to a user image that was not supplied.
    #[error("no image with sha256 {sha256} was supplied")]
    MissingImage {
        /// Hex digest of the missing image.
        sha256: String,
    },
    /// An image's bytes could not be decoded (or are not PNG/JPEG, or exceed the limits).
    #[error("cannot decode image: {0}")]
    Decode(String),
    /// A decoded image has no pixels or a size that does not match its data.
    #[error("invalid image: {0}")]
    InvalidImage(String),
    /// A preview could not be encoded.
    #[error("cannot encode preview: {0}")]
    Encode(String),
}
