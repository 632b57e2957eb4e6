//! The JSON form of one input pattern: `{kind, params, seed}` for procedural patterns and
//! `{kind: "image", sha256}` for user images. Clients send it in capture options; the API
//! answers it in materials and the catalogue's class defaults.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use swatch_core::patterns::{self, PatternKind, PatternSpec};

/// One pattern as JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PatternView {
    /// A pattern kind of the catalogue, or `image`.
    pub kind: String,
    /// Parameters by name (procedural kinds); missing ones take their defaults.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub params: BTreeMap<String, f64>,
    /// The seed (procedural kinds); defaults to the pattern's position in the list.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Hex SHA-256 of the uploaded image file (kind `image`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sha256: Option<String>,
}

impl PatternView {
    /// The view of a spec, every parameter written out.
    pub fn of(spec: &PatternSpec) -> Self {
        match spec {
            PatternSpec::Procedural { kind, params, seed } => Self {
                kind: kind.name().to_owned(),
                params: kind
                    .params()
                    .iter()
                    .zip(params)
                    .map(|(d, &v)| (d.name.to_owned(), f64::from(v)))
                    .collect(),
                seed: Some(*seed),
                sha256: None,
            },
            PatternSpec::Image { sha256 } => Self {
                kind: "image".to_owned(),
                params: BTreeMap::new(),
                seed: None,
                sha256: Some(patterns::hex(sha256)),
            },
        }
    }

    /// The spec this view describes, checked as the `--patterns` parser checks lists;
    /// `position` (0-based) is the default seed. The error says what is wrong.
    pub fn to_spec(&self, position: u64) -> Result<PatternSpec, String> {
        if self.kind == "image" {
            if !self.params.is_empty() || self.seed.is_some() {
                return Err("an image pattern takes only `sha256`".into());
            }
            let hex = self
                .sha256
                .as_deref()
                .ok_or("an image pattern needs `sha256`")?;
            let sha256 =
                patterns::parse_hex(hex).ok_or("`sha256` must be 64 hexadecimal digits")?;
            return Ok(PatternSpec::Image { sha256 });
        }
        if self.sha256.is_some() {
            return Err("only image patterns take `sha256`".into());
        }
        let kind = PatternKind::from_name(&self.kind).ok_or_else(|| {
            let known: Vec<&str> = PatternKind::ALL.iter().map(|k| k.name()).collect();
            format!(
                "unknown pattern kind `{}` (known: {}, image)",
                self.kind,
                known.join(", ")
            )
        })?;
        let mut params = kind.default_params();
        for (name, &value) in &self.params {
            let i = kind.param_index(name).ok_or_else(|| {
                let known: Vec<&str> = kind.params().iter().map(|d| d.name).collect();
                format!(
                    "{} has no parameter `{name}` (it has: {})",
                    kind.name(),
                    known.join(", ")
                )
            })?;
            // Out-of-f32-range values become infinite, which `validate` refuses.
            params[i] = value as f32;
        }
        patterns::validate(kind, &params).map_err(|e| e.to_string())?;
        Ok(PatternSpec::Procedural {
            kind,
            params,
            seed: self.seed.unwrap_or(position),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(kind: &str, params: &[(&str, f64)]) -> PatternView {
        PatternView {
            kind: kind.into(),
            params: params.iter().map(|&(k, v)| (k.to_owned(), v)).collect(),
            seed: None,
            sha256: None,
        }
    }

    #[test]
    fn a_view_round_trips_through_its_spec() {
        let spec = PatternSpec::with_defaults(PatternKind::Bricks, 9);
        assert_eq!(PatternView::of(&spec).to_spec(0).unwrap(), spec);
        let img = PatternSpec::Image { sha256: [7; 32] };
        assert_eq!(PatternView::of(&img).to_spec(0).unwrap(), img);
    }

    #[test]
    fn missing_parameters_take_defaults_and_the_seed_defaults_to_the_position() {
        let spec = view("fbm", &[("octaves", 3.0)]).to_spec(4).unwrap();
        let PatternSpec::Procedural { params, seed, .. } = spec else {
            panic!("procedural expected");
        };
        assert_eq!(seed, 4);
        let i = PatternKind::Fbm.param_index("octaves").unwrap();
        assert_eq!(params[i], 3.0);
    }

    #[test]
    fn unknown_kinds_names_and_out_of_range_values_are_refused_with_a_reason() {
        assert!(view("plaid", &[]).to_spec(0).unwrap_err().contains("plaid"));
        assert!(
            view("fbm", &[("bogus", 1.0)])
                .to_spec(0)
                .unwrap_err()
                .contains("bogus")
        );
        assert!(view("fbm", &[("octaves", 1e9)]).to_spec(0).is_err());
        assert!(view("fbm", &[("octaves", 2.5)]).to_spec(0).is_err());
        assert!(view("fbm", &[("octaves", 1e300)]).to_spec(0).is_err());
        assert!(view("image", &[]).to_spec(0).is_err());
    }
}
