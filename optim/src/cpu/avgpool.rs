//! 2×2 average pooling, stride 2 (a trailing odd row or column is dropped, as PyTorch does).
//!
//! Forward: `y[c][i][j] = ¼ Σ_{a,b ∈ {0,1}} x[c][2i + a][2j + b]`.
//! Derivative: `∂L/∂x[c][2i + a][2j + b] = ¼ ∂L/∂y[c][i][j]`, and 0 on a dropped row or column.
//! The backward can also apply the mask of the ReLU that produced `x`, since VGG pools right
//! after a ReLU.

use rayon::prelude::*;
use swatch_core::Real;

/// Output size of the pooling for an input side.
pub fn out_size(n: usize) -> usize {
    n / 2
}

/// Pools `x` (`c × h × w`) into `y` (`c × h/2 × w/2`).
pub fn forward<T: Real>(x: &[T], c: usize, h: usize, w: usize, y: &mut [T]) {
    let (oh, ow) = (out_size(h), out_size(w));
    assert_eq!(x.len(), c * h * w, "pooling input does not match its shape");
    assert_eq!(y.len(), c * oh * ow, "pooling output does not match its shape");
    if oh == 0 || ow == 0 {
        return;
    }
    let q = T::c(0.25);
    y.par_chunks_mut(oh * ow).zip(x.par_chunks(h * w)).for_each(|(yp, xp)| {
        for i in 0..oh {
            let r0 = &xp[2 * i * w..2 * i * w + w];
            let r1 = &xp[(2 * i + 1) * w..(2 * i + 1) * w + w];
            let out = &mut yp[i * ow..(i + 1) * ow];
            for (j, o) in out.iter_mut().enumerate() {
                *o = q * ((r0[2 * j] + r0[2 * j + 1]) + (r1[2 * j] + r1[2 * j + 1]));
            }
        }
    });
}

/// Backward: `dy` (`c × h/2 × w/2`) to `dx` (`c × h × w`), multiplied by `[relu_of > 0]`
/// when `relu_of` (the pooled activation, `c × h × w`) is given.
pub fn backward<T: Real>(dy: &[T], c: usize, h: usize, w: usize, dx: &mut [T], relu_of: Option<&[T]>) {
    let (oh, ow) = (out_size(h), out_size(w));
    assert_eq!(dy.len(), c * oh * ow, "pooling gradient does not match its shape");
    assert_eq!(dx.len(), c * h * w, "pooling input gradient does not match its shape");
    if let Some(a) = relu_of {
        assert_eq!(a.len(), dx.len(), "ReLU mask does not match the pooling input");
    }
    let q = T::c(0.25);
    dx.par_chunks_mut(h * w).enumerate().for_each(|(ch, dp)| {
        let g = &dy[ch * oh * ow..(ch + 1) * oh * ow];
        let mask = relu_of.map(|a| &a[ch * h * w..(ch + 1) * h * w]);
        for y in 0..h {
            let row = &mut dp[y * w..(y + 1) * w];
            let i = y / 2;
            if i >= oh {
                row.fill(T::zero());
                continue;
            }
            let gr = &g[i * ow..(i + 1) * ow];
            for (x, v) in row.iter_mut().enumerate() {
                let j = x / 2;
                *v = if j < ow { q * gr[j] } else { T::zero() };
            }
            if let Some(m) = mask {
                row.iter_mut().zip(&m[y * w..(y + 1) * w]).for_each(|(v, a)| {
                    if *a <= T::zero() {
                        *v = T::zero();
                    }
                });
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_all_entries, rand_vec};

    #[test]
    fn average_pooling_backward_matches_central_finite_differences() {
        for (h, w) in [(4, 6), (5, 3)] {
            let c = 2;
            let x: Vec<f64> = rand_vec(c * h * w, 1, 1.0);
            let n_out = c * out_size(h) * out_size(w);
            let dy: Vec<f64> = rand_vec(n_out, 2, 1.0);
            let f = |x: &[f64]| {
                let mut y = vec![0.0; n_out];
                forward(x, c, h, w, &mut y);
                y.iter().zip(&dy).map(|(a, b)| a * b).sum::<f64>()
            };
            let mut g = vec![0.0; c * h * w];
            backward(&dy, c, h, w, &mut g, None);
            check_all_entries(&f, &x, &g, 1e-8);
        }
    }

    #[test]
    fn average_pooling_averages_each_two_by_two_block() {
        let x = [1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let mut y = [0.0; 2];
        forward(&x, 1, 2, 4, &mut y);
        assert_eq!(y, [(1.0 + 2.0 + 5.0 + 6.0) / 4.0, (3.0 + 4.0 + 7.0 + 8.0) / 4.0]);
    }

    #[test]
    fn masked_backward_zeroes_where_the_relu_was_off() {
        let dy = [4.0f64];
        let a = [1.0, 0.0, 0.5, -1.0];
        let mut dx = [0.0; 4];
        backward(&dy, 1, 2, 2, &mut dx, Some(&a));
        assert_eq!(dx, [1.0, 0.0, 1.0, 0.0]);
    }
}
