//! Pattern edits of a stored material, as both the instant previews (`edits=` on maps and
//! renders) and the edit jobs (`POST /v1/materials/{id}/edits`) read them: parsed, bounded,
//! applied to the material's inputs, and the user images they bring in found.

use swatch_core::limits::MAX_PATTERNS;
use swatch_core::patterns::{self, EditError, PatternEdit, PatternSpec, apply_edits};

/// Why a list of pattern edits was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EditsError {
    /// An edit does not parse or apply (its text is in the message).
    #[error(transparent)]
    Edit(#[from] EditError),
    /// More edits than a material has inputs at most.
    #[error("at most {MAX_PATTERNS} edits")]
    TooMany,
}

/// Pattern edits checked against a material: the edits, its inputs once edited, and the user
/// images those use that the material did not.
#[derive(Debug, Clone, PartialEq)]
pub struct EditedPatterns {
    /// The edits, in the order given.
    pub edits: Vec<PatternEdit>,
    /// The material's inputs with the edits applied.
    pub patterns: Vec<PatternSpec>,
    /// SHA-256 digests of the images the edited inputs use and the material's did not.
    pub new_images: Vec<[u8; 32]>,
}

/// Parses each `N=KIND[:key=value,...]` item (at most [`MAX_PATTERNS`]).
pub fn parse_edits<'a>(
    items: impl IntoIterator<Item = &'a str>,
) -> Result<Vec<PatternEdit>, EditsError> {
    let mut out = Vec::new();
    for item in items {
        if out.len() == MAX_PATTERNS {
            return Err(EditsError::TooMany);
        }
        out.push(item.parse()?);
    }
    Ok(out)
}

/// Applies `edits` to a material's `inputs`.
pub fn apply(
    inputs: &[PatternSpec],
    edits: Vec<PatternEdit>,
) -> Result<EditedPatterns, EditsError> {
    let patterns = apply_edits(inputs, &edits)?;
    let had = patterns::image_digests(inputs);
    let new_images = patterns::image_digests(&patterns)
        .into_iter()
        .filter(|d| !had.contains(d))
        .collect();
    Ok(EditedPatterns {
        edits,
        patterns,
        new_images,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs() -> Vec<PatternSpec> {
        patterns::parse_list("fbm:seed=4;bricks:rows=4,seed=9").unwrap()
    }

    #[test]
    fn edits_apply_and_name_new_images() {
        let edits = parse_edits(["2=bricks:rows=8"]).unwrap();
        let out = apply(&inputs(), edits).unwrap();
        assert_eq!(out.patterns.len(), 2);
        assert!(out.new_images.is_empty());
        let sha = "ab".repeat(32);
        let edits = parse_edits([format!("1=image:sha256={sha}").as_str()]).unwrap();
        let out = apply(&inputs(), edits).unwrap();
        assert_eq!(out.new_images.len(), 1);
        assert_eq!(patterns::hex(&out.new_images[0]), sha);
    }

    #[test]
    fn bad_or_too_many_edits_are_refused() {
        assert!(matches!(parse_edits(["bricks"]), Err(EditsError::Edit(_))));
        let many = vec!["1=fbm"; MAX_PATTERNS + 1];
        assert_eq!(parse_edits(many), Err(EditsError::TooMany));
        let edits = parse_edits(["3=fbm"]).unwrap();
        assert!(matches!(apply(&inputs(), edits), Err(EditsError::Edit(_))));
    }
}
