//! Detail finer than a grid: the share of a plane's variance at frequencies a coarser grid
//! cannot hold, the measure behind issue 12's "detail above 256²" (maps rendered above the
//! optimised resolution against a bicubic enlargement and against the photo).

use image::imageops::FilterType;
use image::{ImageBuffer, Luma};

use crate::Tensor;
use crate::patterns::{hann_windowed, power_2d};

/// Share of the variance of `plane` (`r × r`, row-major) at frequencies outside the square
/// passband of a `grid × grid` grid (`|fx|` or `|fy|` above `grid / 2` cycles across the
/// plane), in [0, 1]. The plane is Hann-windowed first so that a photo, which does not tile,
/// is measured like a map that does (its edges would add a cross of power at every
/// frequency). 0 for a flat plane.
pub fn share_above(plane: &[f64], r: usize, grid: usize) -> f64 {
    if r == 0 || plane.len() != r * r {
        return 0.0;
    }
    let power = power_2d(&hann_windowed(plane, r), r);
    let limit = grid as f64 / 2.0;
    let freq = |i: usize| crate::patterns::signed_frequency(i, r).abs();
    let (mut above, mut total) = (0.0, 0.0);
    for (i, p) in power.iter().enumerate().skip(1) {
        total += p;
        if freq(i % r) > limit || freq(i / r) > limit {
            above += p;
        }
    }
    if total > 0.0 { above / total } else { 0.0 }
}

/// Rec. 709 luminance of channels `first..first + 3` of `t`, one plane.
pub fn luminance(t: &Tensor<f32>, first: usize) -> Vec<f64> {
    let n = t.h * t.w;
    let at = |c: usize, i: usize| t.data[(first + c) * n + i] as f64;
    (0..n)
        .map(|i| 0.2126 * at(0, i) + 0.7152 * at(1, i) + 0.0722 * at(2, i))
        .collect()
}

/// Channel `c` of `t` as one plane.
pub fn channel(t: &Tensor<f32>, c: usize) -> Vec<f64> {
    let n = t.h * t.w;
    t.data[c * n..(c + 1) * n]
        .iter()
        .map(|&v| v as f64)
        .collect()
}

/// A square plane enlarged from `r × r` to `size × size` by bicubic (Catmull-Rom)
/// interpolation: what an image editor's "enlarge" gives, the baseline that synthesis above
/// the optimised resolution has to beat.
pub fn bicubic(plane: &[f64], r: usize, size: usize) -> Vec<f64> {
    let side = r as u32;
    let img: ImageBuffer<Luma<f32>, Vec<f32>> = ImageBuffer::from_fn(side, side, |x, y| {
        Luma([plane[y as usize * r + x as usize] as f32])
    });
    let big = image::imageops::resize(&img, size as u32, size as u32, FilterType::CatmullRom);
    big.into_raw().into_iter().map(f64::from).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plane of one cosine with `k` cycles across along x.
    fn cosine(r: usize, k: usize) -> Vec<f64> {
        (0..r * r)
            .map(|i| (std::f64::consts::TAU * k as f64 * (i % r) as f64 / r as f64).cos())
            .collect()
    }

    #[test]
    fn a_cosine_is_all_above_or_all_below_a_grid() {
        let r = 64;
        assert!(share_above(&cosine(r, 4), r, 16) < 0.01);
        assert!(share_above(&cosine(r, 20), r, 16) > 0.99);
        let mix: Vec<f64> = cosine(r, 4)
            .iter()
            .zip(cosine(r, 20))
            .map(|(a, b)| a + b)
            .collect();
        let s = share_above(&mix, r, 16);
        assert!((s - 0.5).abs() < 0.02, "{s}");
        assert!(share_above(&vec![0.3; r * r], r, 16) < 1e-9);
    }

    #[test]
    fn a_bicubic_enlargement_adds_little_above_the_source_grid() {
        let r = 32;
        let noise: Vec<f64> = (0..r * r)
            .map(|i| ((i as f64 * 12.9898).sin() * 43758.5453).fract())
            .collect();
        let big = bicubic(&noise, r, 2 * r);
        assert_eq!(big.len(), 4 * r * r);
        let s = share_above(&big, 2 * r, r);
        assert!(s > 0.0 && s < 0.1, "{s}");
        // White noise itself has three quarters of its power outside a half-size grid.
        let white: Vec<f64> = (0..4 * r * r)
            .map(|i| ((i as f64 * 78.233).sin() * 43758.5453).fract())
            .collect();
        assert!(share_above(&white, 2 * r, r) > 0.6);
    }
}
