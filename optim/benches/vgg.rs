use std::time::Instant;
use swatch_optim::cpu::conv3x3::Conv3x3;
use swatch_optim::cpu::winograd::{Scratch, WinogradKind};

fn main() {
    let shapes = [(3usize, 64usize, 256usize), (64, 64, 256), (128, 128, 128), (256, 256, 64), (512, 512, 32), (512, 512, 16)];
    let only: Option<usize> = std::env::var("ONLY").ok().and_then(|v| v.parse().ok());
    for (si, &(c, k, h)) in shapes.iter().enumerate() {
        if only.is_some_and(|o| o != si) { continue; }
        let w: Vec<f32> = (0..k * c * 9).map(|i| ((i * 7919) % 1000) as f32 / 1000.0 - 0.5).collect();
        let b = vec![0.1f32; k];
        let l = Conv3x3::new(c, k, w, b).unwrap();
        let x: Vec<f32> = (0..c * h * h).map(|i| ((i * 104729) % 1000) as f32 / 1000.0).collect();
        let mut y = vec![0.0f32; k * h * h];
        let mut dx = vec![0.0f32; c * h * h];
        for kind in [WinogradKind::F2, WinogradKind::F4] {
            let mut s = Scratch::new();
            l.forward(kind, &x, h, h, &mut y, true, &mut s);
            l.input_grad(kind, &y, h, h, &mut dx, None, &mut s);
            let reps = 5;
            let t = Instant::now();
            for _ in 0..reps { l.forward(kind, &x, h, h, &mut y, true, &mut s); }
            let tf = t.elapsed().as_secs_f64() / reps as f64;
            let t = Instant::now();
            for _ in 0..reps { l.input_grad(kind, &y, h, h, &mut dx, None, &mut s); }
            let tb = t.elapsed().as_secs_f64() / reps as f64;
            let gf = 2.0 * l.macs(h, h) / 1e9;
            println!("{c:4}->{k:4} {h:4}² {kind:?}: fwd {:7.2} ms ({:6.1} GF/s eff)  bwd {:7.2} ms ({:6.1})", tf * 1e3, gf / tf, tb * 1e3, gf / tb);
        }
    }
}
