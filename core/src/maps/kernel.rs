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
    /// Per term, the non-zero second differences of its column factor (see [`Knots`]).
    pub col_knots: Vec<Knots>,
    /// Per term, the non-zero second differences of its row factor.
    pub row_knots: Vec<Knots>,
}

/// A piecewise-linear filter `f` (`size` taps) as its sparse second differences `g`, in f64:
/// `f[j] = Σ_{l ≤ j} (j − l + 1)·g[l]`, so that correlating with `f` costs two running
/// sums and one multiply-add per knot, whatever the filter's length. Bilinear hats and their
/// combinations have at most two knots per breakpoint.
#[derive(Clone, Debug, PartialEq)]
pub struct Knots(pub Vec<(usize, f64)>);

impl Knots {
    /// The second differences of `f` (zero outside it) that are not rounding noise.
    pub fn of(f: &[f64]) -> Self {
        let at = |i: usize, back: usize| -> f64 {
            i.checked_sub(back)
                .and_then(|j| f.get(j))
                .copied()
                .unwrap_or(0.0)
        };
        let max = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // True knots are at least max/size; f64 noise is ~1e-16·max.
        let floor = 1e-9 * max;
        Self(
            (0..f.len() + 2)
                .map(|l| (l, at(l, 0) - 2.0 * at(l, 1) + at(l, 2)))
                .filter(|(_, g)| g.abs() > floor)
                .collect(),
        )
    }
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

/// How a depth-wise kernel is carried to a finer grid.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum KernelRule {
    /// SPEC.md's rule as written: bilinear interpolation of the taps, rescaled. It acts as a
    /// low-pass at the fitted grid's scale, so a map above R0 holds no detail finer than
    /// R0's, whatever its inputs carry (less, measured, than a bicubic enlargement).
    Bilinear,
    /// The bilinear rule plus `α·(δ − b)`: `b` is the bilinear rule's own blur (the resampled
    /// centre tap, unit sum), `α` the kernel's mean response on the fitted grid's Nyquist
    /// boundary. A zero-sum term, so the kernel's sum is kept; where `α` matches the kernel's
    /// response near that Nyquist frequency it also undoes most of the bilinear rule's
    /// attenuation there, and above it the kernel passes the inputs' finer detail at the
    /// gain it had for the finest detail it saw. A delta stays a delta.
    #[default]
    Detail,
}

/// Resamples one `k0 × k0` kernel for rendering at `factor` times its optimised resolution,
/// by SPEC.md's bilinear rule.
pub fn resample(kernel: &[f32], k0: usize, factor: f64) -> Resampled {
    resample_with(kernel, k0, factor, KernelRule::Bilinear)
}

/// [`resample`] under `rule`.
pub fn resample_with(kernel: &[f32], k0: usize, factor: f64, rule: KernelRule) -> Resampled {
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
    let row: Vec<f64> = (0..k0)
        .flat_map(|a| {
            let hat = &hat;
            (0..size).map(move |j| {
                scale
                    * (0..k0)
                        .map(|b| kernel[a * k0 + b] as f64 * hat[b * size + j])
                        .sum::<f64>()
            })
        })
        .collect();
    let mut taps: Vec<f64> = taps.iter().map(|v| v * scale).collect();
    let mut col = hat.clone();
    let mut row = row;
    let mut rank = k0;
    if rule == KernelRule::Detail && r1 > r0 {
        // α: the mean of the kernel's response over the Nyquist boundary of its own grid,
        // which only the centre row's and column's alternating sums contribute to.
        let sign = |i: usize| {
            if (i + r0).is_multiple_of(2) {
                1.0
            } else {
                -1.0
            }
        };
        let centre_row: f64 = (0..k0).map(|b| sign(b) * kernel[r0 * k0 + b] as f64).sum();
        let centre_col: f64 = (0..k0).map(|a| sign(a) * kernel[a * k0 + r0] as f64).sum();
        let mut alpha = 0.5 * (centre_row + centre_col);
        if sum0.abs() <= NEAR_ZERO_SUM * l1 {
            // Kernels without a mean response shrink by the factor under the rule; so does
            // their gain on the finer detail.
            alpha /= factor;
        }
        let blur: Vec<f64> = hat[r0 * size..(r0 + 1) * size].to_vec();
        let norm: f64 = blur.iter().sum();
        let blur: Vec<f64> = blur.iter().map(|v| v / norm).collect();
        let delta: Vec<f64> = (0..size).map(|i| if i == r1 { 1.0 } else { 0.0 }).collect();
        for i in 0..size {
            for j in 0..size {
                taps[i * size + j] += alpha * (delta[i] * delta[j] - blur[i] * blur[j]);
            }
        }
        // −α·blur ⊗ blur shares its column factor with the centre term (blur is the centre
        // hat over its sum), so it joins that term's row factor: one term fewer to filter.
        for (r, b) in row[r0 * size..(r0 + 1) * size].iter_mut().zip(&blur) {
            *r -= alpha * b / norm;
        }
        col.extend_from_slice(&delta);
        row.extend(delta.iter().map(|v| alpha * v));
        rank += 1;
    }
    Resampled {
        size,
        taps: taps.iter().map(|&v| v as f32).collect(),
        col: col.iter().map(|&v| v as f32).collect(),
        row: row.iter().map(|&v| v as f32).collect(),
        rank,
        col_knots: col.chunks(size).map(Knots::of).collect(),
        row_knots: row.chunks(size).map(Knots::of).collect(),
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
    fn knots_rebuild_each_factor_and_stay_few_whatever_the_size() {
        let k = kernel(5);
        let rules = [KernelRule::Bilinear, KernelRule::Detail];
        for (factor, rule) in [1.0, 2.0, 3.3, 8.0, 32.0]
            .into_iter()
            .flat_map(|f| rules.map(|r| (f, r)))
        {
            let r = resample_with(&k, 5, factor, rule);
            for (factors, knots) in [(&r.col, &r.col_knots), (&r.row, &r.row_knots)] {
                for (f, kn) in factors.chunks(r.size).zip(knots) {
                    // A hat has 3 breakpoints, a row factor at most 7: two knots each.
                    assert!(kn.0.len() <= 14, "{} knots at factor {factor}", kn.0.len());
                    // Past the filter's end the knots must rebuild zeros.
                    let padded = f.iter().copied().chain([0.0; 3]);
                    for (j, want) in padded.enumerate() {
                        let got: f64 =
                            kn.0.iter()
                                .filter(|(l, _)| *l <= j)
                                .map(|(l, g)| (j - l + 1) as f64 * g)
                                .sum();
                        assert!((got - want as f64).abs() < 1e-6, "factor {factor} tap {j}");
                    }
                }
            }
        }
    }

    #[test]
    fn separable_factors_rebuild_the_taps_exactly() {
        let k = kernel(4);
        for rule in [KernelRule::Bilinear, KernelRule::Detail] {
            rebuild(&resample_with(&k, 5, 3.3, rule));
        }
    }

    fn rebuild(r: &Resampled) {
        for i in 0..r.size {
            for j in 0..r.size {
                let v: f32 = (0..r.rank)
                    .map(|a| r.col[a * r.size + i] * r.row[a * r.size + j])
                    .sum();
                assert!((v - r.taps[i * r.size + j]).abs() < 1e-5);
            }
        }
    }

    /// The kernel's frequency response at `(fx, fy)` cycles per tap (`size × size` taps).
    fn response(taps: &[f32], size: usize, fx: f64, fy: f64) -> f64 {
        let c = (size / 2) as f64;
        let mut re = 0.0;
        for i in 0..size {
            for j in 0..size {
                let ph = std::f64::consts::TAU * (fx * (j as f64 - c) + fy * (i as f64 - c));
                re += taps[i * size + j] as f64 * ph.cos();
            }
        }
        re
    }

    #[test]
    fn the_detail_rule_keeps_a_delta_a_delta_and_every_sum() {
        let mut delta = vec![0.0f32; 25];
        delta[12] = 1.0;
        for factor in [2.0, 4.0] {
            let r = resample_with(&delta, 5, factor, KernelRule::Detail);
            let c = r.size / 2;
            for (i, v) in r.taps.iter().enumerate() {
                let want = if i == c * r.size + c { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-6, "factor {factor} tap {i}: {v}");
            }
            // Under the bilinear rule the same delta is a blur.
            let b = resample(&delta, 5, factor);
            assert!(b.taps[c * b.size + c] < 0.5);
        }
        for seed in 0..4 {
            let k = kernel(seed);
            let s0: f32 = k.iter().sum();
            let r = resample_with(&k, 5, 2.0, KernelRule::Detail);
            let s1: f32 = r.taps.iter().sum();
            assert!((s0 - s1).abs() < 1e-5, "{s0} vs {s1}");
        }
    }

    #[test]
    fn the_detail_rule_passes_fine_detail_at_the_kernels_nyquist_gain() {
        // A sharpening kernel: strong response at its own Nyquist frequency.
        let mut k = vec![0.0f32; 25];
        k[12] = 3.0;
        for n in [7, 11, 13, 17] {
            k[n] = -0.5;
        }
        let nyquist = response(&k, 5, 0.5, 0.0);
        let (b, d) = (
            resample(&k, 5, 2.0),
            resample_with(&k, 5, 2.0, KernelRule::Detail),
        );
        // Halfway between the old and the new Nyquist frequency (3/8 cycles per new tap).
        let (rb, rd) = (
            response(&b.taps, b.size, 0.375, 0.0),
            response(&d.taps, d.size, 0.375, 0.0),
        );
        assert!(rb.abs() < 0.5 * nyquist.abs(), "bilinear {rb} vs {nyquist}");
        assert!(
            (rd - nyquist).abs() < 0.35 * nyquist.abs(),
            "detail {rd} vs {nyquist}"
        );
        // The mean response (DC) is the original's under both rules.
        assert!((response(&d.taps, d.size, 0.0, 0.0) - response(&k, 5, 0.0, 0.0)).abs() < 1e-5);
    }
}
