//! The 2-D spectrum of one real square plane, kept as its non-negative horizontal frequencies
//! only (a real plane's spectrum is conjugate-symmetric): half the memory of a complex
//! transform, and no copy of the plane. Rows come in and go out through callbacks, so the plane
//! itself may live in any storage (see [`super::planes`]).
//!
//! Layout: column `fx` (0..=n/2) holds the `n` coefficients over `fy` in FFT order, contiguous,
//! so that the vertical transforms run on contiguous memory, one column per task.

use std::sync::Arc;

use rayon::prelude::*;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::patterns::signed_frequency as frequency;

/// Rows transformed together before their coefficients are spread over the columns.
const BLOCK: usize = 64;

/// A real `n × n` plane's spectrum over `fx = 0..=n/2`, unnormalised.
pub(super) struct HalfSpectrum {
    n: usize,
    data: Vec<Complex<f32>>,
}

const ZERO: Complex<f32> = Complex { re: 0.0, im: 0.0 };

impl HalfSpectrum {
    /// The spectrum of the plane whose row `y` `row(y, buf)` writes into `buf` (`n` values).
    pub fn forward(n: usize, row: impl Fn(usize, &mut [f32]) + Sync) -> Self {
        let cols = n / 2 + 1;
        let r2c: Arc<dyn RealToComplex<f32>> = RealFftPlanner::new().plan_fft_forward(n);
        let mut data = vec![ZERO; cols * n];
        let mut block = vec![ZERO; BLOCK * cols];
        for y0 in (0..n).step_by(BLOCK) {
            let rows = BLOCK.min(n - y0);
            block[..rows * cols]
                .par_chunks_mut(cols)
                .enumerate()
                .for_each_init(
                    || (vec![0f32; n], r2c.make_scratch_vec()),
                    |(buf, scratch), (i, out)| {
                        row(y0 + i, buf);
                        // Only fails on buffer lengths, which are the plan's own.
                        let _ = r2c.process_with_scratch(buf, out, scratch);
                    },
                );
            data.par_chunks_mut(n).enumerate().for_each(|(fx, col)| {
                for (i, c) in col[y0..y0 + rows].iter_mut().enumerate() {
                    *c = block[i * cols + fx];
                }
            });
        }
        let fft = FftPlanner::new().plan_fft_forward(n);
        columns(&mut data, n, &fft);
        Self { n, data }
    }

    /// Side of the plane.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Every coefficient with its signed frequencies `(fx, fy)` (`fx ≥ 0`) and its weight: how
    /// many coefficients of the full spectrum it stands for (2, or 1 on the self-conjugate
    /// columns `fx = 0` and, for even `n`, `fx = n/2`).
    pub fn for_each(&self, mut f: impl FnMut(f64, f64, f64, Complex<f32>)) {
        let n = self.n;
        for (fx, col) in self.data.chunks(n).enumerate() {
            let w = self.weight(fx);
            for (i, &c) in col.iter().enumerate() {
                f(fx as f64, frequency(i, n), w, c);
            }
        }
    }

    /// Sets every coefficient to `f(fx, fy, c)`, columns in parallel.
    pub fn map(&mut self, f: impl Fn(f64, f64, Complex<f32>) -> Complex<f32> + Sync) {
        let n = self.n;
        self.data
            .par_chunks_mut(n)
            .enumerate()
            .for_each(|(fx, col)| {
                for (i, c) in col.iter_mut().enumerate() {
                    *c = f(fx as f64, frequency(i, n), *c);
                }
            });
    }

    fn weight(&self, fx: usize) -> f64 {
        if fx == 0 || (self.n.is_multiple_of(2) && fx == self.n / 2) {
            1.0
        } else {
            2.0
        }
    }

    /// The plane back, normalised, row by row into `sink(y, row)` in order.
    pub fn inverse(mut self, mut sink: impl FnMut(usize, &[f32])) {
        let n = self.n;
        let cols = n / 2 + 1;
        let ifft = FftPlanner::new().plan_fft_inverse(n);
        columns(&mut self.data, n, &ifft);
        let c2r: Arc<dyn ComplexToReal<f32>> = RealFftPlanner::new().plan_fft_inverse(n);
        let norm = 1.0 / (n * n) as f32;
        let data = &self.data;
        let mut block = vec![0f32; BLOCK * n];
        for y0 in (0..n).step_by(BLOCK) {
            let rows = BLOCK.min(n - y0);
            block[..rows * n]
                .par_chunks_mut(n)
                .enumerate()
                .for_each_init(
                    || (vec![ZERO; cols], c2r.make_scratch_vec()),
                    |(spec, scratch), (i, out)| {
                        for (fx, c) in spec.iter_mut().enumerate() {
                            *c = data[fx * n + y0 + i];
                        }
                        // A real row's self-conjugate coefficients are real; rounding is dropped.
                        spec[0].im = 0.0;
                        if n.is_multiple_of(2) {
                            spec[cols - 1].im = 0.0;
                        }
                        let _ = c2r.process_with_scratch(spec, out, scratch);
                        out.iter_mut().for_each(|v| *v *= norm);
                    },
                );
            for (i, out) in block[..rows * n].chunks(n).enumerate() {
                sink(y0 + i, out);
            }
        }
    }
}

/// The 1-D transform `fft` over every column of `data` (`n` per column), in parallel.
fn columns(data: &mut [Complex<f32>], n: usize, fft: &Arc<dyn Fft<f32>>) {
    data.par_chunks_mut(n).for_each_init(
        || vec![ZERO; fft.get_inplace_scratch_len()],
        |scratch, col| fft.process_with_scratch(col, scratch),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane(n: usize) -> Vec<f32> {
        (0..n * n)
            .map(|i| ((i as f32 * 0.37).sin() + (i as f32 * 0.011).cos()) * 0.5)
            .collect()
    }

    #[test]
    fn forward_then_inverse_gives_the_plane_back_for_even_and_odd_sides() {
        for n in [8, 9, 64, 70] {
            let p = plane(n);
            let spec = HalfSpectrum::forward(n, |y, buf| buf.copy_from_slice(&p[y * n..][..n]));
            let mut back = vec![0f32; n * n];
            spec.inverse(|y, row| back[y * n..][..n].copy_from_slice(row));
            let worst = p
                .iter()
                .zip(&back)
                .fold(0f32, |m, (a, b)| m.max((a - b).abs()));
            assert!(worst < 1e-5, "n {n}: {worst}");
        }
    }

    #[test]
    fn the_half_spectrum_is_the_full_one_and_its_weights_count_every_coefficient() {
        let n = 16;
        let p = plane(n);
        let spec = HalfSpectrum::forward(n, |y, buf| buf.copy_from_slice(&p[y * n..][..n]));
        // The full complex 2-D transform, the slow way.
        let dft = |fx: f64, fy: f64| -> Complex<f64> {
            let mut acc = Complex::new(0.0, 0.0);
            for y in 0..n {
                for x in 0..n {
                    let ph = -std::f64::consts::TAU * (fx * x as f64 + fy * y as f64) / n as f64;
                    acc += Complex::from_polar(p[y * n + x] as f64, ph);
                }
            }
            acc
        };
        let (mut weight, mut power, mut want_power) = (0.0, 0.0, 0.0);
        spec.for_each(|fx, fy, w, c| {
            let want = dft(fx, fy);
            assert!((want.re - c.re as f64).abs() < 1e-3 && (want.im - c.im as f64).abs() < 1e-3);
            weight += w;
            power += w * c.norm_sqr() as f64;
        });
        for fy in 0..n {
            for fx in 0..n {
                want_power += dft(fx as f64, fy as f64).norm_sqr();
            }
        }
        assert_eq!(weight, (n * n) as f64);
        assert!((power - want_power).abs() < 1e-4 * want_power);
    }
}
