//! Edit benchmark (issue 10): seconds for an edit's fine-tune (50 iterations at 256², a
//! pattern edit, and an albedo-guided edit) on the CPU engine, and on the GPU engine where a
//! real adapter is present; then the latency of an instant preview (pattern edits applied to
//! the inputs, maps drawn and encoded, no fine-tune) at 512² and 1024².
//!
//! `cargo bench --workspace --bench edit`. The time of a fine-tune does not depend on the
//! parent's weights, so the parent is a seeded prior on the class defaults of the photo
//! (`SWATCH_BENCH_PHOTO`, default `../shared/photos/tiles/bricks10.png`; a synthetic photo when
//! absent). Pretrained VGG16 from `SWATCH_VGG_WEIGHTS` or the data directory; random filters of
//! the same widths otherwise (same cost). `SWATCH_BENCH_ITERS` (default 50), `SWATCH_BENCH_RES`
//! (default 256), `SWATCH_BENCH_PREVIEW` (sizes, default `512,1024`).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use swatch_core::export;
use swatch_core::guide::GuideMap;
use swatch_core::maps::{MapFormat, MapKind, MapRequest, Target, draw};
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternEdit, class_defaults};
use swatch_core::render::NormalConvention;
use swatch_core::{Architecture, Material, Tensor};
use swatch_gpu::engines::{EngineChoice, device_available};
use swatch_optim::capture::{self, Control, PhotoSource, Progress, Watch};
use swatch_optim::edit::{self, EditSpec, GuideFile};
use swatch_optim::engine::{Device, initial_state};
use swatch_optim::vgg::{Vgg, VggArch};

fn env_u32(name: &str, default: u32) -> u32 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn vgg() -> (Arc<Vgg<f32>>, &'static str) {
    let path = std::env::var_os("SWATCH_VGG_WEIGHTS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/weights/vgg16-hed.safetensors")
        });
    match Vgg::load_safetensors(&path) {
        Ok(v) => (Arc::new(v), "pretrained VGG16"),
        Err(_) => (
            Arc::new(Vgg::random(VggArch::Vgg16, 1, [64, 128, 256, 512, 512])),
            "random VGG16 (no weights found)",
        ),
    }
}

fn photo_bytes(res: usize) -> Vec<u8> {
    let path = std::env::var_os("SWATCH_BENCH_PHOTO")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/photos/tiles/bricks10.png")
        });
    std::fs::read(&path).unwrap_or_else(|_| {
        let mut t = Tensor::zeros(3, res, res);
        for (i, v) in t.data.iter_mut().enumerate() {
            *v = 0.3 + 0.4 * (((i * 7919) % 251) as f32 / 251.0);
        }
        export::png_rgb8(&t).expect("synthetic photo")
    })
}

fn parent(r0: u32) -> Material {
    let patterns = class_defaults(MaterialClass::Tiles, 0);
    let arch = Architecture {
        inputs: patterns.len() as u16,
        ..Architecture::default()
    };
    capture::material(arch, r0, &initial_state(&arch, 0), patterns)
}

/// The first brick input's rows doubled (every tiles material has one), else input 1 re-seeded.
fn pattern_edit(m: &Material) -> PatternEdit {
    let text = m
        .patterns
        .iter()
        .position(|p| patterns::format_spec(p).starts_with("bricks"))
        .map(|i| format!("{}=bricks:rows=16", i + 1))
        .unwrap_or_else(|| "1=fbm:seed=99".into());
    text.parse().expect("edit")
}

fn main() {
    let res = env_u32("SWATCH_BENCH_RES", 256);
    let iters = env_u32("SWATCH_BENCH_ITERS", 50);
    let (vgg, which) = vgg();
    let photo = photo_bytes(res as usize);
    let material = parent(res);
    let edit = pattern_edit(&material);
    let guide = {
        let mut t = Tensor::zeros(3, 64, 64);
        for (c, v) in [0.7f32, 0.3, 0.25].into_iter().enumerate() {
            t.plane_mut(c).fill(v);
        }
        export::png_rgb8(&t).expect("guide")
    };
    println!(
        "== edit fine-tune: {iters} iterations at {res}², {which}, {} rayon threads",
        rayon::current_num_threads()
    );
    let mut devices = vec![Device::Cpu];
    if device_available(Device::Gpu) {
        devices.push(Device::Gpu);
    } else {
        println!("(no real GPU adapter: GPU engine not measured)");
    }
    for device in devices {
        for (name, guides) in [
            ("pattern edit", Vec::new()),
            (
                "pattern edit + albedo guide",
                vec![GuideFile {
                    map: GuideMap::Albedo,
                    bytes: &guide,
                }],
            ),
        ] {
            let t0 = Instant::now();
            let spec = EditSpec {
                edits: vec![edit.clone()],
                iterations: iters,
            };
            let mut prepared = edit::prepare(
                &material,
                PhotoSource::Bytes(&photo),
                &spec,
                &guides,
                &ImageInputs::new(),
            )
            .expect("prepare");
            let prep = t0.elapsed().as_secs_f64();
            let maker = EngineChoice {
                device,
                ..EngineChoice::default()
            };
            let out = capture::run(
                &mut prepared,
                vgg.clone(),
                &maker,
                None,
                iters,
                &mut Watch(|_: &Progress| Control::Continue),
            )
            .expect("run");
            let total = t0.elapsed().as_secs_f64();
            println!(
                "{:>4} {name:<28} {total:6.2} s in all ({prep:.2} s preparing, {:.3} s/it), \
                 final loss {:.4e}",
                out.engine,
                out.seconds / f64::from(iters),
                out.history.last().map_or(f64::NAN, |r| r.terms.total)
            );
        }
    }

    let sizes: Vec<u32> = std::env::var("SWATCH_BENCH_PREVIEW")
        .unwrap_or_else(|_| "512,1024".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    println!(
        "== instant preview (edit applied to the inputs, drawn and encoded on the CPU; median of 5)"
    );
    for size in sizes {
        for target in [Target::Map(MapKind::Albedo), Target::Render] {
            let req = MapRequest {
                target,
                size,
                format: MapFormat::Png,
                normal: NormalConvention::OpenGl,
            };
            let mut times: Vec<f64> = (0..5)
                .map(|_| {
                    let t = Instant::now();
                    let edited = Material {
                        patterns: patterns::apply_edits(
                            &material.patterns,
                            std::slice::from_ref(&edit),
                        )
                        .expect("edit"),
                        ..material.clone()
                    };
                    let png = draw(&edited, &ImageInputs::new(), &req).expect("draw");
                    std::hint::black_box(png);
                    t.elapsed().as_secs_f64()
                })
                .collect();
            times.sort_by(f64::total_cmp);
            println!(
                "{size:>5}² {:<7} {:.3} s (min {:.3} s)",
                target.name(),
                times[2],
                times[0]
            );
        }
    }
}
