//! Herringbone: 2:1 bricks laid alternately flat and upright in diagonal staircases.
//!
//! In brick units (short side 1) one staircase holds the flat bricks `H_k = [k, k+2]×[k, k+1]`
//! and the upright ones `V_k = [k, k+1]×[k+1, k+3]`; its copies shifted by multiples of (4, 0)
//! tile the plane (one period, spanned by (1, 1) and (4, 0), has area 4: two bricks). The tile
//! holds `repeats` periods each way, `4·repeats` short sides across; bricks are named by their
//! staircase and step reduced modulo the tile's period, so the pattern wraps.

use super::bricks::relief;
use super::hash::{hash3, unit, wrap};

/// A prepared herringbone layout.
#[derive(Clone, Debug)]
pub(crate) struct Herringbone {
    repeats: i64,
    half_mortar: f64,
    bevel: f64,
    variation: f64,
    seed: u64,
}

/// Which brick of a staircase a point lies in, and its distance to that brick's edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Hit {
    /// Upright (true) or flat.
    pub upright: bool,
    /// Step along the staircase.
    pub step: i64,
    /// Staircase (multiple of (4, 0)).
    pub stair: i64,
    /// Distance to the nearest edge, in short sides.
    pub edge: f64,
}

/// The brick at (x, y) in brick units.
pub(crate) fn locate(x: f64, y: f64) -> Hit {
    let base = ((x - y + 3.0) / 4.0).floor() as i64;
    for stair in [base, base - 1, base + 1] {
        let px = x - 4.0 * stair as f64;
        // Flat brick of step floor(y).
        let k = y.floor();
        if px >= k && px < k + 2.0 {
            let (lx, ly) = (px - k, y - k);
            let edge = lx.min(2.0 - lx).min(ly).min(1.0 - ly);
            return Hit {
                upright: false,
                step: k as i64,
                stair,
                edge,
            };
        }
        // Upright brick of step floor(px).
        let k = px.floor();
        if y >= k + 1.0 && y < k + 3.0 {
            let (lx, ly) = (px - k, y - k - 1.0);
            let edge = lx.min(1.0 - lx).min(ly).min(2.0 - ly);
            return Hit {
                upright: true,
                step: k as i64,
                stair,
                edge,
            };
        }
    }
    // Unreachable for finite input: the staircases cover the plane (tested).
    Hit {
        upright: false,
        step: 0,
        stair: base,
        edge: 0.0,
    }
}

impl Herringbone {
    /// `params`: repeats, mortar, bevel, variation.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        Self {
            repeats: p[0] as i64,
            half_mortar: 0.5 * p[1],
            bevel: p[2],
            variation: p[3],
            seed,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let side = 4.0 * self.repeats as f64;
        let h = locate(x * side, y * side);
        // The tile's period is (4r, 0) = r·(4, 0) and (0, 4r) = 4r·(1, 1) − r·(4, 0): reduce the
        // step modulo 4r, move the staircase to match, then reduce it modulo r.
        let period = 4 * self.repeats;
        let step = wrap(h.step, period);
        let stair = wrap(
            h.stair + (h.step - step) / period * self.repeats,
            self.repeats,
        );
        let level = 1.0
            - self.variation
                * unit(hash3(
                    2 * step + i64::from(h.upright),
                    stair,
                    self.seed,
                    0x4b0,
                ));
        relief(h.edge, self.half_mortar, self.bevel, level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_staircases_cover_the_plane_once() {
        // Every point lies in exactly one brick of one staircase: check the found brick holds
        // it, and that no other staircase's brick does.
        for a in 0..4000 {
            let (x, y) = (
                (a as f64 * 0.618_034).fract() * 24.0 - 12.0,
                (a as f64 * 0.414_214).fract() * 24.0 - 12.0,
            );
            let h = locate(x, y);
            assert!(h.edge > 0.0 || h.edge == 0.0 && (x.fract() == 0.0 || y.fract() == 0.0));
            let mut count = 0;
            for stair in -8..8 {
                let px = x - 4.0 * stair as f64;
                for k in -30..30 {
                    let kf = k as f64;
                    let flat = px >= kf && px < kf + 2.0 && y >= kf && y < kf + 1.0;
                    let up = px >= kf && px < kf + 1.0 && y >= kf + 1.0 && y < kf + 3.0;
                    count += usize::from(flat) + usize::from(up);
                }
            }
            assert_eq!(count, 1, "({x}, {y})");
        }
    }

    #[test]
    fn bricks_are_named_the_same_across_the_tile_edge() {
        let hb = Herringbone::new(&[3.0, 0.0, 0.0, 1.0], 5);
        for a in 0..500 {
            let (x, y) = (
                (a as f64 * 0.618_034).fract(),
                (a as f64 * 0.414_214).fract(),
            );
            let v = hb.eval(x, y);
            assert_eq!(v, hb.eval(x + 1.0, y), "({x}, {y})");
            assert_eq!(v, hb.eval(x, y + 1.0), "({x}, {y})");
            assert_eq!(v, hb.eval(x - 1.0, y - 1.0), "({x}, {y})");
        }
    }
}
