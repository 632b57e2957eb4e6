//! Request values parsed into domain types at the edge, one per file, each with its tests:
//! capture options and the JSON form of a pattern. (Map requests are
//! [`swatch_core::maps::MapRequest`], shared with the worker's render jobs.)

pub mod capture_options;
pub mod pattern_view;

pub use capture_options::{CaptureOptions, OptionsError};
pub use pattern_view::PatternView;
