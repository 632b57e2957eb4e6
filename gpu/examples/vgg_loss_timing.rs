//! Times the GPU VGG Gram loss (value and image gradient) with random ImageNet-width VGG16
//! filters, against the CPU loss, and prints the f16 variant's deviation where supported.
//!
//! `cargo run --release -p swatch-gpu --example vgg_loss_timing -- [side] [iterations]`
//! (defaults 64 and 3; a software adapter is accepted, so expect seconds there).

use std::time::Instant;

use swatch_core::Tensor;
use swatch_gpu::ops::conv3x3::Precision;
use swatch_gpu::vgg::{GpuLoss, GpuVgg, VggOptions};
use swatch_gpu::{GpuContext, GpuError};
use swatch_optim::{GramLoss, Vgg, VggArch};

fn image(side: usize, seed: u64) -> Tensor<f32> {
    // A cheap deterministic pattern in [0, 1]; the timing does not depend on the values.
    let n = 3 * side * side;
    let data = (0..n)
        .map(|i| ((i as u64 * 2654435761 + seed * 97) % 1000) as f32 / 999.0)
        .collect();
    Tensor::from_vec(3, side, side, data)
}

fn main() -> Result<(), GpuError> {
    let mut args = std::env::args().skip(1);
    let side: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(64);
    let iters: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(3).max(1);
    let Some(ctx) = GpuContext::new_for_tests()? else {
        println!("no wgpu adapter");
        return Ok(());
    };
    println!("adapter: {}", ctx.adapter_info().name);
    let vgg = Vgg::<f32>::random(VggArch::Vgg16, 1, VggArch::IMAGENET_WIDTHS);
    let flops = 2.0 * vgg.forward_flops(side, side);
    let (target, img) = (image(side, 1), image(side, 2));

    let mut precisions = vec![Precision::F32];
    if ctx.has_f16() {
        precisions.push(Precision::F16);
    }
    let mut reference = None;
    for precision in precisions {
        let options = VggOptions {
            precision,
            ..VggOptions::default()
        };
        let mut loss = GpuLoss::new(&ctx, GpuVgg::new(&ctx, &vgg, options)?, &target)?;
        let first = loss.evaluate(&ctx, &img)?;
        let t0 = Instant::now();
        for _ in 0..iters {
            loss.evaluate(&ctx, &img)?;
        }
        let s = t0.elapsed().as_secs_f64() / iters as f64;
        println!(
            "GPU {precision:?} {side}²: {:.1} ms per value + gradient ({:.1} GFLOP/s of \
             direct-convolution work), TD {:.4e}, L1 {:.4e}",
            s * 1e3,
            flops / s * 1e-9,
            first.td,
            first.l1
        );
        match &reference {
            None => reference = Some(first),
            Some(r) => {
                let scale = r.grad.data.iter().fold(0.0f32, |m, v| m.max(v.abs()));
                let err = r
                    .grad
                    .data
                    .iter()
                    .zip(&first.grad.data)
                    .fold(0.0f32, |m, (a, b)| m.max((a - b).abs()));
                println!(
                    "  f16 against f32: TD {:.2e} relative, gradient {:.2e} of its largest value",
                    ((first.td - r.td) / r.td).abs(),
                    err / scale
                );
            }
        }
    }
    let mut cpu = GramLoss::new(vgg, &target).map_err(|e| GpuError::Invalid(e.to_string()))?;
    let t0 = Instant::now();
    let e = cpu
        .evaluate(&img)
        .map_err(|e| GpuError::Invalid(e.to_string()))?;
    println!(
        "CPU f32 {side}²: {:.1} ms, TD {:.4e}, L1 {:.4e}",
        t0.elapsed().as_secs_f64() * 1e3,
        e.td,
        e.l1
    );
    Ok(())
}
