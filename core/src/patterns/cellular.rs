//! Cellular patterns: Worley noise (F1, F2 − F1) and flat Voronoi crystals.
//!
//! One feature point per lattice cell, placed by hashing the cell index modulo the cell count,
//! so the point set (and every distance to it) is periodic on the tile.

use super::hash::{hash3, next, unit, wrap};

/// Feature points on an `n × n` periodic lattice.
#[derive(Clone, Debug)]
pub(crate) struct Cells {
    n: i64,
    jitter: f64,
    seed: u64,
}

/// The two nearest feature points of a query.
pub(crate) struct Nearest {
    /// Distance to the nearest point, in cell units.
    pub f1: f64,
    /// Distance to the second nearest point, in cell units.
    pub f2: f64,
    /// Hash of the nearest point's (wrapped) cell.
    pub id: u64,
    /// The query minus the nearest point, in cell units (x then y).
    pub offset: (f64, f64),
}

impl Cells {
    /// Points in `n × n` cells, each displaced by up to ±`jitter`/2 cell from its centre.
    pub(crate) fn new(n: i64, jitter: f64, seed: u64) -> Self {
        Self {
            n: n.max(1),
            jitter,
            seed,
        }
    }

    /// The two nearest feature points of (x, y). Searches the 5 × 5 block of cells around the
    /// query, skipping cells whose point box cannot beat the current second distance: with
    /// full jitter a point two cells away can still be among the two nearest.
    pub(crate) fn nearest(&self, x: f64, y: f64) -> Nearest {
        let n = self.n;
        let (qx, qy) = (x * n as f64, y * n as f64);
        let (ix, iy) = (qx.floor() as i64, qy.floor() as i64);
        let lo = 0.5 - 0.5 * self.jitter;
        let hi = 0.5 + 0.5 * self.jitter;
        let mut best = Nearest {
            f1: f64::INFINITY,
            f2: f64::INFINITY,
            id: 0,
            offset: (0.0, 0.0),
        };
        let (mut d1, mut d2) = (f64::INFINITY, f64::INFINITY);
        // Visit the centre cell first, then rings outwards, so pruning bites early.
        for ring in 0..=2i64 {
            for dj in -ring..=ring {
                for di in -ring..=ring {
                    if di.abs().max(dj.abs()) != ring {
                        continue;
                    }
                    let (cx, cy) = (ix + di, iy + dj);
                    let bx = (cx as f64 + lo - qx).max(qx - (cx as f64 + hi)).max(0.0);
                    let by = (cy as f64 + lo - qy).max(qy - (cy as f64 + hi)).max(0.0);
                    if bx * bx + by * by >= d2 {
                        continue;
                    }
                    let h = hash3(wrap(cx, n), wrap(cy, n), self.seed, 0x5eed);
                    let h2 = next(h);
                    let px = cx as f64 + 0.5 + self.jitter * (unit(h) - 0.5);
                    let py = cy as f64 + 0.5 + self.jitter * (unit(h2) - 0.5);
                    let d = (px - qx) * (px - qx) + (py - qy) * (py - qy);
                    if d < d1 {
                        d2 = d1;
                        d1 = d;
                        best.id = next(h2);
                        best.offset = (qx - px, qy - py);
                    } else if d < d2 {
                        d2 = d;
                    }
                }
            }
        }
        best.f1 = d1.sqrt();
        best.f2 = d2.sqrt();
        best
    }
}

/// Worley noise in [0, 1]: mode 0 is F1, mode 1 is F2 − F1.
#[derive(Clone, Debug)]
pub(crate) struct Worley {
    cells: Cells,
    border: bool,
    scale: f64,
}

impl Worley {
    /// `params`: cells, jitter, mode.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let jitter = p[1];
        let border = p[2] >= 0.5;
        // Fixed remaps, not image statistics. F1 ≤ √2/2 on a regular grid; with jitter the
        // largest values grow but stay rare, so 0.71 + 0.25·jitter clips well under 1% of
        // the tile. F2 − F1 is 1 at a regular grid's point and spreads a little with jitter.
        let scale = if border {
            1.0 / (1.0 + 0.1 * jitter)
        } else {
            1.0 / (0.71 + 0.25 * jitter)
        };
        Self {
            cells: Cells::new(p[0] as i64, jitter, seed),
            border,
            scale,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let n = self.cells.nearest(x, y);
        let v = if self.border { n.f2 - n.f1 } else { n.f1 };
        (v * self.scale).clamp(0.0, 1.0)
    }
}

/// Voronoi crystals: the nearest site's random value, flat over its cell.
#[derive(Clone, Debug)]
pub(crate) struct Voronoi {
    cells: Cells,
}

impl Voronoi {
    /// `params`: cells, jitter.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        Self {
            cells: Cells::new(p[0] as i64, p[1], seed),
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        unit(self.cells.nearest(x, y).id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force over every point copy within two tiles.
    fn brute(c: &Cells, x: f64, y: f64) -> (f64, f64) {
        let n = c.n;
        let mut d: Vec<f64> = Vec::new();
        for cy in -2 * n..3 * n {
            for cx in -2 * n..3 * n {
                let h = hash3(wrap(cx, n), wrap(cy, n), c.seed, 0x5eed);
                let px = (cx as f64 + 0.5 + c.jitter * (unit(h) - 0.5)) / n as f64;
                let py = (cy as f64 + 0.5 + c.jitter * (unit(next(h)) - 0.5)) / n as f64;
                d.push(((px - x).powi(2) + (py - y).powi(2)).sqrt() * n as f64);
            }
        }
        d.sort_by(f64::total_cmp);
        (d[0], d[1])
    }

    #[test]
    fn pruned_search_finds_the_true_two_nearest_points() {
        for (n, jitter) in [(1, 1.0), (3, 1.0), (5, 0.5), (4, 0.0)] {
            let c = Cells::new(n, jitter, 9);
            for k in 0..300 {
                let (x, y) = (
                    (k as f64 * 0.618_034).fract(),
                    (k as f64 * 0.414_214).fract(),
                );
                let got = c.nearest(x, y);
                let (f1, f2) = brute(&c, x, y);
                assert!(
                    (got.f1 - f1).abs() < 1e-9 && (got.f2 - f2).abs() < 1e-9,
                    "n={n} k={k}"
                );
            }
        }
    }
}
