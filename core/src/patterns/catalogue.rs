//! What the CLI's `swatch patterns` and the HTTP API list: every kind with its description,
//! role and parameters.

use serde::Serialize;

use super::spec::{ParamDef, PatternKind};

/// Whether a kind is a generic noise or a structured pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// A generic noise (value, fbm, worley, clouds, spectrum, flakes).
    Noise,
    /// A structured pattern (bricks, wood, weave, ...).
    Pattern,
}

/// One kind's entry in the catalogue.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KindInfo {
    /// Name used in `--patterns` lists.
    pub name: &'static str,
    /// One line saying what it draws.
    pub description: &'static str,
    /// Noise or pattern.
    pub role: Role,
    /// Stable code stored in blobs.
    pub code: u8,
    /// Parameters in order, with defaults and ranges.
    pub params: &'static [ParamDef],
}

/// Every kind, in code order.
pub fn catalogue() -> Vec<KindInfo> {
    PatternKind::ALL
        .iter()
        .map(|&k| KindInfo {
            name: k.name(),
            description: k.description(),
            role: if k.is_noise() {
                Role::Noise
            } else {
                Role::Pattern
            },
            code: k.code(),
            params: k.params(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catalogue_lists_every_kind_once_with_its_parameters() {
        let c = catalogue();
        assert_eq!(c.len(), PatternKind::ALL.len());
        for (info, k) in c.iter().zip(PatternKind::ALL) {
            assert_eq!(info.name, k.name());
            assert_eq!(info.params.len(), k.params().len());
            assert!(!info.description.is_empty());
        }
        assert_eq!(c.iter().filter(|i| i.role == Role::Noise).count(), 6);
    }
}
