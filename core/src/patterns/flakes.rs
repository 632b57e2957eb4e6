//! Flakes (issue 11): a fine Voronoi mosaic whose every cell is a small tilted facet with its
//! own level, the input that lets a fit reproduce the sparkle of metal flakes, glitter and
//! galvanised zinc, thousands of tiny mirrors each catching the flash at its own angle.
//!
//! Inside a cell the value is a plane through the cell's site: `0.5 + ½·(level·l + tilt·t·p)`,
//! with `l` in [−1, 1] and `t` in [0, 1] drawn per cell and `p` the query's offset from the
//! site along the cell's random direction, in cell units and clipped to ±1. Used as height, each
//! cell gets its own normal; used as albedo or roughness, its own shade. Cells left out by
//! `coverage` are flat at ½, so sparse glints on a smooth base are one parameter away.

use super::cellular::Cells;
use super::hash::{next, sin_cos, unit};

/// Offsets beyond this many cells from the site (rare with full jitter) are clipped, so the
/// value stays in [0, 1] without a remap that depends on the sample.
const REACH: f64 = 0.7;

/// A prepared flake mosaic.
#[derive(Clone, Debug)]
pub(crate) struct Flakes {
    cells: Cells,
    tilt: f64,
    level: f64,
    coverage: f64,
}

impl Flakes {
    /// `params`: cells, jitter, tilt, level, coverage.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        Self {
            cells: Cells::new(p[0] as i64, p[1], seed),
            tilt: p[2],
            level: p[3],
            coverage: p[4],
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let n = self.cells.nearest(x, y);
        let h0 = n.id;
        if unit(h0) >= self.coverage {
            return 0.5;
        }
        let h1 = next(h0);
        let h2 = next(h1);
        let h3 = next(h2);
        let (s, c) = sin_cos(std::f64::consts::TAU * unit(h1));
        let along = ((n.offset.0 * c + n.offset.1 * s) / REACH).clamp(-1.0, 1.0);
        let v = 0.5 + 0.5 * (self.level * (2.0 * unit(h2) - 1.0) + self.tilt * unit(h3) * along);
        v.clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_cell_is_a_plane_and_cells_differ() {
        let f = Flakes::new(&[8.0, 0.0, 1.0, 0.0, 1.0], 3);
        // Regular grid (jitter 0): the sites are cell centres. Along a short step inside one
        // cell the value changes linearly, and neighbouring cells have different slopes.
        let slope = |cx: f64, cy: f64| {
            let (x, y) = (cx / 8.0, cy / 8.0);
            let d = 0.01 / 8.0;
            let gx = (f.eval(x + d, y) - f.eval(x - d, y)) / (2.0 * d);
            let gy = (f.eval(x, y + d) - f.eval(x, y - d)) / (2.0 * d);
            let gx2 = (f.eval(x + 2.0 * d, y) - f.eval(x, y)) / (2.0 * d);
            assert!((gx - gx2).abs() < 1e-6 * gx.abs().max(1.0), "not planar");
            (gx, gy)
        };
        let a = slope(2.5, 3.5);
        let b = slope(3.5, 3.5);
        let c = slope(2.5, 4.5);
        assert!(a != b && a != c, "{a:?} {b:?} {c:?}");
        assert!(a.0.hypot(a.1) > 0.0);
    }

    #[test]
    fn coverage_zero_is_flat_and_full_tilt_stays_in_range() {
        let flat = Flakes::new(&[32.0, 1.0, 1.0, 1.0, 0.0], 1);
        let sharp = Flakes::new(&[32.0, 1.0, 1.0, 1.0, 1.0], 1);
        for k in 0..500 {
            let (x, y) = (
                (k as f64 * 0.618_034).fract(),
                (k as f64 * 0.414_214).fract(),
            );
            assert_eq!(flat.eval(x, y), 0.5);
            assert!((0.0..=1.0).contains(&sharp.eval(x, y)));
        }
    }
}
