//! Map synthesis on the CPU, as the product runs it: for each size, the full set of files
//! `swatch render` writes (albedo, 16-bit height, height EXR, roughness, normal, re-render),
//! then each map alone as the API draws it (`maps::draw`, 8-bit PNG), each with its wall time
//! and its peak resident memory (the process's high-water mark, reset before each run through
//! `/proc/self/clear_refs`); then every pattern kind at 1024² on one thread.
//!
//! `cargo bench -p swatch-core --bench maps`. `SWATCH_BENCH_MAPS=1024,2048,4096,8192` picks
//! the sizes (default 1024,2048,4096); `SWATCH_BENCH_BLOB=material.swatch` renders a captured
//! material (default: a seeded prior at R0 256 with a detail law); `SWATCH_BENCH_SINGLE=0`
//! skips the single maps; `SWATCH_BENCH_PATTERNS=0` skips the pattern timings.

use std::time::Instant;

use swatch_core::maps::{DetailLaw, MapFormat, MapRequest, MapView, Target, draw, planes_at};
use swatch_core::patterns::{
    ImageInputs, MaterialClass, PatternKind, PatternSpec, class_defaults, generate,
};
use swatch_core::prior::init_weights;
use swatch_core::render::NormalConvention;
use swatch_core::{Architecture, Material, blob};

fn main() {
    let sizes: Vec<usize> = std::env::var("SWATCH_BENCH_MAPS")
        .unwrap_or_else(|_| "1024,2048,4096".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    let flag = |name: &str| std::env::var(name).map_or(true, |v| v != "0");
    let material = match std::env::var("SWATCH_BENCH_BLOB") {
        Ok(path) => match std::fs::read(&path).map(|b| blob::decode(&b)) {
            Ok(Ok(m)) => m,
            Ok(Err(e)) => return println!("{path}: {e}"),
            Err(e) => return println!("{path}: {e}"),
        },
        Err(_) => seeded(),
    };
    println!(
        "== CPU maps ({} rayon threads), R0 {}, {} patterns{}; time and peak RSS",
        rayon::current_num_threads(),
        material.r0,
        material.patterns.len(),
        if material.detail.is_some() {
            ", detail law"
        } else {
            ""
        }
    );
    let images = ImageInputs::new();
    let Ok(dir) = tempfile::tempdir() else {
        return println!("no temporary directory");
    };
    for &size in &sizes {
        let (took, peak, done) = measured(|| full_set(&material, size, &images, dir.path()));
        match done {
            Ok(bytes) => println!(
                "{size:>5}² full set  {took:>7.2} s  peak {:>6} MiB  ({} MiB of files)",
                peak >> 20,
                bytes >> 20
            ),
            Err(e) => println!("{size:>5}² full set: {e}"),
        }
        if !flag("SWATCH_BENCH_SINGLE") {
            continue;
        }
        for target in Target::ALL {
            let request = MapRequest {
                target,
                size: size as u32,
                format: MapFormat::Png,
                normal: NormalConvention::OpenGl,
            };
            let (took, peak, done) = measured(|| draw(&material, &images, &request));
            match done {
                Ok(map) => println!(
                    "{size:>5}² {:<9}  {took:>7.2} s  peak {:>6} MiB  ({} KiB PNG)",
                    target.name(),
                    peak >> 20,
                    map.bytes.len() >> 10
                ),
                Err(e) => println!("{size:>5}² {}: {e}", target.name()),
            }
        }
    }
    if flag("SWATCH_BENCH_PATTERNS") {
        patterns();
    }
}

/// A seeded prior fitted at 256² with the stone defaults and a photo-like detail law.
fn seeded() -> Material {
    let arch = Architecture::default();
    Material {
        arch,
        r0: 256,
        weights: init_weights(&arch, 1).iter().map(|v| v * 3.0).collect(),
        height_scale: 10.0,
        light_scale: 1.0,
        specular: swatch_core::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Stone, 0),
        detail: Some(DetailLaw {
            at: 128,
            levels: vec![3e-4, 1.5e-4, 7e-5],
        }),
    }
}

/// What `swatch render` writes, into `dir`; the bytes written.
fn full_set(
    material: &Material,
    size: usize,
    images: &ImageInputs,
    dir: &std::path::Path,
) -> Result<u64, String> {
    let planes = planes_at(material, size, images).map_err(|e| e.to_string())?;
    MapView::new(material, &planes)
        .write_files(dir, NormalConvention::OpenGl)
        .map_err(|e| e.to_string())
}

/// Runs `f`, returning its wall time in seconds, the peak resident memory (bytes) the process
/// reached while it ran, and its result.
fn measured<T>(f: impl FnOnce() -> T) -> (f64, u64, T) {
    // Writing 5 resets the high-water mark VmHWM to the current RSS (Linux ≥ 4.0).
    let _ = std::fs::write("/proc/self/clear_refs", "5");
    let t = Instant::now();
    let out = f();
    (t.elapsed().as_secs_f64(), peak_rss(), out)
}

/// VmHWM of this process in bytes (0 where /proc is missing).
fn peak_rss() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb << 10)
}

/// Each kind at 1024² on one thread.
fn patterns() {
    println!("== pattern generation, 1024² on one thread");
    let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(1).build() else {
        return;
    };
    for kind in PatternKind::ALL {
        let heavy: Vec<f32> = kind.params().iter().map(|d| d.max).collect();
        for (label, params) in [("defaults", kind.default_params()), ("maxima", heavy)] {
            let spec = PatternSpec::Procedural {
                kind,
                params,
                seed: 1,
            };
            let t = Instant::now();
            let ok = pool
                .install(|| generate(&spec, 1024, &ImageInputs::new()))
                .is_ok();
            println!(
                "{:10} {label:8} {:.3} s{}",
                kind.name(),
                t.elapsed().as_secs_f64(),
                if ok { "" } else { " (failed)" }
            );
        }
    }
}
