//! Class defaults fitted to the photo: the grain direction of wood and fibres, the row and
//! column counts of bricks, and the spectrum noise's band weights, measured from the photo's
//! luminance.
//!
//! The paper has the user pick patterns that roughly match the photo; with fixed defaults a
//! photo of vertical grain meets horizontal rings and the fit never recovers (a strongly
//! structured target needs a pattern close to its structure). Two cheap measurements cover
//! the common cases: the structure tensor's dominant orientation, and the period of the
//! row and column profiles (brick courses and joints). Both work on the high-passed
//! luminance, so the flash highlight and its fall-off do not count. Measurements below a
//! confidence threshold leave the defaults alone.

use crate::Tensor;

use super::spec::{PatternKind, PatternSpec};

/// Least structure-tensor coherence (0 = isotropic, 1 = perfect stripes) to turn patterns.
const MIN_COHERENCE: f64 = 0.25;
/// Least normalised autocorrelation at the period for brick courses to count.
const MIN_ROW_PEAK: f64 = 0.5;
/// Least normalised autocorrelation at the period for brick joints to count.
const MIN_COL_PEAK: f64 = 0.3;

/// What was measured on a photo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhotoStructure {
    /// Direction of the stripes (along the grain) in degrees, 0..180; 0 = horizontal, 90 =
    /// vertical, angles turning from +x towards +y (down the image), as the fibres' `angle`.
    pub stripes_degrees: f64,
    /// Structure-tensor coherence in [0, 1].
    pub coherence: f64,
    /// Period of the row profile in pixels and its autocorrelation, when it has one.
    pub row_period: Option<(f64, f64)>,
    /// Period along rows in pixels and its autocorrelation, when it has one.
    pub col_period: Option<(f64, f64)>,
}

/// Measures the photo (`3 × R × R` in [0, 1]); `None` when it is too small to say anything.
pub fn measure(photo: &Tensor<f32>) -> Option<PhotoStructure> {
    let (h, w) = (photo.h, photo.w);
    if photo.c < 3 || h < 32 || w < 32 {
        return None;
    }
    let (_, hp) = luminance_and_high_pass(photo);
    let (mut jxx, mut jyy, mut jxy) = (0.0, 0.0, 0.0);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let gx = 0.5 * (hp[y * w + x + 1] - hp[y * w + x - 1]);
            let gy = 0.5 * (hp[(y + 1) * w + x] - hp[(y - 1) * w + x]);
            jxx += gx * gx;
            jyy += gy * gy;
            jxy += gx * gy;
        }
    }
    let trace = jxx + jyy;
    if trace <= 0.0 {
        return None;
    }
    let gradient = 0.5 * (2.0 * jxy).atan2(jxx - jyy).to_degrees();
    let stripes = (gradient + 90.0).rem_euclid(180.0);
    let coherence = (jxx - jyy).hypot(2.0 * jxy) / trace;
    // Rows: the mean of each row (courses of mortar); columns: autocorrelation along each row
    // after removing the row's mean, averaged over rows (joints within a course).
    let rows: Vec<f64> = (0..h)
        .map(|y| hp[y * w..(y + 1) * w].iter().sum::<f64>() / w as f64)
        .collect();
    let row_period = period(&[rows], h / 2);
    let lines: Vec<Vec<f64>> = (0..h)
        .map(|y| {
            let row = &hp[y * w..(y + 1) * w];
            let m = row.iter().sum::<f64>() / w as f64;
            row.iter().map(|v| v - m).collect()
        })
        .collect();
    let col_period = period(&lines, w / 2);
    Some(PhotoStructure {
        stripes_degrees: stripes,
        coherence,
        row_period,
        col_period,
    })
}

/// Adjusts class-default `specs` to `photo`: wood rings and fibres follow the grain, bricks
/// take the photo's course and joint counts. Returns what was measured and a line per change.
pub fn adapt_to_photo(
    specs: &mut [PatternSpec],
    photo: &Tensor<f32>,
) -> (Option<PhotoStructure>, Vec<String>) {
    let Some(m) = measure(photo) else {
        return (None, Vec::new());
    };
    let mut changes = Vec::new();
    let set = |spec: &mut PatternSpec, name: &str, value: f32, changes: &mut Vec<String>| {
        if let PatternSpec::Procedural { kind, params, .. } = spec
            && let Some(i) = kind.param_index(name)
            && params[i] != value
        {
            params[i] = value;
            changes.push(format!("{} {name}={value}", kind.name()));
        }
    };
    let res = photo.h as f64;
    // The spectrum noise's weights, fitted once to the photo's detail (see `detail`).
    let mut spectrum: Option<Option<Vec<f32>>> = None;
    for spec in specs.iter_mut() {
        let PatternSpec::Procedural { kind, .. } = spec else {
            continue;
        };
        match *kind {
            PatternKind::Wood if m.coherence >= MIN_COHERENCE => {
                let vertical = (45.0..135.0).contains(&m.stripes_degrees);
                set(
                    spec,
                    "vertical",
                    f32::from(u8::from(vertical)),
                    &mut changes,
                );
            }
            PatternKind::Fibres if m.coherence >= MIN_COHERENCE => {
                let angle = m.stripes_degrees.round() % 180.0;
                set(spec, "angle", angle as f32, &mut changes);
            }
            PatternKind::Bricks => {
                if let Some((p, peak)) = m.row_period
                    && peak >= MIN_ROW_PEAK
                {
                    let rows = (res / p).round().clamp(2.0, 32.0);
                    let cols = match m.col_period {
                        Some((q, peak)) if peak >= MIN_COL_PEAK => (res / q).round(),
                        // Common bricks are twice as long as they are high.
                        _ => (rows / 2.0).round(),
                    };
                    set(spec, "rows", rows as f32, &mut changes);
                    set(spec, "cols", cols.clamp(1.0, 32.0) as f32, &mut changes);
                }
            }
            PatternKind::Spectrum => {
                let fitted = spectrum.get_or_insert_with(|| {
                    (photo.h == photo.w)
                        .then(|| super::spectral::fit_plane(&detail(photo), photo.h))
                        .flatten()
                });
                if let (Some(a), PatternSpec::Procedural { params, .. }) = (fitted, &mut *spec)
                    && params.len() == a.len()
                {
                    params.copy_from_slice(a);
                    let shown: Vec<String> = a.iter().map(|v| format!("{v:.2}")).collect();
                    changes.push(format!("spectrum weights {}", shown.join("/")));
                }
            }
            _ => {}
        }
    }
    (Some(m), changes)
}

/// The photo's detail: its luminance over its local mean (box radius R/16), minus 1, so the
/// flash's highlight and fall-off leave it and the texture's contrast stays relative to the
/// light it is seen under.
pub(crate) fn detail(photo: &Tensor<f32>) -> Vec<f64> {
    let (lum, hp) = luminance_and_high_pass(photo);
    lum.iter()
        .zip(&hp)
        .map(|(l, d)| d / (l - d).max(0.02))
        .collect()
}

/// The photo's Rec. 709 luminance and its high-pass (box radius R/16), which both the
/// structure measurement and the detail fit work on.
fn luminance_and_high_pass(photo: &Tensor<f32>) -> (Vec<f64>, Vec<f64>) {
    let (h, w) = (photo.h, photo.w);
    let lum: Vec<f64> = (0..h * w)
        .map(|p| {
            0.2126 * photo.data[p] as f64
                + 0.7152 * photo.data[h * w + p] as f64
                + 0.0722 * photo.data[2 * h * w + p] as f64
        })
        .collect();
    let hp = high_pass(&lum, h, w, (h.min(w) / 16).max(2));
    (lum, hp)
}

/// `x` minus its box blur of radius `r` (edges clamped): removes the flash fall-off.
fn high_pass(x: &[f64], h: usize, w: usize, r: usize) -> Vec<f64> {
    let blur_1d = |src: &[f64], n: usize, stride: usize, count: usize, step: usize| {
        let mut out = vec![0.0; src.len()];
        for line in 0..count {
            let at = |i: isize| src[line * step + (i.clamp(0, n as isize - 1) as usize) * stride];
            let mut acc: f64 = (-(r as isize)..=r as isize).map(at).sum();
            for i in 0..n {
                out[line * step + i * stride] = acc / (2 * r + 1) as f64;
                acc += at(i as isize + r as isize + 1) - at(i as isize - r as isize);
            }
        }
        out
    };
    let horizontal = blur_1d(x, w, 1, h, w);
    let blurred = blur_1d(&horizontal, h, w, w, 1);
    x.iter().zip(&blurred).map(|(a, b)| a - b).collect()
}

/// The lag in `lo..=max` of the strongest autocorrelation of the `lines` (averaged), past the
/// first minimum so that a blur's slow decay does not count; with its normalised value.
fn period(lines: &[Vec<f64>], max: usize) -> Option<(f64, f64)> {
    let n = lines.first()?.len();
    if n < 8 || max < 4 {
        return None;
    }
    let ac = |lag: usize| -> f64 {
        lines
            .iter()
            .map(|l| {
                l[..n - lag]
                    .iter()
                    .zip(&l[lag..])
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
            })
            .sum::<f64>()
            / (n - lag) as f64
    };
    let zero = ac(0);
    if zero <= 0.0 {
        return None;
    }
    let values: Vec<f64> = (0..=max).map(|l| ac(l) / zero).collect();
    let first_min = (1..max).find(|&l| values[l] <= values[l + 1])?;
    let (lag, peak) = (first_min..=max)
        .map(|l| (l, values[l]))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    // A peak at the end of the search is a trend, not a period.
    (lag < max && lag >= 4).then_some((lag as f64, peak))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::{ImageInputs, MaterialClass, class_defaults, generate};

    /// A photo whose three channels are `f` (gray), with a flash-like bright centre added.
    fn photo(r: usize, f: impl Fn(usize, usize) -> f32) -> Tensor<f32> {
        let mut t = Tensor::zeros(3, r, r);
        for y in 0..r {
            for x in 0..r {
                let (dx, dy) = (x as f32 / r as f32 - 0.5, y as f32 / r as f32 - 0.5);
                let flash = 0.3 * (-(dx * dx + dy * dy) * 20.0).exp();
                for c in 0..3 {
                    t.data[(c * r + y) * r + x] = (0.3 * f(x, y) + flash).clamp(0.0, 1.0);
                }
            }
        }
        t
    }

    fn param(specs: &[PatternSpec], kind: PatternKind, name: &str) -> f32 {
        specs
            .iter()
            .find_map(|s| match s {
                PatternSpec::Procedural {
                    kind: k, params, ..
                } if *k == kind => Some(params[kind.param_index(name).unwrap()]),
                _ => None,
            })
            .unwrap()
    }

    #[test]
    fn vertical_grain_turns_the_wood_rings_and_the_fibres() {
        let stripes = photo(128, |x, y| {
            (((x as f32) * 0.6 + (y as f32 * 0.05).sin() * 2.0).sin() * 0.5 + 0.5).powi(3)
        });
        let mut specs = class_defaults(MaterialClass::Wood, 0);
        assert_eq!(param(&specs, PatternKind::Wood, "vertical"), 0.0);
        let (m, changes) = adapt_to_photo(&mut specs, &stripes);
        let m = m.unwrap();
        assert!(m.coherence > 0.5, "{m:?}");
        assert!((m.stripes_degrees - 90.0).abs() < 10.0, "{m:?}");
        assert_eq!(param(&specs, PatternKind::Wood, "vertical"), 1.0);
        assert!((param(&specs, PatternKind::Fibres, "angle") - 90.0).abs() < 10.0);
        let turns: Vec<_> = changes
            .iter()
            .filter(|c| !c.starts_with("spectrum"))
            .collect();
        assert_eq!(turns.len(), 2, "{changes:?}");
        // The same photo turned by 90° keeps the horizontal defaults.
        let turned = photo(128, |x, y| {
            (((y as f32) * 0.6 + (x as f32 * 0.05).sin() * 2.0).sin() * 0.5 + 0.5).powi(3)
        });
        let mut specs = class_defaults(MaterialClass::Wood, 0);
        adapt_to_photo(&mut specs, &turned);
        assert_eq!(param(&specs, PatternKind::Wood, "vertical"), 0.0);
        let a = param(&specs, PatternKind::Fibres, "angle");
        assert!(!(10.0..170.0).contains(&a), "angle {a}");
    }

    #[test]
    fn a_brick_wall_gives_its_course_and_joint_counts() {
        // 5 courses × 3 bricks of a running bond drawn by our own generator, in a 200 px
        // crop of a 256 px tile (so the counts are not the generator's).
        let wall = PatternSpec::with_defaults(PatternKind::Bricks, 4)
            .set("rows", 5.0)
            .and_then(|s| s.set("cols", 3.0))
            .unwrap();
        let tile = generate(&wall, 256, &ImageInputs::new()).unwrap();
        let r = 200;
        let shot = photo(r, |x, y| tile[y * 256 + x]);
        let mut specs = class_defaults(MaterialClass::Tiles, 0);
        let (m, _) = adapt_to_photo(&mut specs, &shot);
        let m = m.unwrap();
        let rows = param(&specs, PatternKind::Bricks, "rows");
        let cols = param(&specs, PatternKind::Bricks, "cols");
        // 5 courses per 256 px are 3.9 per 200 px; 3 bricks per 256 px are 2.3 per 200 px.
        assert_eq!(rows, 4.0, "{m:?}");
        assert_eq!(cols, 2.0, "{m:?}");
    }

    #[test]
    fn the_spectrum_noise_takes_the_photos_detail_scale() {
        // Fine speckle (bands of 45 to 91 cells) over a broad flash-like fall-off.
        let mut amps = vec![0.0f32; super::super::BAND_CELLS.len()];
        amps[9] = 1.0;
        amps[10] = 0.7;
        amps[11] = 0.5;
        let speckle = PatternSpec::Procedural {
            kind: PatternKind::Spectrum,
            params: amps,
            seed: 5,
        };
        let n = generate(&speckle, 256, &ImageInputs::new()).unwrap();
        let shot = photo(256, |x, y| {
            let d = ((x as f32 - 128.0).powi(2) + (y as f32 - 128.0).powi(2)).sqrt() / 256.0;
            (0.8 - d) * (0.7 + 0.3 * n[y * 256 + x])
        });
        let mut specs = class_defaults(MaterialClass::Leather, 0);
        let (_, changes) = adapt_to_photo(&mut specs, &shot);
        assert!(
            changes.iter().any(|c| c.starts_with("spectrum")),
            "{changes:?}"
        );
        let Some(PatternSpec::Procedural { params, .. }) = specs.iter().find(
            |s| matches!(s, PatternSpec::Procedural { kind, .. } if *kind == PatternKind::Spectrum),
        ) else {
            panic!("leather defaults have a spectrum noise");
        };
        // Most of the fitted weight sits in the fine bands, not in the flash's coarse ones.
        let energy = |r: std::ops::Range<usize>| params[r].iter().map(|a| a * a).sum::<f32>();
        assert!(energy(8..13) > 2.0 * energy(0..6), "fitted {params:?}");
    }

    #[test]
    fn isotropic_noise_leaves_the_defaults_alone() {
        let noise = PatternSpec::with_defaults(PatternKind::Fbm, 3);
        let n = generate(&noise, 128, &ImageInputs::new()).unwrap();
        let shot = photo(128, |x, y| n[y * 128 + x]);
        for class in MaterialClass::ALL {
            let mut specs = class_defaults(class, 0);
            let before = specs.clone();
            let (m, changes) = adapt_to_photo(&mut specs, &shot);
            assert!(m.unwrap().coherence < MIN_COHERENCE);
            // The spectrum noise is fitted to any photo; nothing else turns or counts here.
            let structural = |s: &[PatternSpec]| -> Vec<PatternSpec> {
                s.iter()
                    .filter(|p| {
                        !matches!(p, PatternSpec::Procedural { kind, .. } if *kind == PatternKind::Spectrum)
                    })
                    .cloned()
                    .collect()
            };
            if class != MaterialClass::Tiles {
                assert_eq!(
                    structural(&specs),
                    structural(&before),
                    "{class:?}: {changes:?}"
                );
            }
        }
        // Too small to measure: nothing changes.
        let mut specs = class_defaults(MaterialClass::Wood, 0);
        assert_eq!(adapt_to_photo(&mut specs, &Tensor::zeros(3, 8, 8)).0, None);
    }
}
