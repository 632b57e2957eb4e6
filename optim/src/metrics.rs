//! Quality measures beside the loss.
//!
//! TD scores a flat, blurred material almost as well as the photo itself. The spectrum
//! distance tells them apart: the L1 distance between the radially averaged log power spectra
//! of the two images' luminance. Both images are Hann-windowed first, since a photo is not
//! periodic and its border would otherwise add a spurious cross to its spectrum.

use swatch_core::Tensor;

use crate::spectrum::{RadialBins, log_band_powers, luminance};

/// Radially averaged log10 power spectrum of an image's luminance (Hann-windowed), one value
/// per integer radius from 1 to R/2 (DC excluded).
pub fn radial_log_spectrum(img: &Tensor<f32>) -> Vec<f64> {
    log_band_powers(&luminance(img), &RadialBins::new(img.h, img.w), true)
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
