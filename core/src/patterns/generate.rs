//! Sampling patterns into maps: validation, per-kind preparation and the parallel row loop.
//!
//! Every generator is a continuous function on the unit torus, sampled at pixel centres
//! `((j + ½)/R, (i + ½)/R)`; a map at 2R is the same function sampled twice as finely.

use rayon::prelude::*;

use super::bricks::Bricks;
use super::cellular::{Voronoi, Worley};
use super::continuation::Continuation;
use super::error::PatternError;
use super::flakes::Flakes;
use super::hash::{derive_seed, smoothstep, to_unit};
use super::herringbone::Herringbone;
use super::hexagons::Hexagons;
use super::image_input::{ImageInputs, hex, resample, resample_rows};
use super::noise::{Basis, Fbm};
use super::perforations::Perforations;
use super::planks::Planks;
use super::spec::{PatternKind, PatternSpec};
use super::spectral::Spectral;
use super::strokes::Strokes;
use super::treadplate::Treadplate;
use super::weave::Weave;
use super::wood::Wood;
use crate::Tensor;

/// Largest side length a map may be generated at.
pub const MAX_RES: usize = 16384;
/// Largest number of maps in one input stack.
pub const MAX_PATTERNS: usize = crate::limits::MAX_PATTERNS;
/// Largest side length of a preview PNG.
pub const MAX_PREVIEW: usize = 4096;

/// Checks a resolution against `1..=max`.
pub(crate) fn check_res(res: usize, max: usize) -> Result<(), PatternError> {
    if res == 0 || res > max {
        return Err(PatternError::Resolution { res, max });
    }
    Ok(())
}

/// Checks that `params` has one finite, in-range value per parameter of `kind`, whole where
/// the parameter is an integer.
pub fn validate(kind: PatternKind, params: &[f32]) -> Result<(), PatternError> {
    let defs = kind.params();
    if params.len() != defs.len() {
        return Err(PatternError::ParamCount {
            kind: kind.name(),
            expected: defs.len(),
            got: params.len(),
        });
    }
    for (d, &v) in defs.iter().zip(params) {
        let bad = |reason: String| PatternError::Param {
            kind: kind.name(),
            name: d.name,
            value: v,
            reason,
        };
        if !v.is_finite() {
            return Err(bad("not a finite number".into()));
        }
        if v < d.min || v > d.max {
            return Err(bad(format!("out of range {}..={}", d.min, d.max)));
        }
        if d.integer && v.fract() != 0.0 {
            return Err(bad("must be a whole number".into()));
        }
    }
    Ok(())
}

/// Value or gradient fBm mapped to [0, 1].
#[derive(Clone, Debug)]
struct Noise {
    fbm: Fbm,
    seed: u64,
}

impl Noise {
    /// `params`: octaves, scale, persistence, lacunarity.
    fn new(basis: Basis, p: &[f64], seed: u64, cont: Option<Continuation>) -> Self {
        let fbm = Fbm {
            basis,
            octaves: p[0] as u32,
            base: p[1] as i64,
            persistence: p[2],
            lacunarity: p[3] as i64,
            extra: 0,
        }
        .continued(cont);
        Self { fbm, seed }
    }

    fn eval(&self, x: f64, y: f64) -> f64 {
        to_unit(self.fbm.z(x, y, self.seed))
    }
}

/// Soft clouds: gradient fBm mixed with turbulence.
#[derive(Clone, Debug)]
struct Clouds {
    fbm: Fbm,
    turbulence: f64,
    seed: u64,
}

impl Clouds {
    /// `params`: scale, octaves, persistence, turbulence.
    fn new(p: &[f64], seed: u64, cont: Option<Continuation>) -> Self {
        let fbm = Fbm {
            basis: Basis::Gradient,
            octaves: p[1] as u32,
            base: p[0] as i64,
            persistence: p[2],
            lacunarity: 2,
            extra: 0,
        }
        .continued(cont);
        Self {
            fbm,
            turbulence: p[3],
            seed,
        }
    }

    fn eval(&self, x: f64, y: f64) -> f64 {
        let (z, zt) = self.fbm.z_and_turbulence(x, y, self.seed);
        let t = self.turbulence;
        // Mixing two correlated unit scores shrinks the spread a little; 0.9 keeps it soft.
        to_unit(0.9 * ((1.0 - t) * z + t * zt))
    }
}

/// Stains: a domain-warped fBm, thresholded to the requested coverage with soft edges.
#[derive(Clone, Debug)]
struct Grunge {
    warp_fbm: Fbm,
    fbm: Fbm,
    threshold: f64,
    half_soft: f64,
    warp: f64,
    seed: u64,
}

impl Grunge {
    /// `params`: scale, octaves, coverage, softness, warp.
    fn new(p: &[f64], seed: u64) -> Self {
        let base = p[0] as i64;
        let fbm = Fbm {
            basis: Basis::Gradient,
            octaves: p[1] as u32,
            base,
            persistence: 0.55,
            lacunarity: 2,
            extra: 0,
        };
        let warp_fbm = Fbm {
            octaves: 2,
            persistence: 0.5,
            ..fbm
        };
        // `to_unit` of a unit score is close to uniform, so 1 − coverage is the threshold
        // that leaves about `coverage` of the tile stained.
        Self {
            warp_fbm,
            fbm,
            threshold: 1.0 - p[2],
            half_soft: 0.5 * p[3],
            warp: 0.1 * p[4],
            seed,
        }
    }

    fn eval(&self, x: f64, y: f64) -> f64 {
        let wx = self.warp * self.warp_fbm.z(x, y, derive_seed(self.seed, 1));
        let wy = self.warp * self.warp_fbm.z(x, y, derive_seed(self.seed, 2));
        let v = to_unit(self.fbm.z(x + wx, y + wy, self.seed));
        let t = self.threshold;
        smoothstep(t - self.half_soft, t + self.half_soft, v)
    }
}

/// One prepared generator: a continuous function of (x, y) on the unit torus into [0, 1].
#[derive(Clone, Debug)]
enum Sampler {
    Noise(Noise),
    Worley(Worley),
    Voronoi(Voronoi),
    Bricks(Bricks),
    Wood(Wood),
    Strokes(Strokes),
    Weave(Weave),
    Grunge(Grunge),
    Clouds(Clouds),
    Spectral(Spectral),
    Flakes(Flakes),
    Hexagons(Hexagons),
    Herringbone(Herringbone),
    Planks(Planks),
    Perforations(Perforations),
    Treadplate(Treadplate),
}

impl Sampler {
    /// Prepares `kind` after validating its parameters; `res` only sizes lookup structures;
    /// `cont` continues the noises' detail above a fitted resolution.
    fn new(
        kind: PatternKind,
        params: &[f32],
        seed: u64,
        res: usize,
        cont: Option<Continuation>,
    ) -> Result<Self, PatternError> {
        validate(kind, params)?;
        let p: Vec<f64> = params.iter().map(|&v| v as f64).collect();
        Ok(match kind {
            PatternKind::Value => Sampler::Noise(Noise::new(Basis::Value, &p, seed, cont)),
            PatternKind::Fbm => Sampler::Noise(Noise::new(Basis::Gradient, &p, seed, cont)),
            PatternKind::Worley => Sampler::Worley(Worley::new(&p, seed)),
            PatternKind::Voronoi => Sampler::Voronoi(Voronoi::new(&p, seed)),
            PatternKind::Bricks => Sampler::Bricks(Bricks::new(&p, seed)),
            PatternKind::Wood => Sampler::Wood(Wood::new(&p, seed)),
            PatternKind::Fibres => Sampler::Strokes(Strokes::fibres(&p, seed, res)),
            PatternKind::Weave => Sampler::Weave(Weave::new(&p, seed)),
            PatternKind::Scratches => Sampler::Strokes(Strokes::scratches(&p, seed, res)),
            PatternKind::Grunge => Sampler::Grunge(Grunge::new(&p, seed)),
            PatternKind::Clouds => Sampler::Clouds(Clouds::new(&p, seed, cont)),
            PatternKind::Spectrum => Sampler::Spectral(Spectral::new(&p, seed, cont)),
            PatternKind::Flakes => Sampler::Flakes(Flakes::new(&p, seed)),
            PatternKind::Hexagons => Sampler::Hexagons(Hexagons::new(&p, seed)),
            PatternKind::Herringbone => Sampler::Herringbone(Herringbone::new(&p, seed)),
            PatternKind::Planks => Sampler::Planks(Planks::new(&p, seed)),
            PatternKind::Perforations => Sampler::Perforations(Perforations::new(&p, seed)),
            PatternKind::Treadplate => Sampler::Treadplate(Treadplate::new(&p, seed)),
        })
    }

    #[inline]
    fn eval(&self, x: f64, y: f64) -> f64 {
        match self {
            Sampler::Noise(s) => s.eval(x, y),
            Sampler::Worley(s) => s.eval(x, y),
            Sampler::Voronoi(s) => s.eval(x, y),
            Sampler::Bricks(s) => s.eval(x, y),
            Sampler::Wood(s) => s.eval(x, y),
            Sampler::Strokes(s) => s.eval(x, y),
            Sampler::Weave(s) => s.eval(x, y),
            Sampler::Grunge(s) => s.eval(x, y),
            Sampler::Clouds(s) => s.eval(x, y),
            Sampler::Spectral(s) => s.eval(x, y),
            Sampler::Flakes(s) => s.eval(x, y),
            Sampler::Hexagons(s) => s.eval(x, y),
            Sampler::Herringbone(s) => s.eval(x, y),
            Sampler::Planks(s) => s.eval(x, y),
            Sampler::Perforations(s) => s.eval(x, y),
            Sampler::Treadplate(s) => s.eval(x, y),
        }
    }

    /// Samples at pixel centres of an `res × res` grid, rows in parallel.
    fn sample(&self, res: usize) -> Vec<f32> {
        let mut out = vec![0.0f32; res * res];
        self.sample_rows(res, &(0..res).collect::<Vec<_>>(), &mut out);
        out
    }

    /// Samples rows `rows` of an `res × res` grid into `out` (`rows.len() × res`), in parallel.
    fn sample_rows(&self, res: usize, rows: &[usize], out: &mut [f32]) {
        let inv = 1.0 / res as f64;
        out.par_chunks_mut(res.max(1))
            .zip(rows)
            .for_each(|(row, &i)| {
                let y = (i as f64 + 0.5) * inv;
                for (j, v) in row.iter_mut().enumerate() {
                    *v = self.eval((j as f64 + 0.5) * inv, y) as f32;
                }
            });
    }
}

/// The continuous function of a procedural spec, for tests that probe it off the pixel grid.
#[cfg(test)]
pub(crate) fn eval_fn(
    kind: PatternKind,
    params: &[f32],
    seed: u64,
) -> Result<impl Fn(f64, f64) -> f64 + use<>, PatternError> {
    let s = Sampler::new(kind, params, seed, 256, None)?;
    Ok(move |x, y| s.eval(x, y))
}

/// One map of `spec` at `res × res`, row-major, values in [0, 1]. Image specs are looked up
/// in `images` by their SHA-256 and resampled.
pub fn generate(
    spec: &PatternSpec,
    res: usize,
    images: &ImageInputs,
) -> Result<Vec<f32>, PatternError> {
    generate_continued(spec, res, None, images)
}

/// [`generate`] for a material fitted at a coarser grid: `cont` continues noise detail above it.
pub fn generate_continued(
    spec: &PatternSpec,
    res: usize,
    cont: Option<Continuation>,
    images: &ImageInputs,
) -> Result<Vec<f32>, PatternError> {
    check_res(res, MAX_RES)?;
    match spec {
        PatternSpec::Procedural { kind, params, seed } => {
            Ok(Sampler::new(*kind, params, *seed, res, cont)?.sample(res))
        }
        PatternSpec::Image { sha256 } => resample(image_of(images, sha256)?, res),
    }
}

/// The user image a spec refers to by its SHA-256.
fn image_of<'a>(
    images: &'a ImageInputs,
    sha256: &[u8; 32],
) -> Result<&'a super::image_input::GrayImage, PatternError> {
    images
        .get(sha256)
        .ok_or_else(|| PatternError::MissingImage {
            sha256: hex(sha256),
        })
}

/// The prior's input stack: one channel per spec, `N × res × res`.
pub fn generate_inputs(
    specs: &[PatternSpec],
    res: usize,
    images: &ImageInputs,
) -> Result<Tensor<f32>, PatternError> {
    generate_inputs_fitted(specs, res, res, images)
}

/// The input stack at `res` of a material fitted at `fitted`: equal to [`generate_inputs`] up
/// to `fitted`; above it the noises continue their detail (see [`Continuation`]).
pub fn generate_inputs_fitted(
    specs: &[PatternSpec],
    res: usize,
    fitted: usize,
    images: &ImageInputs,
) -> Result<Tensor<f32>, PatternError> {
    let sampler = InputSampler::new(specs, res, fitted, images)?;
    Ok(sampler.rows(&(0..res).collect::<Vec<_>>()))
}

/// One input's generator, prepared once for any number of row bands.
#[derive(Clone, Debug)]
enum Source<'a> {
    Procedural(Sampler),
    Image(&'a super::image_input::GrayImage),
}

/// The prior's input stack at `res` (of a material fitted at `fitted`), sampled a few rows at a
/// time: map synthesis in bands never holds the whole `N × res × res` stack (issue 46, item 5).
/// Row `i` of every band is bit for bit row `i` of [`generate_inputs_fitted`].
#[derive(Clone, Debug)]
pub struct InputSampler<'a> {
    sources: Vec<Source<'a>>,
    res: usize,
}

impl<'a> InputSampler<'a> {
    /// Validates `specs` and prepares each one's generator at `res`.
    pub fn new(
        specs: &[PatternSpec],
        res: usize,
        fitted: usize,
        images: &'a ImageInputs,
    ) -> Result<Self, PatternError> {
        let cont = Continuation::new(fitted, res);
        if specs.is_empty() || specs.len() > MAX_PATTERNS {
            return Err(PatternError::Count {
                count: specs.len(),
                max: MAX_PATTERNS,
            });
        }
        check_res(res, MAX_RES)?;
        let sources = specs
            .iter()
            .map(|spec| match spec {
                PatternSpec::Procedural { kind, params, seed } => Ok(Source::Procedural(
                    Sampler::new(*kind, params, *seed, res, cont)?,
                )),
                PatternSpec::Image { sha256 } => {
                    let img = image_of(images, sha256)?;
                    super::image_input::check_image(img)?;
                    Ok(Source::Image(img))
                }
            })
            .collect::<Result<Vec<_>, PatternError>>()?;
        Ok(Self { sources, res })
    }

    /// Number of inputs (channels).
    pub fn channels(&self) -> usize {
        self.sources.len()
    }

    /// Side of the maps.
    pub fn res(&self) -> usize {
        self.res
    }

    /// The stack's rows `rows` (each below `res`), in that order: `N × rows.len() × res`.
    pub fn rows(&self, rows: &[usize]) -> Tensor<f32> {
        let (res, n) = (self.res, rows.len());
        let mut data = vec![0.0f32; self.sources.len() * n * res];
        for (source, plane) in self.sources.iter().zip(data.chunks_mut(n * res.max(1))) {
            match source {
                Source::Procedural(s) => s.sample_rows(res, rows, plane),
                Source::Image(img) => resample_rows(img, res, rows, plane),
            }
        }
        Tensor {
            c: self.sources.len(),
            h: n,
            w: res,
            data,
        }
    }
}

/// An 8-bit grayscale PNG of `spec` at `size × size`.
pub fn preview_png(spec: &PatternSpec, size: usize) -> Result<Vec<u8>, PatternError> {
    preview_png_with(spec, size, &ImageInputs::new())
}

/// [`preview_png`] for a list that may refer to user images.
pub fn preview_png_with(
    spec: &PatternSpec,
    size: usize,
    images: &ImageInputs,
) -> Result<Vec<u8>, PatternError> {
    use image::ImageEncoder;
    check_res(size, MAX_PREVIEW)?;
    let map = generate(spec, size, images)?;
    let bytes: Vec<u8> = map
        .iter()
        .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
        .collect();
    let mut png = Vec::new();
    let side = size as u32; // size ≤ MAX_PREVIEW, so this fits.
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&bytes, side, side, image::ExtendedColorType::L8)
        .map_err(|e| PatternError::Encode(e.to_string()))?;
    Ok(png)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::image_input::{GrayImage, sha256};

    fn defaults(kind: PatternKind, seed: u64) -> PatternSpec {
        PatternSpec::with_defaults(kind, seed)
    }

    fn map(kind: PatternKind, res: usize) -> Vec<f32> {
        generate(&defaults(kind, 42), res, &ImageInputs::new()).unwrap()
    }

    fn mean_abs_diff(a: &[f32], b: &[f32]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs() as f64)
            .sum::<f64>()
            / a.len() as f64
    }

    /// 2 × 2 box downsampling.
    fn down2(m: &[f32], r: usize) -> Vec<f32> {
        let h = r / 2;
        (0..h * h)
            .map(|k| {
                let (i, j) = (2 * (k / h), 2 * (k % h));
                (m[i * r + j] + m[i * r + j + 1] + m[(i + 1) * r + j] + m[(i + 1) * r + j + 1])
                    / 4.0
            })
            .collect()
    }

    /// Mean |difference| across each boundary between adjacent columns (index j: between j
    /// and j + 1, wrapping) and between adjacent rows.
    fn line_steps(m: &[f32], r: usize) -> (Vec<f64>, Vec<f64>) {
        let mut cols = vec![0.0; r];
        let mut rows = vec![0.0; r];
        for i in 0..r {
            for j in 0..r {
                cols[j] += (m[i * r + j] - m[i * r + (j + 1) % r]).abs() as f64 / r as f64;
                rows[i] += (m[i * r + j] - m[((i + 1) % r) * r + j]).abs() as f64 / r as f64;
            }
        }
        (cols, rows)
    }

    #[test]
    fn same_spec_gives_identical_bits_and_another_seed_changes_the_map() {
        for kind in PatternKind::ALL {
            let a = generate(&defaults(kind, 5), 64, &ImageInputs::new()).unwrap();
            let b = generate(&defaults(kind, 5), 64, &ImageInputs::new()).unwrap();
            let c = generate(&defaults(kind, 6), 64, &ImageInputs::new()).unwrap();
            assert!(
                a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
                "{kind:?}"
            );
            let changed = a.iter().zip(&c).filter(|(x, y)| x != y).count();
            assert!(
                changed > 64 * 64 / 50,
                "{kind:?}: only {changed} pixels differ"
            );
        }
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        for kind in PatternKind::ALL {
            let single = pool.install(|| map(kind, 96));
            assert_eq!(single, map(kind, 96), "{kind:?}");
        }
    }

    #[test]
    fn every_kind_is_exactly_periodic_as_a_continuous_function() {
        for kind in PatternKind::ALL {
            let f = eval_fn(kind, &kind.default_params(), 3).unwrap();
            for k in 0..3000 {
                // A low-discrepancy set of points over the tile.
                let (x, y) = (
                    (k as f64 * 0.618_034_1).fract(),
                    (k as f64 * 0.754_877_7 + 0.1).fract(),
                );
                let v = f(x, y);
                for (sx, sy) in [(1.0, 0.0), (0.0, 1.0), (-2.0, 3.0)] {
                    let w = f(x + sx, y + sy);
                    assert!(
                        (v - w).abs() < 1e-6,
                        "{kind:?} at ({x}, {y}) shifted ({sx}, {sy}): {v} vs {w}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_wrap_around_edge_is_no_seam() {
        // Each kind's step across the tile edge must look like a step across an interior line:
        // no larger than the largest interior one. Lattice lines (mortar, thread gaps) that
        // fall on the edge also fall on interior lines, since every count is whole.
        let r = 256;
        for kind in PatternKind::ALL {
            for seed in [1, 2] {
                let m = generate(&defaults(kind, seed), r, &ImageInputs::new()).unwrap();
                let (cols, rows) = line_steps(&m, r);
                for (name, lines) in [("columns", &cols), ("rows", &rows)] {
                    let seam = lines[r - 1];
                    let worst = lines[..r - 1].iter().cloned().fold(0.0, f64::max);
                    assert!(
                        seam <= worst + 1e-9,
                        "{kind:?} seed {seed} {name}: seam {seam} vs {worst}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_map_at_twice_the_resolution_downsamples_to_the_map() {
        // Box-averaging 2R to R differs from sampling at R by the pattern's variation inside a
        // pixel. For smooth noises that is a curvature term, (1/4R)²·|f''|/2, far below 0.01 at
        // R = 256. Patterns with edges also lose, at pixels an edge crosses (edge length × 1/R
        // of the tile), about half the jump: bricks' ~24 tile-lengths of mortar edge give
        // 24/256 · ~0.3 ≈ 0.03. Fibres and scratches are strokes 1–1.5 px wide whose profile
        // curvature is resolved only coarsely: about 0.1 on stroke pixels, 70% of the tile for
        // the default fibres. The spectrum's default weights reach bands of 91 and 128 cells,
        // under 3 px a cell at R = 256: like an edge everywhere.
        let r = 256;
        for kind in PatternKind::ALL {
            let bound = match kind {
                PatternKind::Value
                | PatternKind::Fbm
                | PatternKind::Worley
                | PatternKind::Clouds => 0.005,
                PatternKind::Voronoi | PatternKind::Grunge | PatternKind::Scratches => 0.015,
                PatternKind::Bricks
                | PatternKind::Wood
                | PatternKind::Weave
                | PatternKind::Hexagons
                | PatternKind::Herringbone
                | PatternKind::Planks
                | PatternKind::Perforations
                | PatternKind::Treadplate => 0.03,
                PatternKind::Fibres | PatternKind::Spectrum | PatternKind::Flakes => 0.07,
            };
            let mad = mean_abs_diff(&map(kind, r), &down2(&map(kind, 2 * r), 2 * r));
            assert!(mad < bound, "{kind:?}: mean abs diff {mad} ≥ {bound}");
        }
    }

    #[test]
    fn defaults_fill_the_unit_range_without_being_constant() {
        for kind in PatternKind::ALL {
            let m = map(kind, 128);
            assert!(m.iter().all(|v| (0.0..=1.0).contains(v)), "{kind:?}");
            let mean = m.iter().map(|&v| v as f64).sum::<f64>() / m.len() as f64;
            let sd =
                (m.iter().map(|&v| (v as f64 - mean).powi(2)).sum::<f64>() / m.len() as f64).sqrt();
            let (lo, hi) = m
                .iter()
                .fold((1.0f32, 0.0f32), |(l, h), &v| (l.min(v), h.max(v)));
            assert!(sd > 0.05, "{kind:?}: sd {sd}");
            assert!(hi - lo > 0.5, "{kind:?}: range {lo}..{hi}");
        }
    }

    #[test]
    fn noises_spread_over_the_range_rather_than_bunching_at_one_half() {
        for kind in [PatternKind::Value, PatternKind::Fbm, PatternKind::Clouds] {
            let mut m = map(kind, 128);
            m.sort_by(f32::total_cmp);
            let (p10, p90) = (m[m.len() / 10], m[m.len() * 9 / 10]);
            assert!(p90 - p10 > 0.4, "{kind:?}: p10 {p10} p90 {p90}");
        }
    }

    #[test]
    fn random_valid_parameters_always_give_finite_values_in_range() {
        let mut h = 12345u64;
        for kind in PatternKind::ALL {
            for trial in 0..12 {
                let params: Vec<f32> = kind
                    .params()
                    .iter()
                    .map(|d| {
                        h = super::super::hash::mix64(h.wrapping_add(trial));
                        // Hit the bounds exactly now and then.
                        let u = match h % 5 {
                            0 => 0.0,
                            1 => 1.0,
                            _ => super::super::hash::unit(h) as f32,
                        };
                        let v = d.min + (d.max - d.min) * u;
                        if d.integer {
                            v.round()
                        } else {
                            v.clamp(d.min, d.max)
                        }
                    })
                    .collect();
                let spec = PatternSpec::Procedural {
                    kind,
                    params: params.clone(),
                    seed: trial,
                };
                let m = generate(&spec, 24, &ImageInputs::new()).unwrap();
                assert!(
                    m.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v)),
                    "{kind:?} {params:?}"
                );
            }
        }
    }

    #[test]
    fn invalid_parameters_and_resolutions_are_rejected() {
        let none = ImageInputs::new();
        let ok = defaults(PatternKind::Fbm, 0);
        assert!(matches!(
            generate(&ok, 0, &none),
            Err(PatternError::Resolution { res: 0, .. })
        ));
        assert!(matches!(
            generate(&ok, MAX_RES + 1, &none),
            Err(PatternError::Resolution { .. })
        ));
        let with = |i: usize, v: f32| {
            let mut p = PatternKind::Fbm.default_params();
            p[i] = v;
            generate(
                &PatternSpec::Procedural {
                    kind: PatternKind::Fbm,
                    params: p,
                    seed: 0,
                },
                8,
                &none,
            )
        };
        assert!(matches!(
            with(0, 2.5),
            Err(PatternError::Param {
                name: "octaves",
                ..
            })
        ));
        assert!(matches!(
            with(0, 11.0),
            Err(PatternError::Param {
                name: "octaves",
                ..
            })
        ));
        assert!(matches!(
            with(2, f32::NAN),
            Err(PatternError::Param {
                name: "persistence",
                ..
            })
        ));
        assert!(matches!(
            with(2, -0.1),
            Err(PatternError::Param {
                name: "persistence",
                ..
            })
        ));
        assert!(matches!(
            with(3, 1.0),
            Err(PatternError::Param {
                name: "lacunarity",
                ..
            })
        ));
        let short = PatternSpec::Procedural {
            kind: PatternKind::Bricks,
            params: vec![1.0],
            seed: 0,
        };
        assert!(matches!(
            generate(&short, 8, &none),
            Err(PatternError::ParamCount {
                expected: 6,
                got: 1,
                ..
            })
        ));
    }

    #[test]
    fn a_missing_user_image_is_an_error_and_a_supplied_one_is_resampled() {
        let digest = sha256(b"file bytes");
        let spec = PatternSpec::Image { sha256: digest };
        match generate(&spec, 16, &ImageInputs::new()) {
            Err(PatternError::MissingImage { sha256 }) => assert_eq!(sha256, hex(&digest)),
            other => panic!("expected MissingImage, got {other:?}"),
        }
        let mut images = ImageInputs::new();
        let data = (0..64).map(|i| (i % 8) as f32 / 7.0).collect();
        images.insert(
            digest,
            GrayImage {
                width: 8,
                height: 8,
                data,
            },
        );
        let m = generate(&spec, 4, &images).unwrap();
        assert_eq!(m.len(), 16);
        // Area averages of column pairs (0,1), (2,3), ...: (2k + ½)/7.
        for (j, v) in m[..4].iter().enumerate() {
            assert!((v - (2.0 * j as f32 + 0.5) / 7.0).abs() < 1e-6, "{j}: {v}");
        }
    }

    #[test]
    fn input_stacks_hold_one_channel_per_spec() {
        let specs = [
            defaults(PatternKind::Fbm, 1),
            defaults(PatternKind::Bricks, 2),
            defaults(PatternKind::Weave, 3),
        ];
        let t = generate_inputs(&specs, 32, &ImageInputs::new()).unwrap();
        assert_eq!((t.c, t.h, t.w), (3, 32, 32));
        for (c, s) in specs.iter().enumerate() {
            assert_eq!(
                t.plane(c),
                generate(s, 32, &ImageInputs::new()).unwrap().as_slice()
            );
        }
        assert!(matches!(
            generate_inputs(&[], 32, &ImageInputs::new()),
            Err(PatternError::Count { .. })
        ));
        let many = vec![defaults(PatternKind::Value, 0); MAX_PATTERNS + 1];
        assert!(matches!(
            generate_inputs(&many, 32, &ImageInputs::new()),
            Err(PatternError::Count { .. })
        ));
    }

    #[test]
    fn previews_are_eight_bit_gray_pngs_of_the_map() {
        let spec = defaults(PatternKind::Wood, 9);
        let png = preview_png(&spec, 40).unwrap();
        let img = image::load_from_memory_with_format(&png, image::ImageFormat::Png).unwrap();
        let gray = img.as_luma8().expect("8-bit gray");
        assert_eq!(gray.dimensions(), (40, 40));
        let m = generate(&spec, 40, &ImageInputs::new()).unwrap();
        for (p, v) in gray.as_raw().iter().zip(&m) {
            assert_eq!(*p, (v * 255.0).round() as u8);
        }
        assert!(matches!(
            preview_png(&spec, 0),
            Err(PatternError::Resolution { .. })
        ));
        assert!(matches!(
            preview_png(&spec, MAX_PREVIEW + 1),
            Err(PatternError::Resolution { .. })
        ));
    }
}

#[cfg(test)]
mod golden {
    use super::*;
    use crate::patterns::image_input::{hex, sha256};

    /// SHA-256 prefixes of each kind's default map (seed 7, 32 × 32, f32 little-endian),
    /// recorded on x86-64. Stored materials keep only their specs, so any change to these
    /// bytes silently changes every saved material: update the table only on purpose, with a
    /// blob version bump.
    const FINGERPRINTS: [(PatternKind, &str); 11] = [
        (PatternKind::Value, "bcb6af829aa926d2"),
        (PatternKind::Fbm, "092a4c221b729b60"),
        (PatternKind::Worley, "1301ee8f7f468d51"),
        (PatternKind::Voronoi, "edbd30e49bd998bc"),
        (PatternKind::Bricks, "ebec4b43a2c927e0"),
        (PatternKind::Wood, "9da1d9311af806c2"),
        (PatternKind::Fibres, "02f9dc121522a211"),
        (PatternKind::Weave, "176b4a6b94a80dcd"),
        (PatternKind::Scratches, "982372613bd16ed2"),
        (PatternKind::Grunge, "f2d2b38bb38b717d"),
        (PatternKind::Clouds, "216411161e2d4599"),
    ];

    #[test]
    fn generated_bytes_match_the_recorded_fingerprints() {
        for (kind, want) in FINGERPRINTS {
            let spec = PatternSpec::with_defaults(kind, 7);
            let m = generate(&spec, 32, &ImageInputs::new()).unwrap();
            let bytes: Vec<u8> = m.iter().flat_map(|v| v.to_le_bytes()).collect();
            assert_eq!(&hex(&sha256(&bytes))[..16], want, "{kind:?}");
        }
    }
}
