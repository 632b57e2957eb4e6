//! Tread plate (diamond or checker plate): raised lozenges on a grid, each turned a right
//! angle from its four neighbours, as rolled steel and aluminium floor plate are made.
//!
//! Cell (i, j) holds one lozenge at its centre along +45° when i + j is even and −45° when
//! odd; the cell count is rounded up to an even number so the alternation wraps. A lozenge is
//! the diamond `|u|/a + |v|/b ≤ 1` (u along its axis, v across), raised with a rounded
//! shoulder `softness` of its half-width wide; the plate around it is 0. The seed places the
//! grid (a shift of up to one cell each way).

use super::hash::{seeded_shift, smoothstep, wrap};

const HALF_SQRT2: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// A prepared tread plate.
#[derive(Clone, Debug)]
pub(crate) struct Treadplate {
    cells: i64,
    /// Half length along the axis, in cells.
    a: f64,
    /// Half width across the axis, in cells.
    b: f64,
    soft: f64,
    /// The grid's shift, in cells.
    shift: (f64, f64),
}

impl Treadplate {
    /// `params`: cells, length, width, softness.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let cells = p[0] as i64;
        Self {
            cells: cells + cells % 2,
            // Lengths are fractions of the cell diagonal, √2 cells.
            a: 0.5 * p[1] * std::f64::consts::SQRT_2,
            b: 0.5 * p[2] * std::f64::consts::SQRT_2,
            soft: p[3],
            shift: seeded_shift(seed, 0x7d1),
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let n = self.cells;
        let (qx, qy) = (x * n as f64 - self.shift.0, y * n as f64 - self.shift.1);
        let (i, j) = (qx.floor(), qy.floor());
        let (dx, dy) = (qx - i - 0.5, qy - j - 0.5);
        let even = (wrap(i as i64, n) + wrap(j as i64, n)) % 2 == 0;
        let (u, v) = if even {
            ((dx + dy) * HALF_SQRT2, (dy - dx) * HALF_SQRT2)
        } else {
            ((dx - dy) * HALF_SQRT2, (dx + dy) * HALF_SQRT2)
        };
        // 1 at the centre line, 0 on the outline; the shoulder is the outer `soft` of that.
        let inside = 1.0 - (u.abs() / self.a + v.abs() / self.b);
        if self.soft > 0.0 {
            smoothstep(0.0, self.soft, inside)
        } else if inside > 0.0 {
            1.0
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbouring_lozenges_are_turned_a_right_angle() {
        let t = Treadplate {
            shift: (0.0, 0.0),
            ..Treadplate::new(&[8.0, 0.8, 0.2, 0.0], 0)
        };
        let at = |ci: f64, cj: f64, du: f64, dv: f64| {
            t.eval((ci + 0.5 + du) / 8.0, (cj + 0.5 + dv) / 8.0)
        };
        // Cell (0, 0) runs along +45°: a point out along (1, 1) is raised, along (1, −1) not.
        assert_eq!(at(0.0, 0.0, 0.2, 0.2), 1.0);
        assert_eq!(at(0.0, 0.0, 0.2, -0.2), 0.0);
        // Cell (1, 0) runs along −45°.
        assert_eq!(at(1.0, 0.0, 0.2, -0.2), 1.0);
        assert_eq!(at(1.0, 0.0, 0.2, 0.2), 0.0);
        // Cell corners are plate.
        assert_eq!(at(0.0, 0.0, 0.49, 0.0), 0.0);
        // Odd counts round up so the alternation wraps.
        assert_eq!(Treadplate::new(&[7.0, 0.8, 0.2, 0.0], 0).cells, 8);
    }
}
