//! Maps above the optimised resolution R0: the fitted maps themselves, plus detail past their
//! Nyquist frequency that continues their own spectrum.
//!
//! Synthesis at `R > R0` (continued inputs, resampled kernels) blurs what the fit has: its
//! band below R0's Nyquist is a softened copy of the R0 maps, and above it the fitted kernels
//! pass little. So each map is rebuilt in the frequency domain: inside R0's square passband it
//! is the R0 map exactly (ideal periodic interpolation, so it tiles and downsamples back to
//! the fitted map); outside it, the synthesis's own coefficients (its phases: the inputs'
//! structure carried through the network) are kept, and for the roughness and the albedo's
//! luminance lifted radius by radius so that their power reaches the photo's [`DetailLaw`]
//! times the R0 map's variance (so the map has, relative to what it holds below R0's Nyquist,
//! the detail the photo has), or, for a material without a law, the R0 map's own spectrum
//! extrapolated as a power law fitted over its top two octaves. The albedo's colour detail and
//! the height's detail are kept as they are (see [`lift_luminance`], [`HEIGHT_LAW_POWER`]).

use std::sync::Arc;

use rayon::prelude::*;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use super::law::{DetailLaw, log_log_line};
use super::planes::MapPlanes;
use super::spectrum::HalfSpectrum;
use crate::Tensor;
use crate::patterns::signed_frequency as frequency;

/// Largest amplitude gain applied to the synthesis's detail: a map whose detail band is near
/// silent gets a faint continuation, not amplified rounding noise. Fitted kernels pass a
/// tenth or so of their inputs' detail (issue 12's measurements), hence room above 10. The
/// smallest is 1: the synthesis's own detail is kept where it already exceeds the law.
pub const DETAIL_GAIN_MAX: f64 = 16.0;

/// Smallest and largest amplitude gains towards a photo's [`DetailLaw`]. Below 1, because a
/// synthesis can carry more detail than the photo (a granite's albedo had 26% of its variance
/// above R0's Nyquist at 2·R0, its photo 12%); up to twice [`DETAIL_GAIN_MAX`], because the
/// law is measured, not extrapolated (a brick road's synthesis held a hundredth of its
/// photo's detail power).
pub const LAW_GAIN_RANGE: (f64, f64) = (1.0 / 16.0, 2.0 * DETAIL_GAIN_MAX);

/// The height's channel in the maps, lifted to [`HEIGHT_LAW_POWER`] of the photo's law.
const HEIGHT: usize = 0;

/// The albedo's channels in the maps, lifted through their luminance ([`lift_luminance`]).
const ALBEDO: std::ops::Range<usize> = 1..4;

/// Below this luminance a pixel's lightness scale is taken against this value, so that near
/// black the lift stays an increment rather than a division by almost nothing.
const MIN_LUMINANCE: f32 = 1e-2;

/// Largest factor the lightness lift scales a pixel's albedo by.
const MAX_LIGHTNESS_SCALE: f32 = 4.0;

/// Rec. 709 luminance weights of linear R, G, B (as the photo's law is measured:
/// `detail::luminance`).
const LUMA: [f32; 3] = [0.2126, 0.7152, 0.0722];

/// Share of the photo's [`DetailLaw`] (in power) that the height's detail is lifted to (the
/// albedo and roughness take all of it): none, so the height keeps the synthesis's detail.
/// Through the normals a height's fine detail shows multiplied by its frequency, and lifting
/// it amplifies the synthesis's own phases. Measured on ten photos, 256² captures rendered at
/// 2·R0 (`benches/detail.rs`): at 0.5 the height holds ×0.46 of the photo's share of variance
/// above R0's Nyquist (none: ×0.04) and its re-render ×2.1 of the photo's (none: ×0.9), and at
/// 4·R0 a jeans' twill sharpens while concrete gains hairline cracks, bricks rings and leather
/// dark specks that their photos do not have; the whole law turned a black leather to sparkle.
/// A fit at the photo's own resolution (2·R0) itself put ×0.65 of the photo's share in the
/// height, ×0.29 in the albedo, ×1.7 in the re-render.
pub const HEIGHT_LAW_POWER: f64 = 0.0;

/// `continued` (`c × R × R`, synthesised at `R ≥ R0`) rebuilt in place on the fitted maps
/// `base` (`c × R0 × R0`): `base` inside R0's passband, the continued detail outside it (see
/// the module's docs); values clamped to the maps' range [0, 1]. `continued` is returned as it
/// is when it is not larger than `base` or the shapes do not fit.
pub fn extend(base: &Tensor<f32>, continued: Tensor<f32>, law: Option<&DetailLaw>) -> Tensor<f32> {
    extend_with(base, continued, law, HEIGHT_LAW_POWER)
}

/// [`extend`], with the height lifted to `height_power` of the law (0: the synthesis's
/// detail kept as it is; 1: the whole law, as the other maps); without a law the height's
/// detail is kept.
pub fn extend_with(
    base: &Tensor<f32>,
    continued: Tensor<f32>,
    law: Option<&DetailLaw>,
    height_power: f64,
) -> Tensor<f32> {
    if !fits(base, continued.c, continued.h, continued.w) {
        return continued;
    }
    if continued.c == crate::Architecture::OUTPUTS {
        let mut planes = MapPlanes::from_tensor(&continued);
        extend_planes_with(base, &mut planes, law, height_power);
        return planes.to_tensor();
    }
    // Other stacks (single planes, in tests): each plane on its own, lifted in full.
    let (c, r) = (continued.c, continued.h);
    let mut out = continued;
    for ch in 0..c {
        let src = out.plane(ch).to_vec();
        let plane = out.plane_mut(ch);
        extend_plane(
            base.plane(ch),
            r,
            |y, buf| buf.copy_from_slice(&src[y * r..(y + 1) * r]),
            |y, row| plane[y * r..(y + 1) * r].copy_from_slice(row),
            Some(Lift { law, power: 1.0 }),
        );
    }
    out
}

/// [`extend`] on the 5 maps held in `planes` (side `R`), one plane at a time: besides the
/// planes themselves it holds one half spectrum (`R × (R/2 + 1)` complex values).
pub fn extend_planes(base: &Tensor<f32>, planes: &mut MapPlanes, law: Option<&DetailLaw>) {
    extend_planes_with(base, planes, law, HEIGHT_LAW_POWER);
}

/// [`extend_planes`] with the height lifted to `height_power` of the law. The albedo's three
/// channels each take their passband from the base and keep their own detail; then the
/// detail of their luminance alone is lifted ([`lift_luminance`]), so that the lift adds
/// lightness, not colour.
fn extend_planes_with(
    base: &Tensor<f32>,
    planes: &mut MapPlanes,
    law: Option<&DetailLaw>,
    height_power: f64,
) {
    let (c, r) = (crate::Architecture::OUTPUTS, planes.size());
    if !fits(base, c, r, r) {
        return;
    }
    for ch in 0..c {
        let lift = if ALBEDO.contains(&ch) {
            None
        } else {
            lift_for(ch == HEIGHT, law, height_power)
        };
        let spec = HalfSpectrum::forward(r, |y, buf| planes.row(ch, y, buf));
        let spec = lift_spectrum(base.plane(ch), spec, lift);
        spec.inverse(|y, row| planes.set_row(ch, y, row));
    }
    lift_luminance(base, planes, law);
}

/// Lifts the albedo's luminance detail, as one, to the photo's law (or its own spectrum):
/// the luminance increment `D = (g − 1) · Y_detail` is made by scaling R, G and B together by
/// `(Y + D) / Y`, so that each pixel keeps its chromaticity and only its lightness follows the
/// photo's law, which is measured on the photo's luminance too. (Lifting each channel to the
/// law on its own gave each its own gain, and adding `D` to each channel desaturates bright
/// colours unevenly: both read as colour speckle. `docs/method.md`, "Lightness-only detail".)
fn lift_luminance(base: &Tensor<f32>, planes: &mut MapPlanes, law: Option<&DetailLaw>) {
    let r = planes.size();
    let n0 = base.h * base.w;
    let y0: Vec<f32> = (0..n0)
        .map(|i| ALBEDO.zip(LUMA).map(|(c, w)| w * base.plane(c)[i]).sum())
        .collect();
    let mut spec = HalfSpectrum::forward(r, |y, buf| {
        let mut row = vec![0f32; r];
        buf.fill(0.0);
        for (c, w) in ALBEDO.zip(LUMA) {
            planes.row(c, y, &mut row);
            buf.iter_mut().zip(&row).for_each(|(b, v)| *b += w * v);
        }
    });
    let gains = Gains::of(&y0, &spec, Some(Lift { law, power: 1.0 }));
    spec.map(|fx, fy, c| {
        if gains.inside(fx, fy) {
            Complex::new(0.0, 0.0)
        } else {
            c * (gains.at(fx, fy) - 1.0)
        }
    });
    let mut rgb = [vec![0f32; r], vec![0f32; r], vec![0f32; r]];
    spec.inverse(|y, d| {
        for (c, row) in ALBEDO.zip(rgb.iter_mut()) {
            planes.row(c, y, row);
        }
        for (x, &dv) in d.iter().enumerate() {
            let lum: f32 = LUMA.iter().zip(&rgb).map(|(w, row)| w * row[x]).sum();
            let scale = (1.0 + dv / lum.max(MIN_LUMINANCE)).clamp(0.0, MAX_LIGHTNESS_SCALE);
            for row in rgb.iter_mut() {
                row[x] = (row[x] * scale).clamp(0.0, 1.0);
            }
        }
        for (c, row) in ALBEDO.zip(rgb.iter()) {
            planes.set_row(c, y, row);
        }
    });
}

/// Whether `base` can carry a `c × h × w` continuation: same channels, square and larger.
fn fits(base: &Tensor<f32>, c: usize, h: usize, w: usize) -> bool {
    let r0 = base.h;
    h > r0 && base.c == c && base.w == r0 && w == h && r0 >= 8
}

/// The lift of one plane: the height follows a photo's law only, and only `height_power` of
/// it (extrapolating its own spectrum is a guess that the normals would multiply); the other
/// maps follow the whole law, or their own spectrum extrapolated.
fn lift_for(is_height: bool, law: Option<&DetailLaw>, height_power: f64) -> Option<Lift<'_>> {
    if is_height {
        (height_power > 0.0 && law.is_some()).then_some(Lift {
            law,
            power: height_power,
        })
    } else {
        Some(Lift { law, power: 1.0 })
    }
}

/// How a plane's detail is lifted: towards `power` times the photo's law where there is one,
/// else towards the base's own spectrum extrapolated (in full: only the height takes a part,
/// and only of a law).
#[derive(Clone, Copy)]
struct Lift<'a> {
    law: Option<&'a DetailLaw>,
    power: f64,
}

/// Forward and inverse FFTs of one square size.
struct Plan {
    n: usize,
    forward: Arc<dyn Fft<f32>>,
    inverse: Arc<dyn Fft<f32>>,
}

impl Plan {
    fn new(n: usize) -> Self {
        let mut planner = FftPlanner::new();
        Self {
            n,
            forward: planner.plan_fft_forward(n),
            inverse: planner.plan_fft_inverse(n),
        }
    }

    /// In-place unnormalised 2-D transform of an `n × n` grid: rows, then (transposed) columns,
    /// each row on its own thread (the same result for any thread count).
    fn run(&self, data: &mut [Complex<f32>], inverse: bool) {
        let (fft, n) = (
            if inverse {
                &self.inverse
            } else {
                &self.forward
            },
            self.n,
        );
        let rows = |d: &mut [Complex<f32>]| d.par_chunks_mut(n).for_each(|row| fft.process(row));
        let transpose = |from: &[Complex<f32>], to: &mut [Complex<f32>]| {
            to.par_chunks_mut(n).enumerate().for_each(|(x, row)| {
                for (y, c) in row.iter_mut().enumerate() {
                    *c = from[y * n + x];
                }
            })
        };
        rows(data);
        let mut scratch = vec![Complex::new(0.0, 0.0); n * n];
        transpose(data, &mut scratch);
        rows(&mut scratch);
        transpose(&scratch, data);
    }

    /// The plane's spectrum.
    fn spectrum(&self, plane: &[f32]) -> Vec<Complex<f32>> {
        let mut data: Vec<Complex<f32>> = plane.iter().map(|&v| Complex::new(v, 0.0)).collect();
        self.run(&mut data, false);
        data
    }
}

/// Power per coefficient, `|F|² / n⁴`, averaged over integer radii (index `round(|k|)`): the
/// same for a field sampled at any `n`. Only coefficients outside the square passband of half
/// width `skip` count (0: all of them).
fn radial_power(spectrum: &[Complex<f32>], n: usize, bins: usize, skip: f64) -> Vec<f64> {
    let (mut sum, mut count) = (vec![0.0; bins], vec![0usize; bins]);
    let scale = 1.0 / (n as f64).powi(4);
    for (i, c) in spectrum.iter().enumerate() {
        let (fx, fy) = (frequency(i % n, n), frequency(i / n, n));
        if fx.abs() < skip && fy.abs() < skip {
            continue;
        }
        let b = fx.hypot(fy).round() as usize;
        if b < bins {
            sum[b] += c.norm_sqr() as f64 * scale;
            count[b] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &k)| if k > 0 { s / k as f64 } else { 0.0 })
        .collect()
}

/// Variance of a plane from its spectrum: the power of every coefficient but the mean's.
fn variance_of(spectrum: &[Complex<f32>], n: usize) -> f64 {
    let scale = 1.0 / (n as f64).powi(4);
    spectrum
        .iter()
        .skip(1)
        .map(|c| c.norm_sqr() as f64 * scale)
        .sum()
}

/// Least-squares line through `(ln r, ln P(r))` over `r` in `[r0 / 8, r0 / 2)`, the top two
/// octaves, as `(intercept, slope)` with the slope clamped to [`super::law::SLOPE_RANGE`]; `None` when the
/// map has no power there. (Over the middle octaves alone, `[r0 / 16, r0 / 4]`, the law is
/// flatter than the fitted kernels' roll-off towards R0's Nyquist and overshoots: a rusty
/// metal's albedo got 53% of its variance above R0's Nyquist at 2·R0 where its photo has 3%.)
fn power_law(power: &[f64], r0: usize) -> Option<(f64, f64)> {
    let points: Vec<(f64, f64)> = (r0 / 8..r0.div_ceil(2))
        .filter(|&b| b >= 1 && power[b] > 0.0)
        .map(|b| ((b as f64).ln(), power[b].ln()))
        .collect();
    (points.len() >= 3).then(|| log_log_line(&points))
}

/// Wanted power per coefficient at a radius.
type PowerAt = Box<dyn Fn(f64) -> f64>;

/// One plane of side `r`, read by `row` and written by `sink`: `base` (`r0²`) inside its
/// passband, the plane's detail outside, lifted when `lift` is given (see [`lift_spectrum`]).
fn extend_plane(
    base: &[f32],
    r: usize,
    row: impl Fn(usize, &mut [f32]) + Sync,
    sink: impl FnMut(usize, &[f32]),
    lift: Option<Lift<'_>>,
) {
    let spec = HalfSpectrum::forward(r, row);
    let mut sink = sink;
    lift_spectrum(base, spec, lift).inverse(|y, v| sink(y, v));
}

/// The spectrum of a continued plane rebuilt on `base` (`r0²`): `base` inside its passband,
/// the detail outside lifted when `lift` is given ([`Gains`]). Values come out clamped to
/// [0, 1] by the caller's sink (see [`Clamped`]).
fn lift_spectrum(base: &[f32], mut data: HalfSpectrum, lift: Option<Lift<'_>>) -> Clamped {
    let r = data.n();
    let gains = Gains::of(base, &data, lift);
    let r0 = gains.r0;
    let scale = ((r * r) as f64 / (r0 * r0) as f64) as f32;
    data.map(|fx, fy, c| {
        if gains.inside(fx, fy) {
            let at = |f: f64| (f.rem_euclid(r0 as f64)) as usize;
            gains.low[at(fy) * r0 + at(fx)] * scale
        } else {
            c * gains.at(fx, fy)
        }
    });
    Clamped(data)
}

/// The amplitude gain per radius that lifts a continued plane's detail (outside the passband
/// of its base, `r0²`): to the photo's law where there is one (relative to the base's
/// variance), else to the base's own spectrum extrapolated; 1 without a lift.
struct Gains {
    r0: usize,
    /// The base's spectrum (full, `r0²`).
    low: Vec<Complex<f32>>,
    limit: f64,
    gain: Vec<f32>,
}

impl Gains {
    fn of(base: &[f32], data: &HalfSpectrum, lift: Option<Lift<'_>>) -> Self {
        let r = data.n();
        let r0 = (base.len() as f64).sqrt().round() as usize;
        let low = Plan::new(r0).spectrum(base);
        let bins = (r as f64 * std::f64::consts::FRAC_1_SQRT_2).ceil() as usize + 2;
        let limit = r0 as f64 / 2.0;
        let have = half_radial_power(data, bins, limit);
        let own = radial_power(&low, r0, r0, 0.0);
        // The wanted power per radius and the gain's bounds: a photo's law is a measurement,
        // so the synthesis's detail is also lowered to it; the maps' own extrapolation only
        // lifts.
        let power = lift.map_or(0.0, |l| l.power);
        let (want, range): (PowerAt, (f64, f64)) = match lift.map(|l| l.law) {
            None => (Box::new(|_| 0.0), (1.0, 1.0)),
            Some(Some(law)) => {
                let variance = variance_of(&low, r0);
                let law = law.clone();
                // Past the photo's measured bands, the steeper of its slope and the map's own:
                // the flatter photo law alone lifted a granite's far band (4·R0) into the
                // synthesis's squiggles.
                let (last, own_slope) = (law.last_centre(), power_law(&own, r0).map(|p| p.1));
                let slope = own_slope.map_or(law.slope(), |s| s.min(law.slope()));
                let edge = law.relative_power(last);
                (
                    Box::new(move |k| {
                        power
                            * variance
                            * if k <= last {
                                law.relative_power(k)
                            } else {
                                edge * (k / last).powf(slope)
                            }
                    }),
                    LAW_GAIN_RANGE,
                )
            }
            Some(None) => match power_law(&own, r0) {
                Some((a, s)) => (
                    Box::new(move |k: f64| (a + s * k.ln()).exp()),
                    (1.0, DETAIL_GAIN_MAX),
                ),
                None => (Box::new(|_| 0.0), (1.0, 1.0)),
            },
        };
        let gain = (0..bins)
            .map(|b| {
                if b == 0 || have[b] <= 0.0 {
                    return 1.0;
                }
                (want(b as f64) / have[b]).sqrt().clamp(range.0, range.1) as f32
            })
            .collect();
        Self {
            r0,
            low,
            limit,
            gain,
        }
    }

    /// Whether `(fx, fy)` is inside the base's square passband.
    fn inside(&self, fx: f64, fy: f64) -> bool {
        fx.abs() < self.limit && fy.abs() < self.limit
    }

    /// The gain at `(fx, fy)` (outside the passband).
    fn at(&self, fx: f64, fy: f64) -> f32 {
        let b = (fx.hypot(fy).round() as usize).min(self.gain.len() - 1);
        self.gain[b]
    }
}

/// A rebuilt spectrum whose plane is clamped to the maps' range [0, 1] on the way out.
struct Clamped(HalfSpectrum);

impl Clamped {
    fn inverse(self, mut sink: impl FnMut(usize, &[f32])) {
        let mut row = Vec::new();
        self.0.inverse(|y, v| {
            row.clear();
            row.extend(v.iter().map(|x| x.clamp(0.0, 1.0)));
            sink(y, &row);
        });
    }
}

/// [`radial_power`] of a half spectrum, outside the square passband of half width `skip`:
/// each stored coefficient counts for the coefficients of the full spectrum it stands for.
fn half_radial_power(spectrum: &HalfSpectrum, bins: usize, skip: f64) -> Vec<f64> {
    let (mut sum, mut count) = (vec![0.0; bins], vec![0.0; bins]);
    let scale = 1.0 / (spectrum.n() as f64).powi(4);
    spectrum.for_each(|fx, fy, w, c| {
        if fx.abs() < skip && fy.abs() < skip {
            return;
        }
        let b = fx.hypot(fy).round() as usize;
        if b < bins {
            sum[b] += w * c.norm_sqr() as f64 * scale;
            count[b] += w;
        }
    });
    sum.iter()
        .zip(&count)
        .map(|(s, &k)| if k > 0.0 { s / k } else { 0.0 })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maps::detail::share_above;

    /// A tileable plane of `r²` with power ∝ radius^slope at integer frequencies up to
    /// `top`, seeded phases, around 0.5 with a spread of about 0.1.
    fn power_law_plane(r: usize, slope: f64, top: usize, seed: u64) -> Vec<f32> {
        let plan = Plan::new(r);
        let mut data = vec![Complex::new(0.0f32, 0.0); r * r];
        let mut state = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for y in 0..r {
            for x in 0..r {
                let (fx, fy) = (frequency(x, r), frequency(y, r));
                let k = fx.hypot(fy);
                if k < 1.0 || fx.abs() > top as f64 || fy.abs() > top as f64 {
                    continue;
                }
                let phase = std::f64::consts::TAU * next();
                let amp = k.powf(slope / 2.0);
                data[y * r + x] = Complex::from_polar(amp as f32, phase as f32);
            }
        }
        plan.run(&mut data, true);
        // Real part of a random-phase spectrum: a real field with the same radial law.
        let re: Vec<f64> = data.iter().map(|c| c.re as f64).collect();
        let mean = re.iter().sum::<f64>() / re.len() as f64;
        let sd = (re.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / re.len() as f64).sqrt();
        re.iter()
            .map(|v| (0.5 + 0.1 * (v - mean) / sd) as f32)
            .collect()
    }

    /// An `r × r` plane seen on an `n × n` grid: its spectrum cut to the smaller passband.
    fn truncate(plane: &[f32], r: usize, n: usize) -> Vec<f32> {
        let spec = Plan::new(r).spectrum(plane);
        let mut data = vec![Complex::new(0.0f32, 0.0); n * n];
        for (i, c) in data.iter_mut().enumerate() {
            let (fx, fy) = (frequency(i % n, n), frequency(i / n, n));
            if fx.abs() < n as f64 / 2.0 && fy.abs() < n as f64 / 2.0 {
                let at = |f: f64| f.rem_euclid(r as f64) as usize;
                *c = spec[at(fy) * r + at(fx)];
            }
        }
        Plan::new(n).run(&mut data, true);
        let norm = 1.0 / (r * r) as f32;
        data.iter().map(|c| c.re * norm).collect()
    }

    /// The plane with its coefficients outside an `n` grid's square passband times `factor`.
    fn scale_above(plane: &[f32], r: usize, n: usize, factor: f32) -> Vec<f32> {
        let plan = Plan::new(r);
        let mut spec = plan.spectrum(plane);
        for (i, c) in spec.iter_mut().enumerate() {
            let (fx, fy) = (frequency(i % r, r), frequency(i / r, r));
            if fx.abs() >= n as f64 / 2.0 || fy.abs() >= n as f64 / 2.0 {
                *c *= factor;
            }
        }
        plan.run(&mut spec, true);
        let norm = 1.0 / (r * r) as f32;
        spec.iter().map(|c| c.re * norm).collect()
    }

    fn as_f64(p: &[f32]) -> Vec<f64> {
        p.iter().map(|&v| v as f64).collect()
    }

    #[test]
    fn inside_the_fitted_passband_the_map_is_the_fitted_map() {
        let (r0, r) = (32, 64);
        let base = power_law_plane(r0, -2.5, r0 / 2, 1);
        let continued = power_law_plane(r, -2.5, r / 2, 2);
        let t = |p: &[f32], n| Tensor::from_vec(1, n, n, p.to_vec());
        let out = extend(&t(&base, r0), t(&continued, r), None);
        // Truncating the output's spectrum back to R0's passband gives the base again.
        let big = Plan::new(r);
        let small = Plan::new(r0);
        let spec = big.spectrum(&out.data);
        let want = small.spectrum(&base);
        let lift = (r * r / (r0 * r0)) as f32;
        let mut worst = 0.0f32;
        for y in 0..r0 {
            for x in 0..r0 {
                let (fx, fy) = (frequency(x, r0), frequency(y, r0));
                if fx.abs() >= r0 as f64 / 2.0 || fy.abs() >= r0 as f64 / 2.0 {
                    continue;
                }
                let at = |f: f64| f.rem_euclid(r as f64) as usize;
                let got = spec[at(fy) * r + at(fx)] / lift;
                worst = worst.max((got - want[y * r0 + x]).norm());
            }
        }
        // Spectra sum r0² samples of ~0.5; the clamp to [0, 1] never bites at this spread.
        assert!(worst < 1e-3, "passband differs by {worst}");
        assert!(out.data.iter().all(|v| (0.0..=1.0).contains(v)));
    }

    #[test]
    fn detail_continues_the_fitted_power_law_past_its_nyquist() {
        let (r0, r) = (64, 128);
        for slope in [-1.5, -3.0] {
            // The truth: one field with detail at every scale, seen at R and at R0.
            let truth = power_law_plane(r, slope, r / 2, 7);
            let base = truncate(&truth, r, r0);
            // A synthesis whose detail has the right phases but a tenth of the amplitude.
            let detail_poor = scale_above(&truth, r, r0, 0.1);
            const { assert!(1.0 / 0.1 < DETAIL_GAIN_MAX) };
            let t = |p: &[f32], n| Tensor::from_vec(1, n, n, p.to_vec());
            let out = extend(&t(&base, r0), t(&detail_poor, r), None);
            let share = |p: &[f32]| share_above(&as_f64(p), r, r0);
            let (want, got, poor) = (share(&truth), share(&out.data), share(&detail_poor));
            assert!(
                got > 0.7 * want && got < 1.3 * want,
                "slope {slope}: share {got} vs truth {want}"
            );
            // A tenth of the amplitude is a hundredth of the power.
            assert!(got > 20.0 * poor, "slope {slope}: {got} vs {poor}");
        }
    }

    #[test]
    fn with_a_photo_law_the_detail_follows_the_photo_not_the_smoother_fit() {
        let (r0, r) = (64, 128);
        let t = |p: &[f32], n| Tensor::from_vec(1, n, n, p.to_vec());
        let share = |p: &[f32]| share_above(&as_f64(p), r, r0);
        // The photo has detail at every scale; the fit holds only a smoother field's (steeper
        // spectrum), and its synthesis a tenth of the photo's detail amplitude.
        let photo = power_law_plane(r, -1.5, r / 2, 11);
        let smooth_fit = truncate(&power_law_plane(r, -3.0, r / 2, 11), r, r0);
        let poor = scale_above(&photo, r, r0, 0.1);
        let law = DetailLaw::measure(&Tensor::from_vec(3, r, r, photo.repeat(3)), r0).unwrap();
        let with = extend(&t(&smooth_fit, r0), t(&poor, r), Some(&law));
        let without = extend(&t(&smooth_fit, r0), t(&poor, r), None);
        let (want, got, own) = (share(&photo), share(&with.data), share(&without.data));
        assert!(
            got > 0.5 * want && got < 2.0 * want,
            "share {got} vs photo {want}"
        );
        assert!(got > 3.0 * own, "with the law {got}, without {own}");
        // A synthesis with four times the photo's detail amplitude is lowered to the photo's.
        let rich = scale_above(&photo, r, r0, 4.0);
        let base = truncate(&photo, r, r0);
        let lowered = extend(&t(&base, r0), t(&rich, r), Some(&law));
        let (got, kept) = (
            share(&lowered.data),
            share(&extend(&t(&base, r0), t(&rich, r), None).data),
        );
        assert!(
            got > 0.5 * want && got < 2.0 * want,
            "share {got} vs photo {want}"
        );
        assert!(
            kept > 2.0 * want,
            "without the law the detail stays: {kept} vs {want}"
        );
    }

    /// A 5-channel map stack whose every plane is one power-law field: the R0 (32²) base and
    /// a 64² continuation with a fifth of the true detail amplitude, and the synthesis's
    /// (`poor`) plane.
    fn poor_stack() -> (Tensor<f32>, Tensor<f32>, Vec<f32>) {
        let (r0, r) = (32, 64);
        let o = crate::Architecture::OUTPUTS;
        let truth = power_law_plane(r, -2.0, r / 2, 9);
        let poor = scale_above(&truth, r, r0, 0.2);
        let base_plane = truncate(&truth, r, r0);
        let stack = |p: &[f32], n: usize| {
            Tensor::from_vec(o, n, n, (0..o).flat_map(|_| p.iter().copied()).collect())
        };
        (stack(&base_plane, r0), stack(&poor, r), poor)
    }

    #[test]
    fn the_height_takes_the_part_of_the_law_it_is_given() {
        let (r0, r) = (32, 64);
        let (base, continued, _) = poor_stack();
        let law = DetailLaw {
            at: (r0 / 2) as u16,
            levels: vec![2e-4, 1e-4, 5e-5],
        };
        let lifted = |power: f64| extend_with(&base, continued.clone(), Some(&law), power);
        let share = |p: &[f32]| share_above(&as_f64(p), r, r0);
        let (none, quarter, all) = (lifted(0.0), lifted(0.25), lifted(1.0));
        // All of the law: the height is lifted as the albedo (the same planes in: the
        // albedo's luminance is that plane), to rounding.
        let worst = all
            .plane(HEIGHT)
            .iter()
            .zip(all.plane(1))
            .fold(0f32, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst < 1e-4, "{worst}");
        // None of it: the synthesis's detail, as without a law.
        assert_eq!(
            none.plane(HEIGHT),
            extend(&base, continued.clone(), None).plane(HEIGHT)
        );
        let (n, q, a) = (
            share(none.plane(HEIGHT)),
            share(quarter.plane(HEIGHT)),
            share(all.plane(HEIGHT)),
        );
        assert!(n < q && q < a, "none {n} quarter {q} all {a}");
        // A quarter of the power is half the amplitude: its detail's share is about a quarter
        // of the whole law's (shares this small are nearly proportional to power).
        assert!((0.15..0.4).contains(&(q / a)), "quarter {q} all {a}");
        // The albedo takes the whole law whatever the height's part.
        assert_eq!(quarter.plane(1), all.plane(1));
    }

    #[test]
    fn the_height_keeps_the_synthesis_detail_and_the_albedo_is_lifted() {
        let (r0, r) = (32, 64);
        let (base, continued, poor) = poor_stack();
        let out = extend(&base, continued, None);
        let share = |p: &[f32]| share_above(&as_f64(p), r, r0);
        let (height, albedo) = (share(out.plane(HEIGHT)), share(out.plane(1)));
        // The height's detail is the synthesis's: the same share as `poor` (its passband is
        // `truth`'s exactly, as `poor`'s is).
        assert!(
            (height - share(&poor)).abs() < 1e-3 * share(&poor) + 1e-9,
            "{height}"
        );
        assert!(albedo > 10.0 * height, "albedo {albedo} height {height}");
    }

    #[test]
    fn the_extended_map_tiles() {
        let (r0, r) = (32, 128);
        let t = |p: &[f32], n| Tensor::from_vec(1, n, n, p.to_vec());
        let out = extend(
            &t(&power_law_plane(r0, -2.0, r0 / 2, 3), r0),
            t(&power_law_plane(r, -2.0, r / 2, 4), r),
            None,
        );
        let p = &out.data;
        let step = |a: usize, b: usize| (p[a] - p[b]).abs() as f64;
        let (mut inner, mut seam) = (0.0, 0.0);
        for y in 0..r {
            for x in 0..r - 1 {
                inner += step(y * r + x, y * r + x + 1);
            }
            seam += step(y * r + r - 1, y * r);
        }
        let ratio = (seam / r as f64) / (inner / (r * (r - 1)) as f64);
        assert!(ratio < 1.3, "seam ratio {ratio}");
    }

    #[test]
    fn a_silent_detail_band_stays_near_silent_and_shapes_that_do_not_fit_pass_through() {
        let (r0, r) = (32, 64);
        let t = |p: &[f32], n| Tensor::from_vec(1, n, n, p.to_vec());
        let base = t(&power_law_plane(r0, -2.0, r0 / 2, 5), r0);
        // No power above R0's Nyquist: the gain's bound keeps it that way.
        let smooth = t(&power_law_plane(r, -2.0, r0 / 2 - 1, 6), r);
        let out = extend(&base, smooth, None);
        assert!(share_above(&as_f64(&out.data), r, r0) < 1e-6);
        // Not larger, or not the same channels: returned as it is.
        assert_eq!(extend(&base, base.clone(), None).data, base.data);
        let three = Tensor::zeros(3, r, r);
        assert_eq!(extend(&base, three.clone(), None).data, three.data);
    }

    #[test]
    fn the_albedo_takes_the_law_in_its_lightness_and_keeps_its_chromaticity() {
        let (r0, r) = (32, 64);
        let o = crate::Architecture::OUTPUTS;
        // Channels with detail of different shapes and amplitudes: lifting each to the law on
        // its own would change their balance pixel by pixel, which reads as colour.
        let truth = power_law_plane(r, -2.0, r / 2, 21);
        let other = power_law_plane(r, -2.0, r / 2, 22);
        let base_plane = truncate(&truth, r, r0);
        let fields = [
            (0.2f32, &truth),
            (0.3, &truth),
            (0.05, &other),
            (0.6, &truth),
            (0.2, &truth),
        ];
        let continued: Vec<f32> = fields
            .iter()
            .flat_map(|&(a, f)| scale_above(f, r, r0, a))
            .collect();
        let base = Tensor::from_vec(o, r0, r0, base_plane.repeat(o));
        let law = DetailLaw {
            at: (r0 / 2) as u16,
            levels: vec![2e-5, 1e-5, 5e-6],
        };
        let out = extend(
            &base,
            Tensor::from_vec(o, r, r, continued.clone()),
            Some(&law),
        );
        // The albedo with its detail kept as synthesised (every gain 1): what the lift scales.
        let kept: Vec<Vec<f32>> = (1..4)
            .map(|c| {
                let src = &continued[c * r * r..(c + 1) * r * r];
                let mut plane = vec![0f32; r * r];
                extend_plane(
                    base.plane(c),
                    r,
                    |y, buf| buf.copy_from_slice(&src[y * r..(y + 1) * r]),
                    |y, row| plane[y * r..(y + 1) * r].copy_from_slice(row),
                    None,
                );
                plane
            })
            .collect();
        let lum = |p: &dyn Fn(usize, usize) -> f32, i: usize| -> f32 {
            (0..3).zip(LUMA).map(|(c, w)| w * p(c, i)).sum()
        };
        let got = |c: usize, i: usize| out.plane(c + 1)[i];
        let was = |c: usize, i: usize| kept[c][i];
        let mut worst = 0f32;
        for i in 0..r * r {
            let (yg, yw) = (lum(&got, i), lum(&was, i));
            for c in 0..3 {
                worst = worst.max((got(c, i) / yg - was(c, i) / yw).abs());
            }
        }
        // Each pixel keeps its chromaticity (no value reached the clamp here).
        assert!(worst < 1e-4, "chromaticity moved by {worst}");
        // While the lightness is lifted towards the law.
        let (after, before): (Vec<f64>, Vec<f64>) = (0..r * r)
            .map(|i| (lum(&got, i) as f64, lum(&was, i) as f64))
            .unzip();
        let (sa, sb) = (share_above(&after, r, r0), share_above(&before, r, r0));
        assert!(sa > 4.0 * sb, "luminance detail {sa} vs {sb}");
    }
}
