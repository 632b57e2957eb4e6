//! Planks and boards: rows of long boards whose end joints fall at random along each row, as
//! floorboards, decking and board-formed concrete are laid.
//!
//! Row and board counts are whole numbers per tile and each row's joints shift by a random
//! fraction of a board (`stagger` of one), so every row wraps; boards are named by row and
//! (wrapped) position, so a board cut by the tile edge is the same board on both sides.

use super::bricks::relief;
use super::hash::{hash3, unit, wrap};

/// A prepared plank layout.
#[derive(Clone, Debug)]
pub(crate) struct Planks {
    rows: i64,
    boards: i64,
    /// Half the gap, in tile units.
    half_gap: f64,
    /// Bevel width, in tile units.
    bevel: f64,
    variation: f64,
    stagger: f64,
    vertical: bool,
    seed: u64,
}

impl Planks {
    /// `params`: rows, boards, gap, bevel, variation, stagger, vertical.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let rows = p[0] as i64;
        let width = 1.0 / rows as f64;
        Self {
            rows,
            boards: p[1] as i64,
            half_gap: 0.5 * p[2] * width,
            bevel: p[3] * width,
            variation: p[4],
            stagger: p[5],
            vertical: p[6] >= 0.5,
            seed,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        // Rows run along x; a vertical layout swaps the axes.
        let (along, across) = if self.vertical { (y, x) } else { (x, y) };
        let ry = across * self.rows as f64;
        let r = ry.floor();
        let fy = ry - r;
        let r = wrap(r as i64, self.rows);
        let shift = self.stagger * unit(hash3(r, 0, self.seed, 0x91a));
        let cx = along * self.boards as f64 - shift;
        let c = cx.floor();
        let fx = cx - c;
        let c = wrap(c as i64, self.boards);
        let (bl, bw) = (1.0 / self.boards as f64, 1.0 / self.rows as f64);
        let d = (fx.min(1.0 - fx) * bl).min(fy.min(1.0 - fy) * bw);
        let level = 1.0 - self.variation * unit(hash3(c, r, self.seed, 0x91b));
        relief(d, self.half_gap, self.bevel, level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joints_differ_between_rows_and_gaps_run_along_rows() {
        let p = Planks::new(&[4.0, 1.0, 0.1, 0.0, 0.0, 1.0, 0.0], 3);
        // Row boundaries are gaps everywhere along the row.
        for k in 0..50 {
            assert_eq!(p.eval(k as f64 / 50.0, 0.25), 0.0);
        }
        // One board per row: exactly one joint per row, at a place of its own.
        let joint = |row: f64| {
            (0..1000)
                .find(|&k| p.eval(k as f64 / 1000.0, (row + 0.5) / 4.0) == 0.0)
                .unwrap_or(usize::MAX)
        };
        let joints: Vec<usize> = (0..4).map(|r| joint(r as f64)).collect();
        assert!(joints.iter().all(|&j| j < 1000), "{joints:?}");
        assert!(joints.windows(2).any(|w| w[0] != w[1]), "{joints:?}");
    }
}
