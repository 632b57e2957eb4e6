//! 1×1 convolution ("pixconv"): a per-pixel linear map of channels plus bias.
//!
//! Forward: `z[o][p] = b[o] + Σᵢ W[o][i]·x[i][p]`.
//! Backward: `∂L/∂x[i][p] = Σₒ W[o][i]·g[o][p]`, `∂L/∂W[o][i] = Σₚ g[o][p]·x[i][p]`,
//! `∂L/∂b[o] = Σₚ g[o][p]`, with `g = ∂L/∂z`.

use rayon::prelude::*;

use super::lanes;
use crate::Real;

/// Pixels per work item. Fixed (not derived from the thread count) so that reductions are
/// summed in the same order on every machine.
pub(crate) const CHUNK: usize = 4096;

/// Forward pass. `x` is `cin × n`, `w` is `cout × cin`, `b` is `cout`; returns `cout × n`.
pub fn forward<T: Real>(x: &[T], cin: usize, w: &[T], b: &[T], cout: usize) -> Vec<T> {
    let n = x.len() / cin;
    let mut z = vec![T::zero(); cout * n];
    // Work on pixel chunks so each task touches contiguous memory of every channel.
    let chunks = n.div_ceil(CHUNK);
    let parts: Vec<(usize, Vec<T>)> = (0..chunks)
        .into_par_iter()
        .map(|k| {
            let (p0, p1) = (k * CHUNK, ((k + 1) * CHUNK).min(n));
            let m = p1 - p0;
            let mut out = vec![T::zero(); cout * m];
            for o in 0..cout {
                let row = &mut out[o * m..(o + 1) * m];
                row.fill(b[o]);
                for i in 0..cin {
                    let wi = w[o * cin + i];
                    let xs = &x[i * n + p0..i * n + p1];
                    for (r, &xv) in row.iter_mut().zip(xs) {
                        *r += wi * xv;
                    }
                }
            }
            (p0, out)
        })
        .collect();
    for (p0, out) in parts {
        let m = out.len() / cout;
        for o in 0..cout {
            z[o * n + p0..o * n + p0 + m].copy_from_slice(&out[o * m..(o + 1) * m]);
        }
    }
    z
}

/// Gradients of a 1×1 convolution.
pub struct Grads<T> {
    /// `∂L/∂x`, `cin × n` (empty when not asked for).
    pub dx: Vec<T>,
    /// `∂L/∂W`, `cout × cin`.
    pub dw: Vec<T>,
    /// `∂L/∂b`, `cout`.
    pub db: Vec<T>,
}

/// One pixel chunk's share of the gradients: (first pixel, dx, dw, db).
type ChunkGrads<T> = (usize, Vec<T>, Vec<T>, Vec<T>);

/// Backward pass given `g = ∂L/∂z` (`cout × n`). `need_dx` is false for the first layer,
/// whose input is a fixed pattern.
pub fn backward<T: Real>(
    x: &[T],
    cin: usize,
    w: &[T],
    cout: usize,
    g: &[T],
    need_dx: bool,
) -> Grads<T> {
    let n = x.len() / cin;
    let chunks = n.div_ceil(CHUNK);
    let parts: Vec<ChunkGrads<T>> = (0..chunks)
        .into_par_iter()
        .map(|k| {
            let (p0, p1) = (k * CHUNK, ((k + 1) * CHUNK).min(n));
            let m = p1 - p0;
            let mut dw = vec![T::zero(); cout * cin];
            let mut db = vec![T::zero(); cout];
            let mut dx = if need_dx {
                vec![T::zero(); cin * m]
            } else {
                Vec::new()
            };
            for o in 0..cout {
                let gs = &g[o * n + p0..o * n + p1];
                db[o] = lanes::sum(gs);
                for i in 0..cin {
                    let xs = &x[i * n + p0..i * n + p1];
                    dw[o * cin + i] = lanes::dot(gs, xs);
                    if need_dx {
                        let wi = w[o * cin + i];
                        for (d, &gv) in dx[i * m..(i + 1) * m].iter_mut().zip(gs) {
                            *d += wi * gv;
                        }
                    }
                }
            }
            (p0, dx, dw, db)
        })
        .collect();
    let mut out = Grads {
        dx: if need_dx {
            vec![T::zero(); cin * n]
        } else {
            Vec::new()
        },
        dw: vec![T::zero(); cout * cin],
        db: vec![T::zero(); cout],
    };
    // Partial sums are added in chunk order: deterministic whatever the thread count.
    for (p0, dx, dw, db) in parts {
        for (a, b) in out.dw.iter_mut().zip(&dw) {
            *a += *b;
        }
        for (a, b) in out.db.iter_mut().zip(&db) {
            *a += *b;
        }
        if need_dx {
            let m = dx.len() / cin;
            for i in 0..cin {
                out.dx[i * n + p0..i * n + p0 + m].copy_from_slice(&dx[i * m..(i + 1) * m]);
            }
        }
    }
    out
}
