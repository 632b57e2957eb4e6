//! The GPU benchmark: seconds per optimisation iteration of the GPU engine at several
//! resolutions, device memory, and map synthesis times at several sizes.
//!
//! `cargo run --release -p swatch-gpu --example gpu_bench -- [--res 256,512] [--iters 20]
//! [--maps 2048,4096,8192] [--precision f32,f16-forward,f16]` (each precision on the same
//! problem: its time per iteration and final loss, the f16 paths' effect on the loss); `scripts/gpu_bench_bundle.sh` packs it to run on a machine
//! without a Rust toolchain. VGG16 with random ImageNet-width filters unless
//! `SWATCH_VGG_WEIGHTS` names a safetensors file. A software adapter is used only with
//! `SWATCH_ALLOW_SOFTWARE=1`.

use std::sync::Arc;
use std::time::Instant;

use swatch_core::patterns::{ImageInputs, MaterialClass, class_defaults, generate_inputs};
use swatch_core::prior::init_weights;
use swatch_core::{Architecture, Material, Tensor};
use swatch_gpu::ops::conv3x3::Precision;
use swatch_gpu::synth::{self, SynthOptions};
use swatch_gpu::vgg::VggOptions;
use swatch_gpu::{GpuContext, GpuEngine};
use swatch_optim::engine::{Engine, initial_state};
use swatch_optim::vgg::{Vgg, VggArch};

fn pattern(n: usize, r: usize, phase: f32) -> Tensor<f32> {
    let mut t = Tensor::zeros(n, r, r);
    for c in 0..n {
        for y in 0..r {
            for x in 0..r {
                let (u, v) = (x as f32 / r as f32, y as f32 / r as f32);
                let a =
                    std::f32::consts::TAU * ((c + 1) as f32 * u + (c % 3 + 1) as f32 * v + phase);
                t.data[(c * r + y) * r + x] = 0.5 + 0.4 * a.sin();
            }
        }
    }
    t
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut res = vec![256usize, 512];
    let mut iters = 20u32;
    let mut map_sizes = vec![2048usize, 4096, 8192];
    let mut precisions = vec![Precision::F32];
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--res" => {
                res = args
                    .next()
                    .ok_or("--res needs a list")?
                    .split(',')
                    .map(str::parse)
                    .collect::<Result<_, _>>()?
            }
            "--iters" => iters = args.next().ok_or("--iters needs a count")?.parse()?,
            "--precision" => {
                precisions = args
                    .next()
                    .ok_or("--precision needs a list")?
                    .split(',')
                    .map(str::parse)
                    .collect::<Result<_, _>>()?
            }
            "--maps" => {
                map_sizes = args
                    .next()
                    .ok_or("--maps needs a list")?
                    .split(',')
                    .filter(|s| !s.is_empty())
                    .map(str::parse)
                    .collect::<Result<_, _>>()?
            }
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    let ctx = GpuContext::for_benchmarks()?;
    let info = ctx.adapter_info();
    println!(
        "adapter: {} ({:?}, {:?})",
        info.name, info.backend, info.device_type
    );
    let ctx = Arc::new(ctx);
    let vgg: Vgg<f32> = match std::env::var("SWATCH_VGG_WEIGHTS") {
        Ok(path) => Vgg::load_safetensors(path)?,
        Err(_) => Vgg::random(VggArch::Vgg16, 0, [64, 128, 256, 512, 512]),
    };
    let arch = Architecture::default();
    let n = arch.inputs as usize;
    for (r, precision) in res
        .iter()
        .flat_map(|&r| precisions.iter().map(move |&p| (r, p)))
    {
        if precision.needs_f16() && !ctx.has_f16() {
            println!("res {r} {precision:?}: skipped, the adapter has no f16 shaders");
            continue;
        }
        let inputs = pattern(n, r, 0.0);
        let target = pattern(3, r, 0.3);
        let state = initial_state(&arch, 0);
        let before = ctx.storage_bytes_allocated();
        let t0 = Instant::now();
        let options = VggOptions {
            precision,
            ..VggOptions::default()
        };
        let mut engine = GpuEngine::with_options(
            Arc::clone(&ctx),
            arch,
            &inputs,
            &target,
            &vgg,
            state,
            options,
            swatch_optim::loss::PhotoTerm::CAPTURE,
            &[],
        )?;
        let setup = t0.elapsed().as_secs_f64();
        let mut history = Vec::new();
        // One warm-up iteration compiles the remaining pipelines.
        engine.run(1, &mut history)?;
        let t1 = Instant::now();
        let loss = engine.run(iters, &mut history)?;
        let per = t1.elapsed().as_secs_f64() / iters as f64;
        println!(
            "res {r} {precision:?}: {per:.4} s/iteration over {iters} iterations ({:.1} s for 2000; setup \
             {setup:.2} s), loss {:.5}, device buffers {:.1} MiB",
            2000.0 * per,
            loss.total,
            (ctx.storage_bytes_allocated() - before) as f64 / (1 << 20) as f64
        );
        // While the engine's buffers are alive: they are all allocated up front.
        report_memory(&ctx);
        drop(engine);
    }
    maps(&ctx, &map_sizes)
}

/// Device memory as the allocator reports it, where the backend reports it.
fn report_memory(ctx: &GpuContext) {
    match ctx.device().generate_allocator_report() {
        Some(r) => println!(
            "  device memory: {:.1} MiB allocated, {:.1} MiB reserved",
            r.total_allocated_bytes as f64 / (1 << 20) as f64,
            r.total_reserved_bytes as f64 / (1 << 20) as f64
        ),
        None => println!("  device memory: no allocator report on this backend"),
    }
}

/// Map synthesis from a 256² material (wood defaults, a strong random prior) at each size:
/// pattern generation on the CPU and the prior on the GPU, timed apart, after one warm-up.
fn maps(ctx: &GpuContext, sizes: &[usize]) -> Result<(), Box<dyn std::error::Error>> {
    let arch = Architecture::default();
    let material = Material {
        arch,
        r0: 256,
        weights: init_weights(&arch, 1).iter().map(|v| v * 3.0).collect(),
        height_scale: 10.0,
        light_scale: 1.0,
        specular: swatch_core::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Wood, 0),
        detail: None,
    };
    let warm = generate_inputs(&material.patterns, 256, &ImageInputs::new())?;
    synth::synthesize(ctx, &material, &warm, SynthOptions::default())?;
    for &size in sizes {
        let before = ctx.storage_bytes_allocated();
        let t0 = Instant::now();
        let inputs = generate_inputs(&material.patterns, size, &ImageInputs::new())?;
        let t1 = Instant::now();
        let out = synth::synthesize(ctx, &material, &inputs, SynthOptions::default())?;
        let t2 = Instant::now();
        let mean = out.data.iter().map(|&v| v as f64).sum::<f64>() / out.data.len() as f64;
        println!(
            "maps {size}x{size}: {:.3} s on the GPU + {:.3} s of patterns on the CPU \
             ({} threads), device buffers {:.1} MiB, mean value {mean:.4}",
            (t2 - t1).as_secs_f64(),
            (t1 - t0).as_secs_f64(),
            std::thread::available_parallelism().map_or(1, usize::from),
            (ctx.storage_bytes_allocated() - before) as f64 / (1 << 20) as f64
        );
    }
    Ok(())
}
