//! Hexagonal tiles: regular hexagons in offset rows, with mortar, bevel and per-tile level.
//!
//! `cells` hexagons across the tile; the row count is the even number nearest to
//! `2·cells/√3` (even, so the half-cell shift of odd rows wraps), which keeps the hexagons'
//! aspect within `(√3/2)/cells` of regular on a square tile (5% at 16 across). Distances are measured in a metric where
//! neighbouring centres are one unit apart, so the distance to a tile's edge is exact:
//! `(d₂² − d₁²)/2` between the nearest and second-nearest centres.

use super::bricks::relief;
use super::hash::{hash3, unit, wrap};

const ROW_STEP: f64 = 0.866_025_403_784_438_6; // √3/2: row spacing of a regular hex lattice

/// A prepared hexagonal tiling.
#[derive(Clone, Debug)]
pub(crate) struct Hexagons {
    cols: i64,
    rows: i64,
    half_mortar: f64,
    bevel: f64,
    variation: f64,
    seed: u64,
}

impl Hexagons {
    /// `params`: cells, mortar, bevel, variation.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let cols = p[0] as i64;
        Self {
            cols,
            rows: rows_for(cols),
            half_mortar: 0.5 * p[1],
            bevel: p[2],
            variation: p[3],
            seed,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let qx = x * self.cols as f64;
        let qy = y * self.rows as f64 * ROW_STEP;
        let row = (y * self.rows as f64).floor() as i64;
        let (mut d1, mut d2, mut id) = (f64::INFINITY, f64::INFINITY, (0, 0));
        for j in row - 1..=row + 1 {
            let shift = if wrap(j, self.rows) % 2 == 1 {
                1.0
            } else {
                0.5
            };
            let cy = (j as f64 + 0.5) * ROW_STEP;
            let near = (qx - shift).round() as i64;
            for i in near - 1..=near + 1 {
                let cx = i as f64 + shift;
                let d = (qx - cx) * (qx - cx) + (qy - cy) * (qy - cy);
                if d < d1 {
                    d2 = d1;
                    d1 = d;
                    id = (i, j);
                } else if d < d2 {
                    d2 = d;
                }
            }
        }
        let edge = 0.5 * (d2 - d1);
        let (i, j) = (wrap(id.0, self.cols), wrap(id.1, self.rows));
        let level = 1.0 - self.variation * unit(hash3(i, j, self.seed, 0x4e8));
        relief(edge, self.half_mortar, self.bevel, level)
    }
}

/// Rows of a tiling with `cols` hexagons across: even, and as close to regular as allowed.
fn rows_for(cols: i64) -> i64 {
    let ideal = cols as f64 / ROW_STEP;
    ((ideal / 2.0).round() as i64 * 2).max(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_even_and_near_regular() {
        for cols in 2..=64 {
            let rows = rows_for(cols);
            assert_eq!(rows % 2, 0);
            let aspect = rows as f64 * ROW_STEP / cols as f64;
            assert!(
                (aspect - 1.0).abs() <= ROW_STEP / cols as f64 + 1e-12,
                "{cols}: {aspect}"
            );
        }
    }

    #[test]
    fn a_centre_is_inside_its_tile_and_the_edge_midpoint_is_mortar() {
        let h = Hexagons::new(&[8.0, 0.1, 0.0, 0.0], 1);
        let rows = h.rows as f64;
        // Centre of the hexagon in row 2, column 3 (even row: shift ½).
        let (x, y) = (3.5 / 8.0, 2.5 / rows);
        assert_eq!(h.eval(x, y), 1.0);
        // Halfway to its right neighbour: on the shared edge.
        assert_eq!(h.eval(4.0 / 8.0, y), 0.0);
    }
}
