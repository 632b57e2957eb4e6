//! The options of an edit (`POST /v1/materials/{id}/edits`): the JSON body, or the `options`
//! part of a multipart one: `{"patterns": ["2=bricks:rows=8", ...], "iterations": 50}`.

use serde::Deserialize;
use swatch_core::limits::{self, DEFAULT_EDIT_ITERATIONS, LimitError};

use super::capture_options::MAX_OPTIONS_BYTES;

/// An edit's options, checked (the pattern edits themselves are checked against the material
/// by [`super::pattern_edits`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EditOptions {
    /// The pattern edits as given, each `N=KIND[:key=value,...]`.
    pub patterns: Vec<String>,
    /// Adam iterations of the fine-tune.
    pub iterations: u32,
}

/// Why edit options were refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EditOptionsError {
    /// Not the JSON object expected.
    #[error("edit options: {0}")]
    Json(String),
    /// Too large.
    #[error("the edit options exceed {MAX_OPTIONS_BYTES} bytes")]
    TooLarge,
    /// Iterations outside [`swatch_core::limits`].
    #[error(transparent)]
    Limit(#[from] LimitError),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    #[serde(default)]
    patterns: Option<Vec<String>>,
    #[serde(default)]
    iterations: Option<u32>,
}

impl EditOptions {
    /// Parses and checks the options (empty means no pattern edit and the default iterations).
    pub fn parse(bytes: &[u8]) -> Result<Self, EditOptionsError> {
        if bytes.len() > MAX_OPTIONS_BYTES {
            return Err(EditOptionsError::TooLarge);
        }
        let raw: Raw = if bytes.iter().all(u8::is_ascii_whitespace) {
            Raw {
                patterns: None,
                iterations: None,
            }
        } else {
            serde_json::from_slice(bytes).map_err(|e| EditOptionsError::Json(e.to_string()))?
        };
        let iterations = raw.iterations.unwrap_or(DEFAULT_EDIT_ITERATIONS);
        limits::check_iterations(iterations)?;
        Ok(Self {
            patterns: raw.patterns.unwrap_or_default(),
            iterations,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_given_values() {
        let o = EditOptions::parse(b"").unwrap();
        assert_eq!(
            (o.patterns.len(), o.iterations),
            (0, DEFAULT_EDIT_ITERATIONS)
        );
        let o = EditOptions::parse(br#"{"patterns":["2=bricks:rows=8"],"iterations":20}"#).unwrap();
        assert_eq!(
            (o.patterns, o.iterations),
            (vec!["2=bricks:rows=8".to_owned()], 20)
        );
        let o = EditOptions::parse(br#"{"patterns":null}"#).unwrap();
        assert!(o.patterns.is_empty());
    }

    #[test]
    fn bad_options_are_refused() {
        for bad in [
            r#"{"iterations":0}"#,
            r#"{"iterations":100000}"#,
            r#"{"iterations":-1}"#,
            r#"{"patterns":"2=bricks"}"#,
            r#"{"colour":"red"}"#,
            "[1]",
            "{",
        ] {
            assert!(EditOptions::parse(bad.as_bytes()).is_err(), "{bad}");
        }
        let huge = format!(r#"{{"patterns":["{}"]}}"#, "x".repeat(MAX_OPTIONS_BYTES));
        assert_eq!(
            EditOptions::parse(huge.as_bytes()),
            Err(EditOptionsError::TooLarge)
        );
    }
}
