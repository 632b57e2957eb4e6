//! Where Swatch keeps its files (shared with the server and workers, see
//! [`swatch_core::paths`]).

pub use swatch_core::paths::default_weights;
