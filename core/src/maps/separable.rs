//! Circular-in-x, valid-in-y depth-wise correlation with resampled kernels, through their
//! separable form `K = Σₐ colₐ ⊗ rowₐ` and the knots of each factor ([`Knots`]).
//!
//! Every factor of a resampled kernel is piecewise linear (a bilinear hat, or a combination
//! of hats), so correlating with it is two running sums and a multiply-add per knot: the cost
//! per pixel no longer grows with the kernel, and 8192² maps from a 64² capture (513-tap
//! kernels) cost what 2048² maps from a 512² one do. Running sums are kept in f64: they reach
//! about `width²/2` times the values, and the knots' weights cancel to the f32 result.

use rayon::prelude::*;

use super::kernel::{Knots, Resampled};

/// Same contract as [`crate::prior::depthwise::correlate_rows`], one [`Resampled`] kernel per
/// channel (all of one size).
pub fn correlate_rows(
    input: &[f32],
    c: usize,
    width: usize,
    kernels: &[Resampled],
    bias: &[f32],
) -> Vec<f32> {
    let size = kernels[0].size;
    let rows_in = input.len() / (c * width);
    let rows_out = rows_in + 1 - size;
    let r = size / 2;
    let mut out = vec![0f32; c * rows_out * width];
    out.par_chunks_mut(rows_out * width)
        .enumerate()
        .for_each(|(ch, plane_out)| {
            let plane_in = &input[ch * rows_in * width..(ch + 1) * rows_in * width];
            let kern = &kernels[ch];
            let mut acc = vec![bias[ch] as f64; rows_out * width];
            let terms = (0..kern.rank)
                .filter(|&a| !kern.row_knots[a].0.is_empty() && !kern.col_knots[a].0.is_empty());
            // Each row's double suffix sums once, then one term at a time, so that a channel
            // holds one term's horizontal pass (f32 suffices for its results) and one set of
            // vertical sums, whatever the rank.
            let padded = width + size - 1;
            let stride = padded + size + 2;
            let mut row = vec![0f32; padded];
            let mut lines = vec![0f64; rows_in * stride];
            let start = (width * (r / width + 1) - r) % width;
            for (y, line) in lines.chunks_mut(stride).enumerate() {
                let src = &plane_in[y * width..(y + 1) * width];
                for (p, v) in row.iter_mut().enumerate() {
                    *v = src[(start + p) % width];
                }
                let (mut u, mut t) = (0f64, 0f64);
                for (p, &v) in row.iter().enumerate().rev() {
                    u += v as f64;
                    t += u;
                    line[p] = t;
                }
            }
            let mut out_row = vec![0f64; width];
            let mut horizontal = vec![0f32; rows_in * width];
            let mut sums = vec![0f64; rows_in * width];
            for a in terms {
                for (y, line) in lines.chunks(stride).enumerate() {
                    apply(&kern.row_knots[a], line, &mut out_row);
                    let dst = &mut horizontal[y * width..][..width];
                    for (d, &o) in dst.iter_mut().zip(&out_row) {
                        *d = o as f32;
                    }
                }
                double_suffix_sums(&horizontal, width, &mut sums);
                for (y, orow) in acc.chunks_mut(width).enumerate() {
                    for &(l, g) in &kern.col_knots[a].0 {
                        if y + l < rows_in {
                            for (o, &s) in orow.iter_mut().zip(&sums[(y + l) * width..]) {
                                *o += g * s;
                            }
                        }
                    }
                }
            }
            for (o, a) in plane_out.iter_mut().zip(&acc) {
                *o = *a as f32;
            }
        });
    out
}

/// `out[x] = Σ_(l, g) g · sums[x + l]`: the correlation of the row whose double suffix sums
/// are `sums` (zero past their end) with the filter of `knots`.
fn apply(knots: &Knots, sums: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    for &(l, g) in &knots.0 {
        let n = out.len().min(sums.len().saturating_sub(l));
        for (o, &s) in out[..n].iter_mut().zip(&sums[l..l + n]) {
            *o += g * s;
        }
    }
}

/// Column-wise `T[p] = Σ_{q ≥ p} Σ_{t ≥ q} x[t]` over the rows of `x` (`width` columns).
fn double_suffix_sums(x: &[f32], width: usize, out: &mut [f64]) {
    let rows = x.len() / width;
    let mut u = vec![0f64; width];
    let mut t = vec![0f64; width];
    for p in (0..rows).rev() {
        let src = &x[p * width..(p + 1) * width];
        for (((ui, ti), &v), o) in u
            .iter_mut()
            .zip(t.iter_mut())
            .zip(src)
            .zip(&mut out[p * width..(p + 1) * width])
        {
            *ui += v as f64;
            *ti += *ui;
            *o = *ti;
        }
    }
}
