//! Periodic lattice noises (value and gradient) and their fBm sums.
//!
//! A noise with `p` cells across the tile hashes lattice corners modulo `p`, so it is exactly
//! periodic on the unit square whenever `p` is a whole number; fBm octaves multiply `p` by an
//! integer lacunarity, which keeps every octave periodic. Scores are normalised by analytic
//! standard deviations (not by the sampled image), so the output does not depend on resolution.

use super::continuation::Continuation;
use super::hash::{fade, hash3, unit, wrap};

/// Standard deviation of one octave of centred value noise (lattice values uniform in
/// [−½, ½], quintic interpolation), averaged over cell positions. Checked by a test.
pub(crate) const SIGMA_VALUE: f64 = 0.226_191_3;
/// Standard deviation of one octave of gradient noise with unit gradients. Checked by a test.
pub(crate) const SIGMA_GRADIENT: f64 = 0.215_710_8;
/// Mean of |gradient noise| / σ for one octave (measured; ≈ √(2/π) were it Gaussian).
pub(crate) const ABS_MEAN_GRADIENT: f64 = 0.814;
/// Standard deviation of |gradient noise| / σ for one octave (measured).
pub(crate) const ABS_SIGMA_GRADIENT: f64 = 0.575;

/// Sixteen unit gradient directions, 22.5° apart (literals, so no libm is involved).
const GRADIENTS: [(f64, f64); 16] = {
    const C1: f64 = 0.923_879_532_511_286_7;
    const S1: f64 = 0.382_683_432_365_089_8;
    const H: f64 = std::f64::consts::FRAC_1_SQRT_2;
    [
        (1.0, 0.0),
        (C1, S1),
        (H, H),
        (S1, C1),
        (0.0, 1.0),
        (-S1, C1),
        (-H, H),
        (-C1, S1),
        (-1.0, 0.0),
        (-C1, -S1),
        (-H, -H),
        (-S1, -C1),
        (0.0, -1.0),
        (S1, -C1),
        (H, -H),
        (C1, -S1),
    ]
};

/// Which lattice noise an fBm sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Basis {
    /// Interpolated random values.
    Value,
    /// Perlin-style gradients.
    Gradient,
}

impl Basis {
    /// One octave's standard deviation.
    pub(crate) fn sigma(self) -> f64 {
        match self {
            Basis::Value => SIGMA_VALUE,
            Basis::Gradient => SIGMA_GRADIENT,
        }
    }

    /// One octave with `px × py` cells over the tile, centred on 0.
    #[inline]
    pub(crate) fn eval(self, x: f64, y: f64, px: i64, py: i64, seed: u64, salt: u64) -> f64 {
        match self {
            Basis::Value => value_noise(x, y, px, py, seed, salt),
            Basis::Gradient => gradient_noise(x, y, px, py, seed, salt),
        }
    }
}

/// Lattice cell and position inside it along one axis, for `p` cells over the tile.
#[inline]
fn cell(x: f64, p: i64) -> (i64, i64, f64) {
    let fx = x * p as f64;
    let i = fx.floor();
    let t = (fx - i).clamp(0.0, 1.0);
    let i = i as i64;
    (wrap(i, p), wrap(i + 1, p), t)
}

/// Value noise in [−½, ½] with `px × py` cells over the unit tile.
#[inline]
pub(crate) fn value_noise(x: f64, y: f64, px: i64, py: i64, seed: u64, salt: u64) -> f64 {
    let (x0, x1, tx) = cell(x, px);
    let (y0, y1, ty) = cell(y, py);
    let v = |i, j| unit(hash3(i, j, seed, salt)) - 0.5;
    let (sx, sy) = (fade(tx), fade(ty));
    let a = v(x0, y0) + (v(x1, y0) - v(x0, y0)) * sx;
    let b = v(x0, y1) + (v(x1, y1) - v(x0, y1)) * sx;
    a + (b - a) * sy
}

/// Gradient noise (about ±0.8 at most) with `px × py` cells over the unit tile.
#[inline]
pub(crate) fn gradient_noise(x: f64, y: f64, px: i64, py: i64, seed: u64, salt: u64) -> f64 {
    let (x0, x1, tx) = cell(x, px);
    let (y0, y1, ty) = cell(y, py);
    let g = |i, j, dx: f64, dy: f64| {
        let (gx, gy) = GRADIENTS[(hash3(i, j, seed, salt) >> 60) as usize];
        gx * dx + gy * dy
    };
    let (sx, sy) = (fade(tx), fade(ty));
    let a = g(x0, y0, tx, ty) + (g(x1, y0, tx - 1.0, ty) - g(x0, y0, tx, ty)) * sx;
    let b =
        g(x0, y1, tx, ty - 1.0) + (g(x1, y1, tx - 1.0, ty - 1.0) - g(x0, y1, tx, ty - 1.0)) * sx;
    a + (b - a) * sy
}

/// A fractal sum of octaves: `base` cells for the first, ×`lacunarity` each further octave,
/// amplitude ×`persistence`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fbm {
    /// Lattice noise summed.
    pub basis: Basis,
    /// Number of octaves, ≥ 1.
    pub octaves: u32,
    /// Cells across the tile in the first octave.
    pub base: i64,
    /// Integer frequency ratio between octaves.
    pub lacunarity: i64,
    /// Amplitude ratio between octaves.
    pub persistence: f64,
    /// Octaves past `octaves` that continue the series above the grid a material was fitted
    /// at (see `continuation`); they add detail without changing the normalisation.
    pub extra: u32,
}

impl Fbm {
    /// This fBm with the octaves that `cont` adds above a fitted grid (none for `None`).
    pub(crate) fn continued(self, cont: Option<Continuation>) -> Self {
        let top = (1..self.octaves).fold(self.base, |p, _| p.saturating_mul(self.lacunarity));
        let extra = cont.map_or(0, |c| c.extra_octaves(top, self.lacunarity));
        Self { extra, ..self }
    }

    /// √(Σ aᵢ²): the fBm's standard deviation in units of one octave's.
    fn amplitude_norm(&self) -> f64 {
        let mut a = 1.0;
        let mut s = 0.0;
        for _ in 0..self.octaves {
            s += a * a;
            a *= self.persistence;
        }
        s.sqrt()
    }

    /// The fBm as a z-score: about zero mean and unit standard deviation.
    #[inline]
    pub(crate) fn z(&self, x: f64, y: f64, seed: u64) -> f64 {
        let mut sum = 0.0;
        let mut a = 1.0;
        let mut p = self.base;
        for o in 0..self.octaves + self.extra {
            sum += a * self.basis.eval(x, y, p, p, seed, o as u64);
            a *= self.persistence;
            p = p.saturating_mul(self.lacunarity);
        }
        sum / (self.basis.sigma() * self.amplitude_norm())
    }

    /// Plain and turbulent (Σ aᵢ|nᵢ|) sums, both as z-scores.
    pub(crate) fn z_and_turbulence(&self, x: f64, y: f64, seed: u64) -> (f64, f64) {
        let mut sum = 0.0;
        let mut turb = 0.0;
        let mut asum = 0.0;
        let mut a = 1.0;
        let mut p = self.base;
        for o in 0..self.octaves + self.extra {
            let n = self.basis.eval(x, y, p, p, seed, o as u64);
            sum += a * n;
            turb += a * n.abs();
            asum += a;
            a *= self.persistence;
            p = p.saturating_mul(self.lacunarity);
        }
        let s = self.basis.sigma();
        let norm = self.amplitude_norm();
        let z = sum / (s * norm);
        let zt = (turb / s - ABS_MEAN_GRADIENT * asum) / (ABS_SIGMA_GRADIENT * norm);
        (z, zt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Per-position variance of one octave averaged over the cell by midpoint quadrature.
    fn analytic_sigma(basis: Basis) -> f64 {
        let n = 400;
        let mut acc = 0.0;
        for i in 0..n {
            for j in 0..n {
                let (tx, ty) = ((i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64);
                let (sx, sy) = (fade(tx), fade(ty));
                let w = [
                    (1.0 - sx) * (1.0 - sy),
                    sx * (1.0 - sy),
                    (1.0 - sx) * sy,
                    sx * sy,
                ];
                let d2 = [
                    tx * tx + ty * ty,
                    (1.0 - tx).powi(2) + ty * ty,
                    tx * tx + (1.0 - ty).powi(2),
                    (1.0 - tx).powi(2) + (1.0 - ty).powi(2),
                ];
                acc += match basis {
                    // Uniform values on [−½, ½] have variance 1/12.
                    Basis::Value => w.iter().map(|w| w * w).sum::<f64>() / 12.0,
                    // A gradient uniform over a symmetric set of directions: E[(g·d)²] = |d|²/2.
                    Basis::Gradient => w.iter().zip(d2).map(|(w, d)| w * w * d / 2.0).sum(),
                };
            }
        }
        (acc / (n * n) as f64).sqrt()
    }

    fn sample(basis: Basis) -> Vec<f64> {
        let p = 64;
        let n = 512;
        let mut out = Vec::with_capacity(n * n);
        for i in 0..n {
            for j in 0..n {
                let (x, y) = ((j as f64 + 0.37) / n as f64, (i as f64 + 0.61) / n as f64);
                out.push(basis.eval(x, y, p, p, 11, 0));
            }
        }
        out
    }

    fn mean_std(v: &[f64]) -> (f64, f64) {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len() as f64;
        (m, var.sqrt())
    }

    #[test]
    fn normalisation_constants_match_the_analytic_standard_deviations() {
        assert!((analytic_sigma(Basis::Value) - SIGMA_VALUE).abs() < 1e-5);
        assert!((analytic_sigma(Basis::Gradient) - SIGMA_GRADIENT).abs() < 1e-5);
    }

    #[test]
    fn sampled_octaves_have_the_stated_standard_deviation() {
        for basis in [Basis::Value, Basis::Gradient] {
            let (m, s) = mean_std(&sample(basis));
            assert!(m.abs() < 0.02, "{basis:?} mean {m}");
            assert!((s / basis.sigma() - 1.0).abs() < 0.05, "{basis:?} std {s}");
        }
    }

    #[test]
    fn absolute_gradient_noise_has_the_stated_moments() {
        let v: Vec<f64> = sample(Basis::Gradient)
            .iter()
            .map(|n| n.abs() / SIGMA_GRADIENT)
            .collect();
        let (m, s) = mean_std(&v);
        assert!((m - ABS_MEAN_GRADIENT).abs() < 0.03, "mean {m}");
        assert!((s - ABS_SIGMA_GRADIENT).abs() < 0.03, "std {s}");
    }

    #[test]
    fn octaves_are_periodic_in_both_directions() {
        for basis in [Basis::Value, Basis::Gradient] {
            for k in 0..200 {
                let (x, y) = (k as f64 * 0.00731 + 0.013, k as f64 * 0.00419 + 0.201);
                let a = basis.eval(x, y, 7, 5, 3, 1);
                assert!((a - basis.eval(x + 1.0, y, 7, 5, 3, 1)).abs() < 1e-9);
                assert!((a - basis.eval(x, y - 1.0, 7, 5, 3, 1)).abs() < 1e-9);
            }
        }
    }
}
