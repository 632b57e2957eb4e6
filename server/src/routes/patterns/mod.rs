//! `/v1/patterns`: the catalogue (`list`) and previews (`preview`).

pub mod list;
pub mod preview;
