//! Spectrum-shaped noise (issue 11): a tileable random-phase noise whose radial amplitude
//! spectrum follows a photo's own, so an input can carry the photo's detail at every scale
//! instead of a class's fixed octaves.
//!
//! The noise is a sum of gradient-noise bands with 2, 3, 4, 6, … 128 cells across the tile
//! (half-octave steps: integer cell counts keep every band tileable), band `b` weighted by
//! parameter `a{cells}`. The thirteen weights are all the blob stores, so the noise is defined
//! at any resolution like the other kinds. [`fit_amplitudes`] chooses them from a photo: the
//! weighted band spectra that best match the luminance's radial power spectrum (non-negative
//! least squares on relative error, each band's spectrum measured once on the same grid).

use std::sync::OnceLock;

use rustfft::num_complex::Complex;
use rustfft::{FftDirection, FftPlanner};

use super::continuation::Continuation;
use super::hash::to_unit;
use super::noise::{Basis, gradient_noise};
use crate::Tensor;

/// Cells across the tile of each band, in half-octave steps.
pub const BAND_CELLS: [i64; 13] = [2, 3, 4, 6, 8, 11, 16, 23, 32, 45, 64, 91, 128];

/// A prepared spectral noise.
#[derive(Clone, Debug)]
pub(crate) struct Spectral {
    /// Band weights over the sum's standard deviation (zero bands left out).
    bands: Vec<(i64, f64, u64)>,
    seed: u64,
}

impl Spectral {
    /// `p`: one weight per band of [`BAND_CELLS`]; `cont` adds the bands above them that a
    /// material fitted at a coarser grid continues to (normalised with the stored ones only).
    pub(crate) fn new(p: &[f64], seed: u64, cont: Option<Continuation>) -> Self {
        let norm = p.iter().map(|a| a * a).sum::<f64>().sqrt() * Basis::Gradient.sigma();
        let extra = cont.map_or_else(Vec::new, |c| c.extra_bands(&BAND_CELLS, p));
        let bands = BAND_CELLS
            .iter()
            .copied()
            .zip(p.iter().copied())
            .chain(extra)
            .enumerate()
            .filter(|(_, (_, a))| *a > 0.0 && norm > 0.0)
            .map(|(b, (cells, a))| (cells, a / norm, b as u64))
            .collect();
        Self { bands, seed }
    }

    /// The noise at `(x, y)` on the unit torus, in [0, 1] (0.5 where every weight is 0).
    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let z: f64 = self
            .bands
            .iter()
            .map(|&(cells, a, salt)| a * gradient_noise(x, y, cells, cells, self.seed, salt))
            .sum();
        to_unit(z)
    }
}

/// The 2-D power spectrum `|F(fx, fy)|²` of a square `r × r` plane with its mean removed,
/// row-major in FFT order (index `y·r + x` holds frequency `(x, y)` modulo `r`).
pub(crate) fn power_2d(plane: &[f64], r: usize) -> Vec<f64> {
    let mean = plane.iter().sum::<f64>() / plane.len().max(1) as f64;
    let mut data: Vec<Complex<f64>> = plane.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    fft_2d(&mut data, r, FftDirection::Forward);
    data.iter().map(|c| c.norm_sqr()).collect()
}

/// An in-place 2-D FFT of a square `r × r` grid (unnormalised).
pub(crate) fn fft_2d(data: &mut [Complex<f64>], r: usize, direction: FftDirection) {
    let fft = FftPlanner::new().plan_fft(r, direction);
    for row in data.chunks_mut(r) {
        fft.process(row);
    }
    let mut col = vec![Complex::new(0.0, 0.0); r];
    for x in 0..r {
        for y in 0..r {
            col[y] = data[y * r + x];
        }
        fft.process(&mut col);
        for y in 0..r {
            data[y * r + x] = col[y];
        }
    }
}

/// The circular autocorrelation of a square `r × r` plane with its mean removed, over its
/// value at lag 0 (all zeros for a flat plane); lag `(x, y)` at `y·r + x`, modulo `r`.
pub(crate) fn autocorrelation(plane: &[f64], r: usize) -> Vec<f64> {
    let mut data: Vec<Complex<f64>> = power_2d(plane, r)
        .into_iter()
        .map(|p| Complex::new(p, 0.0))
        .collect();
    fft_2d(&mut data, r, FftDirection::Inverse);
    let zero = data.first().map_or(0.0, |c| c.re);
    if zero.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return vec![0.0; data.len()];
    }
    data.iter().map(|c| c.re / zero).collect()
}

/// The signed frequency of FFT index `i` on an `r`-point axis.
pub(crate) fn signed_frequency(i: usize, r: usize) -> f64 {
    if i <= r / 2 {
        i as f64
    } else {
        i as f64 - r as f64
    }
}

/// Radially averaged power spectrum of a square `r × r` plane (mean removed), one value per
/// integer radius `1..=r/2`.
pub fn radial_power(plane: &[f64], r: usize) -> Vec<f64> {
    let power = power_2d(plane, r);
    let bins = r / 2;
    let (mut sum, mut count) = (vec![0.0; bins + 1], vec![0usize; bins + 1]);
    for y in 0..r {
        let fy = signed_frequency(y, r);
        for x in 0..r {
            let fx = signed_frequency(x, r);
            let k = (fx * fx + fy * fy).sqrt().round() as usize;
            if (1..=bins).contains(&k) {
                sum[k] += power[y * r + x];
                count[k] += 1;
            }
        }
    }
    (1..=bins)
        .map(|k| sum[k] / count[k].max(1) as f64)
        .collect()
}

/// A square `r × r` plane with its mean removed and a 2-D Hann window applied, so that a
/// plane which does not tile (a photo) is measured without its edges' cross of power.
pub(crate) fn hann_windowed(plane: &[f64], r: usize) -> Vec<f64> {
    let mean = plane.iter().sum::<f64>() / plane.len().max(1) as f64;
    let hann = |i: usize| 0.5 - 0.5 * (std::f64::consts::TAU * (i as f64 + 0.5) / r as f64).cos();
    plane
        .iter()
        .enumerate()
        .map(|(i, v)| (v - mean) * hann(i % r) * hann(i / r))
        .collect()
}

/// Band spectra measured so far, by grid size.
type SpectraCache = std::sync::Mutex<Vec<(usize, Vec<Vec<f64>>)>>;

/// The radial power spectrum of each band alone at unit weight on an `r × r` grid (the bands'
/// seeds do not matter to it beyond noise), measured once per size.
fn band_spectra(r: usize) -> Vec<Vec<f64>> {
    static CACHE: OnceLock<SpectraCache> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some((_, s)) = cache
        .lock()
        .ok()
        .and_then(|c| c.iter().find(|(n, _)| *n == r).cloned())
    {
        return s;
    }
    let inv = 1.0 / r as f64;
    let spectra: Vec<Vec<f64>> = BAND_CELLS
        .iter()
        .enumerate()
        .map(|(b, &cells)| {
            let plane: Vec<f64> = (0..r * r)
                .map(|i| {
                    let (x, y) = (((i % r) as f64 + 0.5) * inv, ((i / r) as f64 + 0.5) * inv);
                    gradient_noise(x, y, cells, cells, 0x5eed, b as u64)
                })
                .collect();
            radial_power(&plane, r)
        })
        .collect();
    if let Ok(mut c) = cache.lock() {
        c.push((r, spectra.clone()));
    }
    spectra
}

/// The band weights (each in [0, 1], the largest 1) whose noise's radial power spectrum best
/// matches that of `photo`'s luminance (`3 × r × r`, square, `r ≥ 16`): non-negative least
/// squares on the relative error of every radius. `None` for a flat or non-square photo.
pub fn fit_amplitudes(photo: &Tensor<f32>) -> Option<Vec<f32>> {
    let r = photo.h;
    if photo.c != 3 || photo.w != r || r < 16 {
        return None;
    }
    let n = r * r;
    let lum: Vec<f64> = (0..n)
        .map(|i| {
            0.2126 * photo.data[i] as f64
                + 0.7152 * photo.data[n + i] as f64
                + 0.0722 * photo.data[2 * n + i] as f64
        })
        .collect();
    fit_plane(&lum, r)
}

/// [`fit_amplitudes`] on one square `r × r` plane. A photo does not tile, so the plane is
/// Hann-windowed first: its edges would otherwise add a cross of power at every radius. The
/// window scales all power alike, which the normalised weights do not see.
pub(crate) fn fit_plane(plane: &[f64], r: usize) -> Option<Vec<f32>> {
    if r < 16 || plane.len() != r * r {
        return None;
    }
    let target = radial_power(&hann_windowed(plane, r), r);
    if target.iter().all(|&p| p <= 1e-18) {
        return None;
    }
    // Rows: radii, each divided by the target's power there (relative error); columns: bands.
    let spectra = band_spectra(r);
    let rows: Vec<(Vec<f64>, f64)> = target
        .iter()
        .enumerate()
        .filter(|(_, p)| **p > 1e-18)
        .map(|(k, &p)| (spectra.iter().map(|s| s[k] / p).collect(), 1.0))
        .collect();
    let c = nnls(&rows, BAND_CELLS.len());
    let a: Vec<f64> = c.iter().map(|v| v.max(0.0).sqrt()).collect();
    let max = a.iter().cloned().fold(0.0, f64::max);
    if max <= 0.0 {
        return None;
    }
    Some(a.iter().map(|v| (v / max) as f32).collect())
}

/// `min ‖A c − b‖²` over `c ≥ 0` (`rows` are `(A row, b)`), by Lawson and Hanson's active-set
/// method on the normal equations: exact, where gradient descent would crawl on overlapping
/// band spectra.
fn nnls(rows: &[(Vec<f64>, f64)], n: usize) -> Vec<f64> {
    let mut ata = vec![0.0; n * n];
    let mut atb = vec![0.0; n];
    for (a, b) in rows {
        for i in 0..n {
            atb[i] += a[i] * b;
            for j in 0..n {
                ata[i * n + j] += a[i] * a[j];
            }
        }
    }
    let scale = (0..n)
        .map(|i| ata[i * n + i])
        .fold(0.0, f64::max)
        .max(1e-300);
    let tol = 1e-12 * scale;
    let mut x = vec![0.0; n];
    let mut passive = vec![false; n];
    for _ in 0..3 * n {
        let w: Vec<f64> = (0..n)
            .map(|i| atb[i] - (0..n).map(|j| ata[i * n + j] * x[j]).sum::<f64>())
            .collect();
        let Some(j) = (0..n)
            .filter(|&i| !passive[i] && w[i] > tol)
            .max_by(|&a, &b| w[a].total_cmp(&w[b]))
        else {
            break;
        };
        passive[j] = true;
        for _ in 0..3 * n {
            let z = solve_on(&ata, &atb, &passive, n);
            if (0..n).filter(|&i| passive[i]).all(|i| z[i] > 0.0) {
                x = z;
                break;
            }
            // Step toward z as far as feasibility allows, and drop what reaches zero.
            let alpha = (0..n)
                .filter(|&i| passive[i] && z[i] <= 0.0)
                .map(|i| x[i] / (x[i] - z[i]))
                .fold(f64::INFINITY, f64::min);
            for i in 0..n {
                x[i] += alpha * (z[i] - x[i]);
                if passive[i] && x[i] <= 1e-15 {
                    passive[i] = false;
                    x[i] = 0.0;
                }
            }
        }
    }
    x
}

/// The least-squares solution on the passive variables (zero elsewhere), by Gaussian
/// elimination with partial pivoting on the normal equations, lightly regularised.
fn solve_on(ata: &[f64], atb: &[f64], passive: &[bool], n: usize) -> Vec<f64> {
    let idx: Vec<usize> = (0..n).filter(|&i| passive[i]).collect();
    let m = idx.len();
    let ridge = 1e-12 * idx.iter().map(|&i| ata[i * n + i]).fold(0.0, f64::max);
    let mut a: Vec<Vec<f64>> = idx
        .iter()
        .map(|&i| {
            let mut row: Vec<f64> = idx.iter().map(|&j| ata[i * n + j]).collect();
            row.push(atb[i]);
            row
        })
        .collect();
    for (k, row) in a.iter_mut().enumerate() {
        row[k] += ridge;
    }
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))
            .unwrap_or(col);
        a.swap(col, piv);
        let d = a[col][col];
        if d.abs() < 1e-300 {
            continue;
        }
        let (top, rest) = a.split_at_mut(col + 1);
        let pivot = &top[col];
        for row in rest.iter_mut() {
            let f = row[col] / d;
            for (v, p) in row[col..].iter_mut().zip(&pivot[col..]) {
                *v -= f * p;
            }
        }
    }
    let mut sol = vec![0.0; m];
    for r in (0..m).rev() {
        let s: f64 = (r + 1..m).map(|c| a[r][c] * sol[c]).sum();
        sol[r] = if a[r][r].abs() < 1e-300 {
            0.0
        } else {
            (a[r][m] - s) / a[r][r]
        };
    }
    let mut out = vec![0.0; n];
    for (k, &i) in idx.iter().enumerate() {
        out[i] = sol[k];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::{ImageInputs, generate::eval_fn};
    use crate::patterns::{PatternKind, PatternSpec, generate};

    fn spec(amps: &[f32], seed: u64) -> PatternSpec {
        PatternSpec::Procedural {
            kind: PatternKind::Spectrum,
            params: amps.to_vec(),
            seed,
        }
    }

    fn as_photo(plane: &[f32], r: usize) -> Tensor<f32> {
        let mut t = Tensor::zeros(3, r, r);
        for c in 0..3 {
            t.plane_mut(c).copy_from_slice(plane);
        }
        t
    }

    #[test]
    fn the_noise_tiles_and_stays_in_the_unit_range() {
        let amps = PatternKind::Spectrum.default_params();
        let f = eval_fn(PatternKind::Spectrum, &amps, 3).unwrap();
        for i in 0..50 {
            let t = i as f64 / 50.0;
            assert!((f(0.0, t) - f(1.0, t)).abs() < 1e-9, "x seam at {t}");
            assert!((f(t, 0.0) - f(t, 1.0)).abs() < 1e-9, "y seam at {t}");
        }
        let map = generate(&spec(&amps, 3), 128, &ImageInputs::new()).unwrap();
        assert!(map.iter().all(|v| (0.0..=1.0).contains(v)));
        let mean = map.iter().sum::<f32>() / map.len() as f32;
        let var = map.iter().map(|v| (v - mean).powi(2)).sum::<f32>() / map.len() as f32;
        assert!(
            (mean - 0.5).abs() < 0.1 && var > 1e-3,
            "mean {mean}, var {var}"
        );
    }

    #[test]
    fn each_band_puts_its_power_near_its_cells_and_finer_bands_finer() {
        let r = 256;
        let mut last = 0.0;
        for (b, &cells) in BAND_CELLS.iter().enumerate().take(11) {
            let mut amps = vec![0.0; BAND_CELLS.len()];
            amps[b] = 1.0;
            let map = generate(&spec(&amps, 1), r, &ImageInputs::new()).unwrap();
            let plane: Vec<f64> = map.iter().map(|&v| v as f64).collect();
            let p = radial_power(&plane, r);
            // The power-weighted mean radius.
            let total: f64 = p.iter().sum();
            let mean = p
                .iter()
                .enumerate()
                .map(|(k, v)| (k + 1) as f64 * v)
                .sum::<f64>()
                / total;
            let ratio = mean / cells as f64;
            assert!(
                (0.4..=2.5).contains(&ratio),
                "band {cells}: mean radius {mean}"
            );
            assert!(mean > last, "band {cells}: mean radius {mean} after {last}");
            last = mean;
        }
    }

    #[test]
    fn fitting_recovers_the_bands_of_a_spectral_noise() {
        let r = 128;
        // A coarse-and-fine noise: bands 4 and 32 only.
        let mut truth = vec![0.0f32; BAND_CELLS.len()];
        truth[2] = 1.0;
        truth[8] = 0.5;
        let map = generate(&spec(&truth, 9), r, &ImageInputs::new()).unwrap();
        let fitted = fit_amplitudes(&as_photo(&map, r)).unwrap();
        assert_eq!(fitted.len(), BAND_CELLS.len());
        assert!(fitted.iter().all(|v| (0.0..=1.0).contains(v)));
        // The two true bands carry most of the fitted weight.
        let energy: f32 = fitted.iter().map(|a| a * a).sum();
        let on = fitted[2].powi(2)
            + fitted[8].powi(2)
            + fitted[1].powi(2)
            + fitted[3].powi(2)
            + fitted[7].powi(2)
            + fitted[9].powi(2);
        assert!(on / energy > 0.8, "fitted {fitted:?}");
        assert!(fitted[2] > fitted[8], "fitted {fitted:?}");
        // Its noise has the photo's spectrum, unlike the default's.
        let dist = |amps: &[f32]| {
            let m = generate(&spec(amps, 2), r, &ImageInputs::new()).unwrap();
            let a = radial_power(&m.iter().map(|&v| v as f64).collect::<Vec<_>>(), r);
            let b = radial_power(&map.iter().map(|&v| v as f64).collect::<Vec<_>>(), r);
            let (sa, sb): (f64, f64) = (a.iter().sum(), b.iter().sum());
            a.iter()
                .zip(&b)
                .map(|(x, y)| ((x / sa + 1e-12).log10() - (y / sb + 1e-12).log10()).abs())
                .sum::<f64>()
                / a.len() as f64
        };
        let (fit, default) = (dist(&fitted), dist(&PatternKind::Spectrum.default_params()));
        // (The Hann window a photo needs smooths the fitted spectrum a little.)
        assert!(fit < 0.65 * default, "fitted {fit} vs default {default}");
    }

    #[test]
    fn a_flat_photo_has_no_spectrum_to_fit() {
        assert!(fit_amplitudes(&as_photo(&vec![0.4; 64 * 64], 64)).is_none());
        assert!(fit_amplitudes(&Tensor::zeros(3, 32, 64)).is_none());
    }
}
