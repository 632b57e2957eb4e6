//! Woven fabric: vertical warp threads and horizontal weft threads, interlaced plain (over one,
//! under one) or as a k/k twill.
//!
//! In cell (i, j) the warp is on top when `(i + j) mod 2k < k`; the pattern repeats every 2k
//! threads, so the thread count is rounded up to a multiple of 2k to keep the tile periodic.
//! The value is a height: the top thread bulges across its width and along its float, the
//! thread beneath shows lower in the gaps, and the holes between threads are 0.

use super::hash::{hash3, unit, wrap};

/// A prepared weave generator.
#[derive(Clone, Debug)]
pub(crate) struct Weave {
    n: i64,
    k: i64,
    half_width: f64,
    variation: f64,
    seed: u64,
}

/// Round cross-section of a thread, 1 on its axis and 0 at its edges; `t` is the distance from
/// the axis in units of the thread pitch.
#[inline]
fn across(t: f64, half_width: f64) -> f64 {
    let s = t / half_width;
    if s >= 1.0 { 0.0 } else { (1.0 - s * s).sqrt() }
}

impl Weave {
    /// `params`: threads, twill, width, variation.
    pub(crate) fn new(p: &[f64], seed: u64) -> Self {
        let k = p[1] as i64;
        let period = 2 * k;
        let threads = p[0] as i64;
        let n = (threads + period - 1) / period * period;
        Self {
            n,
            k,
            half_width: 0.5 * p[2],
            variation: p[3],
            seed,
        }
    }

    /// Threads across the tile after rounding to the weave's repeat.
    #[cfg(test)]
    pub(crate) fn threads(&self) -> i64 {
        self.n
    }

    pub(crate) fn eval(&self, x: f64, y: f64) -> f64 {
        let (n, k) = (self.n, self.k);
        let (sx, sy) = (x * n as f64, y * n as f64);
        let (fi, fj) = (sx.floor(), sy.floor());
        let (fx, fy) = (sx - fi, sy - fj);
        let (i, j) = (wrap(fi as i64, n), wrap(fj as i64, n));
        let phase = (i + j) % (2 * k);
        let warp_on_top = phase < k;
        // Position along the current float, 0 → 1 over the k cells it spans.
        let along = if warp_on_top {
            (phase as f64 + fy) / k as f64
        } else {
            ((phase - k) as f64 + fx) / k as f64
        };
        let c = 2.0 * along - 1.0;
        let lift = 1.0 - c * c;
        let warp_level = 1.0 - self.variation * unit(hash3(i, 0, self.seed, 0x3a4));
        let weft_level = 1.0 - self.variation * unit(hash3(0, j, self.seed, 0x3e5));
        let a_warp = across((fx - 0.5).abs(), self.half_width);
        let a_weft = across((fy - 0.5).abs(), self.half_width);
        // Heights of both threads; each is continuous and 0 at its edges, and a thread's top
        // and under heights meet at its float ends, so their max is continuous too.
        let (warp_h, weft_h) = if warp_on_top {
            (a_warp * (0.45 + 0.55 * lift), a_weft * 0.45)
        } else {
            (a_warp * 0.45, a_weft * (0.45 + 0.55 * lift))
        };
        (warp_level * warp_h).max(weft_level * weft_h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_counts_round_up_to_the_weave_repeat() {
        assert_eq!(Weave::new(&[5.0, 2.0, 0.8, 0.0], 0).threads(), 8);
        assert_eq!(Weave::new(&[8.0, 2.0, 0.8, 0.0], 0).threads(), 8);
        assert_eq!(Weave::new(&[3.0, 1.0, 0.8, 0.0], 0).threads(), 4);
    }

    #[test]
    fn plain_weave_alternates_which_thread_is_on_top() {
        let w = Weave::new(&[4.0, 1.0, 0.8, 0.0], 0);
        // Cell centres: the top thread's axis is at full height there.
        let at = |i: usize, j: usize| w.eval((i as f64 + 0.5) / 4.0, (j as f64 + 0.5) / 4.0);
        for i in 0..4 {
            for j in 0..4 {
                assert!((at(i, j) - 1.0).abs() < 1e-12);
            }
        }
        // Just off the centre along y, a warp float (on top) keeps its height longer than a
        // weft float, which runs along x.
        let off = |i: usize, j: usize| w.eval((i as f64 + 0.5) / 4.0, (j as f64 + 0.8) / 4.0);
        assert!(off(0, 0) > off(1, 0));
        assert!(off(1, 1) > off(0, 1));
    }
}
