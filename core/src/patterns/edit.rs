//! Pattern edits on a captured material's inputs (the paper's §3.4; issue 10): `N=SPEC`
//! replaces input N (1-based) by another kind, re-seeds it, or changes some of its parameters.
//!
//! `SPEC` is list syntax (`bricks:rows=8,seed=7`). When input N is already of that kind, the
//! keys given change its parameters and seed and the rest stay as they are; another kind
//! starts from its defaults and keeps input N's seed. So `2=bricks:rows=8` doubles the rows
//! of a brick input and keeps its layout, and `2=wood` swaps it for default wood rings.

use std::fmt;
use std::str::FromStr;

use super::error::PatternError;
use super::parse::{build_spec, split_item};
use super::spec::PatternSpec;

/// Longest edit text accepted.
const MAX_EDIT_LEN: usize = 1024;

/// One edit, syntax checked; applied to a material's inputs by [`apply_edits`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PatternEdit {
    /// Which input, from 0.
    pub index: usize,
    /// The item as given (`bricks:rows=8`).
    item: String,
}

impl PatternEdit {
    /// The edit's item text (`bricks:rows=8`).
    pub fn item(&self) -> &str {
        &self.item
    }
}

impl fmt::Display for PatternEdit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.index + 1, self.item)
    }
}

/// Why an edit could not be read or applied.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EditError {
    /// Not `N=SPEC`.
    #[error("a pattern edit is `N=KIND[:key=value,...]` with N from 1, got `{0}`")]
    Syntax(String),
    /// N names no input of the material.
    #[error("pattern edit `{edit}`: the material has {count} inputs")]
    NoSuchInput {
        /// The edit.
        edit: String,
        /// How many inputs there are.
        count: usize,
    },
    /// Two edits of one input.
    #[error("input {0} is edited twice")]
    Twice(usize),
    /// The spec does not parse or is out of range.
    #[error(transparent)]
    Spec(#[from] PatternError),
}

impl FromStr for PatternEdit {
    type Err = EditError;

    fn from_str(s: &str) -> Result<Self, EditError> {
        let shown = || EditError::Syntax(s.chars().take(64).collect());
        if s.len() > MAX_EDIT_LEN {
            return Err(shown());
        }
        let (n, item) = s.split_once('=').ok_or_else(shown)?;
        let n: usize = n.trim().parse().map_err(|_| shown())?;
        let item = item.trim();
        if n == 0 || item.is_empty() {
            return Err(shown());
        }
        // The syntax now; kinds and keys once the input it replaces is known.
        split_item(item).map_err(|reason| PatternError::Parse {
            index: n,
            item: item.to_owned(),
            reason,
        })?;
        Ok(Self {
            index: n - 1,
            item: item.to_owned(),
        })
    }
}

/// `inputs` with `edits` applied (each input edited at most once); ranges checked.
pub fn apply_edits(
    inputs: &[PatternSpec],
    edits: &[PatternEdit],
) -> Result<Vec<PatternSpec>, EditError> {
    let mut out = inputs.to_vec();
    let mut seen = vec![false; inputs.len()];
    for e in edits {
        let Some(slot) = out.get_mut(e.index) else {
            return Err(EditError::NoSuchInput {
                edit: e.to_string(),
                count: inputs.len(),
            });
        };
        if std::mem::replace(&mut seen[e.index], true) {
            return Err(EditError::Twice(e.index + 1));
        }
        let parse_err = |reason| PatternError::Parse {
            index: e.index + 1,
            item: e.item.clone(),
            reason,
        };
        let (name, pairs) = split_item(&e.item).map_err(parse_err)?;
        let seed = match &*slot {
            PatternSpec::Procedural { seed, .. } => *seed,
            PatternSpec::Image { .. } => e.index as u64,
        };
        *slot = build_spec(name, &pairs, Some(slot), seed).map_err(parse_err)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::{PatternKind, parse_list};

    fn inputs() -> Vec<PatternSpec> {
        parse_list("fbm:seed=4;bricks:rows=4,cols=3,seed=9;value:seed=2").unwrap()
    }

    fn edit(s: &str) -> PatternEdit {
        s.parse().unwrap()
    }

    fn param(spec: &PatternSpec, name: &str) -> f32 {
        let PatternSpec::Procedural { kind, params, .. } = spec else {
            panic!("procedural expected")
        };
        params[kind.param_index(name).unwrap()]
    }

    #[test]
    fn a_parameter_edit_keeps_the_other_parameters_and_the_seed() {
        let out = apply_edits(&inputs(), &[edit("2=bricks:rows=8")]).unwrap();
        assert_eq!(param(&out[1], "rows"), 8.0);
        assert_eq!(param(&out[1], "cols"), 3.0);
        assert!(matches!(out[1], PatternSpec::Procedural { seed: 9, .. }));
        assert_eq!((&out[0], &out[2]), (&inputs()[0], &inputs()[2]));
    }

    #[test]
    fn reseeding_and_replacing_by_another_kind() {
        let out = apply_edits(&inputs(), &[edit("1=fbm:seed=77"), edit("2=wood")]).unwrap();
        assert!(matches!(out[0], PatternSpec::Procedural { seed: 77, .. }));
        let PatternSpec::Procedural { kind, params, seed } = &out[1] else {
            panic!()
        };
        assert_eq!(*kind, PatternKind::Wood);
        assert_eq!(params, &PatternKind::Wood.default_params());
        assert_eq!(*seed, 9, "another kind keeps the input's seed");
    }

    #[test]
    fn bad_edits_are_named() {
        for bad in ["", "bricks", "0=fbm", "x=fbm", "2=", "2=bricks:rows"] {
            assert!(bad.parse::<PatternEdit>().is_err(), "{bad}");
        }
        let e = apply_edits(&inputs(), &[edit("4=fbm")]).unwrap_err();
        assert!(e.to_string().contains("3 inputs"), "{e}");
        let e = apply_edits(&inputs(), &[edit("2=bricks:rows=8"), edit("2=wood")]).unwrap_err();
        assert_eq!(e, EditError::Twice(2));
        let e = apply_edits(&inputs(), &[edit("2=bricks:rows=100000")]).unwrap_err();
        assert!(matches!(e, EditError::Spec(_)), "{e}");
        let e = apply_edits(&inputs(), &[edit("2=bricks:petals=3")]).unwrap_err();
        assert!(e.to_string().contains("petals"), "{e}");
        let e = apply_edits(&inputs(), &[edit("2=teapot")]).unwrap_err();
        assert!(e.to_string().contains("unknown kind"), "{e}");
    }

    #[test]
    fn edits_print_as_they_parse() {
        let e = edit("3=value:seed=5");
        assert_eq!(e.to_string(), "3=value:seed=5");
        assert_eq!(e.to_string().parse::<PatternEdit>().unwrap(), e);
    }
}
