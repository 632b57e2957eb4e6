//! Material classes and the default input maps for each: three noises plus two patterns that
//! suit the class (one tile pattern for `tiles`), as the paper's prior expects.

use serde::Serialize;

use super::hash::derive_seed;
use super::spec::{PatternKind, PatternSpec};

/// The material classes a capture may be told it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MaterialClass {
    /// Wood: rings and grain.
    Wood,
    /// Leather: cellular grain and stains.
    Leather,
    /// Stone: speckle (flakes) and stains.
    Stone,
    /// Metal: scratches and grunge.
    Metal,
    /// Tiles: a regular tile layout.
    Tiles,
    /// Fabric: weave and fibres.
    Fabric,
}

impl MaterialClass {
    /// Every class.
    pub const ALL: [MaterialClass; 6] = [
        MaterialClass::Wood,
        MaterialClass::Leather,
        MaterialClass::Stone,
        MaterialClass::Metal,
        MaterialClass::Tiles,
        MaterialClass::Fabric,
    ];

    /// The name used on the command line and in the API.
    pub fn name(self) -> &'static str {
        match self {
            MaterialClass::Wood => "wood",
            MaterialClass::Leather => "leather",
            MaterialClass::Stone => "stone",
            MaterialClass::Metal => "metal",
            MaterialClass::Tiles => "tiles",
            MaterialClass::Fabric => "fabric",
        }
    }

    /// The class called `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|c| c.name() == name)
    }
}

/// A class name that is none of [`MaterialClass::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown class `{0}` (expected one of wood, leather, stone, metal, tiles, fabric)")]
pub struct UnknownClass(pub String);

impl std::str::FromStr for MaterialClass {
    type Err = UnknownClass;
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::from_name(name).ok_or_else(|| UnknownClass(name.chars().take(32).collect()))
    }
}

/// A spec of `kind` at its defaults with some parameters changed. Names and values are ours
/// and valid (a test generates every class), so a mismatch would be a bug caught there.
fn spec(kind: PatternKind, seed: u64, set: &[(&str, f32)]) -> PatternSpec {
    PatternSpec::with_params(kind, seed, set)
}

/// The default input maps of `class`: three noises then the class's patterns. Every seed is
/// derived from `seed`, so a new seed gives new noises (and new pattern layouts).
pub fn class_defaults(class: MaterialClass, seed: u64) -> Vec<PatternSpec> {
    use PatternKind as K;
    let s = |k: u64| derive_seed(seed, k);
    // Three noises at different scales: broad variation, mid detail and fine speckle.
    let broad = spec(K::Fbm, s(0), &[("scale", 2.0), ("octaves", 5.0)]);
    let clouds = spec(K::Clouds, s(1), &[("scale", 2.0)]);
    // Fine detail: a noise whose spectrum `adapt_to_photo` fits to the photo's own.
    let fine = spec(K::Spectrum, s(2), &[]);
    let mid = spec(K::Fbm, s(5), &[("scale", 8.0), ("octaves", 4.0)]);
    let mut out = match class {
        MaterialClass::Wood => vec![broad, clouds, fine],
        MaterialClass::Leather => vec![broad, mid, fine],
        MaterialClass::Stone => vec![broad, clouds, fine],
        MaterialClass::Metal => vec![broad, clouds, fine],
        MaterialClass::Tiles => vec![broad, mid, fine],
        MaterialClass::Fabric => vec![broad, clouds, fine],
    };
    let (a, b) = (s(3), s(4));
    out.extend(match class {
        MaterialClass::Wood => vec![
            spec(K::Wood, a, &[]),
            spec(
                K::Fibres,
                b,
                &[
                    ("density", 1500.0),
                    ("length", 0.5),
                    ("width", 0.005),
                    ("spread", 2.0),
                ],
            ),
        ],
        MaterialClass::Leather => vec![
            spec(
                K::Worley,
                a,
                &[("cells", 40.0), ("mode", 1.0), ("jitter", 1.0)],
            ),
            spec(
                K::Grunge,
                b,
                &[("scale", 4.0), ("coverage", 0.35), ("softness", 0.4)],
            ),
        ],
        MaterialClass::Stone => vec![
            spec(K::Flakes, a, &[]),
            spec(
                K::Grunge,
                b,
                &[("scale", 3.0), ("coverage", 0.45), ("softness", 0.3)],
            ),
        ],
        MaterialClass::Metal => vec![
            spec(K::Scratches, a, &[("count", 120.0), ("width", 0.005)]),
            spec(
                K::Grunge,
                b,
                &[("scale", 2.0), ("coverage", 0.3), ("softness", 0.5)],
            ),
        ],
        MaterialClass::Tiles => vec![spec(
            K::Bricks,
            a,
            // Running bond, the commonest laying; square tiles are one `offset=0` away.
            &[
                ("rows", 6.0),
                ("cols", 3.0),
                ("offset", 0.5),
                ("mortar", 0.05),
                ("bevel", 0.05),
            ],
        )],
        MaterialClass::Fabric => vec![
            spec(K::Weave, a, &[("threads", 32.0)]),
            spec(
                K::Fibres,
                b,
                &[
                    ("density", 1200.0),
                    ("length", 0.15),
                    ("width", 0.005),
                    ("spread", 20.0),
                ],
            ),
        ],
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::generate::validate;

    #[test]
    fn class_names_parse_and_unknown_ones_name_the_known() {
        for c in MaterialClass::ALL {
            assert_eq!(c.name().parse::<MaterialClass>(), Ok(c));
        }
        let e = "cheese".parse::<MaterialClass>().unwrap_err().to_string();
        assert!(e.contains("cheese") && e.contains("fabric"), "{e}");
    }

    #[test]
    fn names_round_trip() {
        for c in MaterialClass::ALL {
            assert_eq!(MaterialClass::from_name(c.name()), Some(c));
        }
        assert_eq!(MaterialClass::from_name("plastic"), None);
    }

    #[test]
    fn every_class_has_three_noises_and_its_patterns() {
        for c in MaterialClass::ALL {
            let specs = class_defaults(c, 7);
            assert_eq!(
                specs.len(),
                if c == MaterialClass::Tiles { 4 } else { 5 },
                "{c:?}"
            );
            for (i, s) in specs.iter().enumerate() {
                let PatternSpec::Procedural { kind, params, .. } = s else {
                    panic!("{c:?}")
                };
                validate(*kind, params).unwrap();
                assert_eq!(
                    kind.is_noise(),
                    i < 3 || matches!(kind, PatternKind::Worley | PatternKind::Flakes),
                    "{c:?} {i}"
                );
            }
            // All maps differ from each other (distinct seeds or kinds or parameters).
            for i in 0..specs.len() {
                for j in 0..i {
                    assert_ne!(specs[i], specs[j], "{c:?} {i} {j}");
                }
            }
        }
    }

    #[test]
    fn the_seed_changes_the_noises() {
        for c in MaterialClass::ALL {
            let (a, b) = (class_defaults(c, 1), class_defaults(c, 2));
            for i in 0..3 {
                assert_ne!(a[i], b[i], "{c:?} noise {i}");
            }
            assert_eq!(class_defaults(c, 1), a);
        }
    }
}
