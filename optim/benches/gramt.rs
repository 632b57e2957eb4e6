use std::time::Instant;
fn main() {
    for &(c, n) in &[(64usize, 16384usize), (128, 4096), (256, 1024), (512, 256), (512, 64)] {
        let f: Vec<f32> = (0..c * n).map(|i| (i % 17) as f32 * 0.1).collect();
        let mut g = vec![0.0f32; c * c];
        swatch_optim::cpu::gram::forward(&f, c, n, 1.0, &mut g);
        let t = Instant::now();
        for _ in 0..10 { swatch_optim::cpu::gram::forward(&f, c, n, 1.0, &mut g); }
        let s = t.elapsed().as_secs_f64() / 10.0;
        let dg = vec![0.001f32; c * c];
        let mut df = vec![0.0f32; c * n];
        let t = Instant::now();
        for _ in 0..10 { swatch_optim::cpu::gram::backward(&f, c, n, 1.0, &dg, &mut df, true); }
        let b = t.elapsed().as_secs_f64() / 10.0;
        println!("c={c} n={n}: fwd {:.2} ms bwd {:.2} ms", s * 1e3, b * 1e3);
    }
}
