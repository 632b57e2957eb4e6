//! Perforations: a sheet with round holes on a square or staggered grid (perforated metal,
//! speaker grilles, acoustic panels).
//!
//! The sheet is 1 and a hole 0, with an edge `softness` of the radius wide. A staggered grid
//! shifts every other row by half a hole; its row count is rounded up to an even number so the
//! shift wraps. The seed places the grid (a shift of up to one hole each way), as it places
//! the other kinds' layouts.

use super::hash::{seeded_shift, smoothstep, wrap};

/// A prepared perforated sheet.
#[derive(Clone, Debug)]
pub(crate) struct Perforations {
    cols: i64,
    rows: i64,
    radius: f64,
    soft: f64,
    stagger: bool,
    /// The grid's shift, in hole spacings.
    shift: (f64, f64),
}

impl Perforations {
    /// `params`: cells, radius, stagger, softness.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let cols = p[0] as i64;
        let stagger = p[2] >= 0.5;
        let rows = if stagger { cols + cols % 2 } else { cols };
        Self {
            cols,
            rows,
            radius: p[1],
            soft: p[3] * p[1],
            stagger,
            shift: seeded_shift(seed, 0x9e7),
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        // Distances in hole spacings along x (rows may be a little closer when rounded up).
        let (qx, qy) = (
            x * self.cols as f64 - self.shift.0,
            y * self.rows as f64 - self.shift.1,
        );
        let aspect = self.cols as f64 / self.rows as f64;
        let row = qy.floor() as i64;
        let mut d = f64::INFINITY;
        for j in row - 1..=row + 1 {
            let shift = if self.stagger && wrap(j, self.rows) % 2 == 1 {
                1.0
            } else {
                0.5
            };
            let cx = (qx - shift).round() + shift;
            let dy = (qy - (j as f64 + 0.5)) * aspect;
            d = d.min((qx - cx).hypot(dy));
        }
        let r = self.radius;
        smoothstep(r - 0.5 * self.soft, r + 0.5 * self.soft, d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holes_sit_on_the_grid_and_staggered_rows_shift_by_half() {
        let unshifted = |p: &[f64]| Perforations {
            shift: (0.0, 0.0),
            ..Perforations::new(p, 0)
        };
        let square = unshifted(&[8.0, 0.3, 0.0, 0.0]);
        assert_eq!(square.eval(0.5 / 8.0, 0.5 / 8.0), 0.0);
        assert_eq!(square.eval(1.0 / 8.0, 1.0 / 8.0), 1.0);
        let staggered = unshifted(&[8.0, 0.3, 1.0, 0.0]);
        // Row 1 (odd) has its holes at whole columns.
        assert_eq!(staggered.eval(1.0 / 8.0, 1.5 / 8.0), 0.0);
        assert_eq!(staggered.eval(1.5 / 8.0, 1.5 / 8.0), 1.0);
        // Odd counts round the rows up so the shift wraps.
        assert_eq!(Perforations::new(&[7.0, 0.3, 1.0, 0.0], 0).rows, 8);
    }
}
