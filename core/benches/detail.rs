//! Detail above the optimised resolution (issue 12, item 6): for each captured material, the
//! share of variance above the R0 grid's Nyquist frequency in its albedo (luminance) and
//! height rendered at k·R0 (the product's `maps_at`, continuing the photo's detail law),
//! beside the same share for the maps extended without the law (continuing their own
//! spectrum, synthesis version 3), for the synthesis before its extension on the R0 maps
//! (version 2), for a bicubic enlargement of its R0 maps, and for the photo's luminance at
//! k·R0; and each one's ratio to the photo's share, with the share of the flash re-render of
//! the maps at k·R0 beside the photo's (and of the maps with the height lifted to another part
//! of the law, `SWATCH_BENCH_DETAIL_HEIGHT`, default 1: all of it; the product lifts it to
//! `HEIGHT_LAW_POWER`). A material captured before the law existed gets the law
//! measured from its photo, as a capture does.
//!
//! `SWATCH_BENCH_DETAIL=DIR cargo bench -p swatch-core --bench detail`, DIR holding
//! `swatch-CLASS-NAME/material.swatch` folders as `../shared/reference/compare.sh` leaves them;
//! the photos are read from `SWATCH_PHOTOS` (default `../shared/photos`) as `CLASS/NAME.jpg` or
//! `.png`. `SWATCH_BENCH_DETAIL_FACTOR` sets k (default 2); `SWATCH_BENCH_DETAIL_OUT=DIR` also
//! writes each albedo and height at 4·R0 there (product, version 2, plain and bicubic) to look
//! at. `SWATCH_BENCH_DETAIL_FIT=DIR2` (same layout) holds captures of the same photos fitted at
//! k·R0 itself, where the photo has that resolution: their maps' and re-render's shares above
//! R0's Nyquist are what a fit at the photo's own resolution puts there, printed beside the
//! product's.

use std::path::{Path, PathBuf};

use swatch_core::image_io::DecodedPhoto;
use swatch_core::image_io::{PhotoLimits, load_photo_file};
use swatch_core::maps::detail::{bicubic, channel, luminance, share_above};
use swatch_core::maps::{DetailLaw, HEIGHT_LAW_POWER, extend_with, inputs_at, maps_at, synthesize};
use swatch_core::patterns::ImageInputs;
use swatch_core::{Material, Tensor, blob};

/// Albedo luminance and height planes of a 5-channel map stack.
fn planes(maps: &Tensor<f32>) -> [Vec<f64>; 2] {
    [luminance(maps, 1), channel(maps, 0)]
}

/// The maps at `size` extended on the R0 maps with `law` (none: their own spectrum), the
/// height lifted to `height_power` of it.
fn extended_maps(
    m: &Material,
    size: usize,
    law: Option<&DetailLaw>,
    height_power: f64,
) -> Option<Tensor<f32>> {
    let base = continued_maps(m, m.r0 as usize)?;
    Some(extend_with(
        &base,
        continued_maps(m, size)?,
        law,
        height_power,
    ))
}

/// The photo's law above R0, measured as a capture measures it.
fn measured_law(photo: &Path, r0: u32) -> Option<DetailLaw> {
    let decoded = DecodedPhoto::read_file(photo, &PhotoLimits::default()).ok()?;
    DetailLaw::of_photo(&decoded, r0).ok().flatten()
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
    // The comparison column's height lift (the product's is HEIGHT_LAW_POWER).
    let other_height: f64 = std::env::var("SWATCH_BENCH_DETAIL_HEIGHT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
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
        "material", "R0", "product", "no law", "version 2", "bicubic", "photo"
    );
    // Per column (product, no law, version 2, bicubic): ratios to the bicubic share and to the
    // photo's, albedo and height.
    let mut to_bicubic = vec![(Vec::new(), Vec::new()); 4];
    let mut to_photo = vec![(Vec::new(), Vec::new()); 4];
    let mut render_to_photo = (Vec::new(), Vec::new(), Vec::new());
    let fitted_dir = std::env::var("SWATCH_BENCH_DETAIL_FIT")
        .ok()
        .map(PathBuf::from);
    // Fitted at k·R0, to the photo: albedo, height and re-render shares over the photo's.
    let mut fitted_to_photo = (Vec::new(), Vec::new(), Vec::new());
    for folder in folders {
        let path = Path::new(&dir).join(&folder).join("material.swatch");
        let Some(mut material) = std::fs::read(&path)
            .ok()
            .and_then(|b| blob::decode(&b).ok())
        else {
            println!("{folder}: no readable material.swatch");
            continue;
        };
        let photo_path = photo_for(&photos, &folder);
        if material.detail.is_none() {
            material.detail = photo_path
                .as_ref()
                .and_then(|p| measured_law(p, material.r0));
        }
        let law = material.detail.clone();
        println!(
            "{folder}: detail law {}",
            law.as_ref().map_or("none".into(), |l| format!(
                "from radius {}, half-octave bands {:?}",
                l.at,
                l.levels
                    .iter()
                    .map(|v| format!("{v:.2e}"))
                    .collect::<Vec<_>>()
            ))
        );
        let r0 = material.r0 as usize;
        let size = k * r0;
        let images = ImageInputs::new();
        let (Ok(product), Some(no_law), Some(v2), Ok(base)) = (
            maps_at(&material, size, &images),
            extended_maps(&material, size, None, HEIGHT_LAW_POWER),
            continued_maps(&material, size),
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
            planes(&no_law).map(|p| share(&p)),
            planes(&v2).map(|p| share(&p)),
            up.each_ref().map(|p| share(p)),
        ];
        let photo = photo_path.as_ref().and_then(|p| {
            load_photo_file(p, size as u32, &PhotoLimits::default())
                .ok()
                .map(|t| share(&luminance(&t, 0)))
        });
        // The same measure one octave down, at R0: how much fine detail the fit itself has.
        let octave = |p: &[f64]| share_above(p, r0, r0 / 2);
        let [oa, oh] = b.each_ref().map(|p| octave(p));
        let photo_r0 = photo_path.as_ref().and_then(|p| {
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
            let img = material.render(maps);
            share(&luminance(&img, 0))
        };
        let lifted = extended_maps(&material, size, law.as_ref(), other_height);
        let (rp, rn, rh) = (lit(&product), lit(&no_law), lifted.as_ref().map(lit));
        let height_lifted = lifted.as_ref().map(|m| share(&channel(m, 0)));
        println!(
            "  re-render at {k}·R0, luminance: product {:.3}%, no law {:.3}%, height at \
             {other_height} of the law {} (its height {})",
            100.0 * rp,
            100.0 * rn,
            rh.map_or("-".into(), |v| format!("{:.3}%", 100.0 * v)),
            height_lifted.map_or("-".into(), |v| format!("{:.3}%", 100.0 * v)),
        );
        if let Some(p) = photo.filter(|p| *p > 0.0) {
            render_to_photo.0.push(rp / p);
            render_to_photo.1.push(rn / p);
            render_to_photo.2.push(rh.unwrap_or(0.0).max(1e-12) / p);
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
        let fitted = fitted_dir.as_ref().and_then(|d| {
            let bytes = std::fs::read(d.join(&folder).join("material.swatch")).ok()?;
            let m = blob::decode(&bytes).ok()?;
            if m.r0 as usize != size {
                println!("  fitted at {size}: its R0 is {}, skipped", m.r0);
                return None;
            }
            let maps = maps_at(&m, size, &images).ok()?;
            let [a, h] = planes(&maps).map(|p| share(&p));
            Some((a, h, share(&luminance(&m.render(&maps), 0))))
        });
        if let Some((a, h, r)) = fitted {
            println!(
                "  fitted at {k}·R0: albedo {:.3}%, height {:.3}%, re-render {:.3}% \
                 (product: {:.3}%, {:.3}%, {:.3}%)",
                100.0 * a,
                100.0 * h,
                100.0 * r,
                100.0 * columns[0][0],
                100.0 * columns[0][1],
                100.0 * rp
            );
            if let Some(p) = photo.filter(|p| *p > 0.0) {
                fitted_to_photo.0.push(a / p);
                fitted_to_photo.1.push(h / p);
                fitted_to_photo.2.push(r / p);
            }
        }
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
                (
                    "nolaw",
                    extended_maps(&material, big, None, HEIGHT_LAW_POWER),
                ),
                (
                    "liftheight",
                    extended_maps(&material, big, law.as_ref(), other_height),
                ),
            ];
            for (label, maps) in sets {
                if let Some(maps) = maps {
                    let img = material.render(&maps);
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
    for (i, label) in ["product", "no law", "version 2", "bicubic"]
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
        "geometric mean, re-render / photo: product ×{:.3}, no law ×{:.3}, height at \
         {other_height} of the law ×{:.3}",
        gmean(&render_to_photo.0),
        gmean(&render_to_photo.1),
        gmean(&render_to_photo.2)
    );
    if !fitted_to_photo.0.is_empty() {
        println!(
            "geometric mean, fitted at {k}·R0 / photo ({} photos): albedo ×{:.3}, height ×{:.3}, \
             re-render ×{:.3}",
            fitted_to_photo.0.len(),
            gmean(&fitted_to_photo.0),
            gmean(&fitted_to_photo.1),
            gmean(&fitted_to_photo.2)
        );
    }
}
