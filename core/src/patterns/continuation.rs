//! Detail above the fitted resolution (issue 12, item 6): when a material fitted at `R0` is
//! rendered at `R > R0`, the noises whose series reaches past the `R0` grid's Nyquist frequency
//! continue it up to the output's, so the larger map carries finer detail of the same kind
//! instead of the fitted grid's detail, enlarged.
//!
//! Only what the fitted grid could not show is added: a series continues when its next octave
//! (band) would lie above `R0 / 2` cells across the tile, and at `R ≤ R0` nothing changes. The
//! added terms keep the series' own law (an fBm's persistence; a fitted spectrum's slope over
//! its last visible bands) and leave its normalisation alone, so the coarse content of the
//! map is the one that was fitted.

/// Rendering at `res` a material fitted at `fitted` (both in pixels across the tile).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Continuation {
    /// Resolution the material's prior was fitted at (R0).
    pub fitted: usize,
    /// Resolution the inputs are sampled at.
    pub res: usize,
}

/// At most this many octaves or bands are added (4096 cells from 16 is eight octaves).
const MAX_EXTRA: usize = 16;

/// Bands of the spectral noise are half an octave apart.
const BAND_STEP: f64 = std::f64::consts::SQRT_2;

/// Last bands below the fitted Nyquist whose weights give the continued spectrum's slope.
const SLOPE_BANDS: usize = 3;

/// The steepest and the flattest slopes (d ln weight / d ln cells) a continued spectrum takes.
const SLOPE_RANGE: (f64, f64) = (-4.0, 0.0);

impl Continuation {
    /// A continuation to `res`, or `None` where `res` does not exceed `fitted`.
    pub fn new(fitted: usize, res: usize) -> Option<Self> {
        (fitted > 0 && res > fitted).then_some(Self { fitted, res })
    }

    /// Nyquist frequency of the fitted grid, in cycles across the tile.
    fn fitted_nyquist(&self) -> f64 {
        self.fitted as f64 / 2.0
    }

    /// Nyquist frequency of the output grid.
    fn nyquist(&self) -> f64 {
        self.res as f64 / 2.0
    }

    /// Octaves to add to an fBm whose last octave has `top` cells and whose octaves step by
    /// `lacunarity`: none unless the next octave would be above the fitted Nyquist, then every
    /// further octave up to the output's Nyquist.
    pub(crate) fn extra_octaves(&self, top: i64, lacunarity: i64) -> u32 {
        if lacunarity < 2 || top < 1 {
            return 0;
        }
        let mut cells = top.saturating_mul(lacunarity) as f64;
        if cells <= self.fitted_nyquist() {
            return 0;
        }
        let mut n = 0;
        while cells <= self.nyquist() && n < MAX_EXTRA {
            n += 1;
            cells *= lacunarity as f64;
        }
        n as u32
    }

    /// Bands to add to a spectral noise with bands `cells` (ascending, half an octave apart)
    /// weighted `weights`: `(cells, weight)` for each band above the last one up to the output's
    /// Nyquist, on the slope (in log weight over log cells) of the last [`SLOPE_BANDS`]
    /// positive weights at or below the fitted Nyquist. None where the series stops below the
    /// fitted Nyquist, or the photo's spectrum had nothing near it (those weights are zero).
    pub(crate) fn extra_bands(&self, cells: &[i64], weights: &[f64]) -> Vec<(i64, f64)> {
        let Some(&last) = cells.last() else {
            return Vec::new();
        };
        let first = last as f64 * BAND_STEP;
        if first <= self.fitted_nyquist() {
            return Vec::new();
        }
        let visible: Vec<(f64, f64)> = cells
            .iter()
            .zip(weights)
            .filter(|(c, _)| **c as f64 <= self.fitted_nyquist())
            .map(|(&c, &a)| (c as f64, a))
            .collect();
        // The top visible band must carry weight: a zero there says the photo is smooth.
        let Some(&(top_cells, top_weight)) = visible.last() else {
            return Vec::new();
        };
        if top_weight <= 0.0 {
            return Vec::new();
        }
        let tail: Vec<(f64, f64)> = visible
            .iter()
            .rev()
            .take(SLOPE_BANDS)
            .filter(|(_, a)| *a > 0.0)
            .map(|&(c, a)| (c.ln(), a.ln()))
            .collect();
        let slope = fit_slope(&tail).clamp(SLOPE_RANGE.0, SLOPE_RANGE.1);
        let mut out = Vec::new();
        let mut c = first;
        while c.round() <= self.nyquist() && out.len() < MAX_EXTRA {
            let weight = top_weight * (c / top_cells).powf(slope);
            out.push((c.round() as i64, weight));
            c *= BAND_STEP;
        }
        out
    }
}

/// Least-squares slope of `(x, y)` points; 0 for fewer than two distinct `x`.
fn fit_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    if points.len() < 2 {
        return 0.0;
    }
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx <= 1e-12 { 0.0 } else { sxy / sxx }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Tensor;
    use crate::maps::detail::share_above;
    use crate::maps::downsample;
    use crate::patterns::{
        BAND_CELLS, ImageInputs, PatternKind, PatternSpec, generate_inputs, generate_inputs_fitted,
    };

    #[test]
    fn nothing_is_continued_at_or_below_the_fitted_resolution() {
        assert_eq!(Continuation::new(256, 256), None);
        assert_eq!(Continuation::new(256, 128), None);
        assert!(Continuation::new(256, 512).is_some());
    }

    #[test]
    fn an_fbm_continues_only_when_its_next_octave_is_above_the_fitted_nyquist() {
        let c = Continuation::new(256, 1024).unwrap();
        // 2..64 cells: the next octave (128) is still on the fitted grid.
        assert_eq!(c.extra_octaves(64, 2), 0);
        // 2..128 cells: 256 and 512 are added (1024 is above the output's Nyquist).
        assert_eq!(c.extra_octaves(128, 2), 2);
        assert_eq!(c.extra_octaves(128, 4), 1);
    }

    #[test]
    fn a_spectrum_continues_on_the_slope_of_its_last_visible_bands() {
        let cells = [32i64, 45, 64, 91, 128];
        // Weights falling as cells^-1.
        let weights: Vec<f64> = cells.iter().map(|&c| 32.0 / c as f64).collect();
        let c = Continuation::new(256, 1024).unwrap();
        let extra = c.extra_bands(&cells, &weights);
        let got: Vec<i64> = extra.iter().map(|e| e.0).collect();
        assert_eq!(got, vec![181, 256, 362, 512]);
        for (cells, w) in extra {
            assert!((w - 32.0 / cells as f64).abs() < 1e-3 * w, "{cells}: {w}");
        }
    }

    #[test]
    fn a_smooth_photo_adds_no_bands_and_rising_weights_do_not_grow() {
        let cells = [32i64, 45, 64, 91, 128];
        let c = Continuation::new(256, 512).unwrap();
        assert!(c.extra_bands(&cells, &[1.0, 0.5, 0.2, 0.1, 0.0]).is_empty());
        let rising = c.extra_bands(&cells, &[0.1, 0.2, 0.4, 0.8, 1.0]);
        assert_eq!(rising.len(), 2);
        assert!(rising.iter().all(|(_, w)| (*w - 1.0).abs() < 1e-12));
        // Fitted at 512 (Nyquist 256), 128 is not the series' end as the grid saw it.
        let c = Continuation::new(512, 2048).unwrap();
        assert!(c.extra_bands(&cells, &[1.0; 5]).is_empty());
    }

    /// A fitted-looking spectrum (weights falling towards fine bands) and a fine fBm.
    fn fine_noises() -> Vec<PatternSpec> {
        let weights: Vec<f32> = BAND_CELLS
            .iter()
            .map(|&c| (16.0 / c as f32).sqrt().min(1.0))
            .collect();
        vec![
            PatternSpec::Procedural {
                kind: PatternKind::Spectrum,
                params: weights,
                seed: 3,
            },
            PatternSpec::Procedural {
                kind: PatternKind::Fbm,
                // 8 octaves from 1 cell: 1..128, the last at the Nyquist of a 256 grid.
                params: vec![8.0, 1.0, 0.8, 2.0],
                seed: 4,
            },
        ]
    }

    #[test]
    fn up_to_the_fitted_resolution_the_inputs_are_unchanged() {
        let specs = fine_noises();
        let images = ImageInputs::new();
        for res in [64, 128] {
            assert_eq!(
                generate_inputs_fitted(&specs, res, 128, &images)
                    .unwrap()
                    .data,
                generate_inputs(&specs, res, &images).unwrap().data
            );
        }
    }

    #[test]
    fn above_it_the_noises_gain_detail_and_keep_their_coarse_content() {
        let (fitted, res) = (128, 512);
        let specs = fine_noises();
        let images = ImageInputs::new();
        let cont = generate_inputs_fitted(&specs, res, fitted, &images).unwrap();
        let plain = generate_inputs(&specs, res, &images).unwrap();
        let n = res * res;
        for c in 0..specs.len() {
            let plane = |t: &Tensor<f32>| -> Vec<f64> {
                t.data[c * n..(c + 1) * n]
                    .iter()
                    .map(|&v| v as f64)
                    .collect()
            };
            let (a, b) = (plane(&cont), plane(&plain));
            let (sa, sb) = (share_above(&a, res, fitted), share_above(&b, res, fitted));
            assert!(sa > 1.5 * sb && sa > 0.01, "channel {c}: {sa} vs {sb}");
            // Seen at the fitted grid, the two are nearly the same map.
            let coarse = |t: &Tensor<f32>| downsample(t, fitted).data;
            let (ca, cb) = (coarse(&cont), coarse(&plain));
            let m = fitted * fitted;
            let mean_abs = |f: &dyn Fn(usize) -> f64| {
                (c * m..(c + 1) * m).map(|i| f(i).abs()).sum::<f64>() / m as f64
            };
            let mean = mean_abs(&|i| cb[i] as f64);
            let diff = mean_abs(&|i| (ca[i] - cb[i]) as f64);
            let spread = mean_abs(&|i| cb[i] as f64 - mean);
            assert!(
                diff < 0.15 * spread,
                "channel {c}: mean |difference| {diff}, spread {spread}"
            );
        }
    }
}
