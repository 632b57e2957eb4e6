//! Structures fitted to a photo by their spectrum: for each tile-like kind, the layout (rows,
//! cells, repeats, orientation) whose map's 2-D amplitude spectrum best matches the photo's
//! detail. The race (`proposals`) offers the best-matching ones as candidate input sets.
//!
//! A layout repeats along its lattice vectors, and so does a structured photo's detail: both
//! autocorrelations peak there. They are compared over lags from R/64 to R/4 (the centre
//! peak, which every map has, and lags too long to repeat within the tile left out); the
//! match is the cosine between the two. Compared as spectra instead, the harmonics of the
//! shapes (a lozenge's narrowness, a mortar line's width) outweigh the lattice, and fine
//! layouts match any grainy photo.

use super::adapt::detail;
use super::generate::generate;
use super::hash::derive_seed;
use super::image_input::ImageInputs;
use super::spec::{PatternKind, PatternSpec};
use super::spectral::{autocorrelation, signed_frequency};
use crate::Tensor;

/// The structures fitted for the race, in the order their notes list them.
pub const STRUCTURE_KINDS: [PatternKind; 6] = [
    PatternKind::Bricks,
    PatternKind::Hexagons,
    PatternKind::Herringbone,
    PatternKind::Planks,
    PatternKind::Perforations,
    PatternKind::Treadplate,
];

/// Largest grid the spectra are compared on: the lattice peaks are found as well at 128² as
/// at full size, at a quarter of the cost.
const MATCH_RES: usize = 128;

/// Counts tried for a layout's repeat across the tile: from 4 (fewer repeat beyond the
/// longest lag compared, so their match would be their shape's alone), every one to 12, then
/// steps of about a sixth (a photo's lattice is rarely a whole number of repeats across).
const COUNTS: [f32; 18] = [
    4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0, 16.0, 18.0, 20.0, 24.0, 28.0, 32.0, 40.0,
    48.0,
];

/// A structure pattern fitted to a photo.
#[derive(Clone, Debug, PartialEq)]
pub struct FittedStructure {
    /// The pattern at its best layout.
    pub spec: PatternSpec,
    /// Cosine between its autocorrelation and the photo's detail's, in [-1, 1].
    pub score: f64,
}

/// The photo's detail autocorrelation, measured once and matched against every layout.
#[derive(Clone, Debug)]
pub struct DetailSpectrum {
    /// Autocorrelation at the compared lags (zero elsewhere), normalised to unit length.
    lags: Vec<f64>,
    /// Grid side.
    res: usize,
}

impl DetailSpectrum {
    /// Measures `photo` (`3 × R × R`); `None` for a non-square photo, one under 32², or one
    /// without detail (a flat image).
    pub fn of_photo(photo: &Tensor<f32>) -> Option<Self> {
        let r = photo.h;
        if photo.c < 3 || photo.w != r || r < 32 {
            return None;
        }
        let plane = downsample(&detail(photo), r, MATCH_RES);
        Self::of_plane(&plane.0, plane.1)
    }

    fn of_plane(plane: &[f64], res: usize) -> Option<Self> {
        let mut lags = windowed_autocorrelation(plane, res);
        let norm = lags.iter().map(|a| a * a).sum::<f64>().sqrt();
        if norm.partial_cmp(&1e-12) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        lags.iter_mut().for_each(|a| *a /= norm);
        Some(Self { lags, res })
    }

    /// The cosine between this autocorrelation and `spec`'s map's, in [-1, 1]; 0 for a map
    /// that cannot be generated or is flat.
    pub fn score(&self, spec: &PatternSpec) -> f64 {
        let Ok(map) = generate(spec, self.res, &ImageInputs::new()) else {
            return 0.0;
        };
        let plane: Vec<f64> = map.iter().map(|&v| f64::from(v)).collect();
        let a = windowed_autocorrelation(&plane, self.res);
        let norm = a.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm.partial_cmp(&1e-12) != Some(std::cmp::Ordering::Greater) {
            return 0.0;
        }
        a.iter().zip(&self.lags).map(|(x, y)| x * y).sum::<f64>() / norm
    }
}

/// `plane`'s circular autocorrelation (`res × res`, lag `(x, y)` at `y·res + x` modulo
/// `res`) at lags of length R/64 to R/4, zero elsewhere.
fn windowed_autocorrelation(plane: &[f64], res: usize) -> Vec<f64> {
    let (lo, hi) = (res as f64 / 64.0, res as f64 / 4.0);
    let mut ac = autocorrelation(plane, res);
    for y in 0..res {
        let ly = signed_frequency(y, res);
        for x in 0..res {
            if !(lo..=hi).contains(&signed_frequency(x, res).hypot(ly)) {
                ac[y * res + x] = 0.0;
            }
        }
    }
    ac
}

/// `plane` (`r × r`) box-averaged down to at most `max` a side when `r` is a multiple of it;
/// otherwise unchanged. Returns the plane and its side.
fn downsample(plane: &[f64], r: usize, max: usize) -> (Vec<f64>, usize) {
    if r <= max || !r.is_multiple_of(max) {
        return (plane.to_vec(), r);
    }
    let f = r / max;
    let mut out = vec![0.0; max * max];
    for y in 0..r {
        for x in 0..r {
            out[(y / f) * max + x / f] += plane[y * r + x];
        }
    }
    let n = (f * f) as f64;
    out.iter_mut().for_each(|v| *v /= n);
    (out, max)
}

/// The layouts tried for `kind`: parameter settings over its defaults.
fn layouts(kind: PatternKind) -> Vec<Vec<(&'static str, f32)>> {
    let counts = |max: f32| COUNTS.iter().copied().filter(move |&c| c <= max);
    match kind {
        // Running bond with 2:1 bricks, and square tiles.
        PatternKind::Bricks => counts(32.0)
            .flat_map(|r| {
                [
                    vec![("rows", r), ("cols", (r / 2.0).max(1.0).round())],
                    vec![("rows", r), ("cols", r), ("offset", 0.0)],
                ]
            })
            .collect(),
        PatternKind::Hexagons => counts(32.0).map(|c| vec![("cells", c)]).collect(),
        // One repeat is four brick widths: two repeats already show bricks within the lags.
        PatternKind::Herringbone => (2..=12).map(|r| vec![("repeats", r as f32)]).collect(),
        PatternKind::Planks => counts(32.0)
            .flat_map(|r| [0.0, 1.0].map(|v| vec![("rows", r), ("vertical", v)]))
            .collect(),
        PatternKind::Perforations => counts(48.0)
            .flat_map(|c| [0.0, 1.0].map(|s| vec![("cells", c), ("stagger", s)]))
            .collect(),
        // The lozenges turn every other cell, so only even counts wrap.
        PatternKind::Treadplate => counts(32.0)
            .filter(|c| (*c as u32).is_multiple_of(2))
            .map(|c| vec![("cells", c)])
            .collect(),
        _ => Vec::new(),
    }
}

/// `kind`'s best layout for the photo whose detail spectrum is `target`; `None` for a kind
/// that is no structure. Ties go to the first layout tried (the coarser).
pub fn fit_structure(
    kind: PatternKind,
    seed: u64,
    target: &DetailSpectrum,
) -> Option<FittedStructure> {
    let mut best: Option<FittedStructure> = None;
    for (i, set) in layouts(kind).iter().enumerate() {
        // The layout's own seed, so that a layout's random variation is the same whichever
        // layouts were tried before it.
        let spec = PatternSpec::with_params(kind, derive_seed(seed, i as u64), set);
        let score = target.score(&spec);
        if best.as_ref().is_none_or(|b| score > b.score) {
            best = Some(FittedStructure { spec, score });
        }
    }
    // The winning layout keeps the caller's seed: the seed only places the random variation.
    best.map(|mut b| {
        if let PatternSpec::Procedural { seed: s, .. } = &mut b.spec {
            *s = seed;
        }
        b
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A photo whose luminance is `spec`'s map (grey, so the detail is the map itself).
    fn photo_of(spec: &PatternSpec, res: usize) -> Tensor<f32> {
        let map = generate(spec, res, &ImageInputs::new()).unwrap();
        let mut data = Vec::with_capacity(3 * res * res);
        for _ in 0..3 {
            data.extend(map.iter().map(|v| 0.25 + 0.5 * v));
        }
        Tensor {
            c: 3,
            h: res,
            w: res,
            data,
        }
    }

    fn param(spec: &PatternSpec, name: &str) -> f32 {
        let PatternSpec::Procedural { kind, params, .. } = spec else {
            panic!("procedural")
        };
        params[kind.param_index(name).unwrap()]
    }

    #[test]
    fn a_structure_is_found_at_its_own_layout() {
        for (kind, name, truth) in [
            (PatternKind::Treadplate, "cells", 12.0),
            (PatternKind::Hexagons, "cells", 10.0),
            (PatternKind::Perforations, "cells", 16.0),
            (PatternKind::Herringbone, "repeats", 4.0),
        ] {
            let photo = photo_of(&PatternSpec::with_params(kind, 99, &[(name, truth)]), 256);
            let target = DetailSpectrum::of_photo(&photo).unwrap();
            let fit = fit_structure(kind, 3, &target).unwrap();
            assert_eq!(param(&fit.spec, name), truth, "{kind:?}");
            assert!(fit.score > 0.5, "{kind:?} {}", fit.score);
        }
    }

    #[test]
    fn planks_find_their_orientation_and_bricks_their_courses() {
        let planks =
            PatternSpec::with_params(PatternKind::Planks, 5, &[("rows", 8.0), ("vertical", 1.0)]);
        let target = DetailSpectrum::of_photo(&photo_of(&planks, 256)).unwrap();
        let fit = fit_structure(PatternKind::Planks, 1, &target).unwrap();
        assert_eq!(
            (param(&fit.spec, "rows"), param(&fit.spec, "vertical")),
            (8.0, 1.0)
        );
        let bricks =
            PatternSpec::with_params(PatternKind::Bricks, 5, &[("rows", 6.0), ("cols", 3.0)]);
        let target = DetailSpectrum::of_photo(&photo_of(&bricks, 256)).unwrap();
        let fit = fit_structure(PatternKind::Bricks, 1, &target).unwrap();
        assert_eq!(
            (param(&fit.spec, "rows"), param(&fit.spec, "cols")),
            (6.0, 3.0)
        );
    }

    #[test]
    fn the_matching_kind_scores_above_the_others() {
        let truth = PatternSpec::with_params(PatternKind::Treadplate, 7, &[("cells", 8.0)]);
        let target = DetailSpectrum::of_photo(&photo_of(&truth, 256)).unwrap();
        let scores: Vec<(PatternKind, f64)> = STRUCTURE_KINDS
            .iter()
            .map(|&k| (k, fit_structure(k, 2, &target).unwrap().score))
            .collect();
        let best = scores.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert_eq!(best.0, PatternKind::Treadplate, "{scores:?}");
    }

    #[test]
    fn flat_or_small_photos_have_no_spectrum_and_noises_no_layouts() {
        let flat = Tensor {
            c: 3,
            h: 64,
            w: 64,
            data: vec![0.5; 3 * 64 * 64],
        };
        assert!(DetailSpectrum::of_photo(&flat).is_none());
        let small = Tensor {
            c: 3,
            h: 16,
            w: 16,
            data: vec![0.5; 3 * 16 * 16],
        };
        assert!(DetailSpectrum::of_photo(&small).is_none());
        let photo = photo_of(&PatternSpec::with_params(PatternKind::Hexagons, 1, &[]), 64);
        let target = DetailSpectrum::of_photo(&photo).unwrap();
        assert!(fit_structure(PatternKind::Fbm, 1, &target).is_none());
    }
}
