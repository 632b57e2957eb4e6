//! Element-wise activations of the prior.
//!
//! LeakyReLU(0.2): `y = x` for `x > 0`, else `0.2·x`; `dy/dx = 1` or `0.2` (the kink at 0
//! takes 0.2, as PyTorch does). Since the slope is positive, `sign(y) = sign(x)`, so the
//! backward pass needs only the output.
//! Sigmoid: `y = 1/(1+e^{−x})`, `dy/dx = y·(1−y)`.

use rayon::prelude::*;

use crate::Real;

/// Negative slope of every LeakyReLU in the prior.
pub const LEAKY_SLOPE: f64 = 0.2;

/// LeakyReLU in place.
pub fn leaky_relu<T: Real>(x: &mut [T]) {
    let s = T::c(LEAKY_SLOPE);
    x.par_iter_mut().for_each(|v| {
        if *v <= T::zero() {
            *v *= s;
        }
    });
}

/// Multiplies the incoming gradient by LeakyReLU's derivative, judged from the output `y`.
pub fn leaky_relu_backward<T: Real>(y: &[T], g: &mut [T]) {
    let s = T::c(LEAKY_SLOPE);
    g.par_iter_mut().zip(y).for_each(|(g, &y)| {
        if y <= T::zero() {
            *g *= s;
        }
    });
}

/// Sigmoid in place.
pub fn sigmoid<T: Real>(x: &mut [T]) {
    x.par_iter_mut()
        .for_each(|v| *v = T::one() / (T::one() + (-*v).exp()));
}

/// Multiplies the incoming gradient by the sigmoid's derivative, from the output `y`.
pub fn sigmoid_backward<T: Real>(y: &[T], g: &mut [T]) {
    g.par_iter_mut()
        .zip(y)
        .for_each(|(g, &y)| *g *= y * (T::one() - y));
}
