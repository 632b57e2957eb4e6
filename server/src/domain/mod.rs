//! Request values parsed into domain types at the edge, one per file, each with its tests:
//! capture options, map requests, and the JSON form of a pattern.

pub mod capture_options;
pub mod map_request;
pub mod pattern_view;

pub use capture_options::{CaptureOptions, OptionsError};
pub use map_request::{MapRequest, MapRequestError, Target};
pub use pattern_view::PatternView;
