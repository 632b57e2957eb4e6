//! Quality measures that the loss does not optimise directly.
//!
//! TD scores a flat, blurred material almost as well as the photo itself. The spectrum
//! distance tells them apart: the L1 distance between the radially averaged log power spectra
//! of the two images' luminance. Both images are Hann-windowed first, since a photo is not
//! periodic and its border would otherwise add a spurious cross to its spectrum.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use swatch_core::Tensor;

/// Rec. 709 luminance of a 3-channel image.
fn luminance(t: &Tensor<f32>) -> Vec<f64> {
    let n = t.plane_len();
    (0..n)
        .map(|p| {
            0.2126 * t.data[p] as f64
                + 0.7152 * t.data[n + p] as f64
                + 0.0722 * t.data[2 * n + p] as f64
        })
        .collect()
}

/// Radially averaged log10 power spectrum of a square image's luminance, one value per
/// integer radius from 1 to R/2 (DC excluded).
pub fn radial_log_spectrum(img: &Tensor<f32>) -> Vec<f64> {
    let (h, w) = (img.h, img.w);
    let y = luminance(img);
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let hann = |i: usize, n: usize| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos();
    let mut buf: Vec<Complex<f64>> = (0..h * w)
        .map(|p| Complex::new((y[p] - mean) * hann(p / w, h) * hann(p % w, w), 0.0))
        .collect();
    let mut planner = FftPlanner::new();
    let (fr, fc) = (planner.plan_fft_forward(w), planner.plan_fft_forward(h));
    for row in buf.chunks_mut(w) {
        fr.process(row);
    }
    let mut col = vec![Complex::new(0.0, 0.0); h];
    for x in 0..w {
        for yy in 0..h {
            col[yy] = buf[yy * w + x];
        }
        fc.process(&mut col);
        for yy in 0..h {
            buf[yy * w + x] = col[yy];
        }
    }
    let bins = h.min(w) / 2;
    let mut sum = vec![0.0; bins + 1];
    let mut count = vec![0usize; bins + 1];
    for yy in 0..h {
        for x in 0..w {
            let fy = if yy <= h / 2 {
                yy as f64
            } else {
                yy as f64 - h as f64
            };
            let fx = if x <= w / 2 {
                x as f64
            } else {
                x as f64 - w as f64
            };
            let r = (fy * fy + fx * fx).sqrt().round() as usize;
            if (1..=bins).contains(&r) {
                sum[r] += buf[yy * w + x].norm_sqr() / (h * w) as f64;
                count[r] += 1;
            }
        }
    }
    (1..=bins)
        .map(|r| (sum[r] / count[r].max(1) as f64 + 1e-12).log10())
        .collect()
}

/// Mean absolute difference of the two images' radial log power spectra (same size).
pub fn spectrum_distance(a: &Tensor<f32>, b: &Tensor<f32>) -> f64 {
    let (sa, sb) = (radial_log_spectrum(a), radial_log_spectrum(b));
    sa.iter().zip(&sb).map(|(x, y)| (x - y).abs()).sum::<f64>() / sa.len().max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise(r: usize, seed: u32) -> Tensor<f32> {
        let mut s = seed.wrapping_mul(2654435761).max(1);
        let data = (0..3 * r * r)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s % 1000) as f32 / 1000.0
            })
            .collect();
        Tensor::from_vec(3, r, r, data)
    }

    fn blur(t: &Tensor<f32>) -> Tensor<f32> {
        let mut out = t.clone();
        for c in 0..3 {
            for y in 0..t.h {
                for x in 0..t.w {
                    let mut s = 0.0;
                    for dy in 0..5 {
                        for dx in 0..5 {
                            s += t.at(c, (y + dy + t.h - 2) % t.h, (x + dx + t.w - 2) % t.w);
                        }
                    }
                    out.data[(c * t.h + y) * t.w + x] = s / 25.0;
                }
            }
        }
        out
    }

    #[test]
    fn identical_images_are_at_distance_zero_and_a_blur_is_far() {
        let a = noise(64, 1);
        assert!(spectrum_distance(&a, &a) < 1e-12);
        let other = spectrum_distance(&a, &noise(64, 2));
        let blurred = spectrum_distance(&a, &blur(&a));
        assert!(
            blurred > 5.0 * other,
            "blur {blurred} vs another noise {other}"
        );
    }
}
