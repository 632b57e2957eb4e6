//! `GET /v1/patterns`: every pattern kind with its parameter schema, and each class's default
//! patterns (at seed 0; a capture's seed derives new ones).

use axum::Json;
use serde::Serialize;
use swatch_core::patterns::{self, KindInfo, MaterialClass, class_defaults};

use crate::auth::Tenant;
use crate::domain::PatternView;

/// A class and its default patterns.
#[derive(Debug, Clone, Serialize)]
pub struct ClassDefaults {
    /// The class name.
    pub class: &'static str,
    /// Its default patterns at seed 0.
    pub patterns: Vec<PatternView>,
    /// The same in `--patterns` syntax.
    pub pattern_spec: String,
}

/// The catalogue.
#[derive(Debug, Clone, Serialize)]
pub struct Catalogue {
    /// Every kind, in code order.
    pub kinds: Vec<KindInfo>,
    /// Every class's defaults.
    pub classes: Vec<ClassDefaults>,
}

/// The catalogue as JSON.
pub fn build() -> Catalogue {
    Catalogue {
        kinds: patterns::catalogue(),
        classes: MaterialClass::ALL
            .iter()
            .map(|&c| {
                let specs = class_defaults(c, 0);
                ClassDefaults {
                    class: c.name(),
                    patterns: specs.iter().map(PatternView::of).collect(),
                    pattern_spec: patterns::format_list(&specs),
                }
            })
            .collect(),
    }
}

/// Lists the catalogue.
#[tracing::instrument(name = "pattern_catalogue", skip_all, fields(tenant = %tenant.0))]
pub async fn catalogue(tenant: Tenant) -> Json<Catalogue> {
    Json(build())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_class_default_is_valid_pattern_json() {
        let c = build();
        assert_eq!(c.classes.len(), MaterialClass::ALL.len());
        for class in &c.classes {
            for (i, p) in class.patterns.iter().enumerate() {
                p.to_spec(i as u64).unwrap();
            }
        }
    }
}
