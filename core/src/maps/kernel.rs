//! The kernel-resampling rule of SPEC.md ("Higher resolutions"): to render at `k = R/R0`
//! times the optimised resolution, each depth-wise kernel of radius `r` becomes one of radius
//! `round(r·k)` whose taps bilinearly interpolate the original taps at scaled offsets, rescaled
//! so that its weights keep their original sum (or, where that sum is near zero, so that its
//! L2 norm becomes the original norm divided by `k`).
//!
//! Bilinear interpolation of a `k0 × k0` grid is a sum of `k0` separable terms, so the
//! resampled kernel also comes as `k0` pairs of 1-D filters for large kernels.

/// A depth-wise kernel after resampling: its full taps and its exact separable factors.
#[derive(Clone, Debug, PartialEq)]
pub struct Resampled {
    /// Side of the new kernel (odd).
    pub size: usize,
    /// `size × size` taps, row-major.
    pub taps: Vec<f32>,
    /// Vertical factors: `rank × size` (row filter for each original kernel row).
    pub col: Vec<f32>,
    /// Horizontal factors: `rank × size`.
    pub row: Vec<f32>,
    /// Number of separable terms (the original kernel's side).
    pub rank: usize,
}

/// Below this fraction of the kernel's L1 norm a sum counts as "near zero".
const NEAR_ZERO_SUM: f64 = 1e-2;

/// The triangle (bilinear hat) function.
fn tri(t: f64) -> f64 {
    (1.0 - t.abs()).max(0.0)
}

/// New radius for an original radius `r` at scale factor `factor` (SPEC: 2 → `round(2k)`).
pub fn resampled_radius(r: usize, factor: f64) -> usize {
    ((r as f64 * factor).round() as usize).max(r.min(1))
}

/// Resamples one `k0 × k0` kernel for rendering at `factor` times its optimised resolution.
pub fn resample(kernel: &[f32], k0: usize, factor: f64) -> Resampled {
    let r0 = k0 / 2;
    let r1 = resampled_radius(r0, factor);
    let size = 2 * r1 + 1;
    // Original tap coordinate (0..k0-1) of each new tap.
    let pos = |i: usize| -> f64 {
        if r1 == 0 {
            r0 as f64
        } else {
            (i as f64 - r1 as f64) * r0 as f64 / r1 as f64 + r0 as f64
        }
    };
    // hat[a][i]: weight of original row/column a at new tap i.
    let hat: Vec<f64> = (0..k0)
        .flat_map(|a| (0..size).map(move |i| tri(pos(i) - a as f64)))
        .collect();
    let mut taps = vec![0f64; size * size];
    for a in 0..k0 {
        for b in 0..k0 {
            let w = kernel[a * k0 + b] as f64;
            for i in 0..size {
                let ha = hat[a * size + i];
                if ha == 0.0 {
                    continue;
                }
                for j in 0..size {
                    taps[i * size + j] += w * ha * hat[b * size + j];
                }
            }
        }
    }
    let sum0: f64 = kernel.iter().map(|&v| v as f64).sum();
    let l1: f64 = kernel.iter().map(|&v| (v as f64).abs()).sum();
    let sum1: f64 = taps.iter().sum();
    let scale = if sum0.abs() > NEAR_ZERO_SUM * l1 && sum1.abs() > 0.0 {
        sum0 / sum1
    } else {
        let n0 = kernel
            .iter()
            .map(|&v| (v as f64).powi(2))
            .sum::<f64>()
            .sqrt();
        let n1 = taps.iter().map(|v| v * v).sum::<f64>().sqrt();
        if n1 > 0.0 {
            n0 / factor.max(1e-12) / n1
        } else {
            0.0
        }
    };
    // Separable factors: K' = scale · Σ_a hat_a ⊗ (Σ_b w[a][b] hat_b).
    let mut row = vec![0f32; k0 * size];
    for a in 0..k0 {
        for j in 0..size {
            let v: f64 = (0..k0)
                .map(|b| kernel[a * k0 + b] as f64 * hat[b * size + j])
                .sum();
            row[a * size + j] = (v * scale) as f32;
        }
    }
    Resampled {
        size,
        taps: taps.iter().map(|v| (v * scale) as f32).collect(),
        col: hat.iter().map(|&v| v as f32).collect(),
        row,
        rank: k0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kernel(seed: u32) -> Vec<f32> {
        (0..25)
            .map(|i| (((i * 7 + seed * 13) % 11) as f32 - 4.0) / 10.0)
            .collect()
    }

    #[test]
    fn factor_one_leaves_the_kernel_unchanged() {
        let k = kernel(1);
        let r = resample(&k, 5, 1.0);
        assert_eq!(r.size, 5);
        for (a, b) in r.taps.iter().zip(&k) {
            assert!((a - b).abs() < 1e-6);
        }
    }

    #[test]
    fn doubling_gives_nine_taps_with_the_original_sum_and_interpolated_values() {
        let k = kernel(2);
        let r = resample(&k, 5, 2.0);
        assert_eq!(r.size, 9);
        let s0: f32 = k.iter().sum();
        let s1: f32 = r.taps.iter().sum();
        assert!((s0 - s1).abs() < 1e-5, "{s0} vs {s1}");
        // Even taps of the new kernel sit exactly on original taps (up to the global scale).
        let big = (0..25)
            .max_by(|&a, &b| k[a].abs().total_cmp(&k[b].abs()))
            .unwrap_or(0);
        let scale = r.taps[(2 * (big / 5)) * 9 + 2 * (big % 5)] / k[big];
        for a in 0..5 {
            for b in 0..5 {
                let v = r.taps[(2 * a) * 9 + 2 * b];
                assert!((v - k[a * 5 + b] * scale).abs() < 1e-5);
            }
        }
        // Odd taps between two original taps are their average (times the scale).
        let mid = r.taps[9];
        assert!((mid - 0.5 * (k[0] + k[5]) * scale).abs() < 1e-5);
    }

    #[test]
    fn zero_sum_kernels_keep_their_norm_divided_by_the_factor() {
        let mut k = kernel(3);
        let mean: f32 = k.iter().sum::<f32>() / 25.0;
        k.iter_mut().for_each(|v| *v -= mean);
        let r = resample(&k, 5, 4.0);
        assert_eq!(r.size, 17);
        let n0 = k.iter().map(|v| v * v).sum::<f32>().sqrt();
        let n1 = r.taps.iter().map(|v| v * v).sum::<f32>().sqrt();
        assert!((n1 - n0 / 4.0).abs() < 1e-5 * n0);
    }

    #[test]
    fn separable_factors_rebuild_the_taps_exactly() {
        let k = kernel(4);
        let r = resample(&k, 5, 3.3);
        for i in 0..r.size {
            for j in 0..r.size {
                let v: f32 = (0..r.rank)
                    .map(|a| r.col[a * r.size + i] * r.row[a * r.size + j])
                    .sum();
                assert!((v - r.taps[i * r.size + j]).abs() < 1e-5);
            }
        }
    }
}
