//! How a capture's input maps are chosen: raced among candidate sets (`auto`, the default),
//! the class defaults fitted to the photo without a race (`class`), or an explicit list.

use super::error::PatternError;
use super::parse::{format_list, parse_list};
use super::spec::PatternSpec;

/// The word for [`PatternChoice::Auto`] in requests and jobs.
pub const AUTO: &str = "auto";
/// The word for [`PatternChoice::Class`] in requests and jobs.
pub const CLASS: &str = "class";

/// How a capture's input maps are chosen.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum PatternChoice {
    /// Candidate sets proposed from the photo, raced, the winner kept.
    #[default]
    Auto,
    /// The class defaults fitted to the photo, without a race.
    Class,
    /// These maps, as given.
    Explicit(Vec<PatternSpec>),
}

impl PatternChoice {
    /// Parses `auto`, `class` or a pattern list (`fbm:octaves=5;bricks:rows=8`).
    pub fn parse(text: &str) -> Result<Self, PatternError> {
        match text.trim() {
            AUTO => Ok(PatternChoice::Auto),
            CLASS => Ok(PatternChoice::Class),
            list => parse_list(list).map(PatternChoice::Explicit),
        }
    }

    /// The text [`PatternChoice::parse`] reads back.
    pub fn format(&self) -> String {
        match self {
            PatternChoice::Auto => AUTO.into(),
            PatternChoice::Class => CLASS.into(),
            PatternChoice::Explicit(list) => format_list(list),
        }
    }

    /// The explicit maps, if any.
    pub fn explicit(&self) -> Option<&[PatternSpec]> {
        match self {
            PatternChoice::Explicit(list) => Some(list),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::PatternKind;

    #[test]
    fn the_words_and_lists_round_trip() {
        for c in [
            PatternChoice::Auto,
            PatternChoice::Class,
            PatternChoice::Explicit(vec![
                PatternSpec::with_defaults(PatternKind::Fbm, 3),
                PatternSpec::with_params(PatternKind::Bricks, 4, &[("rows", 5.0)]),
            ]),
        ] {
            assert_eq!(PatternChoice::parse(&c.format()).unwrap(), c);
        }
        assert_eq!(PatternChoice::parse(" auto ").unwrap(), PatternChoice::Auto);
        assert_eq!(PatternChoice::default(), PatternChoice::Auto);
        assert!(PatternChoice::parse("plaid").is_err());
        assert!(PatternChoice::parse("").is_err());
        assert!(PatternChoice::Class.explicit().is_none());
    }
}
