//! Wood: growth rings plus grain, as on a plain-sawn board.
//!
//! The rings are the level lines of `rings · (v + warp · w(u, v))`, with `v` the across-grain
//! coordinate and `w` a periodic low-frequency noise: since `rings` is whole, `v → v + 1` moves
//! exactly `rings` ring periods, so the rings tile while the warp bends them into arches. The
//! grain is value noise with far more cells across the grain than along it, sampled on the
//! warped coordinate so that it follows the rings.

use super::hash::{derive_seed, fract, smoothstep, to_unit};
use super::noise::{SIGMA_GRADIENT, SIGMA_VALUE, gradient_noise, value_noise};

/// A prepared wood generator.
#[derive(Clone, Debug)]
pub(crate) struct Wood {
    rings: f64,
    warp: f64,
    grain: f64,
    grain_across: i64,
    grain_along: i64,
    vertical: bool,
    seed: u64,
}

impl Wood {
    /// `params`: rings, warp, grain, grain_freq, vertical.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let grain_across = p[3] as i64;
        Self {
            rings: p[0],
            warp: p[1],
            grain: p[2],
            grain_across,
            // Streaks about 24 times longer than wide.
            grain_along: (grain_across / 24).max(1),
            vertical: p[4] >= 0.5,
            seed,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        // `u` runs along the grain, `v` across it.
        let (u, v) = if self.vertical { (y, x) } else { (x, y) };
        let ws = derive_seed(self.seed, 1);
        // Three octaves of gradient noise as a z-score, varying mostly along the grain: a
        // warp that changed fast across it would fold the rings into closed loops.
        let w = (gradient_noise(u, v, 1, 1, ws, 0)
            + 0.35 * gradient_noise(u, v, 2, 1, ws, 1)
            + 0.12 * gradient_noise(u, v, 4, 2, ws, 2))
            / (SIGMA_GRADIENT * (1.0f64 + 0.35 * 0.35 + 0.12 * 0.12).sqrt());
        let vw = v + self.warp * w;
        let p = fract(self.rings * vw);
        // Earlywood is light; latewood a dark band at the end of each ring, back to light at
        // the next ring's start so the profile is continuous.
        let late = smoothstep(0.55, 0.85, p) * (1.0 - smoothstep(0.9, 1.0, p));
        let ring = 1.0 - 0.7 * late;
        let gs = derive_seed(self.seed, 2);
        let (ga, gc) = (self.grain_along, self.grain_across);
        let g = (value_noise(u, vw, ga, gc, gs, 0)
            + 0.5 * value_noise(u, vw, 2 * ga, 2 * gc, gs, 1))
            / (SIGMA_VALUE * 1.25f64.sqrt());
        let g = to_unit(1.3 * g);
        (ring * (1.0 - self.grain * (1.0 - g))).clamp(0.0, 1.0)
    }
}
