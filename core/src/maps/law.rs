//! The photo's own detail law above the optimised grid (issue 12, item 6): how the power of a
//! photo's luminance falls with frequency past R0's Nyquist, measured once at capture time from
//! the photo at its own resolution and stored with the material, so that maps rendered above R0
//! get as much fine detail as the photo had rather than what the (smoother) fit extrapolates to.
//!
//! The law is the photo's luminance power per Fourier coefficient relative to its variance
//! inside R0's square passband (what the fitted maps hold), averaged over half-octave bands of
//! radius from R0's Nyquist up: `levels[i]` for radii in `[at·2^(i/2), at·2^((i+1)/2))`, `k` in
//! cycles across the tile, log-linear between the bands' centres and continued past the last
//! one by the slope of the last two. At most [`MAX_BANDS`] numbers, any resolution. Bands, not
//! one power law: a weave or a grain has a peak above R0's Nyquist that a line would miss.

use crate::Tensor;
use crate::patterns::{hann_windowed, power_2d, signed_frequency};

/// Steepest and flattest log-log slopes the law continues with past its last band (white noise
/// is 0; natural textures lie around −2 to −3).
pub const SLOPE_RANGE: (f64, f64) = (-4.0, 0.0);

/// Largest side the photo is measured at, in multiples of R0: four times the grid covers two
/// octaves of detail, and a phone's 4000 px photo costs one 1024² FFT instead of a 4000² one.
pub const MEASURE_MAX_FACTOR: u32 = 4;

/// Most half-octave bands a law holds: four octaves above R0's Nyquist, more than
/// [`MEASURE_MAX_FACTOR`]'s square can fill (its corners reach 2.8× its Nyquist).
pub const MAX_BANDS: usize = 8;

/// Largest relative level stored: a coefficient as strong as the whole passband's variance.
const MAX_LEVEL: f32 = 1.0;

/// Fraction of the photo's Nyquist frequency the measure stops at, along each axis: the
/// camera's demosaicing, the JPEG's quantisation and the resampling filter bend its top.
const TOP: f64 = 0.9;

/// Fewest coefficients a band must average over to be kept.
const MIN_COEFFICIENTS: usize = 16;

/// Least-squares line through `(ln r, ln P)` points as `(intercept, slope)`, the slope clamped
/// to [`SLOPE_RANGE`] and the intercept refitted through the points' mean with it (slope 0
/// for fewer than two distinct radii).
pub(crate) fn log_log_line(points: &[(f64, f64)]) -> (f64, f64) {
    let m = points.len().max(1) as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / m, b + y / m));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let slope = slope.clamp(SLOPE_RANGE.0, SLOPE_RANGE.1);
    (my - slope * mx, slope)
}

/// The photo's relative detail power above R0's Nyquist, band by band (see the module's docs).
#[derive(Clone, Debug, PartialEq)]
pub struct DetailLaw {
    /// Radius where the first band starts, cycles across the tile (R0's Nyquist when measured).
    pub at: u16,
    /// Power per coefficient over the passband's variance, one per half-octave band, each in
    /// (0, 1]; 1 to [`MAX_BANDS`] of them.
    pub levels: Vec<f32>,
}

impl DetailLaw {
    /// Geometric centre of band `i`.
    fn centre(&self, i: usize) -> f64 {
        f64::from(self.at) * 2f64.powf((i as f64 + 0.5) / 2.0)
    }

    /// The law's relative power per coefficient at radius `k` (cycles across the tile).
    pub fn relative_power(&self, k: f64) -> f64 {
        let n = self.levels.len();
        let ln = |i: usize| f64::from(self.levels[i]).ln();
        if n == 1 || k <= self.centre(0) {
            return f64::from(self.levels[0]);
        }
        // Position in band-centre units: centres are half an octave apart.
        let t = 2.0 * (k / self.centre(0)).log2();
        if t <= (n - 1) as f64 {
            let i = (t.floor() as usize).min(n - 2);
            return (ln(i) + (ln(i + 1) - ln(i)) * (t - i as f64)).exp();
        }
        // Past the last centre: the bands' least-squares log-log slope, clamped (the top band
        // alone is the noisiest: fewest coefficients, nearest the camera's roll-off).
        (ln(n - 1) + self.slope() * (k / self.centre(n - 1)).ln()).exp()
    }

    /// Radius of the last band's centre: past it the law is extrapolated, not measured.
    pub fn last_centre(&self) -> f64 {
        self.centre(self.levels.len().saturating_sub(1))
    }

    /// Least-squares slope of log level against log radius over the bands, in
    /// [`SLOPE_RANGE`] (0 for a single band): how [`DetailLaw::relative_power`] continues past
    /// the last band.
    pub fn slope(&self) -> f64 {
        let points: Vec<(f64, f64)> = (0..self.levels.len())
            .map(|i| (self.centre(i).ln(), f64::from(self.levels[i]).ln()))
            .collect();
        log_log_line(&points).1
    }

    /// Whether the fields are in range (1 to [`MAX_BANDS`] levels, each finite in (0, 1], a
    /// reference radius of at least 1): what a blob may carry.
    pub fn is_valid(&self) -> bool {
        self.at >= 1
            && (1..=MAX_BANDS).contains(&self.levels.len())
            && self
                .levels
                .iter()
                .all(|l| l.is_finite() && *l > 0.0 && *l <= MAX_LEVEL)
    }

    /// The law of a decoded photo for a capture at `r0`, measured on its centred square at its
    /// own resolution (at most [`MEASURE_MAX_FACTOR`]·R0); `None` for a photo with no pixels
    /// to spare.
    pub fn of_photo(
        photo: &crate::image_io::DecodedPhoto,
        r0: u32,
    ) -> Result<Option<Self>, crate::image_io::ImageIoError> {
        let side = photo.side().min(MEASURE_MAX_FACTOR * r0);
        if side <= r0 {
            return Ok(None);
        }
        Ok(Self::measure(&photo.square(side)?, r0 as usize))
    }

    /// Measures the law of `photo` (`3 × n × n`, RGB in [0, 1]) above the Nyquist frequency of
    /// an `r0` grid, on its Hann-windowed luminance. `None` when the photo is too small to
    /// have a band above the grid, not square, or flat inside the grid's passband.
    pub fn measure(photo: &Tensor<f32>, r0: usize) -> Option<Self> {
        let n = photo.h;
        if photo.c < 3 || photo.w != n || r0 < 8 || n <= r0 {
            return None;
        }
        let lum = crate::maps::detail::luminance(photo, 0);
        let power = power_2d(&hann_windowed(&lum, n), n);
        let (half, top) = (r0 as f64 / 2.0, TOP * n as f64 / 2.0);
        let mut passband = 0.0;
        let (mut sum, mut count) = ([0.0f64; MAX_BANDS], [0usize; MAX_BANDS]);
        for (i, p) in power.iter().enumerate().skip(1) {
            let (fx, fy) = (signed_frequency(i % n, n), signed_frequency(i / n, n));
            if fx.abs() < half && fy.abs() < half {
                passband += p;
                continue;
            }
            if fx.abs() > top || fy.abs() > top {
                continue;
            }
            let band = (2.0 * (fx.hypot(fy) / half).log2()).floor();
            if (0.0..MAX_BANDS as f64).contains(&band) {
                sum[band as usize] += p;
                count[band as usize] += 1;
            }
        }
        if passband <= 0.0 || !passband.is_finite() {
            return None;
        }
        let levels: Vec<f32> = (0..MAX_BANDS)
            .take_while(|&b| count[b] >= MIN_COEFFICIENTS && sum[b] > 0.0)
            .map(|b| ((sum[b] / count[b] as f64 / passband) as f32).min(MAX_LEVEL))
            .collect();
        let law = Self {
            at: u16::try_from(r0 / 2).ok()?,
            levels,
        };
        law.is_valid().then_some(law)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A gray `3 × n × n` photo with power ∝ radius^slope at every frequency, seeded phases,
    /// around 0.5 with a spread of about 0.1.
    fn power_law_photo(n: usize, slope: f64, seed: u64) -> Tensor<f32> {
        let mut data = vec![rustfft::num_complex::Complex::new(0.0, 0.0); n * n];
        let mut state = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for (i, c) in data.iter_mut().enumerate() {
            let k = signed_frequency(i % n, n).hypot(signed_frequency(i / n, n));
            if k >= 1.0 {
                *c = rustfft::num_complex::Complex::from_polar(
                    k.powf(slope / 2.0),
                    std::f64::consts::TAU * next(),
                );
            }
        }
        crate::patterns::fft_2d(&mut data, n, rustfft::FftDirection::Inverse);
        let re: Vec<f64> = data.iter().map(|c| c.re).collect();
        let sd = (re.iter().map(|v| v * v).sum::<f64>() / re.len() as f64).sqrt();
        let plane: Vec<f32> = re.iter().map(|v| (0.5 + 0.1 * v / sd) as f32).collect();
        Tensor::from_vec(3, n, n, plane.repeat(3))
    }

    #[test]
    fn the_measured_bands_follow_the_photos_slope() {
        for slope in [-1.0, -2.5] {
            let law = DetailLaw::measure(&power_law_photo(256, slope, 3), 64).unwrap();
            assert_eq!(law.at, 32);
            assert!(law.levels.len() >= 4, "{law:?}");
            assert!(law.is_valid());
            // An octave up the power falls by 2^slope.
            let ratio = law.relative_power(90.0) / law.relative_power(45.0);
            let want = 2f64.powf(slope);
            assert!(
                (ratio / want).ln().abs() < 0.25,
                "slope {slope}: octave ratio {ratio} want {want}"
            );
            // Past the measured bands the law continues the same way.
            let far = law.relative_power(800.0) / law.relative_power(400.0);
            assert!((far / want).ln().abs() < 0.4, "{far} vs {want}");
        }
    }

    #[test]
    fn a_peak_above_the_grid_is_kept() {
        // A flat photo plus a weave: a cosine at 80 cycles on a 256 px photo.
        let n = 256;
        let mut photo = power_law_photo(n, -3.0, 2);
        for (i, v) in photo.data.iter_mut().enumerate() {
            let x = (i % (n * n)) % n;
            *v += 0.05 * (std::f64::consts::TAU * 80.0 * x as f64 / n as f64).cos() as f32;
        }
        let law = DetailLaw::measure(&photo, 64).unwrap();
        assert!(
            law.relative_power(80.0) > 3.0 * law.relative_power(40.0),
            "{law:?}"
        );
    }

    #[test]
    fn a_rougher_photo_has_a_higher_level_above_the_grid() {
        let smooth = DetailLaw::measure(&power_law_photo(256, -3.0, 5), 64).unwrap();
        let rough = DetailLaw::measure(&power_law_photo(256, -1.0, 5), 64).unwrap();
        assert!(
            rough.relative_power(100.0) > 10.0 * smooth.relative_power(100.0),
            "{rough:?} vs {smooth:?}"
        );
    }

    #[test]
    fn no_law_without_a_band_above_the_grid_or_for_a_flat_photo() {
        // A photo no larger than the grid holds nothing above its Nyquist frequency.
        assert!(DetailLaw::measure(&power_law_photo(64, -2.0, 1), 64).is_none());
        assert!(
            DetailLaw::measure(&Tensor::from_vec(3, 64, 64, vec![0.4; 3 * 64 * 64]), 32).is_none()
        );
        assert!(DetailLaw::measure(&Tensor::zeros(3, 32, 64), 16).is_none());
    }

    #[test]
    fn out_of_range_laws_are_invalid() {
        let ok = DetailLaw {
            at: 128,
            levels: vec![1e-6, 5e-7],
        };
        assert!(ok.is_valid());
        let with = |levels: Vec<f32>| DetailLaw {
            levels,
            ..ok.clone()
        };
        for bad in [
            DetailLaw {
                at: 0,
                ..ok.clone()
            },
            with(Vec::new()),
            with(vec![1e-6; MAX_BANDS + 1]),
            with(vec![0.0]),
            with(vec![1.5]),
            with(vec![1e-6, f32::NAN]),
        ] {
            assert!(!bad.is_valid(), "{bad:?}");
        }
    }
}
