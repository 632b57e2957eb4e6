//! Bilinear resizing with align-corners sampling, and its adjoint.
//!
//! Output index `o` of `d` samples the input at `u = o·(n − 1)/(d − 1)` (0 when `d = 1`):
//! `y[o] = (1 − f)·x[⌊u⌋] + f·x[⌊u⌋ + 1]`, `f = u − ⌊u⌋`, applied to rows then columns. The
//! map is linear, `y = R x`, so the gradient is the adjoint: `∂L/∂x = Rᵀ ∂L/∂y`, which
//! scatters each output gradient back onto its two (per axis) taps with the same weights.

use swatch_core::{Real, Tensor};

/// The two taps and the weight of the second, per output sample along one axis.
fn taps(n: usize, d: usize) -> Vec<(usize, usize, f64)> {
    (0..d)
        .map(|o| {
            let u = if d <= 1 || n <= 1 { 0.0 } else { o as f64 * (n - 1) as f64 / (d - 1) as f64 };
            let i0 = (u.floor() as usize).min(n.saturating_sub(1));
            let i1 = (i0 + 1).min(n.saturating_sub(1));
            (i0, i1, u - i0 as f64)
        })
        .collect()
}

/// Resizes every channel of `x` to `d × d`.
pub fn forward<T: Real>(x: &Tensor<T>, d: usize) -> Tensor<T> {
    let (c, h, w) = (x.c, x.h, x.w);
    let mut out = Tensor::zeros(c, d, d);
    if h == 0 || w == 0 {
        return out;
    }
    let (ty, tx) = (taps(h, d), taps(w, d));
    let mut rows = vec![T::zero(); d * w];
    for ch in 0..c {
        let p = x.plane(ch);
        for (o, &(i0, i1, f)) in ty.iter().enumerate() {
            let (a, b) = (T::c(1.0 - f), T::c(f));
            for j in 0..w {
                rows[o * w + j] = a * p[i0 * w + j] + b * p[i1 * w + j];
            }
        }
        let q = out.plane_mut(ch);
        for o in 0..d {
            for (k, &(j0, j1, f)) in tx.iter().enumerate() {
                q[o * d + k] = T::c(1.0 - f) * rows[o * w + j0] + T::c(f) * rows[o * w + j1];
            }
        }
    }
    out
}

/// The adjoint of [`forward`]: maps a `c × d × d` gradient back to `c × h × w`.
pub fn adjoint<T: Real>(dy: &Tensor<T>, h: usize, w: usize) -> Tensor<T> {
    let (c, d) = (dy.c, dy.h);
    assert_eq!(dy.w, d, "resize gradient must be square");
    let mut dx = Tensor::zeros(c, h, w);
    if h == 0 || w == 0 {
        return dx;
    }
    let (ty, tx) = (taps(h, d), taps(w, d));
    let mut rows = vec![T::zero(); d * w];
    for ch in 0..c {
        rows.iter_mut().for_each(|v| *v = T::zero());
        let g = dy.plane(ch);
        for o in 0..d {
            for (k, &(j0, j1, f)) in tx.iter().enumerate() {
                let v = g[o * d + k];
                rows[o * w + j0] += T::c(1.0 - f) * v;
                rows[o * w + j1] += T::c(f) * v;
            }
        }
        let q = dx.plane_mut(ch);
        for (o, &(i0, i1, f)) in ty.iter().enumerate() {
            let (a, b) = (T::c(1.0 - f), T::c(f));
            for j in 0..w {
                q[i0 * w + j] += a * rows[o * w + j];
                q[i1 * w + j] += b * rows[o * w + j];
            }
        }
    }
    dx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_all_entries, rand_tensor};

    #[test]
    fn align_corners_keeps_the_corner_pixels() {
        let x = rand_tensor::<f64>(2, 9, 7, 1);
        let y = forward(&x, 4);
        for ch in 0..2 {
            assert_eq!(y.at(ch, 0, 0), x.at(ch, 0, 0));
            assert_eq!(y.at(ch, 3, 3), x.at(ch, 8, 6));
            assert_eq!(y.at(ch, 0, 3), x.at(ch, 0, 6));
        }
    }

    #[test]
    fn resizing_a_linear_ramp_samples_it_exactly() {
        let (h, w) = (11, 6);
        let x = Tensor::from_vec(1, h, w, (0..h * w).map(|i| (i / w) as f64 * 2.0 + (i % w) as f64).collect());
        let y = forward(&x, 5);
        for o in 0..5 {
            for k in 0..5 {
                let (u, v) = (o as f64 * 10.0 / 4.0, k as f64 * 5.0 / 4.0);
                assert!((y.at(0, o, k) - (2.0 * u + v)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn resize_adjoint_matches_central_finite_differences() {
        let (c, h, w, d) = (2, 7, 5, 3);
        let x = rand_tensor::<f64>(c, h, w, 2);
        let dy = rand_tensor::<f64>(c, d, d, 3);
        let f = |v: &[f64]| {
            let t = Tensor::from_vec(c, h, w, v.to_vec());
            forward(&t, d).data.iter().zip(&dy.data).map(|(a, b)| a * b).sum::<f64>()
        };
        let g = adjoint(&dy, h, w);
        check_all_entries(&f, &x.data, &g.data, 1e-8);
    }
}
