//! Mean absolute difference.
//!
//! `L = (1/n) Σ |a_i − b_i|`; derivative `∂L/∂a_i = sign(a_i − b_i) / n`, with sign(0) = 0.

use swatch_core::Real;

/// `(1/n) Σ |a − b|` (0 for empty inputs).
pub fn forward<T: Real>(a: &[T], b: &[T]) -> T {
    assert_eq!(a.len(), b.len(), "L1 operands differ in length");
    if a.is_empty() {
        return T::zero();
    }
    let s: T = a.iter().zip(b).map(|(x, y)| (*x - *y).abs()).sum();
    s / T::c(a.len() as f64)
}

/// `grad = scale · sign(a − b) / n`, the gradient of `scale · forward(a, b)` w.r.t. `a`.
pub fn backward<T: Real>(a: &[T], b: &[T], scale: T, grad: &mut [T]) {
    assert_eq!(a.len(), b.len(), "L1 operands differ in length");
    assert_eq!(grad.len(), a.len(), "L1 gradient differs in length");
    if a.is_empty() {
        return;
    }
    let k = scale / T::c(a.len() as f64);
    for ((g, x), y) in grad.iter_mut().zip(a).zip(b) {
        let d = *x - *y;
        *g = if d > T::zero() {
            k
        } else if d < T::zero() {
            -k
        } else {
            T::zero()
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_all_entries, rand_vec};

    #[test]
    fn l1_backward_matches_central_finite_differences() {
        let a: Vec<f64> = rand_vec(30, 1, 1.0);
        let b: Vec<f64> = rand_vec(30, 2, 1.0);
        let f = |a: &[f64]| 3.0 * forward(a, &b);
        let mut g = vec![0.0; 30];
        backward(&a, &b, 3.0, &mut g);
        check_all_entries(&f, &a, &g, 1e-8);
    }

    #[test]
    fn l1_gradient_is_zero_where_the_operands_agree() {
        let mut g = vec![9.0f64; 3];
        backward(&[1.0, 2.0, 3.0], &[1.0, 0.0, 4.0], 1.0, &mut g);
        assert_eq!(g, vec![0.0, 1.0 / 3.0, -1.0 / 3.0]);
        assert!((forward(&[1.0f64, 2.0, 3.0], &[1.0, 0.0, 4.0]) - 1.0).abs() < 1e-15);
    }
}
