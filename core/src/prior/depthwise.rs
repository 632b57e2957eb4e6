//! Depth-wise k×k convolution ("channelconv") with circular padding.
//!
//! Forward (cross-correlation, as PyTorch's `Conv2d(groups = C, padding_mode = "circular")`),
//! with `r = k/2` and indices taken modulo the plane size:
//! `z[c][y][x] = b[c] + Σ_{u,v} K[c][u][v]·a[c][y+u−r][x+v−r]`.
//! Backward: `∂L/∂a` is the same correlation of `g = ∂L/∂z` with the kernel flipped in both
//! axes; `∂L/∂K[c][u][v] = Σ_{y,x} g[c][y][x]·a[c][y+u−r][x+v−r]`; `∂L/∂b[c] = Σ g[c]`.
//! Circular padding is what makes the material exactly tileable.

use rayon::prelude::*;

use super::lanes::{self, LANES};
use crate::Real;

/// Rows of output computed per work item.
const ROW_BLOCK: usize = 16;

/// Correlates each of `c` channels with its own `k × k` kernel. The input holds
/// `rows_out + k − 1` rows per channel (a vertical halo of `k/2` rows on each side, already
/// in place), `width` columns, and wraps around horizontally. Returns `c × rows_out × width`.
///
/// This "valid in y, circular in x" form serves both whole-plane circular convolution (the
/// halo is the wrapped rows) and banded map synthesis (the halo is the neighbouring band).
pub fn correlate_rows<T: Real>(
    input: &[T],
    c: usize,
    width: usize,
    kernel: &[T],
    k: usize,
    bias: Option<&[T]>,
) -> Vec<T> {
    let rows_in = input.len() / (c * width);
    let rows_out = rows_in + 1 - k;
    let r = k / 2;
    let pw = width + k - 1;
    let mut out = vec![T::zero(); c * rows_out * width];
    out.par_chunks_mut(rows_out * width)
        .enumerate()
        .for_each(|(ch, plane_out)| {
            let plane_in = &input[ch * rows_in * width..(ch + 1) * rows_in * width];
            let kern = &kernel[ch * k * k..(ch + 1) * k * k];
            let b = bias.map_or(T::zero(), |b| b[ch]);
            plane_out
                .par_chunks_mut(ROW_BLOCK * width)
                .enumerate()
                .for_each(|(blk, rows)| {
                    let y0 = blk * ROW_BLOCK;
                    let nrows = rows.len() / width;
                    // Horizontally wrapped copy of the input rows this block reads.
                    let mut padded = vec![T::zero(); (nrows + k - 1) * pw];
                    for (yy, prow) in padded.chunks_mut(pw).enumerate() {
                        wrap_row(&plane_in[(y0 + yy) * width..(y0 + yy + 1) * width], r, prow);
                    }
                    for (yy, orow) in rows.chunks_mut(width).enumerate() {
                        orow.fill(b);
                        for u in 0..k {
                            let prow = &padded[(yy + u) * pw..(yy + u + 1) * pw];
                            for v in 0..k {
                                let wt = kern[u * k + v];
                                for (o, &p) in orow.iter_mut().zip(&prow[v..v + width]) {
                                    *o += wt * p;
                                }
                            }
                        }
                    }
                });
        });
    out
}

/// Fills `out` (`src.len() + 2r` long) with `src` wrapped horizontally by `r` on each side:
/// `out[x] = src[(x − r) mod w]`.
fn wrap_row<T: Real>(src: &[T], r: usize, out: &mut [T]) {
    let w = src.len();
    if r <= w {
        out[..r].copy_from_slice(&src[w - r..]);
        out[r..r + w].copy_from_slice(src);
        out[r + w..].copy_from_slice(&src[..r]);
    } else {
        // A plane narrower than the kernel's reach wraps more than once.
        for (x, p) in out.iter_mut().enumerate() {
            *p = src[(x + w * (r / w + 1) - r) % w];
        }
    }
}

/// Wraps each `h × w` plane vertically by `r` rows on each side (the halo of
/// [`correlate_rows`]).
pub fn wrap_rows<T: Real>(x: &[T], c: usize, h: usize, w: usize, r: usize) -> Vec<T> {
    let hp = h + 2 * r;
    let mut out = Vec::with_capacity(c * hp * w);
    for ch in 0..c {
        let plane = &x[ch * h * w..(ch + 1) * h * w];
        for yy in 0..hp {
            let y = (yy + h * (r / h + 1) - r) % h;
            out.extend_from_slice(&plane[y * w..(y + 1) * w]);
        }
    }
    out
}

/// Whole-plane circular depth-wise convolution: `x` is `c × h × w`, `kernel` is `c × k × k`.
pub fn forward<T: Real>(
    x: &[T],
    c: usize,
    h: usize,
    w: usize,
    kernel: &[T],
    k: usize,
    bias: &[T],
) -> Vec<T> {
    correlate_rows(&wrap_rows(x, c, h, w, k / 2), c, w, kernel, k, Some(bias))
}

/// Gradients of a depth-wise convolution.
pub struct Grads<T> {
    /// `∂L/∂a`, `c × h × w`.
    pub dx: Vec<T>,
    /// `∂L/∂K`, `c × k × k`.
    pub dk: Vec<T>,
    /// `∂L/∂b`, `c`.
    pub db: Vec<T>,
}

/// Backward pass of [`forward`] given `g = ∂L/∂z`.
pub fn backward<T: Real>(
    x: &[T],
    c: usize,
    h: usize,
    w: usize,
    kernel: &[T],
    k: usize,
    g: &[T],
) -> Grads<T> {
    let r = k / 2;
    // ∂L/∂a: correlation with the flipped kernel.
    let mut flipped = vec![T::zero(); kernel.len()];
    for ch in 0..c {
        for u in 0..k {
            for v in 0..k {
                flipped[ch * k * k + u * k + v] =
                    kernel[ch * k * k + (k - 1 - u) * k + (k - 1 - v)];
            }
        }
    }
    let dx = correlate_rows(&wrap_rows(g, c, h, w, r), c, w, &flipped, k, None);

    // ∂L/∂K and ∂L/∂b, one channel per task. The plane is wrapped by r on all sides once,
    // then each tap's sum runs over lanes (fixed order: deterministic).
    let n = h * w;
    let pw = w + k - 1;
    let per_channel: Vec<(Vec<T>, T)> = (0..c)
        .into_par_iter()
        .map(|ch| {
            let plane = &x[ch * n..(ch + 1) * n];
            let gp = &g[ch * n..(ch + 1) * n];
            let mut padded = vec![T::zero(); (h + k - 1) * pw];
            let rows = wrap_rows(plane, 1, h, w, r);
            for (prow, src) in padded.chunks_mut(pw).zip(rows.chunks_exact(w)) {
                wrap_row(src, r, prow);
            }
            let mut acc = vec![[T::zero(); LANES]; k * k];
            for (y, grow) in gp.chunks_exact(w).enumerate() {
                for u in 0..k {
                    let prow = &padded[(y + u) * pw..(y + u + 1) * pw];
                    for v in 0..k {
                        lanes::dot_into(&mut acc[u * k + v], grow, &prow[v..v + w]);
                    }
                }
            }
            let dk = acc.iter().map(lanes::total).collect();
            (dk, lanes::sum(gp))
        })
        .collect();
    let mut dk = Vec::with_capacity(c * k * k);
    let mut db = Vec::with_capacity(c);
    for (k_, b) in per_channel {
        dk.extend(k_);
        db.push(b);
    }
    Grads { dx, dk, db }
}
