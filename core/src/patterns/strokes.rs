//! Straight strokes on the torus: fibres (many long, nearly parallel strands) and scratches
//! (fewer, thinner, any direction).
//!
//! Each stroke is a segment whose distance is measured to its nearest periodic copy, so any
//! angle tiles exactly. Strokes longer than [`MAX_PIECE`] are cut into collinear pieces that
//! keep the parent's taper; then a piece's influence radius stays below half a tile and the
//! minimum-image offset is the only copy that can reach a point. Overlaps combine by `max`,
//! which is exact for the pieces and independent of order, so the spatial bins used to find
//! candidate pieces (sized to the resolution) never change a value; bins list the brightest
//! pieces first so a sample stops as soon as no remaining piece could raise it.

use super::hash::{hash3, ipow, next, sin_cos, unit};

/// Longest piece a stroke is cut into, in tile widths.
const MAX_PIECE: f64 = 0.4;

/// One straight piece of a stroke.
#[derive(Clone, Copy, Debug)]
struct Piece {
    cx: f64,
    cy: f64,
    dx: f64,
    dy: f64,
    half_len: f64,
    half_width: f64,
    amp: f64,
    /// Position of the piece centre along its stroke, from the stroke centre.
    s0: f64,
    /// Half the stroke's length.
    stroke_half: f64,
}

/// How a family of strokes is drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StrokeStyle {
    /// Number of strokes.
    pub count: usize,
    /// Mean length, in tile widths.
    pub length: f64,
    /// Full width, in tile widths.
    pub width: f64,
    /// Mean direction, degrees.
    pub angle: f64,
    /// Maximum deviation from the mean direction, degrees.
    pub spread: f64,
    /// Relative length variation: lengths are uniform in `length · [1 − v, 1 + v]`.
    pub length_var: f64,
    /// Smallest stroke brightness (brightness is uniform up to 1).
    pub min_amp: f64,
    /// Exponent of the along-stroke taper `1 − |t|^e`: large keeps strokes even to their ends.
    pub taper: u32,
}

/// Prepared strokes with a bin grid for lookup.
#[derive(Clone, Debug)]
pub(crate) struct Strokes {
    pieces: Vec<Piece>,
    taper: u32,
    grid: usize,
    /// Start of each bin's run in `items` (`grid² + 1` entries).
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Strokes {
    /// Fibres from `params` (density, length, width, angle, spread).
    pub(crate) fn fibres(p: &[f64], seed: u64, res: usize) -> Self {
        let style = StrokeStyle {
            count: p[0] as usize,
            length: p[1],
            width: p[2],
            angle: p[3],
            spread: p[4],
            length_var: 0.5,
            min_amp: 0.35,
            taper: 6,
        };
        Self::new(style, seed, res)
    }

    /// Scratches from `params` (count, length, width, angle, spread).
    pub(crate) fn scratches(p: &[f64], seed: u64, res: usize) -> Self {
        let style = StrokeStyle {
            count: p[0] as usize,
            length: p[1],
            width: p[2],
            angle: p[3],
            spread: p[4],
            length_var: 0.7,
            min_amp: 0.4,
            taper: 2,
        };
        Self::new(style, seed, res)
    }

    /// Places the strokes (a pure function of style and seed) and bins them for sampling at
    /// `res` (which only sizes the bins).
    pub(crate) fn new(style: StrokeStyle, seed: u64, res: usize) -> Self {
        let mut pieces = Vec::new();
        let half_width = 0.5 * style.width;
        for k in 0..style.count {
            let h0 = hash3(k as i64, 0, seed, 0x5c7a);
            let h1 = next(h0);
            let h2 = next(h1);
            let h3 = next(h2);
            let h4 = next(h3);
            let (cx, cy) = (unit(h0), unit(h1));
            let deg = style.angle + style.spread * (2.0 * unit(h2) - 1.0);
            let (dy, dx) = sin_cos(deg * (std::f64::consts::PI / 180.0));
            let len = style.length * (1.0 + style.length_var * (2.0 * unit(h3) - 1.0));
            let amp = style.min_amp + (1.0 - style.min_amp) * unit(h4);
            let n = (len / MAX_PIECE).ceil().max(1.0);
            let piece_len = len / n;
            for i in 0..n as usize {
                let s0 = -0.5 * len + (i as f64 + 0.5) * piece_len;
                pieces.push(Piece {
                    cx: cx + s0 * dx,
                    cy: cy + s0 * dy,
                    dx,
                    dy,
                    half_len: 0.5 * piece_len,
                    half_width,
                    amp,
                    s0,
                    stroke_half: 0.5 * len,
                });
            }
        }
        // About 8 × 8 pixels per bin, between 4 and 512 bins a side.
        let (grid, starts, items) = bin_within_budget(&pieces, (res / 8).clamp(4, 512));
        Self {
            pieces,
            taper: style.taper,
            grid,
            starts,
            items,
        }
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let x = x - x.floor();
        let y = y - y.floor();
        let g = self.grid;
        let bx = ((x * g as f64) as usize).min(g - 1);
        let by = ((y * g as f64) as usize).min(g - 1);
        let b = by * g + bx;
        let mut best: f64 = 0.0;
        for &pi in &self.items[self.starts[b] as usize..self.starts[b + 1] as usize] {
            let p = &self.pieces[pi as usize];
            if p.amp <= best {
                break;
            }
            // Minimum-image offset to the piece centre.
            let mut ox = x - p.cx;
            let mut oy = y - p.cy;
            ox -= ox.round();
            oy -= oy.round();
            let s = ox * p.dx + oy * p.dy;
            let sc = s.clamp(-p.half_len, p.half_len);
            let (px, py) = (ox - sc * p.dx, oy - sc * p.dy);
            let d2 = px * px + py * py;
            let w2 = p.half_width * p.half_width;
            if d2 >= w2 {
                continue;
            }
            let t = ((p.s0 + s) / p.stroke_half).abs();
            if t >= 1.0 {
                continue;
            }
            let taper = 1.0 - ipow(t, self.taper);
            let a = 1.0 - d2 / w2;
            best = best.max(p.amp * a * a * taper);
        }
        best
    }
}

/// Most bin entries we allow, so memory stays bounded at any resolution and stroke count.
const MAX_BIN_ITEMS: usize = 1 << 23;

/// Bins `pieces` on the finest grid of at most `grid` cells a side whose entries fit in
/// [`MAX_BIN_ITEMS`]; returns the grid and its lists.
fn bin_within_budget(pieces: &[Piece], grid: usize) -> (usize, Vec<u32>, Vec<u32>) {
    let mut g = grid;
    loop {
        if let Some((starts, items)) = bin(pieces, g, MAX_BIN_ITEMS) {
            return (g, starts, items);
        }
        if g <= 1 {
            // One bin holds each piece once: pieces.len() entries, bounded by the caller.
            let starts = vec![0, pieces.len() as u32];
            return (1, starts, (0..pieces.len() as u32).collect());
        }
        g /= 2;
    }
}

/// Lists, for every cell of a `grid × grid` bin grid, the pieces that can reach it: cells of
/// the piece's bounding box (padded by one cell against rounding) whose centre lies within
/// the piece's half-width plus the cell's half-diagonal, plus a cell's width of slack (the
/// whole box when that reach is too coarse for the nearest-copy test).
/// Returns `None` if more than `budget` entries would be needed.
fn bin(pieces: &[Piece], grid: usize, budget: usize) -> Option<(Vec<u32>, Vec<u32>)> {
    let g = grid as i64;
    let cell = 1.0 / g as f64;
    let range = |c: f64, e: f64| -> (i64, i64) {
        let lo = ((c - e) * g as f64).floor() as i64 - 1;
        let hi = ((c + e) * g as f64).floor() as i64 + 1;
        if hi - lo + 1 >= g {
            (0, g - 1)
        } else {
            (lo, hi)
        }
    };
    let mut lists: Vec<Vec<u32>> = vec![Vec::new(); grid * grid];
    let mut total = 0usize;
    for (i, p) in pieces.iter().enumerate() {
        let ex = p.half_len * p.dx.abs() + p.half_width;
        let ey = p.half_len * p.dy.abs() + p.half_width;
        let reach = p.half_width + cell * (std::f64::consts::FRAC_1_SQRT_2 + 1.0);
        let (x0, x1) = range(p.cx, ex);
        let (y0, y1) = range(p.cy, ey);
        // The nearest-copy argument below needs the reach to stay under half a tile.
        let filter = p.half_len + reach < 0.5;
        for by in y0..=y1 {
            for bx in x0..=x1 {
                // Distance from the cell centre to the piece's nearest copy.
                let mut ox = (bx as f64 + 0.5) * cell - p.cx;
                let mut oy = (by as f64 + 0.5) * cell - p.cy;
                ox -= ox.round();
                oy -= oy.round();
                let s = (ox * p.dx + oy * p.dy).clamp(-p.half_len, p.half_len);
                let (px, py) = (ox - s * p.dx, oy - s * p.dy);
                if filter && px * px + py * py > reach * reach {
                    continue;
                }
                total += 1;
                if total > budget {
                    return None;
                }
                let (wx, wy) = (bx.rem_euclid(g) as usize, by.rem_euclid(g) as usize);
                lists[wy * grid + wx].push(i as u32);
            }
        }
    }
    let mut starts = Vec::with_capacity(grid * grid + 1);
    let mut items = Vec::with_capacity(total);
    starts.push(0);
    for mut l in lists {
        // Brightest first, so sampling can stop once no remaining piece can beat the max.
        l.sort_by(|&a, &b| {
            pieces[b as usize]
                .amp
                .total_cmp(&pieces[a as usize].amp)
                .then(a.cmp(&b))
        });
        items.extend_from_slice(&l);
        starts.push(items.len() as u32);
    }
    Some((starts, items))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn style() -> StrokeStyle {
        StrokeStyle {
            count: 40,
            length: 0.9,
            width: 0.02,
            angle: 37.0,
            spread: 60.0,
            length_var: 0.3,
            min_amp: 0.5,
            taper: 4,
        }
    }

    #[test]
    fn bin_grid_size_never_changes_a_value() {
        let coarse = Strokes::new(style(), 5, 1);
        let fine = Strokes::new(style(), 5, 4096);
        assert!(coarse.grid != fine.grid);
        let mut hits = 0;
        for k in 0..20_000 {
            let (x, y) = (
                (k as f64 * 0.618_034).fract(),
                (k as f64 * 0.414_214 + 0.1).fract(),
            );
            let (a, b) = (coarse.eval(x, y), fine.eval(x, y));
            assert_eq!(a.to_bits(), b.to_bits());
            hits += (a > 0.0) as usize;
        }
        assert!(
            hits > 100,
            "strokes should cover part of the tile, hit {hits}"
        );
    }

    #[test]
    fn long_strokes_wrap_across_the_tile_edge() {
        let s = Strokes::new(style(), 8, 256);
        for k in 0..2000 {
            let (x, y) = (
                (k as f64 * 0.618_034).fract(),
                (k as f64 * 0.414_214).fract(),
            );
            assert!((s.eval(x, y) - s.eval(x - 1.0, y + 2.0)).abs() < 1e-12);
        }
    }
}
