//! The render's radial power spectrum against the photo's: a loss term for grain scale and
//! contrast, which a Gram matrix does not pin (issue 11).
//!
//! `S = mean_b |log10 P_b(render) − log10 P_b(photo)|` over the integer radii b = 1..=R/2 of
//! the luminance's power spectrum, `P_b` the mean of `|F_k|² / (h·w)` over the frequencies k
//! of radius b (rounded). The render tiles, so its periodogram is taken as it is; the photo
//! does not, so its own is Hann-windowed and renormalised by the window's mean square, which
//! keeps its border's jump from adding a spurious cross of power (windowing the render too was
//! tried: its border then counts for little, and black leather's 32×32 L1 doubled; taking
//! the photo's as it is matched the reference metric's estimator but cost the glossy wood
//! half again on L1₃₂). The gradient is one inverse
//! FFT: `∂S/∂y = 2·Re(IFFT_unnormalised(c ⊙ F))` with `c_k = ∂S/∂P_b(k) / (h·w·N_b)`.
//!
//! Everything runs in f64 (a 256² image costs two FFTs per evaluation, about a millisecond).

use std::f64::consts::{LN_10, TAU};
use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use swatch_core::{Real, Tensor};

/// Rec. 709 luminance weights.
pub const LUMA: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Added to every band's power before its log (an all-flat band stays finite).
const EPS: f64 = 1e-12;

/// Rec. 709 luminance of a 3-channel image, in f64.
pub fn luminance<T: Real>(t: &Tensor<T>) -> Vec<f64> {
    let n = t.plane_len();
    (0..n)
        .map(|p| (0..3).map(|c| LUMA[c] * t.data[c * n + p].f64()).sum())
        .collect()
}

/// The periodic Hann window's value at `i` of `n`.
pub fn hann(i: usize, n: usize) -> f64 {
    0.5 - 0.5 * (TAU * i as f64 / n as f64).cos()
}

/// Row and column FFT plans of one image size, either direction.
struct Fft2 {
    h: usize,
    w: usize,
    rows: Arc<dyn Fft<f64>>,
    cols: Arc<dyn Fft<f64>>,
}

impl Fft2 {
    fn new(h: usize, w: usize, inverse: bool) -> Self {
        let mut planner = FftPlanner::new();
        let (rows, cols) = if inverse {
            (planner.plan_fft_inverse(w), planner.plan_fft_inverse(h))
        } else {
            (planner.plan_fft_forward(w), planner.plan_fft_forward(h))
        };
        Self { h, w, rows, cols }
    }

    /// Transforms `buf` (`h × w`, row-major) in place, unnormalised.
    fn process(&self, buf: &mut [Complex<f64>]) {
        let (h, w) = (self.h, self.w);
        for row in buf.chunks_mut(w) {
            self.rows.process(row);
        }
        let mut col = vec![Complex::new(0.0, 0.0); h];
        for x in 0..w {
            for y in 0..h {
                col[y] = buf[y * w + x];
            }
            self.cols.process(&mut col);
            for y in 0..h {
                buf[y * w + x] = col[y];
            }
        }
    }
}

/// Which radial band each frequency of an `h × w` spectrum falls in.
#[derive(Clone, Debug)]
pub struct RadialBins {
    h: usize,
    w: usize,
    /// Per frequency (row-major, unshifted): its band 1..=bands, or 0 for none (DC, corners).
    band: Vec<u32>,
    /// Frequencies per band (index 0 unused).
    count: Vec<usize>,
}

impl RadialBins {
    /// The bands of integer radius 1..=min(h, w)/2 (rounded), signed frequencies.
    pub fn new(h: usize, w: usize) -> Self {
        let bands = h.min(w) / 2;
        let signed = |i: usize, n: usize| {
            if i <= n / 2 {
                i as f64
            } else {
                i as f64 - n as f64
            }
        };
        let mut count = vec![0usize; bands + 1];
        let band = (0..h * w)
            .map(|p| {
                let (fy, fx) = (signed(p / w, h), signed(p % w, w));
                let r = (fy * fy + fx * fx).sqrt().round() as usize;
                if (1..=bands).contains(&r) {
                    count[r] += 1;
                    r as u32
                } else {
                    0
                }
            })
            .collect();
        Self { h, w, band, count }
    }

    /// The number of bands.
    pub fn bands(&self) -> usize {
        self.count.len() - 1
    }

    /// Per frequency, its band (0: none).
    pub fn band_of(&self) -> &[u32] {
        &self.band
    }

    /// Frequencies in each band (index 0 unused).
    pub fn counts(&self) -> &[usize] {
        &self.count
    }

    /// Mean `|F_k|² / (h·w)` per band (index 0 unused) of a transformed image.
    fn powers(&self, spectrum: &[Complex<f64>]) -> Vec<f64> {
        let mut sum = vec![0.0; self.count.len()];
        for (f, &b) in spectrum.iter().zip(&self.band) {
            sum[b as usize] += f.norm_sqr();
        }
        let hw = (self.h * self.w) as f64;
        sum.iter()
            .zip(&self.count)
            .map(|(s, &n)| s / (hw * n.max(1) as f64))
            .collect()
    }
}

/// The log10 band powers, bands 1..=R/2, of luminance `y` (`h × w`): plain (a tiling image)
/// or Hann-windowed and renormalised (a photo).
pub fn log_band_powers(y: &[f64], bins: &RadialBins, windowed: bool) -> Vec<f64> {
    let (h, w) = (bins.h, bins.w);
    let mean = y.iter().sum::<f64>() / y.len().max(1) as f64;
    let win = |p: usize| {
        if windowed {
            hann(p / w, h) * hann(p % w, w)
        } else {
            1.0
        }
    };
    let mut buf: Vec<Complex<f64>> = (0..h * w)
        .map(|p| Complex::new((y[p] - mean) * win(p), 0.0))
        .collect();
    Fft2::new(h, w, false).process(&mut buf);
    // A window's power is its mean square (9/64 for the 2-D Hann): divide it back out.
    let norm = if windowed {
        (0..h * w).map(|p| win(p) * win(p)).sum::<f64>() / (h * w) as f64
    } else {
        1.0
    };
    bins.powers(&buf)[1..]
        .iter()
        .map(|p| (p / norm + EPS).log10())
        .collect()
}

/// The spectrum term against one photo, for images of the photo's size.
pub struct SpectrumLoss {
    bins: RadialBins,
    target: Vec<f64>,
    forward: Fft2,
    inverse: Fft2,
}

impl std::fmt::Debug for SpectrumLoss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpectrumLoss")
            .field("h", &self.bins.h)
            .field("w", &self.bins.w)
            .field("bands", &self.bins.bands())
            .finish()
    }
}

impl SpectrumLoss {
    /// The term against `photo` (3 × h × w): its windowed log band powers, kept.
    pub fn new<T: Real>(photo: &Tensor<T>) -> Self {
        let (h, w) = (photo.h, photo.w);
        let bins = RadialBins::new(h, w);
        let target = log_band_powers(&luminance(photo), &bins, true);
        Self {
            bins,
            target,
            forward: Fft2::new(h, w, false),
            inverse: Fft2::new(h, w, true),
        }
    }

    /// The `(h, w)` of the images this term scores.
    pub fn size(&self) -> (usize, usize) {
        (self.bins.h, self.bins.w)
    }

    /// The photo's log10 band powers.
    pub fn target(&self) -> &[f64] {
        &self.target
    }

    fn spectrum(&self, y: &[f64]) -> Vec<Complex<f64>> {
        let mut buf: Vec<Complex<f64>> = y.iter().map(|&v| Complex::new(v, 0.0)).collect();
        self.forward.process(&mut buf);
        buf
    }

    /// `S` of `image` (the photo's size; not checked here, [`crate::GramLoss`] does).
    pub fn value<T: Real>(&self, image: &Tensor<T>) -> f64 {
        let f = self.spectrum(&luminance(image));
        self.distance(&self.bins.powers(&f))
    }

    fn distance(&self, powers: &[f64]) -> f64 {
        let b = self.target.len();
        powers[1..]
            .iter()
            .zip(&self.target)
            .map(|(p, t)| ((p + EPS).log10() - t).abs())
            .sum::<f64>()
            / b.max(1) as f64
    }

    /// `S` of `image`, adding `weight · ∂S/∂image` to `grad` (same shape).
    pub fn evaluate<T: Real>(&self, image: &Tensor<T>, weight: f64, grad: &mut Tensor<T>) -> f64 {
        let mut f = self.spectrum(&luminance(image));
        let powers = self.bins.powers(&f);
        let s = self.distance(&powers);
        let hw = (self.bins.h * self.bins.w) as f64;
        let nb = self.target.len().max(1) as f64;
        // ∂S/∂P_b = sign(log10 P_b − t_b) / (B · ln10 · (P_b + ε)), spread over the band's
        // frequencies as ∂P_b/∂|F_k|² = 1 / (h·w·N_b).
        let c: Vec<f64> = (0..powers.len())
            .map(|b| {
                if b == 0 {
                    return 0.0;
                }
                let d = (powers[b] + EPS).log10() - self.target[b - 1];
                let sign = if d > 0.0 {
                    1.0
                } else if d < 0.0 {
                    -1.0
                } else {
                    0.0
                };
                sign / (nb * LN_10 * (powers[b] + EPS)) / (hw * self.bins.count[b].max(1) as f64)
            })
            .collect();
        for (fk, &b) in f.iter_mut().zip(&self.bins.band) {
            *fk *= c[b as usize];
        }
        self.inverse.process(&mut f);
        let n = image.plane_len();
        for (plane, luma) in grad.data.chunks_mut(n).zip(LUMA) {
            let k = 2.0 * weight * luma;
            for (g, fk) in plane.iter_mut().zip(&f) {
                *g += T::c(k * fk.re);
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_directional, rand_image, rand_vec};

    fn image(h: usize, w: usize, seed: u64) -> Tensor<f64> {
        rand_image(h, w, seed, 0.3)
    }

    #[test]
    fn the_gradient_matches_finite_differences() {
        for (h, w) in [(16, 16), (12, 20)] {
            let photo = image(h, w, 1);
            let x = image(h, w, 2);
            let loss = SpectrumLoss::new(&photo);
            let mut grad = Tensor::zeros(3, h, w);
            let s = loss.evaluate(&x, 1.7, &mut grad);
            assert!((s - loss.value(&x)).abs() < 1e-12);
            let f = |v: &[f64]| 1.7 * loss.value(&Tensor::from_vec(3, h, w, v.to_vec()));
            check_directional(&f, &x.data, &grad.data, 6, 11, 1e-5);
        }
    }

    #[test]
    fn band_powers_are_a_direct_dft_s() {
        // An independent sum: the DFT at each frequency by its definition.
        let (h, w) = (6, 8);
        let y: Vec<f64> = rand_vec(h * w, 3, 1.0);
        let bins = RadialBins::new(h, w);
        let got = log_band_powers(&y, &bins, false);
        let mean = y.iter().sum::<f64>() / (h * w) as f64;
        let mut sum = vec![0.0; bins.bands() + 1];
        for ky in 0..h {
            for kx in 0..w {
                let f: Complex<f64> = (0..h * w)
                    .map(|p| {
                        let a = -TAU
                            * ((ky * (p / w)) as f64 / h as f64 + (kx * (p % w)) as f64 / w as f64);
                        Complex::new(a.cos(), a.sin()) * (y[p] - mean)
                    })
                    .sum();
                sum[bins.band[ky * w + kx] as usize] += f.norm_sqr() / (h * w) as f64;
            }
        }
        for b in 1..=bins.bands() {
            let want = (sum[b] / bins.count[b] as f64 + EPS).log10();
            assert!(
                (got[b - 1] - want).abs() < 1e-9,
                "band {b}: {} vs {want}",
                got[b - 1]
            );
        }
        assert_eq!(bins.bands(), 3);
        assert_eq!(bins.count[1], 4 + 4);
    }

    #[test]
    fn a_photo_scores_zero_against_itself_once_tiled_and_its_window_keeps_its_border_out() {
        // A smooth ramp does not tile: its border is one big jump, all power along the axes.
        let (h, w) = (32, 32);
        let ramp = Tensor::from_vec(
            3,
            h,
            w,
            (0..3 * h * w).map(|i| (i % w) as f64 / w as f64).collect(),
        );
        let bins = RadialBins::new(h, w);
        let y = luminance(&ramp);
        let plain = log_band_powers(&y, &bins, false);
        let windowed = log_band_powers(&y, &bins, true);
        let (p, q) = (plain[bins.bands() - 1], windowed[bins.bands() - 1]);
        assert!(p > q + 3.0, "highest band: plain {p}, windowed {q}");
        // A tiling image is its own target when its windowed and plain spectra agree well.
        let noise = image(h, w, 5);
        let loss = SpectrumLoss::new(&noise);
        let (own, other) = (loss.value(&noise), loss.value(&ramp));
        assert!(
            own < 0.2 && other > 3.0 * own,
            "itself {own}, a ramp {other}"
        );
    }
}
