//! Map synthesis on the CPU: seconds to regenerate the patterns, run the resampled prior and
//! extend the result on the R0 maps at each size, for materials optimised at 64² and 256² (kernels resampled by up to 128×);
//! then every pattern kind at 1024² on one thread, at its defaults and at its costliest
//! parameters.
//!
//! `cargo bench -p swatch-core --bench maps`; `SWATCH_BENCH_MAPS=1024,2048,4096` picks sizes.

use std::time::Instant;

use swatch_core::maps::{extend, synthesize};
use swatch_core::patterns::{
    ImageInputs, MaterialClass, PatternKind, PatternSpec, class_defaults, generate, generate_inputs,
};
use swatch_core::prior::init_weights;
use swatch_core::{Architecture, Material};

fn main() {
    let sizes: Vec<usize> = std::env::var("SWATCH_BENCH_MAPS")
        .unwrap_or_else(|_| "1024,2048,4096".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    println!(
        "== CPU map synthesis ({} rayon threads)",
        rayon::current_num_threads()
    );
    for r0 in [64u32, 256] {
        let arch = Architecture::default();
        let material = Material {
            arch,
            r0,
            weights: init_weights(&arch, 1).iter().map(|v| v * 3.0).collect(),
            height_scale: 10.0,
            light_scale: 1.0,
            specular: swatch_core::render::DEFAULT_SPECULAR,
            patterns: class_defaults(MaterialClass::Wood, 0),
            detail: None,
        };
        for &size in &sizes {
            let t0 = Instant::now();
            let Ok(inputs) = generate_inputs(&material.patterns, size, &ImageInputs::new()) else {
                println!("size {size}: cannot generate the patterns");
                continue;
            };
            let t1 = Instant::now();
            let maps = synthesize(&material, &inputs);
            let t2 = Instant::now();
            // Above R0 the product rebuilds the maps on the R0 ones (`maps::extend`).
            let base = generate_inputs(&material.patterns, r0 as usize, &ImageInputs::new())
                .map(|low| synthesize(&material, &low));
            let extended = base.map(|b| extend(&b, maps.clone(), material.detail.as_ref()));
            let t3 = Instant::now();
            let side = swatch_core::maps::kernel::resampled_radius(2, size as f64 / r0 as f64);
            println!(
                "r0 {r0:>3} -> {size:>4}x{size:<4} ({:>3}-tap kernels): prior {:.2} s, patterns {:.2} s, \
                 extension {:.2} s, total {:.2} s (mean {:.4})",
                2 * side + 1,
                (t2 - t1).as_secs_f64(),
                (t1 - t0).as_secs_f64(),
                (t3 - t2).as_secs_f64(),
                (t3 - t0).as_secs_f64(),
                extended.map_or(f64::NAN, |m| m.data.iter().map(|&v| v as f64).sum::<f64>()
                    / m.data.len() as f64)
            );
        }
    }
    patterns();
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
