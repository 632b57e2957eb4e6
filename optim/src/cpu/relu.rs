//! ReLU, `y = max(x, 0)`.
//!
//! Derivative: `∂y/∂x = [x > 0]` (taken as 0 at x = 0). Because `y > 0 ⇔ x > 0`, the backward
//! reads the mask from the stored output, so the pre-activation need not be kept. The fast VGG
//! path fuses both directions into the convolution epilogues; these are the stand-alone forms.

use rayon::prelude::*;
use swatch_core::Real;

/// `x ← max(x, 0)`.
pub fn forward_in_place<T: Real>(x: &mut [T]) {
    x.par_chunks_mut(1 << 14).for_each(|c| c.iter_mut().for_each(|v| *v = v.max(T::zero())));
}

/// `grad ← grad · [y > 0]`, where `y` is the ReLU's output.
pub fn backward_in_place<T: Real>(y: &[T], grad: &mut [T]) {
    assert_eq!(y.len(), grad.len(), "ReLU gradient does not match its activation");
    grad.par_chunks_mut(1 << 14).zip(y.par_chunks(1 << 14)).for_each(|(g, y)| {
        g.iter_mut().zip(y).for_each(|(g, y)| {
            if *y <= T::zero() {
                *g = T::zero();
            }
        })
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_all_entries, rand_vec};

    #[test]
    fn relu_backward_matches_central_finite_differences() {
        // Keep entries away from the kink so that the central difference is exact.
        let x: Vec<f64> = rand_vec::<f64>(40, 1, 1.0).iter().map(|v| if v.abs() < 0.1 { 0.5 } else { *v }).collect();
        let dy: Vec<f64> = rand_vec(40, 2, 1.0);
        let f = |x: &[f64]| {
            let mut y = x.to_vec();
            forward_in_place(&mut y);
            y.iter().zip(&dy).map(|(a, b)| a * b).sum::<f64>()
        };
        let mut y = x.clone();
        forward_in_place(&mut y);
        let mut g = dy.clone();
        backward_in_place(&y, &mut g);
        check_all_entries(&f, &x, &g, 1e-8);
    }

    #[test]
    fn relu_gradient_is_zero_at_zero() {
        let mut g = vec![1.0f64, 1.0];
        backward_in_place(&[0.0, 2.0], &mut g);
        assert_eq!(g, vec![0.0, 1.0]);
    }
}
