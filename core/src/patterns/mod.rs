//! Procedural patterns and noises: pure, exactly tileable functions of (kind, parameters,
//! seed) that can be sampled at any resolution.

mod spec;

pub use spec::{ParamDef, PatternKind, PatternSpec};
