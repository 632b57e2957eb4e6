//! Detail above the optimised resolution (issue 12, item 6): for each captured material, the
//! share of variance above the R0 grid's Nyquist frequency in its albedo (luminance) and
//! height rendered at k·R0, beside the same share for a bicubic enlargement of its R0 maps,
//! for the same maps without the noises' continuation, for a candidate (the R0 maps enlarged
//! plus the continued maps' band above R0's Nyquist), and for the photo's luminance at k·R0.
//!
//! `SWATCH_BENCH_DETAIL=DIR cargo bench -p swatch-core --bench detail`, DIR holding
//! `swatch-CLASS-NAME/material.swatch` folders as `../shared/reference/compare.sh` leaves them;
//! the photos are read from `SWATCH_PHOTOS` (default `../shared/photos`) as `CLASS/NAME.jpg` or
//! `.png`. `SWATCH_BENCH_DETAIL_FACTOR` sets k (default 2); `SWATCH_BENCH_DETAIL_OUT=DIR` also
//! writes each albedo and height at 4·R0 there (continued, plain and bicubic) to look at.

use std::path::{Path, PathBuf};

use swatch_core::image_io::{PhotoLimits, load_photo_file};
use swatch_core::maps::detail::{bicubic, channel, luminance, share_above};
use swatch_core::maps::{KernelRule, downsample, maps_at, synthesize_with};
use swatch_core::patterns::{ImageInputs, generate_inputs};
use swatch_core::{Material, Tensor, blob};

/// Albedo luminance and height planes of a 5-channel map stack.
fn planes(maps: &Tensor<f32>) -> [Vec<f64>; 2] {
    [luminance(maps, 1), channel(maps, 0)]
}

/// The maps at `size` as they were made before continuation: the inputs only resampled and
/// the kernels carried by SPEC.md's bilinear rule.
fn plain_maps(m: &Material, size: usize) -> Option<Tensor<f32>> {
    let inputs = generate_inputs(&m.patterns, size, &ImageInputs::new()).ok()?;
    Some(synthesize_with(m, &inputs, KernelRule::Bilinear))
}

fn photo_for(photos: &Path, folder: &str) -> Option<PathBuf> {
    let rest = folder.strip_prefix("swatch-")?;
    let (class, name) = rest.split_once('-')?;
    ["jpg", "png"]
        .iter()
        .map(|ext| photos.join(class).join(format!("{name}.{ext}")))
        .find(|p| p.exists())
}

fn write_png(dir: &Path, name: &str, plane: &[f64], side: usize, srgb: bool) {
    let (lo, hi) = if srgb {
        (0.0, 1.0)
    } else {
        plane
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)))
    };
    let span = (hi - lo).max(1e-9);
    let bytes: Vec<u8> = plane
        .iter()
        .map(|&v| {
            let t = ((v - lo) / span).clamp(0.0, 1.0);
            let t = if srgb { t.powf(1.0 / 2.2) } else { t };
            (t * 255.0).round() as u8
        })
        .collect();
    let img = image::GrayImage::from_raw(side as u32, side as u32, bytes);
    if let Some(img) = img {
        let _ = img.save(dir.join(name));
    }
}

fn main() {
    let Ok(dir) = std::env::var("SWATCH_BENCH_DETAIL") else {
        println!(
            "set SWATCH_BENCH_DETAIL to a folder of swatch-CLASS-NAME/material.swatch captures"
        );
        return;
    };
    let photos = std::env::var("SWATCH_PHOTOS").map_or_else(
        |_| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/photos"),
        PathBuf::from,
    );
    let k: usize = std::env::var("SWATCH_BENCH_DETAIL_FACTOR")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2);
    let look = std::env::var("SWATCH_BENCH_DETAIL_OUT")
        .ok()
        .map(PathBuf::from);
    let mut folders: Vec<String> = std::fs::read_dir(&dir)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.starts_with("swatch-"))
                .collect()
        })
        .unwrap_or_default();
    folders.sort();
    println!(
        "== share of variance above the R0 grid's Nyquist, maps at {k}·R0 \
         (albedo luminance | height)"
    );
    println!(
        "{:<26} {:>5} {:>17} {:>17} {:>17} {:>17} {:>7}",
        "material", "R0", "continued", "plain", "bicubic", "R0 + detail", "photo"
    );
    let mut ratios = (Vec::new(), Vec::new());
    let mut blend_ratios = (Vec::new(), Vec::new());
    for folder in folders {
        let path = Path::new(&dir).join(&folder).join("material.swatch");
        let Some(material) = std::fs::read(&path)
            .ok()
            .and_then(|b| blob::decode(&b).ok())
        else {
            println!("{folder}: no readable material.swatch");
            continue;
        };
        let r0 = material.r0 as usize;
        let size = k * r0;
        let images = ImageInputs::new();
        let (Ok(cont), Some(plain), Ok(base)) = (
            maps_at(&material, size, &images),
            plain_maps(&material, size),
            maps_at(&material, r0, &images),
        ) else {
            println!("{folder}: cannot synthesise its maps");
            continue;
        };
        let share = |p: &[f64]| share_above(p, size, r0);
        let (c, b) = (planes(&cont), planes(&base));
        let up = b.each_ref().map(|p| bicubic(p, r0, size));
        let [ca, ch] = c.each_ref().map(|p| share(p));
        let [pa, ph] = planes(&plain).map(|p| share(&p));
        let [ba, bh] = up.each_ref().map(|p| share(p));
        // A candidate synthesis: the exact R0 maps enlarged, plus the continued maps' band
        // above R0's Nyquist (their own enlargement taken off).
        let m = planes(&downsample(&cont, r0));
        let [xa, xh] = [0usize, 1].map(|i| {
            let lo = bicubic(&m[i], r0, size);
            let blend: Vec<f64> = (0..size * size)
                .map(|j| up[i][j] + c[i][j] - lo[j])
                .collect();
            share(&blend)
        });
        let photo = photo_for(&photos, &folder).and_then(|p| {
            load_photo_file(p, size as u32, &PhotoLimits::default())
                .ok()
                .map(|t| share(&luminance(&t, 0)))
        });
        // The same measure one octave down, at R0: how much fine detail the fit itself has.
        let octave = |p: &[f64]| share_above(p, r0, r0 / 2);
        let [oa, oh] = b.each_ref().map(|p| octave(p));
        let photo_r0 = photo_for(&photos, &folder).and_then(|p| {
            load_photo_file(p, r0 as u32, &PhotoLimits::default())
                .ok()
                .map(|t| octave(&luminance(&t, 0)))
        });
        println!(
            "  at R0, above R0/2's Nyquist: albedo {:.3}%, height {:.3}%, photo {}",
            100.0 * oa,
            100.0 * oh,
            photo_r0.map_or("-".into(), |p| format!("{:.2}%", 100.0 * p))
        );
        let pct = |a: f64, b: f64| format!("{:>7.3}% |{:>6.3}%", 100.0 * a, 100.0 * b);
        println!(
            "{folder:<26} {r0:>5} {} {} {} {} {:>6}",
            pct(ca, ch),
            pct(pa, ph),
            pct(ba, bh),
            pct(xa, xh),
            photo.map_or("-".into(), |p| format!("{:.2}%", 100.0 * p))
        );
        ratios.0.push(ca / ba.max(1e-12));
        ratios.1.push(ch / bh.max(1e-12));
        blend_ratios.0.push(xa / ba.max(1e-12));
        blend_ratios.1.push(xh / bh.max(1e-12));
        if let Some(out) = &look {
            let big = 4 * r0;
            let _ = std::fs::create_dir_all(out);
            if let (Ok(c4), Some(p4)) =
                (maps_at(&material, big, &images), plain_maps(&material, big))
            {
                let name = folder.trim_start_matches("swatch-");
                let [a, h] = planes(&c4);
                write_png(out, &format!("{name}-albedo-continued.png"), &a, big, true);
                write_png(out, &format!("{name}-height-continued.png"), &h, big, false);
                let [a, h] = planes(&p4);
                write_png(out, &format!("{name}-albedo-plain.png"), &a, big, true);
                write_png(out, &format!("{name}-height-plain.png"), &h, big, false);
                let [a, h] = planes(&base);
                write_png(
                    out,
                    &format!("{name}-albedo-bicubic.png"),
                    &bicubic(&a, r0, big),
                    big,
                    true,
                );
                write_png(
                    out,
                    &format!("{name}-height-bicubic.png"),
                    &bicubic(&h, r0, big),
                    big,
                    false,
                );
            }
        }
    }
    let gmean = |v: &[f64]| (v.iter().map(|x| x.ln()).sum::<f64>() / v.len().max(1) as f64).exp();
    println!(
        "geometric mean, continued / bicubic: albedo ×{:.2}, height ×{:.2}",
        gmean(&ratios.0),
        gmean(&ratios.1)
    );
    println!(
        "geometric mean, R0 + detail / bicubic: albedo ×{:.2}, height ×{:.2}",
        gmean(&blend_ratios.0),
        gmean(&blend_ratios.1)
    );
}
