//! Times the VGG Gram loss: forward + backward to the image for VGG16 and VGG19 at 256² and
//! 512², with per-layer GFLOP/s (direct-convolution FLOPs divided by the time, so Winograd's
//! savings show as rates above the machine's matrix-product peak).
//!
//! Uses the weights at `SWATCH_VGG_WEIGHTS` for VGG16 when set, random ImageNet-width
//! weights otherwise (the timing does not depend on the values). `VGG_BENCH_QUICK=1` runs
//! VGG16 at 256² only; `VGG_BENCH_SIZES=64,128` picks the sizes; `VGG_BENCH_LAYERS=1` prints
//! every layer.

use std::time::Instant;

use swatch_core::Tensor;
use swatch_optim::{GramLoss, Vgg, VggArch};

fn image(r: usize, seed: u64) -> Tensor<f32> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let data = (0..3 * r * r)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 40) as f32 / (1u64 << 24) as f32
        })
        .collect();
    Tensor::from_vec(3, r, r, data)
}

/// Single-layer timings (minimum over repetitions, robust to a busy machine):
/// `VGG_BENCH_CONV=1`, with `VGG_CHUNK_TILES` to try chunk sizes.
fn conv_layers() {
    use swatch_optim::cpu::conv3x3::Conv3x3;
    use swatch_optim::cpu::winograd::{Scratch, WinogradKind};
    let chunk = std::env::var("VGG_CHUNK_TILES")
        .ok()
        .and_then(|v| v.parse().ok());
    let shapes = [
        (3usize, 64usize, 256usize),
        (64, 64, 256),
        (128, 128, 128),
        (256, 256, 64),
        (512, 512, 32),
        (512, 512, 16),
    ];
    for &(c, k, h) in &shapes {
        let w: Vec<f32> = (0..k * c * 9)
            .map(|i| ((i * 7919) % 1000) as f32 / 1000.0 - 0.5)
            .collect();
        let l = Conv3x3::new(c, k, w, vec![0.1f32; k]).expect("shape");
        let x: Vec<f32> = (0..c * h * h)
            .map(|i| ((i * 104729) % 1000) as f32 / 1000.0)
            .collect();
        let mut y = vec![0.0f32; k * h * h];
        let mut dx = vec![0.0f32; c * h * h];
        for kind in [WinogradKind::F2, WinogradKind::F4] {
            let mut s = Scratch::new();
            s.set_chunk_tiles(chunk);
            let (mut tf, mut tb) = (f64::INFINITY, f64::INFINITY);
            for _ in 0..8 {
                let t = Instant::now();
                l.forward(kind, &x, h, h, &mut y, true, &mut s);
                tf = tf.min(t.elapsed().as_secs_f64());
                let t = Instant::now();
                l.input_grad(kind, &y, h, h, &mut dx, None, &mut s);
                tb = tb.min(t.elapsed().as_secs_f64());
            }
            let gf = 2.0 * l.macs(h, h) / 1e9;
            println!(
                "{c:4}->{k:4} {h:4}² {kind:?}: fwd {:7.2} ms ({:6.1} GFLOP/s)  bwd {:7.2} ms ({:6.1})",
                tf * 1e3,
                gf / tf,
                tb * 1e3,
                gf / tb
            );
        }
    }
}

fn main() {
    if std::env::var("VGG_BENCH_CONV").is_ok() {
        conv_layers();
        return;
    }
    let quick = std::env::var("VGG_BENCH_QUICK").is_ok();
    let layers = std::env::var("VGG_BENCH_LAYERS").is_ok();
    let reps: usize = std::env::var("VGG_BENCH_REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    println!("threads: {}", rayon::current_num_threads());
    let archs: &[VggArch] = if quick {
        &[VggArch::Vgg16]
    } else {
        &[VggArch::Vgg16, VggArch::Vgg19]
    };
    let sizes: Vec<usize> = match std::env::var("VGG_BENCH_SIZES") {
        Ok(v) => v.split(',').filter_map(|r| r.trim().parse().ok()).collect(),
        Err(_) if quick => vec![256],
        Err(_) => vec![256, 512],
    };
    for &arch in archs {
        let vgg = match (arch, std::env::var("SWATCH_VGG_WEIGHTS")) {
            (VggArch::Vgg16, Ok(p)) => match Vgg::load_safetensors(&p) {
                Ok(v) => {
                    println!("{}: weights from {p}", arch.name());
                    v
                }
                Err(e) => {
                    println!("{}: {e}; using random weights", arch.name());
                    Vgg::random(arch, 1, VggArch::IMAGENET_WIDTHS)
                }
            },
            _ => Vgg::random(arch, 1, VggArch::IMAGENET_WIDTHS),
        };
        let vgg = std::sync::Arc::new(vgg);
        for &r in &sizes {
            let target = image(r, 1);
            let x = image(r, 2);
            let t = Instant::now();
            let mut loss = GramLoss::new(vgg.clone(), &target).expect("valid target");
            let chunk = std::env::var("VGG_CHUNK_TILES")
                .ok()
                .and_then(|v| v.parse().ok());
            loss.workspace_mut().scratch_mut().set_chunk_tiles(chunk);
            let setup = t.elapsed().as_secs_f64();
            // Warm-up (first use transforms the filters for this size's tile kinds).
            let _ = loss.evaluate(&x).expect("valid");
            let mut best = f64::INFINITY;
            let mut sum = 0.0;
            let mut best_timings = Vec::new();
            for _ in 0..reps {
                let t = Instant::now();
                let e = loss.evaluate(&x).expect("valid");
                let s = t.elapsed().as_secs_f64();
                std::hint::black_box(&e);
                sum += s;
                if s < best {
                    best = s;
                    best_timings = loss.timings().to_vec();
                }
            }
            let t = Instant::now();
            let _ = loss.value_only(&x).expect("valid");
            let fwd = t.elapsed().as_secs_f64();
            let flops = 2.0 * vgg.forward_flops(r, r);
            println!(
                "{} {r}x{r}: forward+backward best {best:.3} s, mean {:.3} s over {reps} \
                 ({:.0} GFLOP direct-equivalent, {:.0} GFLOP/s); forward only {fwd:.3} s; \
                 setup (target + filter transforms) {setup:.2} s",
                arch.name(),
                sum / reps as f64,
                flops / 1e9,
                flops / best / 1e9
            );
            let conv_f: f64 = best_timings
                .iter()
                .filter(|t| t.name.ends_with("fwd") && t.direct_flops > 0.0)
                .map(|t| t.seconds)
                .sum();
            let conv_b: f64 = best_timings
                .iter()
                .filter(|t| t.name.ends_with("bwd") && t.direct_flops > 0.0)
                .map(|t| t.seconds)
                .sum();
            let other: f64 = best_timings
                .iter()
                .filter(|t| t.direct_flops == 0.0)
                .map(|t| t.seconds)
                .sum();
            println!(
                "  conv fwd {conv_f:.3} s, conv bwd {conv_b:.3} s, pool/gram/other {other:.3} s"
            );
            if layers || (r == 256 && arch == VggArch::Vgg16) {
                for t in &best_timings {
                    if t.direct_flops > 0.0 {
                        println!(
                            "    {:14} {:7.2} ms {:7.1} GFLOP/s",
                            t.name,
                            t.seconds * 1e3,
                            t.direct_flops / t.seconds / 1e9
                        );
                    } else {
                        println!("    {:14} {:7.2} ms", t.name, t.seconds * 1e3);
                    }
                }
            }
        }
    }
}
