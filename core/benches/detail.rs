//! Detail above the optimised resolution (issue 12, item 6): for each captured material, the
//! share of variance above the R0 grid's Nyquist frequency in its albedo (luminance) and
//! height rendered at k·R0 (the product's `maps_at`), beside the same share for the synthesis
//! before its extension on the R0 maps (synthesis version 2), for the maps without the noises'
//! continuation (the bilinear kernel rule, version 1), for a bicubic enlargement of its R0
//! maps, and for the photo's luminance at k·R0; and each one's ratio to the photo's share,
//! with the share of the flash re-render of the maps at k·R0 beside the photo's.
//!
//! `SWATCH_BENCH_DETAIL=DIR cargo bench -p swatch-core --bench detail`, DIR holding
//! `swatch-CLASS-NAME/material.swatch` folders as `../shared/reference/compare.sh` leaves them;
//! the photos are read from `SWATCH_PHOTOS` (default `../shared/photos`) as `CLASS/NAME.jpg` or
//! `.png`. `SWATCH_BENCH_DETAIL_FACTOR` sets k (default 2); `SWATCH_BENCH_DETAIL_OUT=DIR` also
//! writes each albedo and height at 4·R0 there (product, version 2, plain and bicubic) to look
//! at.

use std::path::{Path, PathBuf};

use swatch_core::image_io::{PhotoLimits, load_photo_file};
use swatch_core::maps::detail::{bicubic, channel, luminance, share_above};
use swatch_core::maps::{KernelRule, inputs_at, maps_at, synthesize, synthesize_with};
use swatch_core::patterns::{ImageInputs, generate_inputs};
use swatch_core::render::render;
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

/// The maps at `size` as synthesis version 2 made them: continued inputs and the detail
/// kernel rule, not extended on the R0 maps.
fn continued_maps(m: &Material, size: usize) -> Option<Tensor<f32>> {
    let inputs = inputs_at(m, size, &ImageInputs::new()).ok()?;
    Some(synthesize(m, &inputs))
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

/// A 3-channel image in [0, 1] (display-referred, as the renderer gives it) as an 8-bit PNG.
fn write_rgb(dir: &Path, name: &str, t: &Tensor<f32>) {
    let n = t.h * t.w;
    let bytes: Vec<u8> = (0..n)
        .flat_map(|i| {
            (0..3).map(move |c| (t.data[c * n + i].clamp(0.0, 1.0) * 255.0).round() as u8)
        })
        .collect();
    if let Some(img) = image::RgbImage::from_raw(t.w as u32, t.h as u32, bytes) {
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
        "material", "R0", "product", "version 2", "plain", "bicubic", "photo"
    );
    // Per column (product, version 2, plain, bicubic): ratios to the bicubic share and to the
    // photo's, albedo and height.
    let mut to_bicubic = vec![(Vec::new(), Vec::new()); 4];
    let mut to_photo = vec![(Vec::new(), Vec::new()); 4];
    let mut render_to_photo = (Vec::new(), Vec::new());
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
        let (Ok(product), Some(v2), Some(plain), Ok(base)) = (
            maps_at(&material, size, &images),
            continued_maps(&material, size),
            plain_maps(&material, size),
            maps_at(&material, r0, &images),
        ) else {
            println!("{folder}: cannot synthesise its maps");
            continue;
        };
        let share = |p: &[f64]| share_above(p, size, r0);
        let b = planes(&base);
        let up = b.each_ref().map(|p| bicubic(p, r0, size));
        let columns: [[f64; 2]; 4] = [
            planes(&product).map(|p| share(&p)),
            planes(&v2).map(|p| share(&p)),
            planes(&plain).map(|p| share(&p)),
            up.each_ref().map(|p| share(p)),
        ];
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
        // What the photo's own share is comparable with: the flash re-render of the maps at
        // k·R0 (the height's detail shows there through the normals).
        let lit = |maps: &Tensor<f32>| {
            let img = render(maps, material.height_scale, material.light_scale);
            share(&luminance(&img, 0))
        };
        let (rp, rv) = (lit(&product), lit(&v2));
        println!(
            "  re-render at {k}·R0, luminance: product {:.3}%, version 2 {:.3}%",
            100.0 * rp,
            100.0 * rv
        );
        if let Some(p) = photo.filter(|p| *p > 0.0) {
            render_to_photo.0.push(rp / p);
            render_to_photo.1.push(rv / p);
        }
        let pct = |[a, b]: [f64; 2]| format!("{:>7.3}% |{:>6.3}%", 100.0 * a, 100.0 * b);
        println!(
            "{folder:<26} {r0:>5} {} {} {} {} {:>6}",
            pct(columns[0]),
            pct(columns[1]),
            pct(columns[2]),
            pct(columns[3]),
            photo.map_or("-".into(), |p| format!("{:.2}%", 100.0 * p))
        );
        let bic = columns[3];
        for (i, [a, h]) in columns.iter().enumerate() {
            to_bicubic[i].0.push(a / bic[0].max(1e-12));
            to_bicubic[i].1.push(h / bic[1].max(1e-12));
            if let Some(p) = photo.filter(|p| *p > 0.0) {
                to_photo[i].0.push(a / p);
                to_photo[i].1.push(h / p);
            }
        }
        if let Some(out) = &look {
            let big = 4 * r0;
            let _ = std::fs::create_dir_all(out);
            let name = folder.trim_start_matches("swatch-");
            let sets = [
                ("product", maps_at(&material, big, &images).ok()),
                ("v2", continued_maps(&material, big)),
                ("plain", plain_maps(&material, big)),
            ];
            for (label, maps) in sets {
                if let Some(maps) = maps {
                    let img = render(&maps, material.height_scale, material.light_scale);
                    write_rgb(out, &format!("{name}-render-{label}.png"), &img);
                    let [a, h] = planes(&maps);
                    write_png(out, &format!("{name}-albedo-{label}.png"), &a, big, true);
                    write_png(out, &format!("{name}-height-{label}.png"), &h, big, false);
                }
            }
            let [a, h] = b.each_ref().map(|p| bicubic(p, r0, big));
            write_png(out, &format!("{name}-albedo-bicubic.png"), &a, big, true);
            write_png(out, &format!("{name}-height-bicubic.png"), &h, big, false);
        }
    }
    let gmean = |v: &[f64]| (v.iter().map(|x| x.ln()).sum::<f64>() / v.len().max(1) as f64).exp();
    for (i, label) in ["product", "version 2", "plain", "bicubic"]
        .iter()
        .enumerate()
    {
        println!(
            "geometric mean, {label:<9}: / bicubic albedo ×{:.2} height ×{:.2}; \
             / photo albedo ×{:.3} height ×{:.3}",
            gmean(&to_bicubic[i].0),
            gmean(&to_bicubic[i].1),
            gmean(&to_photo[i].0),
            gmean(&to_photo[i].1)
        );
    }
    println!(
        "geometric mean, re-render / photo: product ×{:.3}, version 2 ×{:.3}",
        gmean(&render_to_photo.0),
        gmean(&render_to_photo.1)
    );
}
