//! Seconds per optimisation iteration of the GPU engine at several resolutions.
//!
//! `cargo run --release -p swatch-gpu --example gpu_bench -- [--res 256,512] [--iters 20]`
//! VGG16 with random ImageNet-width filters unless `SWATCH_VGG_WEIGHTS` names a safetensors
//! file. A software adapter is used only with `SWATCH_ALLOW_SOFTWARE=1`.

use std::sync::Arc;
use std::time::Instant;

use swatch_core::{Architecture, Tensor};
use swatch_gpu::{AdapterOptions, DevicePreference, GpuContext, GpuEngine};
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
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    let allow_software = std::env::var("SWATCH_ALLOW_SOFTWARE").as_deref() == Ok("1");
    let ctx = GpuContext::with_options(AdapterOptions {
        preference: DevicePreference::Gpu,
        allow_software,
    })?
    .ok_or("no adapter")?;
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
    for r in res {
        let inputs = pattern(n, r, 0.0);
        let target = pattern(3, r, 0.3);
        let state = initial_state(&arch, 0);
        let before = ctx.storage_bytes_allocated();
        let t0 = Instant::now();
        let mut engine = GpuEngine::new(Arc::clone(&ctx), arch, &inputs, &target, &vgg, state)?;
        let setup = t0.elapsed().as_secs_f64();
        let mut history = Vec::new();
        // One warm-up iteration compiles the remaining pipelines.
        engine.run(1, &mut history)?;
        let t1 = Instant::now();
        let loss = engine.run(iters, &mut history)?;
        let per = t1.elapsed().as_secs_f64() / iters as f64;
        println!(
            "res {r}: {per:.4} s/iteration over {iters} iterations (setup {setup:.2} s), \
             loss {:.5}, device buffers {:.1} MiB",
            loss.total,
            (ctx.storage_bytes_allocated() - before) as f64 / (1 << 20) as f64
        );
    }
    Ok(())
}
