//! Sums and dot products over independent lanes.
//!
//! A plain `iter().sum()` of floats is one dependency chain (each add waits for the last), so
//! the compiler may not vectorise it. Summing into [`LANES`] separate accumulators and adding
//! those at the end lets it use vector registers, and the order is still fixed: the result
//! depends on the data alone, never on the machine or the thread count.

use crate::Real;

/// Accumulators per reduction: two AVX-512 registers of `f32`.
pub const LANES: usize = 32;

/// Adds `a[i]·b[i]` into the lane accumulators `acc` (`i` modulo [`LANES`]).
#[inline]
pub fn dot_into<T: Real>(acc: &mut [T; LANES], a: &[T], b: &[T]) {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut ca = a.chunks_exact(LANES);
    let mut cb = b.chunks_exact(LANES);
    for (x, y) in (&mut ca).zip(&mut cb) {
        for l in 0..LANES {
            acc[l] += x[l] * y[l];
        }
    }
    for (l, (&x, &y)) in ca.remainder().iter().zip(cb.remainder()).enumerate() {
        acc[l] += x * y;
    }
}

/// Adds `a[i]` into the lane accumulators `acc`.
#[inline]
pub fn sum_into<T: Real>(acc: &mut [T; LANES], a: &[T]) {
    let mut ca = a.chunks_exact(LANES);
    for x in &mut ca {
        for l in 0..LANES {
            acc[l] += x[l];
        }
    }
    for (l, &x) in ca.remainder().iter().enumerate() {
        acc[l] += x;
    }
}

/// The total of the lane accumulators, added pairwise.
#[inline]
pub fn total<T: Real>(acc: &[T; LANES]) -> T {
    let mut v = *acc;
    let mut n = LANES;
    while n > 1 {
        n /= 2;
        for l in 0..n {
            let upper = v[l + n];
            v[l] += upper;
        }
    }
    v[0]
}

/// `Σ a[i]·b[i]` over the shorter length.
pub fn dot<T: Real>(a: &[T], b: &[T]) -> T {
    let mut acc = [T::zero(); LANES];
    dot_into(&mut acc, a, b);
    total(&acc)
}

/// `Σ a[i]`.
pub fn sum<T: Real>(a: &[T]) -> T {
    let mut acc = [T::zero(); LANES];
    sum_into(&mut acc, a);
    total(&acc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_and_sum_agree_with_plain_loops_at_every_length() {
        for n in [0usize, 1, 5, 31, 32, 33, 64, 100, 257] {
            let a: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.11).cos() - 0.2).collect();
            let want_dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            let want_sum: f64 = a.iter().sum();
            assert!((dot(&a, &b) - want_dot).abs() < 1e-12, "dot at {n}");
            assert!((sum(&a) - want_sum).abs() < 1e-12, "sum at {n}");
        }
        // Unequal lengths: the shorter one decides.
        assert_eq!(dot(&[1.0f64, 2.0, 3.0], &[1.0, 1.0]), 3.0);
    }
}
