//! Seeded integer hashing and a few deterministic maths helpers.
//!
//! Every random choice a generator makes comes from [`hash3`] of integer lattice coordinates
//! (already reduced modulo the lattice period, which is what makes the patterns tile) and the
//! seed. Only IEEE-exact operations (`+ − × ÷ √ floor`) are used on floats so that the same
//! seed gives the same bytes on every platform; trigonometry is our own polynomial.

/// SplitMix64's finaliser: a bijective avalanche mix of 64 bits.
#[inline]
pub(crate) fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Hash of two lattice coordinates, a seed and a salt (which octave, which feature).
#[inline]
pub(crate) fn hash3(ix: i64, iy: i64, seed: u64, salt: u64) -> u64 {
    let mut h = mix64(seed ^ salt.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    h = mix64(h ^ (ix as u64).wrapping_mul(0xd6e8_feb8_6659_fd93));
    mix64(h ^ (iy as u64).wrapping_mul(0xa076_1d64_78bd_642f))
}

/// Uniform in [0, 1) from the top 53 bits of a hash.
#[inline]
pub(crate) fn unit(h: u64) -> f64 {
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A second, independent hash derived from `h` (for several numbers from one lattice point).
#[inline]
pub(crate) fn next(h: u64) -> u64 {
    mix64(h.wrapping_add(0x9e37_79b9_7f4a_7c15))
}

/// A seed derived from `seed` for sub-stream `k`.
pub(crate) fn derive_seed(seed: u64, k: u64) -> u64 {
    mix64(
        seed.wrapping_add(k.wrapping_mul(0x9e37_79b9_7f4a_7c15))
            .wrapping_add(0x632b_e59b_d9b4_e019),
    )
}

/// Where a seed places a regular layout: a shift in [0, 1)² of its cell, so another seed moves
/// the grid without changing it.
pub(crate) fn seeded_shift(seed: u64, salt: u64) -> (f64, f64) {
    let h = hash3(0, 0, seed, salt);
    (unit(h), unit(next(h)))
}

/// `x` modulo the positive period `p`, in `0..p`.
#[inline]
pub(crate) fn wrap(x: i64, p: i64) -> i64 {
    x.rem_euclid(p)
}

/// The fractional part, in [0, 1).
#[inline]
pub(crate) fn fract(x: f64) -> f64 {
    let f = x - x.floor();
    // `x − floor(x)` can round up to exactly 1 for tiny negative x.
    if f >= 1.0 { 0.0 } else { f }
}

/// Quintic fade 6t⁵ − 15t⁴ + 10t³: C² interpolation weight.
#[inline]
pub(crate) fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

/// Hermite smoothstep of `x` between edges `a < b`.
#[inline]
pub(crate) fn smoothstep(a: f64, b: f64, x: f64) -> f64 {
    if b <= a {
        return if x < a { 0.0 } else { 1.0 };
    }
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A smooth saturating map of ℝ onto (−1, 1): `z / √(1 + z²)`.
#[inline]
pub(crate) fn soft_sat(z: f64) -> f64 {
    z / (1.0 + z * z).sqrt()
}

/// Maps a roughly standard-normal score to [0, 1]; close to the normal CDF for |z| ≤ 1.5, so
/// noise fills the range fairly evenly without hard clipping.
#[inline]
pub(crate) fn to_unit(z: f64) -> f64 {
    (0.5 + 0.5 * soft_sat(z)).clamp(0.0, 1.0)
}

/// `x` to a small whole power by repeated multiplication (`powi` may round differently from
/// one platform to another).
#[inline]
pub(crate) fn ipow(x: f64, n: u32) -> f64 {
    let mut r = 1.0;
    for _ in 0..n {
        r *= x;
    }
    r
}

/// Sine and cosine of `x` (radians) by range reduction and Taylor polynomials; error below
/// 1e-13, and bit-identical on every platform (unlike the libm calls).
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    use std::f64::consts::FRAC_PI_2;
    let k = (x / FRAC_PI_2).round();
    let r = x - k * FRAC_PI_2;
    let r2 = r * r;
    // Horner forms of the Taylor series up to r¹⁵ and r¹⁴; |r| ≤ π/4.
    let s = r
        * (1.0
            - r2 / 6.0
                * (1.0
                    - r2 / 20.0
                        * (1.0
                            - r2 / 42.0
                                * (1.0
                                    - r2 / 72.0
                                        * (1.0
                                            - r2 / 110.0
                                                * (1.0 - r2 / 156.0 * (1.0 - r2 / 210.0)))))));
    let c = 1.0
        - r2 / 2.0
            * (1.0
                - r2 / 12.0
                    * (1.0
                        - r2 / 30.0
                            * (1.0
                                - r2 / 56.0
                                    * (1.0
                                        - r2 / 90.0 * (1.0 - r2 / 132.0 * (1.0 - r2 / 182.0))))));
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_matches_the_standard_library() {
        for i in -2000..2000 {
            let x = i as f64 * 0.0137;
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() < 1e-12, "sin({x})");
            assert!((c - x.cos()).abs() < 1e-12, "cos({x})");
        }
    }

    #[test]
    fn unit_values_are_in_the_half_open_unit_interval_and_spread() {
        let mut lo: f64 = 1.0;
        let mut hi: f64 = 0.0;
        for i in 0..10_000 {
            let u = unit(hash3(i, -i, 7, 1));
            assert!((0.0..1.0).contains(&u));
            lo = lo.min(u);
            hi = hi.max(u);
        }
        assert!(lo < 0.01 && hi > 0.99);
    }

    #[test]
    fn hash_depends_on_every_input() {
        let h = hash3(3, 4, 5, 6);
        assert_ne!(h, hash3(4, 4, 5, 6));
        assert_ne!(h, hash3(3, 5, 5, 6));
        assert_ne!(h, hash3(3, 4, 6, 6));
        assert_ne!(h, hash3(3, 4, 5, 7));
        assert_ne!(hash3(1, 2, 0, 0), hash3(2, 1, 0, 0));
    }

    #[test]
    fn fract_stays_below_one() {
        assert_eq!(fract(-1e-300), 0.0);
        assert!((fract(-0.25) - 0.75).abs() < 1e-15);
        assert_eq!(fract(3.0), 0.0);
    }
}
