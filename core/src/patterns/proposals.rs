//! Candidate input sets for a photo, which `patterns: auto` races against each other: the
//! class defaults fitted to the photo, a detail set (spectrum-fitted noises and flakes), and
//! the class's noises with the structures whose spectra best match the photo's.
//!
//! A structure no input carries is never found by the fit, and an input's structure the photo
//! lacks is printed into it: which set suits a photo is only known by trying, so several are
//! proposed and the optimiser's race decides.

use super::adapt::adapt_to_photo;
use super::classes::{MaterialClass, class_defaults};
use super::hash::derive_seed;
use super::spec::{PatternKind, PatternSpec};
use super::structure_fit::{DetailSpectrum, STRUCTURE_KINDS, fit_structure};
use crate::Tensor;

/// Structured candidates proposed beside the class and detail sets, at most.
pub const STRUCTURE_CANDIDATES: usize = 2;

/// Least match (autocorrelation cosine) for a structure to be proposed: below it the photo
/// has no lattice the structure would print (granite and plain leather match every layout
/// at about 0.1; brick walls and tread plates at 0.4 to 0.75).
pub const MIN_STRUCTURE_MATCH: f64 = 0.3;

/// Seed salts of the proposals' own patterns, apart from the class defaults' (0 to 5).
const SALT_DETAIL_FLAKES: u64 = 16;
const SALT_DETAIL_SPECTRUM: u64 = 17;
const SALT_STRUCTURE: u64 = 18;
const SALT_STAIN: u64 = 19;

/// One candidate input set.
#[derive(Clone, Debug, PartialEq)]
pub struct Proposal {
    /// Its name in the race's record: `class`, `detail` or `structure:<kind>`.
    pub name: String,
    /// The input maps.
    pub patterns: Vec<PatternSpec>,
    /// What was fitted to the photo, one line per change.
    pub notes: Vec<String>,
}

/// The candidate sets for a photo (`3 × R × R` in [0, 1]) of `class`, the class defaults
/// first: at most `2 + structures` of them, no two alike. Deterministic in its arguments.
pub fn propose(
    class: MaterialClass,
    seed: u64,
    photo: &Tensor<f32>,
    structures: usize,
) -> Vec<Proposal> {
    let s = |k: u64| derive_seed(seed, k);
    let mut base = class_defaults(class, seed);
    let (_, notes) = adapt_to_photo(&mut base, photo);
    // The class's three noises, as fitted (the spectrum noise's weights included).
    let noises: Vec<PatternSpec> = base.iter().take(3).cloned().collect();
    let mut out = vec![Proposal {
        name: "class".into(),
        patterns: base.clone(),
        notes,
    }];

    // Detail: the noises, a second fitted spectrum noise and flakes for sparkle and speckle.
    let mut detail = noises.clone();
    detail.push(PatternSpec::with_defaults(
        PatternKind::Flakes,
        s(SALT_DETAIL_FLAKES),
    ));
    detail.push(PatternSpec::with_defaults(
        PatternKind::Spectrum,
        s(SALT_DETAIL_SPECTRUM),
    ));
    let (_, notes) = adapt_to_photo(&mut detail, photo);
    push_new(
        &mut out,
        Proposal {
            name: "detail".into(),
            patterns: detail,
            notes,
        },
    );

    // Structures: the best-matching layouts, each with the noises and a soft stain.
    if structures == 0 {
        return out;
    }
    let Some(target) = DetailSpectrum::of_photo(photo) else {
        return out;
    };
    let in_class: Vec<PatternKind> = base.iter().filter_map(kind_of).collect();
    let mut fitted: Vec<_> = STRUCTURE_KINDS
        .iter()
        .filter(|k| !in_class.contains(k))
        .filter_map(|&k| fit_structure(k, s(SALT_STRUCTURE), &target))
        .filter(|f| f.score >= MIN_STRUCTURE_MATCH)
        .collect();
    // Best score first; the sort is stable, so ties keep STRUCTURE_KINDS' order.
    fitted.sort_by(|a, b| b.score.total_cmp(&a.score));
    for f in fitted.into_iter().take(structures) {
        let Some(kind) = kind_of(&f.spec) else {
            continue;
        };
        let mut patterns = noises.clone();
        patterns.push(f.spec.clone());
        patterns.push(PatternSpec::with_params(
            PatternKind::Grunge,
            s(SALT_STAIN),
            &[("scale", 3.0), ("coverage", 0.4), ("softness", 0.4)],
        ));
        let layout = super::parse::format_spec(&f.spec);
        push_new(
            &mut out,
            Proposal {
                name: format!("structure:{}", kind.name()),
                patterns,
                notes: vec![format!("{layout} (spectrum match {:.2})", f.score)],
            },
        );
    }
    out
}

fn kind_of(spec: &PatternSpec) -> Option<PatternKind> {
    match spec {
        PatternSpec::Procedural { kind, .. } => Some(*kind),
        PatternSpec::Image { .. } => None,
    }
}

/// Appends `p` unless a proposal with the same patterns is already there.
fn push_new(out: &mut Vec<Proposal>, p: Proposal) {
    if !out.iter().any(|q| q.patterns == p.patterns) {
        out.push(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::generate::{MAX_PATTERNS, generate, validate};
    use crate::patterns::image_input::ImageInputs;

    fn photo_of(spec: &PatternSpec, res: usize) -> Tensor<f32> {
        let map = generate(spec, res, &ImageInputs::new()).unwrap();
        let mut data = Vec::with_capacity(3 * res * res);
        for c in 0..3 {
            data.extend(map.iter().map(|v| 0.2 + 0.1 * c as f32 + 0.5 * v));
        }
        Tensor {
            c: 3,
            h: res,
            w: res,
            data,
        }
    }

    #[test]
    fn the_class_defaults_come_first_then_detail_then_structures() {
        let truth = PatternSpec::with_params(PatternKind::Hexagons, 4, &[("cells", 8.0)]);
        let photo = photo_of(&truth, 128);
        for class in MaterialClass::ALL {
            let p = propose(class, 11, &photo, STRUCTURE_CANDIDATES);
            let mut want = class_defaults(class, 11);
            adapt_to_photo(&mut want, &photo);
            assert_eq!(p[0].name, "class");
            assert_eq!(p[0].patterns, want, "{class:?}");
            assert_eq!(p[1].name, "detail");
            assert_eq!(p.len(), 2 + STRUCTURE_CANDIDATES, "{class:?}");
            assert!(p[2..].iter().all(|q| q.name.starts_with("structure:")));
            assert!(
                p[2..].iter().any(|q| q.name == "structure:hexagons"),
                "{class:?}: {:?}",
                p.iter().map(|q| &q.name).collect::<Vec<_>>()
            );
            for q in &p {
                assert!(!q.patterns.is_empty() && q.patterns.len() <= MAX_PATTERNS);
                for s in &q.patterns {
                    let PatternSpec::Procedural { kind, params, .. } = s else {
                        panic!()
                    };
                    validate(*kind, params).unwrap();
                }
            }
            for i in 0..p.len() {
                for j in 0..i {
                    assert_ne!(p[i].patterns, p[j].patterns);
                }
            }
        }
    }

    #[test]
    fn proposals_are_deterministic_and_follow_the_seed() {
        let photo = photo_of(&PatternSpec::with_defaults(PatternKind::Treadplate, 1), 64);
        let a = propose(MaterialClass::Metal, 3, &photo, 2);
        assert_eq!(a, propose(MaterialClass::Metal, 3, &photo, 2));
        let b = propose(MaterialClass::Metal, 4, &photo, 2);
        assert_ne!(a[1].patterns, b[1].patterns);
        assert_eq!(propose(MaterialClass::Metal, 3, &photo, 0).len(), 2);
    }

    #[test]
    fn a_class_keeps_its_own_structure_out_of_the_structured_candidates() {
        let bricks = PatternSpec::with_params(PatternKind::Bricks, 2, &[("rows", 6.0)]);
        let p = propose(MaterialClass::Tiles, 0, &photo_of(&bricks, 128), 6);
        assert!(p.iter().all(|q| q.name != "structure:bricks"));
        assert_eq!(p.len(), 2 + 5);
    }
}
