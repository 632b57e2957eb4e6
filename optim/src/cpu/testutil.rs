//! Helpers shared by the kernel tests.

use rand::{Rng, SeedableRng, rngs::StdRng};
use swatch_core::{Real, Tensor};

/// `n` values uniform in `[−scale, scale]`, from a seed.
pub fn rand_vec<T: Real>(n: usize, seed: u64, scale: f64) -> Vec<T> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| T::c(rng.random_range(-scale..=scale)))
        .collect()
}

/// A tensor of values uniform in `[−1, 1]`.
pub fn rand_tensor<T: Real>(c: usize, h: usize, w: usize, seed: u64) -> Tensor<T> {
    Tensor::from_vec(c, h, w, rand_vec(c * h * w, seed, 1.0))
}

/// An RGB image of values uniform in `[0.5 − spread, 0.5 + spread]` (photos and renders of
/// the loss tests).
pub fn rand_image(h: usize, w: usize, seed: u64, spread: f64) -> Tensor<f64> {
    let v: Vec<f64> = rand_vec(3 * h * w, seed, spread);
    Tensor::from_vec(3, h, w, v.iter().map(|x| 0.5 + x).collect())
}

/// `Σ a·b`.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `max |a − b| / max |b|`: the error relative to the magnitude of the reference.
pub fn max_rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// Checks `grad` (the claimed gradient of `f` at `x`) against central differences along a
/// few random directions: `(f(x + εd) − f(x − εd)) / 2ε ≈ <grad, d>`.
pub fn check_directional(
    f: &dyn Fn(&[f64]) -> f64,
    x: &[f64],
    grad: &[f64],
    dirs: usize,
    seed: u64,
    tol: f64,
) {
    let eps = 1e-6;
    for k in 0..dirs {
        let d: Vec<f64> = rand_vec(x.len(), seed + k as u64, 1.0);
        let xp: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + eps * b).collect();
        let xm: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a - eps * b).collect();
        let fd = (f(&xp) - f(&xm)) / (2.0 * eps);
        let an = dot(grad, &d);
        let err = (fd - an).abs() / fd.abs().max(an.abs()).max(1e-12);
        assert!(
            err < tol,
            "direction {k}: finite difference {fd} vs analytic {an} (rel {err:e})"
        );
    }
}

/// Checks every entry of `grad` against central differences (for tiny inputs).
pub fn check_all_entries(f: &dyn Fn(&[f64]) -> f64, x: &[f64], grad: &[f64], tol: f64) {
    let eps = 1e-6;
    let scale = grad.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
    for i in 0..x.len() {
        let mut xp = x.to_vec();
        let mut xm = x.to_vec();
        xp[i] += eps;
        xm[i] -= eps;
        let fd = (f(&xp) - f(&xm)) / (2.0 * eps);
        let err = (fd - grad[i]).abs() / scale;
        assert!(
            err < tol,
            "entry {i}: finite difference {fd} vs analytic {} (rel {err:e})",
            grad[i]
        );
    }
}
