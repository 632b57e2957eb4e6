//! Gram matrix of a feature map.
//!
//! With `F` the `c × n` feature matrix (`n = h·w` pixels) and `s` a scale:
//! `G = s · F Fᵀ / n` (`c × c`).
//! Derivative: `∂L/∂F = (s / n) · (∂L/∂G + (∂L/∂G)ᵀ) · F`.

use swatch_core::Real;

use super::matmul::{Layout, matmul};

/// `g = scale · F Fᵀ / n`, with `f` holding `c × n` values and `g` `c × c`.
pub fn forward<T: Real>(f: &[T], c: usize, n: usize, scale: T, g: &mut [T]) {
    assert_eq!(f.len(), c * n, "Gram input does not match its shape");
    assert_eq!(g.len(), c * c, "Gram output does not match its shape");
    let fl = Layout::row_major(c, n);
    let k = if n == 0 { T::zero() } else { scale / T::c(n as f64) };
    matmul(g, Layout::row_major(c, c), f, fl, f, fl.t(), false, k);
}

/// `df = (scale / n) · (dg + dgᵀ) · F` (or `df +=` that when `accumulate`).
pub fn backward<T: Real>(f: &[T], c: usize, n: usize, scale: T, dg: &[T], df: &mut [T], accumulate: bool) {
    assert_eq!(f.len(), c * n, "Gram input does not match its shape");
    assert_eq!(dg.len(), c * c, "Gram gradient does not match its shape");
    assert_eq!(df.len(), c * n, "Gram input gradient does not match its shape");
    let mut sym = vec![T::zero(); c * c];
    for i in 0..c {
        for j in 0..c {
            sym[i * c + j] = dg[i * c + j] + dg[j * c + i];
        }
    }
    let k = if n == 0 { T::zero() } else { scale / T::c(n as f64) };
    let fl = Layout::row_major(c, n);
    matmul(df, fl, &sym, Layout::row_major(c, c), f, fl, accumulate, k);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_all_entries, rand_vec};

    #[test]
    fn gram_forward_is_the_scaled_feature_product() {
        let (c, n) = (3, 5);
        let f: Vec<f64> = rand_vec(c * n, 1, 1.0);
        let mut g = vec![0.0; c * c];
        forward(&f, c, n, 2.0, &mut g);
        for i in 0..c {
            for j in 0..c {
                let s: f64 = (0..n).map(|t| f[i * n + t] * f[j * n + t]).sum();
                assert!((g[i * c + j] - 2.0 * s / n as f64).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn gram_backward_matches_central_finite_differences() {
        let (c, n) = (4, 6);
        let f: Vec<f64> = rand_vec(c * n, 2, 1.0);
        let dg: Vec<f64> = rand_vec(c * c, 3, 1.0);
        let loss = |f: &[f64]| {
            let mut g = vec![0.0; c * c];
            forward(f, c, n, 0.7, &mut g);
            g.iter().zip(&dg).map(|(a, b)| a * b).sum::<f64>()
        };
        let mut df = vec![0.0; c * n];
        backward(&f, c, n, 0.7, &dg, &mut df, false);
        check_all_entries(&loss, &f, &df, 1e-8);
        // Accumulating adds onto what is there.
        let mut twice = df.clone();
        backward(&f, c, n, 0.7, &dg, &mut twice, true);
        for (a, b) in twice.iter().zip(&df) {
            assert!((a - 2.0 * b).abs() < 1e-12);
        }
    }
}
