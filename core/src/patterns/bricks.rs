//! Bricks and tiles: a height-like map, 0 in the mortar, rising over a bevel to each brick's
//! own level.
//!
//! Rows and columns are whole numbers per tile and odd rows shift by `offset` bricks; brick
//! indices are taken modulo the counts, so a brick cut by the tile edge is the same brick on
//! both sides.

use super::hash::{hash3, smoothstep, unit, wrap};

/// A prepared bricks generator.
#[derive(Clone, Debug)]
pub(crate) struct Bricks {
    rows: i64,
    cols: i64,
    /// Half the mortar width, in tile units.
    half_mortar: f64,
    /// Bevel width, in tile units.
    bevel: f64,
    offset: f64,
    variation: f64,
    seed: u64,
}

impl Bricks {
    /// `params`: rows, cols, mortar, offset, bevel, variation.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let (rows, cols) = (p[0] as i64, p[1] as i64);
        let side = (1.0 / rows as f64).min(1.0 / cols as f64);
        Self {
            rows,
            cols,
            half_mortar: 0.5 * p[2] * side,
            bevel: p[4] * side,
            offset: p[3],
            variation: p[5],
            seed,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let (bw, bh) = (1.0 / self.cols as f64, 1.0 / self.rows as f64);
        let ry = y * self.rows as f64;
        let r = ry.floor();
        let fy = ry - r;
        let r = wrap(r as i64, self.rows);
        let shift = if r % 2 == 1 { self.offset } else { 0.0 };
        let cx = x * self.cols as f64 - shift;
        let c = cx.floor();
        let fx = cx - c;
        let c = wrap(c as i64, self.cols);
        // Distance to the nearest brick edge, in tile units.
        let d = (fx.min(1.0 - fx) * bw).min(fy.min(1.0 - fy) * bh);
        if d <= self.half_mortar {
            return 0.0;
        }
        let level = 1.0 - self.variation * unit(hash3(c, r, self.seed, 0xb1c));
        relief(d, self.half_mortar, self.bevel, level)
    }
}

/// The height of a laid tile at distance `d` from its nearest edge (any unit): 0 in the
/// mortar (`d ≤ half_mortar`), rising over `bevel` to the tile's `level`. Shared by every
/// tile layout so bricks, hexagons, herringbone and planks have the same profile.
pub(crate) fn relief(d: f64, half_mortar: f64, bevel: f64, level: f64) -> f64 {
    if d <= half_mortar {
        return 0.0;
    }
    let rise = if bevel > 0.0 {
        smoothstep(0.0, 1.0, (d - half_mortar) / bevel)
    } else {
        1.0
    };
    // Even a fresh bevel edge stands a little above the mortar, so the edge stays visible.
    level * (0.15 + 0.85 * rise)
}
