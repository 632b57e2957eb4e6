use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;

fn rand_vec(rng: &mut ChaCha8Rng, n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(lo..hi)).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Checks `<grad, dir>` against the central difference of `f` along `dir`.
fn check_directional(f: impl Fn(&[f64]) -> f64, x: &[f64], grad: &[f64], seed: u64, what: &str) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..3 {
        let dir = rand_vec(&mut rng, x.len(), -1.0, 1.0);
        let eps = 1e-6;
        let plus: Vec<f64> = x.iter().zip(&dir).map(|(a, d)| a + eps * d).collect();
        let minus: Vec<f64> = x.iter().zip(&dir).map(|(a, d)| a - eps * d).collect();
        let fd = (f(&plus) - f(&minus)) / (2.0 * eps);
        let an = dot(grad, &dir);
        let rel = (fd - an).abs() / fd.abs().max(an.abs()).max(1e-12);
        assert!(
            rel < 1e-6,
            "{what}: finite difference {fd} vs analytic {an} (rel {rel})"
        );
    }
}

/// Naive circular depth-wise correlation written from the definition, as a reference.
fn depthwise_reference(
    x: &[f64],
    c: usize,
    h: usize,
    w: usize,
    kern: &[f64],
    k: usize,
) -> Vec<f64> {
    let r = k as isize / 2;
    let mut out = vec![0.0; c * h * w];
    for ch in 0..c {
        for y in 0..h {
            for xx in 0..w {
                let mut s = 0.0;
                for u in 0..k {
                    for v in 0..k {
                        let sy = (y as isize + u as isize - r).rem_euclid(h as isize) as usize;
                        let sx = (xx as isize + v as isize - r).rem_euclid(w as isize) as usize;
                        s += kern[ch * k * k + u * k + v] * x[(ch * h + sy) * w + sx];
                    }
                }
                out[(ch * h + y) * w + xx] = s;
            }
        }
    }
    out
}

#[test]
fn depthwise_matches_the_definition_including_planes_smaller_than_the_kernel() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for (h, w, k) in [(7, 9, 5), (3, 4, 5), (16, 16, 3), (2, 2, 5)] {
        let c = 3;
        let x = rand_vec(&mut rng, c * h * w, -1.0, 1.0);
        let kern = rand_vec(&mut rng, c * k * k, -1.0, 1.0);
        let got = depthwise::forward(&x, c, h, w, &kern, k, &[0.0; 3]);
        let want = depthwise_reference(&x, c, h, w, &kern, k);
        for (a, b) in got.iter().zip(&want) {
            assert!((a - b).abs() < 1e-12, "{h}x{w} k={k}: {a} vs {b}");
        }
    }
}

#[test]
fn depthwise_backward_matches_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    // Rows narrower than the kernel's reach, and rows longer than the sums' lanes.
    for (c, h, w, k) in [(2, 6, 7, 5), (2, 3, 2, 5), (2, 5, 70, 5)] {
        let x = rand_vec(&mut rng, c * h * w, -1.0, 1.0);
        let kern = rand_vec(&mut rng, c * k * k, -1.0, 1.0);
        let bias = rand_vec(&mut rng, c, -1.0, 1.0);
        let probe = rand_vec(&mut rng, c * h * w, -1.0, 1.0);
        let g = depthwise::backward(&x, c, h, w, &kern, k, &probe);
        let loss = |x: &[f64], kern: &[f64], b: &[f64]| {
            dot(&depthwise::forward(x, c, h, w, kern, k, b), &probe)
        };
        check_directional(|v| loss(v, &kern, &bias), &x, &g.dx, 3, "depthwise dx");
        check_directional(|v| loss(&x, v, &bias), &kern, &g.dk, 4, "depthwise dk");
        check_directional(|v| loss(&x, &kern, v), &bias, &g.db, 5, "depthwise db");
    }
}

#[test]
fn pointwise_backward_matches_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let (cin, cout, n) = (3, 4, 5000); // more than one chunk
    let x = rand_vec(&mut rng, cin * n, -1.0, 1.0);
    let w = rand_vec(&mut rng, cout * cin, -1.0, 1.0);
    let b = rand_vec(&mut rng, cout, -1.0, 1.0);
    let probe = rand_vec(&mut rng, cout * n, -1.0, 1.0);
    let g = pointwise::backward(&x, cin, &w, cout, &probe, true);
    let loss =
        |x: &[f64], w: &[f64], b: &[f64]| dot(&pointwise::forward(x, cin, w, b, cout), &probe);
    check_directional(|v| loss(v, &w, &b), &x, &g.dx, 7, "pointwise dx");
    check_directional(|v| loss(&x, v, &b), &w, &g.dw, 8, "pointwise dw");
    check_directional(|v| loss(&x, &w, v), &b, &g.db, 9, "pointwise db");
}

#[test]
fn activations_backward_match_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(10);
    // Keep away from LeakyReLU's kink at 0.
    let x: Vec<f64> = rand_vec(&mut rng, 50, 0.05, 2.0)
        .into_iter()
        .enumerate()
        .map(|(i, v)| if i % 2 == 0 { v } else { -v })
        .collect();
    let probe = rand_vec(&mut rng, 50, -1.0, 1.0);
    for (name, f, b) in [
        (
            "leaky_relu",
            activation::leaky_relu::<f64> as fn(&mut [f64]),
            activation::leaky_relu_backward::<f64> as fn(&[f64], &mut [f64]),
        ),
        (
            "sigmoid",
            activation::sigmoid::<f64>,
            activation::sigmoid_backward::<f64>,
        ),
    ] {
        let mut y = x.clone();
        f(&mut y);
        let mut g = probe.clone();
        b(&y, &mut g);
        let loss = |v: &[f64]| {
            let mut y = v.to_vec();
            f(&mut y);
            dot(&y, &probe)
        };
        check_directional(loss, &x, &g, 11, name);
    }
}

fn random_inputs(arch: &Architecture, r: usize, seed: u64) -> Tensor<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    Tensor::from_vec(
        arch.inputs as usize,
        r,
        r,
        rand_vec(&mut rng, arch.inputs as usize * r * r, 0.0, 1.0),
    )
}

#[test]
fn whole_prior_gradient_matches_directional_derivatives() {
    let arch = Architecture::default();
    let weights: Vec<f64> = init_weights(&arch, 3)
        .iter()
        .map(|&v| v as f64 * 2.0)
        .collect();
    let inputs = random_inputs(&arch, 12, 4);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let probe = Tensor::from_vec(5, 12, 12, rand_vec(&mut rng, 5 * 144, -1.0, 1.0));
    let fwd = forward(&arch, &weights, &inputs);
    let grad = backward(&arch, &weights, &fwd, &probe);
    let signs =
        |f: &Forward<f64>| -> Vec<bool> { f.hidden.iter().flatten().map(|v| *v > 0.0).collect() };
    let base = signs(&fwd);
    let mut checked = 0;
    for _ in 0..20 {
        let dir = rand_vec(&mut rng, weights.len(), -1.0, 1.0);
        let eps = 1e-7;
        let at =
            |s: f64| -> Vec<f64> { weights.iter().zip(&dir).map(|(w, d)| w + s * d).collect() };
        let (fp, fm) = (
            forward(&arch, &at(eps), &inputs),
            forward(&arch, &at(-eps), &inputs),
        );
        // A step that crosses a LeakyReLU kink is not a fair test of the derivative.
        if signs(&fp) != base || signs(&fm) != base {
            continue;
        }
        let fd = (dot(&fp.maps.data, &probe.data) - dot(&fm.maps.data, &probe.data)) / (2.0 * eps);
        let an = dot(&grad, &dir);
        let rel = (fd - an).abs() / fd.abs().max(an.abs());
        assert!(
            rel < 1e-6,
            "prior weights: finite difference {fd} vs analytic {an} (rel {rel})"
        );
        checked += 1;
    }
    assert!(checked >= 3, "only {checked} directions avoided every kink");
}

#[test]
fn prior_on_tiled_inputs_equals_tiled_output() {
    let arch = Architecture::default();
    let weights = init_weights(&arch, 7);
    let inputs: Tensor<f32> = random_inputs(&arch, 32, 8).cast();
    let once = forward(&arch, &weights, &inputs).maps.tile(2, 2);
    let tiled = forward(&arch, &weights, &inputs.tile(2, 2)).maps;
    let worst = once
        .data
        .iter()
        .zip(&tiled.data)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f32::max);
    assert!(worst <= 1e-5, "tiling changed the output by {worst}");
}

#[test]
fn initialisation_is_seeded_and_follows_pytorch_fans() {
    let arch = Architecture::default();
    let a = init_weights(&arch, 42);
    assert_eq!(a, init_weights(&arch, 42));
    assert_ne!(a, init_weights(&arch, 43));
    let l = Layout::new(&arch);
    assert_eq!(l.len(), 1285);
    let bound = (6.0f32 / 425.0).sqrt();
    let c1 = &a[l.c1.0.clone()];
    let max = c1.iter().fold(0.0f32, |m, v| m.max(v.abs()));
    assert!(
        max <= bound && max > 0.9 * bound,
        "depth-wise weights reach {max}, bound {bound}"
    );
    let biases: Vec<f32> = [&l.p1.1, &l.c1.1, &l.p2.1, &l.c2.1, &l.p3.1]
        .iter()
        .flat_map(|r| a[(*r).clone()].to_vec())
        .collect();
    let std = (biases.iter().map(|b| b * b).sum::<f32>() / biases.len() as f32).sqrt();
    assert!((0.01..0.03).contains(&std), "bias std {std}");
}
