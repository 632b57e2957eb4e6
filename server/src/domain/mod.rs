//! Request values parsed into domain types at the edge, one per file, each with its tests:
//! capture options, edit options, pattern edits and the JSON form of a pattern. (Map requests are
//! [`swatch_core::maps::MapRequest`], shared with the worker's render jobs.)

pub mod capture_options;
pub mod edit_options;
pub mod pattern_edits;
pub mod pattern_view;

pub use capture_options::{CaptureOptions, OptionsError};
pub use edit_options::{EditOptions, EditOptionsError};
pub use pattern_view::PatternView;
