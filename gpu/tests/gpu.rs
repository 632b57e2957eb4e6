//! Every GPU op against its CPU twin in `swatch_core`, at small sizes.
//!
//! One context serves the whole binary. Without any adapter the tests print why and pass;
//! with `SWATCH_REQUIRE_GPU=1` they fail instead, so a machine that should have one (CI with
//! lavapipe) cannot skip silently. Run them with
//! `WGPU_BACKEND=vulkan cargo test -p swatch-gpu -- --nocapture` to see the adapter and times.

use std::cell::Cell;
use std::sync::{Arc, OnceLock};
use std::time::Instant;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use swatch_core::{Architecture, Tensor};
use swatch_gpu::ops::activation;
use swatch_gpu::ops::adam::{self, AdamHyper};
use swatch_gpu::ops::depthwise::{self, Depthwise};
use swatch_gpu::ops::pointwise::{self, Pointwise};
use swatch_gpu::ops::prior::GpuPrior;
use swatch_gpu::ops::render::{GpuRenderer, ScalarsAt};
use swatch_gpu::{DevicePreference, GpuContext, GpuError};

/// Agreement required of every value: relative to the largest magnitude of the reference.
const TOL: f64 = 1e-4;

thread_local! {
    /// Worst `error / scale` seen by [`assert_close`] in the current test (one per thread).
    static WORST: Cell<f64> = const { Cell::new(0.0) };
}

static CONTEXT: OnceLock<Option<Arc<GpuContext>>> = OnceLock::new();

/// The shared test context, or `None` (after saying so) when there is no adapter at all.
fn context() -> Option<&'static GpuContext> {
    let ctx = CONTEXT
        .get_or_init(|| {
            let ctx = GpuContext::new_for_tests()
                .unwrap_or_else(|e| panic!("an adapter exists but the device failed: {e}"));
            if let Some(c) = &ctx {
                let i = c.adapter_info();
                println!(
                    "wgpu adapter: {} ({:?}, {:?}, driver {} {})",
                    i.name, i.backend, i.device_type, i.driver, i.driver_info
                );
            }
            ctx.map(Arc::new)
        })
        .as_deref();
    if ctx.is_none() {
        assert!(
            std::env::var("SWATCH_REQUIRE_GPU").as_deref() != Ok("1"),
            "SWATCH_REQUIRE_GPU=1 but there is no wgpu adapter"
        );
        println!(
            "skipped: no wgpu adapter (install mesa-vulkan-drivers and set WGPU_BACKEND=vulkan)"
        );
    }
    ctx
}

/// Runs `f` on the test context, timing it; returns quietly when there is none.
fn run(name: &str, f: fn(&GpuContext) -> Result<(), GpuError>) {
    let Some(ctx) = context() else { return };
    WORST.with(|w| w.set(0.0));
    let t0 = Instant::now();
    if let Err(e) = f(ctx) {
        panic!("{name}: {e}");
    }
    println!(
        "{name}: {:.1} ms on {}, worst error {:.1e} of the reference's largest value",
        t0.elapsed().as_secs_f64() * 1e3,
        ctx.adapter_info().name,
        WORST.with(Cell::get)
    );
}

/// One `#[test]` per function `fn(&GpuContext) -> Result<(), GpuError>` of a module
/// (`cases` unless named first).
macro_rules! gpu_tests {
    ($module:ident: $($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                run(stringify!($name), $module::$name);
            }
        )*
    };
    ($($name:ident),* $(,)?) => {
        gpu_tests!(cases: $($name),*);
    };
}

gpu_tests!(
    the_context_reports_its_adapter_and_auto_never_takes_a_software_one,
    pointwise_forward_matches_the_cpu,
    pointwise_backward_matches_the_cpu_across_several_pixel_chunks,
    depthwise_forward_matches_the_cpu_for_every_odd_kernel,
    depthwise_backward_matches_the_cpu_for_every_odd_kernel,
    depthwise_wraps_correctly_on_planes_smaller_than_the_kernel,
    activations_match_the_cpu_forward_and_backward,
    the_whole_prior_matches_the_cpu_forward_and_backward,
    the_prior_backward_is_bitwise_deterministic,
    render_forward_matches_the_cpu,
    render_backward_matches_the_cpu_with_positive_and_negative_height_scale,
    render_backward_matches_the_cpu_where_pixels_saturate,
    render_backward_is_bitwise_deterministic,
    adam_matches_the_pytorch_formula_over_several_steps,
    mismatched_sizes_are_shape_errors_not_device_errors,
);

fn random(n: usize, lo: f32, hi: f32, seed: u64) -> Vec<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n).map(|_| rng.random_range(lo..hi)).collect()
}

/// Asserts `max |gpu − cpu| ≤ TOL · max |cpu|`, and that the reference is not all zeros.
fn assert_close(what: &str, gpu: &[f32], cpu: &[f32]) {
    let scale = cpu.iter().fold(0.0f64, |m, v| m.max(v.abs() as f64));
    assert_close_to(what, gpu, cpu, scale);
}

/// Asserts `max |gpu − cpu| ≤ TOL · scale` for a positive `scale`.
fn assert_close_to(what: &str, gpu: &[f32], cpu: &[f32], scale: f64) {
    assert_eq!(gpu.len(), cpu.len(), "{what}: lengths differ");
    assert!(
        gpu.iter().all(|v| v.is_finite()),
        "{what}: non-finite GPU value"
    );
    assert!(
        scale > 0.0,
        "{what}: the reference is all zeros, the test proves nothing"
    );
    let (worst, at) = gpu
        .iter()
        .zip(cpu)
        .enumerate()
        .map(|(k, (g, c))| ((*g as f64 - *c as f64).abs(), k))
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
    WORST.with(|w| w.set(w.get().max(worst / scale)));
    if std::env::var("SWATCH_GPU_VERBOSE").is_ok() {
        println!("  {what}: {:.1e}", worst / scale);
    }
    assert!(
        worst <= TOL * scale,
        "{what}: value {at}: GPU {} vs CPU {} (error {worst:.3e}, scale {scale:.3e})",
        gpu[at],
        cpu[at]
    );
}

/// Maps kept away from the renderer's clamps, as the CPU tests choose them.
fn random_maps(r: usize, seed: u64) -> Tensor<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut m = Tensor::zeros(5, r, r);
    for c in 0..5 {
        let range = match c {
            0 => 0.05..0.95,
            4 => 0.35..0.9,
            _ => 0.1..0.9,
        };
        for v in m.plane_mut(c) {
            *v = rng.random_range(range.clone());
        }
    }
    m
}

mod cases {
    use super::*;
    use swatch_core::prior::pointwise as cpu_pw;
    use swatch_core::prior::{self, activation as cpu_act, depthwise as cpu_dw};
    use swatch_core::render;

    pub fn the_context_reports_its_adapter_and_auto_never_takes_a_software_one(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let info = ctx.adapter_info();
        assert!(!info.name.is_empty());
        println!("adapter {:?}, software: {}", info.name, ctx.is_software());
        if let Some(auto) = GpuContext::new(DevicePreference::Auto)? {
            assert!(
                !auto.is_software(),
                "auto chose {}",
                auto.adapter_info().name
            );
        } else {
            assert!(ctx.is_software(), "a real GPU exists but auto found none");
            assert!(matches!(
                GpuContext::new(DevicePreference::Gpu),
                Err(GpuError::NoAdapter { .. })
            ));
        }
        Ok(())
    }

    pub fn pointwise_forward_matches_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
        for (cin, cout, n, seed) in [(5, 16, 256, 1), (16, 5, 13 * 11, 2), (3, 7, 4500, 3)] {
            let x = random(cin * n, -1.0, 1.0, seed);
            // Weights after some padding, to exercise the offset.
            let at = 7;
            let mut w = random(at + cout * cin + cout, -0.5, 0.5, seed + 10);
            w[..at].fill(f32::NAN);
            let cpu = cpu_pw::forward(
                &x,
                cin,
                &w[at..at + cout * cin],
                &w[at + cout * cin..],
                cout,
            );
            let (gx, gw, gz) = (ctx.upload(&x)?, ctx.upload(&w)?, ctx.zeros(cout * n)?);
            let mut enc = ctx.encoder();
            let shape = Pointwise {
                cin,
                cout,
                pixels: n,
            };
            pointwise::forward(ctx, &mut enc, shape, &gx, &gw, at, &gz)?;
            ctx.submit(enc)?;
            assert_close(
                &format!("1×1 forward {cin}→{cout}, {n} px"),
                &ctx.read(&gz)?,
                &cpu,
            );
        }
        Ok(())
    }

    pub fn pointwise_backward_matches_the_cpu_across_several_pixel_chunks(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // 9000 pixels span three 4096-pixel chunks, the last one partial.
        for (cin, cout, n, seed) in [(5, 16, 256, 4), (16, 5, 9000, 5)] {
            let x = random(cin * n, -1.0, 1.0, seed);
            let w = random(cout * cin + cout, -0.5, 0.5, seed + 10);
            let g = random(cout * n, -1.0, 1.0, seed + 20);
            let cpu = cpu_pw::backward(&x, cin, &w[..cout * cin], cout, &g, true);
            let shape = Pointwise {
                cin,
                cout,
                pixels: n,
            };
            let (gx, gw, gg) = (ctx.upload(&x)?, ctx.upload(&w)?, ctx.upload(&g)?);
            let dx = ctx.zeros(cin * n)?;
            let scratch = ctx.zeros(shape.scratch_len())?;
            // Gradient slots after an offset, surrounded by sentinels that must survive.
            let grad = ctx.upload(&vec![123.0; 3 + shape.param_len() + 2])?;
            let mut enc = ctx.encoder();
            pointwise::backward_input(ctx, &mut enc, shape, &gw, 0, &gg, &dx)?;
            pointwise::backward_params(ctx, &mut enc, shape, &gx, &gg, &scratch, &grad, 3)?;
            ctx.submit(enc)?;
            assert_close("1×1 input gradient", &ctx.read(&dx)?, &cpu.dx);
            let grad = ctx.read(&grad)?;
            assert_eq!(&grad[..3], &[123.0; 3]);
            assert_eq!(&grad[grad.len() - 2..], &[123.0; 2]);
            let pl = shape.param_len();
            assert_close("1×1 weight gradient", &grad[3..3 + cout * cin], &cpu.dw);
            assert_close("1×1 bias gradient", &grad[3 + cout * cin..3 + pl], &cpu.db);
        }
        Ok(())
    }

    fn depthwise_case(
        ctx: &GpuContext,
        c: usize,
        h: usize,
        w: usize,
        k: usize,
        seed: u64,
    ) -> Result<(), GpuError> {
        let n = c * h * w;
        let a = random(n, -1.0, 1.0, seed);
        let kern = random(c * k * k + c, -0.5, 0.5, seed + 1);
        let g = random(n, -1.0, 1.0, seed + 2);
        let (kk, bias) = kern.split_at(c * k * k);
        let fwd = cpu_dw::forward(&a, c, h, w, kk, k, bias);
        let bwd = cpu_dw::backward(&a, c, h, w, kk, k, &g);
        let shape = Depthwise {
            channels: c,
            height: h,
            width: w,
            kernel: k,
        };
        let (ga, gk, gg) = (ctx.upload(&a)?, ctx.upload(&kern)?, ctx.upload(&g)?);
        let (z, dx) = (ctx.zeros(n)?, ctx.zeros(n)?);
        let scratch = ctx.zeros(shape.scratch_len())?;
        let grad = ctx.zeros(shape.param_len())?;
        let mut enc = ctx.encoder();
        depthwise::forward(ctx, &mut enc, shape, &ga, &gk, 0, &z)?;
        depthwise::backward_input(ctx, &mut enc, shape, &gk, 0, &gg, &dx)?;
        depthwise::backward_params(ctx, &mut enc, shape, &ga, &gg, &scratch, &grad, 0)?;
        ctx.submit(enc)?;
        let what = format!("depth-wise {c}×{h}×{w}, k = {k}");
        assert_close(&format!("{what} forward"), &ctx.read(&z)?, &fwd);
        assert_close(&format!("{what} input gradient"), &ctx.read(&dx)?, &bwd.dx);
        let grad = ctx.read(&grad)?;
        assert_close(
            &format!("{what} kernel gradient"),
            &grad[..c * k * k],
            &bwd.dk,
        );
        assert_close(
            &format!("{what} bias gradient"),
            &grad[c * k * k..],
            &bwd.db,
        );
        Ok(())
    }

    pub fn depthwise_forward_matches_the_cpu_for_every_odd_kernel(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        for (k, seed) in [(1, 10), (3, 11), (5, 12), (7, 13)] {
            depthwise_case(ctx, 16, 16, 16, k, seed)?;
        }
        Ok(())
    }

    pub fn depthwise_backward_matches_the_cpu_for_every_odd_kernel(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // Non-square planes, and one of 4800 pixels that spans two reduction chunks.
        depthwise_case(ctx, 3, 12, 20, 3, 20)?;
        depthwise_case(ctx, 2, 60, 80, 5, 21)?;
        depthwise_case(ctx, 4, 9, 7, 9, 22)
    }

    pub fn depthwise_wraps_correctly_on_planes_smaller_than_the_kernel(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        depthwise_case(ctx, 2, 2, 3, 5, 30)?;
        depthwise_case(ctx, 1, 1, 1, 7, 31)
    }

    pub fn activations_match_the_cpu_forward_and_backward(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let mut x = random(1000, -6.0, 6.0, 40);
        x[0] = 0.0; // the kink takes the slope 0.2
        let g = random(1000, -1.0, 1.0, 41);
        let (mut lr, mut sg) = (x.clone(), x.clone());
        cpu_act::leaky_relu(&mut lr);
        cpu_act::sigmoid(&mut sg);
        let (mut dlr, mut dsg) = (g.clone(), g.clone());
        cpu_act::leaky_relu_backward(&lr, &mut dlr);
        cpu_act::sigmoid_backward(&sg, &mut dsg);
        let (ylr, ysg) = (ctx.upload(&x)?, ctx.upload(&x)?);
        let (glr, gsg) = (ctx.upload(&g)?, ctx.upload(&g)?);
        let mut enc = ctx.encoder();
        activation::leaky_relu(ctx, &mut enc, &ylr)?;
        activation::sigmoid(ctx, &mut enc, &ysg)?;
        activation::leaky_relu_backward(ctx, &mut enc, &ylr, &glr)?;
        activation::sigmoid_backward(ctx, &mut enc, &ysg, &gsg)?;
        ctx.submit(enc)?;
        assert_close("LeakyReLU forward", &ctx.read(&ylr)?, &lr);
        assert_close("sigmoid forward", &ctx.read(&ysg)?, &sg);
        assert_close("LeakyReLU backward", &ctx.read(&glr)?, &dlr);
        assert_close("sigmoid backward", &ctx.read(&gsg)?, &dsg);
        Ok(())
    }

    struct PriorCase {
        arch: Architecture,
        inputs: Tensor<f32>,
        weights: Vec<f32>,
        d_maps: Tensor<f32>,
    }

    fn prior_case(r: usize) -> PriorCase {
        let arch = Architecture::default();
        let n = arch.inputs as usize;
        PriorCase {
            arch,
            inputs: Tensor::from_vec(n, r, r, random(n * r * r, 0.0, 1.0, 50)),
            weights: prior::init_weights(&arch, 7),
            d_maps: Tensor::from_vec(5, r, r, random(5 * r * r, -1.0, 1.0, 51)),
        }
    }

    /// Runs the GPU prior forward and backward; the gradient array holds two extra slots.
    fn gpu_prior(ctx: &GpuContext, case: &PriorCase) -> Result<(GpuPrior, Vec<f32>), GpuError> {
        let r = case.inputs.w;
        let gp = GpuPrior::new(ctx, &case.arch, r, r)?;
        let mut w = case.weights.clone();
        w.extend([10.0, 0.8]); // H and S follow the weights, as in the optimiser
        let weights = ctx.upload(&w)?;
        let inputs = ctx.upload(&case.inputs.data)?;
        let d_maps = ctx.upload(&case.d_maps.data)?;
        let grad = ctx.upload(&vec![-7.0; w.len()])?;
        let mut enc = ctx.encoder();
        gp.forward(ctx, &mut enc, &weights, &inputs)?;
        gp.backward(ctx, &mut enc, &weights, &inputs, &d_maps, &grad)?;
        ctx.submit(enc)?;
        let grad = ctx.read(&grad)?;
        Ok((gp, grad))
    }

    pub fn the_whole_prior_matches_the_cpu_forward_and_backward(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let case = prior_case(16);
        let fwd = prior::forward(&case.arch, &case.weights, &case.inputs);
        let grad = prior::backward(&case.arch, &case.weights, &fwd, &case.d_maps);
        let (gp, ggrad) = gpu_prior(ctx, &case)?;
        for (l, (g, c)) in gp.hidden().iter().zip(&fwd.hidden).enumerate() {
            assert_close(&format!("prior hidden layer {}", l + 1), &ctx.read(g)?, c);
        }
        assert_close("prior maps", &ctx.read(gp.maps())?, &fwd.maps.data);
        let l = gp.layout();
        for (name, (w, b)) in [
            ("P1", &l.p1),
            ("C1", &l.c1),
            ("P2", &l.p2),
            ("C2", &l.c2),
            ("P3", &l.p3),
        ] {
            assert_close(
                &format!("{name} weight gradient"),
                &ggrad[w.clone()],
                &grad[w.clone()],
            );
            assert_close(
                &format!("{name} bias gradient"),
                &ggrad[b.clone()],
                &grad[b.clone()],
            );
        }
        assert_eq!(
            &ggrad[l.len()..],
            &[-7.0, -7.0],
            "slots after the weights were touched"
        );
        Ok(())
    }

    pub fn the_prior_backward_is_bitwise_deterministic(ctx: &GpuContext) -> Result<(), GpuError> {
        let case = prior_case(20);
        let (_, a) = gpu_prior(ctx, &case)?;
        let (_, b) = gpu_prior(ctx, &case)?;
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        Ok(())
    }

    /// GPU render and its backward for maps `m`, H, S; returns (image, d_maps, dH, dS).
    fn gpu_render(
        ctx: &GpuContext,
        m: &Tensor<f32>,
        hs: f32,
        light: f32,
        d_image: &Tensor<f32>,
    ) -> Result<(Vec<f32>, Vec<f32>, f32, f32), GpuError> {
        let r = m.w;
        let rend = GpuRenderer::new(ctx, r)?;
        let maps = ctx.upload(&m.data)?;
        // H and S at the end of a longer array, as in the optimiser's parameters.
        let scalars = ctx.upload(&[1.0, 2.0, 3.0, hs, light])?;
        let at = ScalarsAt { h: 3, s: 4 };
        let image = ctx.zeros(3 * r * r)?;
        let di = ctx.upload(&d_image.data)?;
        let d_maps = ctx.zeros(5 * r * r)?;
        let grad = ctx.upload(&[5.0; 4])?;
        let gat = ScalarsAt { h: 2, s: 0 };
        let mut enc = ctx.encoder();
        rend.forward(ctx, &mut enc, &maps, &scalars, at, &image)?;
        rend.backward(ctx, &mut enc, &maps, &scalars, at, &di, &d_maps, &grad, gat)?;
        ctx.submit(enc)?;
        let g = ctx.read(&grad)?;
        assert_eq!(
            [g[1], g[3]],
            [5.0, 5.0],
            "other gradient slots were touched"
        );
        Ok((ctx.read(&image)?, ctx.read(&d_maps)?, g[2], g[0]))
    }

    fn check_render(
        ctx: &GpuContext,
        r: usize,
        hs: f32,
        light: f32,
        seed: u64,
    ) -> Result<(), GpuError> {
        let m = random_maps(r, seed);
        let d_image = Tensor::from_vec(3, r, r, random(3 * r * r, -1.0, 1.0, seed + 1));
        let cpu_img = render::render(&m, hs, light);
        let cpu = render::render_backward(&m, hs, light, &d_image);
        let (img, d_maps, dh, ds) = gpu_render(ctx, &m, hs, light, &d_image)?;
        let what = format!("render R = {r}, H = {hs}, S = {light}");
        assert_close(&format!("{what}: image"), &img, &cpu_img.data);
        let names = ["height", "albedo R", "albedo G", "albedo B", "roughness"];
        let n = r * r;
        for (c, name) in names.iter().enumerate() {
            let plane = &d_maps[c * n..(c + 1) * n];
            assert_close(&format!("{what}: d {name}"), plane, cpu.d_maps.plane(c));
        }
        // H and S gradients are sums over pixels whose terms cancel; measured against the
        // size of the terms, Σ|term|, not against the (possibly tiny) sum itself.
        let (sh, ss) = scalar_term_sizes(&m, hs, light, &d_image);
        assert_close_to(&format!("{what}: dH"), &[dh], &[cpu.d_h_scale], sh);
        assert_close_to(&format!("{what}: dS"), &[ds], &[cpu.d_light], ss);
        Ok(())
    }

    /// `(Σ_p |∂L/∂H from pixel p|, Σ_p |∂L/∂S from pixel p|)`, in f64: the CPU backward
    /// with the image gradient kept at one pixel at a time gives that pixel's terms alone.
    fn scalar_term_sizes(
        m: &Tensor<f32>,
        hs: f32,
        light: f32,
        d_image: &Tensor<f32>,
    ) -> (f64, f64) {
        let (m, di) = (m.cast::<f64>(), d_image.cast::<f64>());
        let n = m.w * m.w;
        let (mut sh, mut ss) = (0.0, 0.0);
        for k in 0..n {
            let mut one = Tensor::zeros(3, m.w, m.w);
            for c in 0..3 {
                one.data[c * n + k] = di.data[c * n + k];
            }
            let g = render::render_backward(&m, hs as f64, light as f64, &one);
            sh += g.d_h_scale.abs();
            ss += g.d_light.abs();
        }
        (sh, ss)
    }

    pub fn render_forward_matches_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
        // 20² = 400 pixels: the last workgroup is partial.
        check_render(ctx, 16, 10.0, 0.8, 60)?;
        check_render(ctx, 20, 25.0, 1.0, 61)
    }

    pub fn render_backward_matches_the_cpu_with_positive_and_negative_height_scale(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        check_render(ctx, 16, 10.0, 0.8, 62)?;
        check_render(ctx, 16, -60.0, 0.6, 63)
    }

    pub fn render_backward_matches_the_cpu_where_pixels_saturate(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // A bright light clamps part of the image at 1, where no gradient may flow.
        let r = 16;
        let m = random_maps(r, 64);
        let lin = render::render(&m, 10.0, 3.0);
        let saturated = lin.data.iter().filter(|&&v| v >= 1.0).count();
        assert!(
            saturated > 0 && saturated < lin.data.len(),
            "test needs some clamped pixels"
        );
        check_render(ctx, r, 10.0, 3.0, 64)
    }

    pub fn render_backward_is_bitwise_deterministic(ctx: &GpuContext) -> Result<(), GpuError> {
        let r = 24;
        let m = random_maps(r, 70);
        let di = Tensor::from_vec(3, r, r, random(3 * r * r, -1.0, 1.0, 71));
        let a = gpu_render(ctx, &m, 12.0, 0.9, &di)?;
        let b = gpu_render(ctx, &m, 12.0, 0.9, &di)?;
        assert!(
            a.1.iter()
                .zip(&b.1)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
        assert_eq!(
            (a.2.to_bits(), a.3.to_bits()),
            (b.2.to_bits(), b.3.to_bits())
        );
        Ok(())
    }

    /// PyTorch's Adam in f64 with f32 state, as `swatch_optim::adam::Adam::update` does it.
    fn cpu_adam(h: &AdamHyper, t: u64, p: &mut [f32], g: &[f32], m: &mut [f32], v: &mut [f32]) {
        let bc1 = 1.0 - h.beta1.powi(t as i32);
        let bc2 = 1.0 - h.beta2.powi(t as i32);
        for k in 0..p.len() {
            let gk = g[k] as f64;
            let m1 = h.beta1 * m[k] as f64 + (1.0 - h.beta1) * gk;
            let v1 = h.beta2 * v[k] as f64 + (1.0 - h.beta2) * gk * gk;
            m[k] = m1 as f32;
            v[k] = v1 as f32;
            p[k] = (p[k] as f64 - h.lr * (m1 / bc1) / ((v1 / bc2).sqrt() + h.eps)) as f32;
        }
    }

    pub fn adam_matches_the_pytorch_formula_over_several_steps(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let n = 1287;
        let h = AdamHyper::default();
        let mut p = random(n, -1.0, 1.0, 80);
        let (mut m, mut v) = (vec![0.0f32; n], vec![0.0f32; n]);
        let (gp, gm, gv) = (ctx.upload(&p)?, ctx.zeros(n)?, ctx.zeros(n)?);
        let start = p.clone();
        let gg = ctx.zeros(n)?;
        for t in 1..=5u64 {
            let mut g = random(n, -2.0, 2.0, 80 + t);
            g[0] = 0.0; // a zero gradient: its moments stay zero and it never moves
            ctx.write(&gg, &g)?;
            let mut enc = ctx.encoder();
            adam::step(ctx, &mut enc, &h, t, &gp, &gg, &gm, &gv)?;
            ctx.submit(enc)?;
            cpu_adam(&h, t, &mut p, &g, &mut m, &mut v);
        }
        let moved: Vec<f32> = p.iter().zip(&start).map(|(a, b)| a - b).collect();
        let gpu = ctx.read(&gp)?;
        let gmoved: Vec<f32> = gpu.iter().zip(&start).map(|(a, b)| a - b).collect();
        // Compare the displacement: the parameters themselves would hide its error.
        assert_close("Adam displacement", &gmoved, &moved);
        assert_close("Adam first moments", &ctx.read(&gm)?, &m);
        assert_close("Adam second moments", &ctx.read(&gv)?, &v);
        assert_eq!(gpu[0], start[0]);
        assert!(matches!(
            adam::step(ctx, &mut ctx.encoder(), &h, 0, &gp, &gp, &gm, &gv),
            Err(GpuError::Invalid(_))
        ));
        Ok(())
    }

    pub fn mismatched_sizes_are_shape_errors_not_device_errors(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let small = ctx.zeros(10)?;
        let shape = Pointwise {
            cin: 5,
            cout: 16,
            pixels: 256,
        };
        let mut enc = ctx.encoder();
        let e = pointwise::forward(ctx, &mut enc, shape, &small, &small, 0, &small);
        assert!(matches!(e, Err(GpuError::Shape(_))), "{e:?}");
        let even = Depthwise {
            channels: 1,
            height: 4,
            width: 4,
            kernel: 4,
        };
        let e = depthwise::forward(ctx, &mut enc, even, &small, &small, 0, &small);
        assert!(matches!(e, Err(GpuError::Shape(_))), "{e:?}");
        let arch = Architecture {
            kernel: 2,
            ..Architecture::default()
        };
        assert!(matches!(
            GpuPrior::new(ctx, &arch, 8, 8),
            Err(GpuError::Shape(_))
        ));
        assert!(matches!(GpuRenderer::new(ctx, 0), Err(GpuError::Shape(_))));
        let rend = GpuRenderer::new(ctx, 4)?;
        let e = rend.forward(
            ctx,
            &mut enc,
            &small,
            &small,
            ScalarsAt { h: 0, s: 1 },
            &small,
        );
        assert!(matches!(e, Err(GpuError::Shape(_))), "{e:?}");
        // Nothing invalid reached the device.
        ctx.submit(enc)?;
        ctx.wait()
    }
}

gpu_tests!(vgg_cases:
    conv3x3_forward_matches_the_cpu_direct_convolution,
    conv3x3_input_gradient_matches_the_cpu_with_and_without_the_relu_mask,
    conv3x3_split_into_channel_parts_gives_the_same_result,
    conv3x3_in_f16_stays_close_to_f32,
    relu_matches_the_cpu_forward_and_backward,
    avgpool_matches_the_cpu_forward_and_backward_on_odd_sizes,
    gram_matches_the_cpu_forward_and_backward_across_tiles_chunks_and_parts,
    resize_matches_the_cpu_forward_and_adjoint,
    l1_matches_the_cpu_value_and_gradient,
    preprocess_matches_the_cpu_for_torchvision_and_caffe,
    narrow_vgg_grams_and_image_gradient_match_the_cpu,
    narrow_vgg_split_into_channel_parts_matches_the_cpu,
    real_width_first_block_matches_the_cpu,
    gpu_loss_matches_the_cpu_gram_loss,
    gpu_loss_is_bitwise_deterministic_and_scores_the_target_zero,
    gpu_loss_rejects_images_it_cannot_score,
);

/// The VGG Gram loss kernels against `swatch_optim`'s CPU ops, the references in f64.
mod vgg_cases {
    use super::*;
    use swatch_gpu::GpuMaps;
    use swatch_gpu::Plan;
    use swatch_gpu::ops::conv3x3::{GpuConv3x3, Precision};
    use swatch_gpu::ops::l1::Operands;
    use swatch_gpu::ops::resize::GpuResize;
    use swatch_gpu::ops::{avgpool, gram, l1, preprocess, relu};
    use swatch_gpu::vgg::{GpuLoss, GpuVgg, TAPS, VggOptions, VggPass};
    use swatch_optim::cpu::{
        avgpool as cpu_pool, conv3x3 as cpu_conv, gram as cpu_gram, l1 as cpu_l1, relu as cpu_relu,
        resize as cpu_resize,
    };
    use swatch_optim::{GramLoss, Preprocess, Vgg, VggArch, VggWorkspace};

    fn f64s(v: &[f32]) -> Vec<f64> {
        v.iter().map(|&x| x as f64).collect()
    }

    fn f32s(v: &[f64]) -> Vec<f32> {
        v.iter().map(|&x| x as f32).collect()
    }

    /// A map in parts of `per` channels holding `data`.
    fn maps(
        ctx: &GpuContext,
        data: &[f32],
        (c, h, w): (usize, usize, usize),
        per: usize,
    ) -> Result<GpuMaps, GpuError> {
        let m = GpuMaps::with_per(ctx, c, h, w, per)?;
        m.write(ctx, data)?;
        Ok(m)
    }

    struct ConvCase {
        cin: usize,
        cout: usize,
        h: usize,
        w: usize,
        weight: Vec<f32>,
        bias: Vec<f32>,
        x: Vec<f32>,
        dy: Vec<f32>,
        mask: Vec<f32>,
    }

    fn conv_case(cin: usize, cout: usize, h: usize, w: usize, seed: u64) -> ConvCase {
        let bound = (6.0 / (9.0 * cin as f32)).sqrt();
        ConvCase {
            cin,
            cout,
            h,
            w,
            weight: random(cout * cin * 9, -bound, bound, seed),
            bias: random(cout, -0.1, 0.1, seed + 1),
            x: random(cin * h * w, -1.0, 1.0, seed + 2),
            dy: random(cout * h * w, -1.0, 1.0, seed + 3),
            mask: random(cin * h * w, -1.0, 1.0, seed + 4),
        }
    }

    /// (forward, relu forward, input gradient, masked input gradient) on the GPU with
    /// input parts of `pin` and output parts of `pout` channels.
    fn gpu_conv(
        ctx: &GpuContext,
        k: &ConvCase,
        (pin, pout): (usize, usize),
        precision: Precision,
    ) -> Result<[Vec<f32>; 4], GpuError> {
        let (h, w) = (k.h, k.w);
        let layer = GpuConv3x3::new(ctx, k.cin, k.cout, &k.weight, &k.bias)?;
        let x = maps(ctx, &k.x, (k.cin, h, w), pin)?;
        let dy = maps(ctx, &k.dy, (k.cout, h, w), pout)?;
        let mask = maps(ctx, &k.mask, (k.cin, h, w), pin)?;
        let y = GpuMaps::with_per(ctx, k.cout, h, w, pout)?;
        let yr = GpuMaps::with_per(ctx, k.cout, h, w, pout)?;
        let dx = GpuMaps::with_per(ctx, k.cin, h, w, pin)?;
        let dxm = GpuMaps::with_per(ctx, k.cin, h, w, pin)?;
        let mut plan = Plan::new();
        layer.forward(ctx, &mut plan, &x, &y, false, precision)?;
        layer.forward(ctx, &mut plan, &x, &yr, true, precision)?;
        layer.backward(ctx, &mut plan, &dy, &dx, None, precision)?;
        layer.backward(ctx, &mut plan, &dy, &dxm, Some(&mask), precision)?;
        ctx.run(&plan)?;
        Ok([y.read(ctx)?, yr.read(ctx)?, dx.read(ctx)?, dxm.read(ctx)?])
    }

    /// The CPU's (forward, relu forward, input gradient, masked input gradient) in f64.
    fn cpu_conv(k: &ConvCase) -> [Vec<f32>; 4] {
        let x = Tensor::from_vec(k.cin, k.h, k.w, f64s(&k.x));
        let dy = Tensor::from_vec(k.cout, k.h, k.w, f64s(&k.dy));
        let (wt, b) = (f64s(&k.weight), f64s(&k.bias));
        let y = cpu_conv::direct_forward(&x, &wt, &b, k.cout).data;
        let yr: Vec<f64> = y.iter().map(|v| v.max(0.0)).collect();
        let dx = cpu_conv::direct_input_grad(&dy, &wt, k.cin).data;
        let dxm: Vec<f64> = dx
            .iter()
            .zip(&k.mask)
            .map(|(g, m)| if *m > 0.0 { *g } else { 0.0 })
            .collect();
        [f32s(&y), f32s(&yr), f32s(&dx), f32s(&dxm)]
    }

    fn check_conv(ctx: &GpuContext, k: &ConvCase, parts: (usize, usize)) -> Result<(), GpuError> {
        let gpu = gpu_conv(ctx, k, parts, Precision::F32)?;
        let cpu = cpu_conv(k);
        let what = format!(
            "3×3 {}→{} at {}×{}, parts {parts:?}",
            k.cin, k.cout, k.h, k.w
        );
        let names = [
            "forward",
            "forward + ReLU",
            "input gradient",
            "masked input gradient",
        ];
        for ((g, c), name) in gpu.iter().zip(&cpu).zip(names) {
            assert_close(&format!("{what}: {name}"), g, c);
        }
        Ok(())
    }

    pub fn conv3x3_forward_matches_the_cpu_direct_convolution(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // Sizes that are not multiples of the 16×16 tile, 8-channel chunk or 32-channel
        // block, one single pixel, and a full block of 64 channels.
        for (cin, cout, h, w, seed) in [
            (3, 8, 20, 17, 100),
            (13, 40, 9, 33, 101),
            (1, 1, 1, 1, 102),
            (64, 64, 16, 16, 103),
        ] {
            let k = conv_case(cin, cout, h, w, seed);
            check_conv(ctx, &k, (cin, cout))?;
        }
        Ok(())
    }

    pub fn conv3x3_input_gradient_matches_the_cpu_with_and_without_the_relu_mask(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // The input gradient maps cout back to cin: wide outputs to narrow inputs too.
        for (cin, cout, h, w, seed) in [(40, 13, 18, 7, 110), (9, 33, 2, 35, 111)] {
            let k = conv_case(cin, cout, h, w, seed);
            check_conv(ctx, &k, (cin, cout))?;
        }
        Ok(())
    }

    pub fn conv3x3_split_into_channel_parts_gives_the_same_result(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // Input parts of 5 (three parts, accumulated), output parts of 7 and of 16.
        let k = conv_case(13, 40, 11, 19, 120);
        check_conv(ctx, &k, (5, 7))?;
        check_conv(ctx, &k, (13, 16))?;
        // The parts agree with the single-part result to rounding.
        let one = gpu_conv(ctx, &k, (13, 40), Precision::F32)?;
        let split = gpu_conv(ctx, &k, (5, 7), Precision::F32)?;
        for (a, b) in one.iter().zip(&split) {
            assert_close("3×3 parts against one part", b, a);
        }
        Ok(())
    }

    pub fn conv3x3_in_f16_stays_close_to_f32(ctx: &GpuContext) -> Result<(), GpuError> {
        if !ctx.has_f16() {
            println!("skipped: the adapter has no SHADER_F16");
            return Ok(());
        }
        // VGG-like magnitudes: 64 channels, He-scaled filters, inputs in [−1, 1].
        let k = conv_case(64, 32, 20, 20, 130);
        let f32r = gpu_conv(ctx, &k, (64, 32), Precision::F32)?;
        let f16r = gpu_conv(ctx, &k, (64, 32), Precision::F16)?;
        let names = [
            "forward",
            "forward + ReLU",
            "input gradient",
            "masked input gradient",
        ];
        for ((a, b), name) in f16r.iter().zip(&f32r).zip(names) {
            let scale = b.iter().fold(0.0f32, |m, v| m.max(v.abs()));
            let err = a
                .iter()
                .zip(b)
                .fold(0.0f32, |m, (x, y)| m.max((x - y).abs()));
            println!(
                "  f16 3×3 {name}: max error {:.2e} of the largest value",
                err / scale
            );
            assert!(err <= 1e-2 * scale, "f16 {name}: {err} vs scale {scale}");
        }
        Ok(())
    }

    pub fn relu_matches_the_cpu_forward_and_backward(ctx: &GpuContext) -> Result<(), GpuError> {
        let (c, h, w) = (5, 7, 9);
        let mut x = random(c * h * w, -1.0, 1.0, 140);
        x[3] = 0.0;
        let g = random(c * h * w, -1.0, 1.0, 141);
        let mut y = x.clone();
        cpu_relu::forward_in_place(&mut y);
        let mut dg = g.clone();
        cpu_relu::backward_in_place(&y, &mut dg);
        let gx = maps(ctx, &x, (c, h, w), 2)?;
        let gg = maps(ctx, &g, (c, h, w), 2)?;
        let mut plan = Plan::new();
        relu::forward(ctx, &mut plan, &gx)?;
        relu::backward(ctx, &mut plan, &gx, &gg)?;
        ctx.run(&plan)?;
        assert_eq!(gx.read(ctx)?, y, "ReLU forward");
        assert_eq!(gg.read(ctx)?, dg, "ReLU backward");
        Ok(())
    }

    pub fn avgpool_matches_the_cpu_forward_and_backward_on_odd_sizes(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        for (c, h, w, per, seed) in [(3, 9, 6, 3, 150), (5, 8, 11, 2, 151)] {
            let (oh, ow) = (h / 2, w / 2);
            let x = random(c * h * w, -1.0, 1.0, seed);
            let dy = random(c * oh * ow, -1.0, 1.0, seed + 1);
            let mut y = vec![0.0f32; c * oh * ow];
            cpu_pool::forward(&x, c, h, w, &mut y);
            let mut dx = vec![0.0f32; c * h * w];
            cpu_pool::backward(&dy, c, h, w, &mut dx, None);
            let mut dxm = vec![0.0f32; c * h * w];
            cpu_pool::backward(&dy, c, h, w, &mut dxm, Some(&x));
            let gx = maps(ctx, &x, (c, h, w), per)?;
            let gdy = maps(ctx, &dy, (c, oh, ow), per)?;
            let gy = GpuMaps::with_per(ctx, c, oh, ow, per)?;
            let gdx = GpuMaps::with_per(ctx, c, h, w, per)?;
            let gdxm = GpuMaps::with_per(ctx, c, h, w, per)?;
            let mut plan = Plan::new();
            avgpool::forward(ctx, &mut plan, &gx, &gy)?;
            avgpool::backward(ctx, &mut plan, &gdy, &gdx, None)?;
            avgpool::backward(ctx, &mut plan, &gdy, &gdxm, Some(&gx))?;
            ctx.run(&plan)?;
            let what = format!("pool {c}×{h}×{w}");
            assert_close(&format!("{what} forward"), &gy.read(ctx)?, &y);
            assert_close(&format!("{what} backward"), &gdx.read(ctx)?, &dx);
            assert_close(&format!("{what} masked backward"), &gdxm.read(ctx)?, &dxm);
        }
        Ok(())
    }

    pub fn gram_matches_the_cpu_forward_and_backward_across_tiles_chunks_and_parts(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // 70 channels cross the 64-wide tile; 45×41 pixels span two chunks; parts of 70 (one)
        // and of 30 (three, the last of 10).
        let (c, h, w) = (70, 45, 41);
        let n = h * w;
        let f = random(c * n, 0.0, 1.0, 160);
        let dg = random(c * c, -1.0, 1.0, 161);
        let base = random(c * n, -1.0, 1.0, 162);
        let scale = 0.7f32;
        let f64v = f64s(&f);
        let mut g = vec![0.0; c * c];
        cpu_gram::forward(&f64v, c, n, scale as f64, &mut g);
        let mut df = f64s(&base);
        cpu_gram::backward(&f64v, c, n, scale as f64, &f64s(&dg), &mut df, true);
        let mut df0 = vec![0.0; c * n];
        cpu_gram::backward(&f64v, c, n, scale as f64, &f64s(&dg), &mut df0, false);
        for per in [70, 30] {
            let gf = maps(ctx, &f, (c, h, w), per)?;
            let gdf = maps(ctx, &base, (c, h, w), per)?;
            let gdf0 = maps(ctx, &base, (c, h, w), per)?;
            // The Gram after 3 values of padding, to exercise the offsets.
            let out = ctx.upload(&vec![9.0; 3 + c * c])?;
            let mut dgp = vec![f32::NAN; 5];
            dgp.extend(&dg);
            let gdg = ctx.upload(&dgp)?;
            let partials = ctx.zeros(gram::partials_len(c, n))?;
            let sym = ctx.zeros(c * c)?;
            let mut plan = Plan::new();
            gram::forward(ctx, &mut plan, &gf, scale, &partials, &out, 3)?;
            gram::backward(ctx, &mut plan, &gf, scale, &gdg, 5, &sym, &gdf, true)?;
            gram::backward(ctx, &mut plan, &gf, scale, &gdg, 5, &sym, &gdf0, false)?;
            ctx.run(&plan)?;
            let out = ctx.read(&out)?;
            assert_eq!(&out[..3], &[9.0; 3]);
            let what = format!("Gram {c}×{n}, parts of {per}");
            assert_close(&format!("{what}: forward"), &out[3..], &f32s(&g));
            assert_close(
                &format!("{what}: accumulated backward"),
                &gdf.read(ctx)?,
                &f32s(&df),
            );
            assert_close(&format!("{what}: backward"), &gdf0.read(ctx)?, &f32s(&df0));
        }
        Ok(())
    }

    pub fn resize_matches_the_cpu_forward_and_adjoint(ctx: &GpuContext) -> Result<(), GpuError> {
        // Down to 32 from a non-square image, up to 32 from a small one, and 32 to 32.
        for (c, h, w, seed) in [(3, 50, 37, 170), (2, 20, 24, 171), (3, 32, 32, 172)] {
            let d = 32;
            let x = random(c * h * w, 0.0, 1.0, seed);
            let dy = random(c * d * d, -1.0, 1.0, seed + 1);
            let base = random(c * h * w, -1.0, 1.0, seed + 2);
            let xt = Tensor::from_vec(c, h, w, f64s(&x));
            let y = cpu_resize::forward(&xt, d);
            let adj = cpu_resize::adjoint(&Tensor::from_vec(c, d, d, f64s(&dy)), h, w);
            let acc: Vec<f64> = adj
                .data
                .iter()
                .zip(&base)
                .map(|(a, b)| a + *b as f64)
                .collect();
            let r = GpuResize::new(ctx, c, h, w, d)?;
            let (gx, gdy) = (ctx.upload(&x)?, ctx.upload(&dy)?);
            let gy = ctx.zeros(c * d * d)?;
            let (gdx, gacc) = (ctx.upload(&base)?, ctx.upload(&base)?);
            let mut plan = Plan::new();
            r.forward(ctx, &mut plan, &gx, &gy)?;
            r.adjoint(ctx, &mut plan, &gdy, &gdx, false)?;
            r.adjoint(ctx, &mut plan, &gdy, &gacc, true)?;
            ctx.run(&plan)?;
            let what = format!("resize {c}×{h}×{w} → {d}²");
            assert_close(&format!("{what}: forward"), &ctx.read(&gy)?, &f32s(&y.data));
            assert_close(
                &format!("{what}: adjoint"),
                &ctx.read(&gdx)?,
                &f32s(&adj.data),
            );
            assert_close(
                &format!("{what}: accumulated adjoint"),
                &ctx.read(&gacc)?,
                &f32s(&acc),
            );
        }
        Ok(())
    }

    pub fn l1_matches_the_cpu_value_and_gradient(ctx: &GpuContext) -> Result<(), GpuError> {
        // 10000 values span three 4096-value chunks; some pairs agree exactly (sign 0).
        let n = 10000;
        let a = random(n, -1.0, 1.0, 180);
        let mut b = random(n, -1.0, 1.0, 181);
        for i in (0..n).step_by(97) {
            b[i] = a[i];
        }
        let value = cpu_l1::forward(&f64s(&a), &f64s(&b));
        let mut grad = vec![0.0f64; n];
        cpu_l1::backward(&f64s(&a), &f64s(&b), 0.3, &mut grad);
        // Operands after an offset within longer arrays.
        let mut pa = vec![5.0f32; 2];
        pa.extend(&a);
        let mut pb = vec![7.0f32; 4];
        pb.extend(&b);
        let (ga, gb) = (ctx.upload(&pa)?, ctx.upload(&pb)?);
        let ops = Operands {
            a: &ga,
            a_at: 2,
            b: &gb,
            b_at: 4,
            n,
        };
        let out = ctx.upload(&[1.0, 1.0])?;
        let partials = ctx.zeros(l1::partials_len(n))?;
        let gg = ctx.zeros(n + 1)?;
        let mut plan = Plan::new();
        l1::forward(ctx, &mut plan, ops, &partials, &out, 1)?;
        l1::backward(ctx, &mut plan, ops, 0.3, &gg, 1)?;
        ctx.run(&plan)?;
        let out = ctx.read(&out)?;
        assert_eq!(out[0], 1.0);
        assert_close("L1 value", &out[1..], &[value as f32]);
        let g = ctx.read(&gg)?;
        assert_close("L1 gradient", &g[1..], &f32s(&grad));
        assert!(
            (0..n).step_by(97).all(|i| g[1 + i] == 0.0),
            "sign(0) must be 0"
        );
        Ok(())
    }

    pub fn preprocess_matches_the_cpu_for_torchvision_and_caffe(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let (h, w) = (6, 5);
        let img = random(3 * h * w, 0.0, 1.0, 190);
        let d = random(3 * h * w, -1.0, 1.0, 191);
        for pre in [Preprocess::Torchvision, Preprocess::Caffe] {
            let t = Tensor::from_vec(3, h, w, f64s(&img));
            let mut want = Tensor::zeros(0, 0, 0);
            pre.apply(&t, &mut want);
            let want_back = pre.backward(&Tensor::from_vec(3, h, w, f64s(&d)));
            for per in [3, 1] {
                let gi = ctx.upload(&img)?;
                let net = GpuMaps::with_per(ctx, 3, h, w, per)?;
                let dnet = maps(ctx, &d, (3, h, w), per)?;
                let dimg = ctx.zeros(3 * h * w)?;
                let mut plan = Plan::new();
                preprocess::forward(ctx, &mut plan, pre, &gi, &net)?;
                preprocess::backward(ctx, &mut plan, pre, &dnet, &dimg)?;
                ctx.run(&plan)?;
                let what = format!("{} preprocessing, parts of {per}", pre.name());
                assert_close(
                    &format!("{what}: forward"),
                    &net.read(ctx)?,
                    &f32s(&want.data),
                );
                assert_close(
                    &format!("{what}: backward"),
                    &ctx.read(&dimg)?,
                    &f32s(&want_back.data),
                );
            }
        }
        Ok(())
    }

    /// An RGB image in [0, 1].
    fn image(h: usize, w: usize, seed: u64) -> Tensor<f32> {
        Tensor::from_vec(3, h, w, random(3 * h * w, 0.0, 1.0, seed))
    }

    /// The CPU's Grams (concatenated) and image gradient for Gram gradients `dg`.
    fn cpu_vgg(vgg: &Vgg<f64>, img: &Tensor<f32>, dg: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
        let img = img.cast::<f64>();
        let mut pre = Tensor::zeros(0, 0, 0);
        vgg.preprocess().apply(&img, &mut pre);
        let mut ws = VggWorkspace::new();
        vgg.forward(&pre, &mut ws);
        let s = vgg.gram_scale();
        let mut grams = Vec::new();
        for t in 0..TAPS {
            let (f, (c, h, w)) = ws.tap(t);
            let mut g = vec![0.0; c * c];
            cpu_gram::forward(f, c, h * w, s, &mut g);
            grams.extend(g);
        }
        let d_pre = vgg
            .backward(&pre, &mut ws, |t, f, grad| {
                let c = dg[t].len().isqrt();
                cpu_gram::backward(f, c, f.len() / c, s, &dg[t], grad, true);
            })
            .clone();
        (grams, vgg.preprocess().backward(&d_pre).data)
    }

    /// Runs the GPU network forward and backward with Gram gradients `dg`; checks the taps'
    /// shapes and compares Grams and image gradient with the CPU. Returns the pass.
    fn check_vgg(
        ctx: &GpuContext,
        vgg: &Vgg<f32>,
        options: VggOptions,
        (h, w): (usize, usize),
        seed: u64,
    ) -> Result<VggPass, GpuError> {
        let gv = GpuVgg::new(ctx, vgg, options)?;
        let pass = gv.pass(ctx, h, w)?;
        let img = image(h, w, seed);
        let chans = gv.tap_channels();
        let dg: Vec<Vec<f64>> = (0..TAPS)
            .map(|t| f64s(&random(chans[t] * chans[t], -1.0, 1.0, seed + 1 + t as u64)))
            .collect();
        let (grams, grad) = cpu_vgg(&vgg.cast(), &img, &dg);
        ctx.write(pass.image(), &img.data)?;
        let flat: Vec<f32> = dg.iter().flat_map(|g| f32s(g)).collect();
        ctx.write(pass.d_grams(), &flat)?;
        let mut plan = pass.forward().clone();
        plan.extend(pass.backward());
        ctx.run(&plan)?;
        for (t, &c) in chans.iter().enumerate() {
            let tap = pass.tap(t).expect("five taps");
            assert_eq!(
                (tap.channels(), tap.height(), tap.width()),
                (c, h >> (t + 1), w >> (t + 1))
            );
        }
        let what = format!(
            "{} {:?} at {h}×{w}, options {options:?}",
            vgg.arch().name(),
            chans
        );
        let g = ctx.read(pass.grams())?;
        let at = pass.gram_offsets();
        let mut cpu_at = 0;
        for (t, &c) in chans.iter().enumerate() {
            let n = c * c;
            assert_close(
                &format!("{what}: Gram {}", t + 1),
                &g[at[t]..at[t] + n],
                &f32s(&grams[cpu_at..cpu_at + n]),
            );
            cpu_at += n;
        }
        assert_close(
            &format!("{what}: image gradient"),
            &ctx.read(pass.d_image())?,
            &f32s(&grad),
        );
        Ok(pass)
    }

    pub fn narrow_vgg_grams_and_image_gradient_match_the_cpu(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let vgg16 = Vgg::<f32>::random(VggArch::Vgg16, 200, [4, 8, 8, 8, 8]);
        check_vgg(ctx, &vgg16, VggOptions::default(), (32, 32), 201)?;
        // VGG19's deeper blocks, a non-square image and the Caffe preprocessing.
        let vgg19 = Vgg::<f32>::random(VggArch::Vgg19, 202, [4, 8, 8, 8, 8])
            .with_preprocess(Preprocess::Caffe, 3.0e-4);
        check_vgg(ctx, &vgg19, VggOptions::default(), (32, 48), 203).map(drop)
    }

    pub fn narrow_vgg_split_into_channel_parts_matches_the_cpu(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        // 48×64 planes of 12 KiB under a 16 KiB binding: one channel per part at full size, five
        // at half size.
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 210, [4, 8, 8, 8, 8]);
        let options = VggOptions {
            max_binding_bytes: Some(16 << 10),
            ..VggOptions::default()
        };
        let pass = check_vgg(ctx, &vgg, options, (48, 64), 211)?;
        assert_eq!(pass.input().part_count(), 3);
        assert_eq!(pass.d_input().part_count(), 3);
        assert_eq!(
            (
                pass.tap(0).expect("five taps").part_count(),
                pass.tap(0).expect("five taps").per()
            ),
            (4, 1)
        );
        assert_eq!(
            (
                pass.tap(1).expect("five taps").part_count(),
                pass.tap(1).expect("five taps").per()
            ),
            (2, 5)
        );
        assert_eq!(pass.tap(2).expect("five taps").part_count(), 1);
        Ok(())
    }

    pub fn real_width_first_block_matches_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 220, [64, 8, 8, 8, 8]);
        check_vgg(ctx, &vgg, VggOptions::default(), (32, 32), 221).map(drop)
    }

    pub fn gpu_loss_matches_the_cpu_gram_loss(ctx: &GpuContext) -> Result<(), GpuError> {
        for (arch, pre, scale, seed) in [
            (VggArch::Vgg16, Preprocess::Torchvision, 1.0, 230),
            (VggArch::Vgg19, Preprocess::Caffe, 3.0e-4, 240),
        ] {
            let vgg = Vgg::<f32>::random(arch, seed, [4, 8, 8, 8, 8]).with_preprocess(pre, scale);
            // The target and the image differ in size: Grams and thumbnails do not.
            let target = image(32, 32, seed + 1);
            let img = image(32, 48, seed + 2);
            let mut cpu = GramLoss::new(vgg.cast::<f64>(), &target.cast())
                .unwrap_or_else(|e| panic!("CPU loss: {e}"));
            let want = cpu
                .evaluate(&img.cast())
                .unwrap_or_else(|e| panic!("CPU loss: {e}"));
            let gv = GpuVgg::new(ctx, &vgg, VggOptions::default())?;
            let mut loss = GpuLoss::new(ctx, gv, &target)?;
            let got = loss.evaluate(ctx, &img)?;
            let what = format!("{} loss", arch.name());
            assert_close(&format!("{what}: TD"), &[got.td], &[want.td as f32]);
            assert_close(&format!("{what}: L1"), &[got.l1], &[want.l1 as f32]);
            assert_close(
                &format!("{what}: total"),
                &[got.total],
                &[want.total as f32],
            );
            assert_close(
                &format!("{what}: gradient"),
                &got.grad.data,
                &f32s(&want.grad.data),
            );
            let (t, td, l1v) = loss.value_only(ctx, &img)?;
            assert_eq!((t, td, l1v), (got.total, got.td, got.l1));
        }
        Ok(())
    }

    pub fn gpu_loss_is_bitwise_deterministic_and_scores_the_target_zero(
        ctx: &GpuContext,
    ) -> Result<(), GpuError> {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 250, [4, 8, 8, 8, 8]);
        let target = image(32, 32, 251);
        let mut loss = GpuLoss::new(ctx, GpuVgg::new(ctx, &vgg, VggOptions::default())?, &target)?;
        assert_eq!(loss.value_only(ctx, &target)?, (0.0, 0.0, 0.0));
        let img = image(32, 32, 252);
        let a = loss.evaluate(ctx, &img)?;
        let b = loss.evaluate(ctx, &img)?;
        assert!(a.td > 0.0 && a.l1 > 0.0);
        assert_eq!(a.total.to_bits(), b.total.to_bits());
        assert!(
            a.grad
                .data
                .iter()
                .zip(&b.grad.data)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
        // Recording from and into the caller's buffers gives the same bits.
        let (gi, gg) = (
            ctx.upload(&img.data)?,
            ctx.upload(&vec![f32::NAN; 3 * 32 * 32])?,
        );
        let mut enc = ctx.encoder();
        loss.record(ctx, &mut enc, &gi, (32, 32), Some(&gg))?;
        ctx.submit(enc)?;
        let recorded = ctx.read(&gg)?;
        assert!(
            recorded
                .iter()
                .zip(&a.grad.data)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
        let values = ctx.read(loss.values().expect("evaluated"))?;
        assert_eq!(values, [a.total, a.td, a.l1]);
        // A pure Gram loss drops the L1 term.
        let mut pure = loss.with_weights(ctx, 1.0, 0.0)?;
        let p = pure.evaluate(ctx, &img)?;
        assert_eq!((p.total, p.td), (a.td, a.td));
        Ok(())
    }

    pub fn gpu_loss_rejects_images_it_cannot_score(ctx: &GpuContext) -> Result<(), GpuError> {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 260, [4, 8, 8, 8, 8]);
        let target = image(32, 32, 261);
        let mut loss = GpuLoss::new(ctx, GpuVgg::new(ctx, &vgg, VggOptions::default())?, &target)?;
        let grey = Tensor::from_vec(1, 32, 32, vec![0.5f32; 1024]);
        assert!(matches!(loss.evaluate(ctx, &grey), Err(GpuError::Shape(_))));
        assert!(matches!(
            loss.evaluate(ctx, &image(16, 64, 1)),
            Err(GpuError::Shape(_))
        ));
        let mut nan = image(32, 32, 2);
        nan.data[7] = f32::NAN;
        assert!(matches!(
            loss.value_only(ctx, &nan),
            Err(GpuError::Invalid(_))
        ));
        let short = Tensor {
            c: 3,
            h: 32,
            w: 32,
            data: vec![0.0f32; 10],
        };
        assert!(matches!(
            loss.evaluate(ctx, &short),
            Err(GpuError::Shape(_))
        ));
        // Mismatched maps are shape errors before anything reaches the device.
        let layer = GpuConv3x3::new(ctx, 3, 4, &[0.0; 108], &[0.0; 4])?;
        let x = GpuMaps::with_per(ctx, 2, 8, 8, 2)?;
        let y = GpuMaps::with_per(ctx, 4, 8, 8, 4)?;
        let e = layer.forward(ctx, &mut Plan::new(), &x, &y, true, Precision::F32);
        assert!(matches!(e, Err(GpuError::Shape(_))), "{e:?}");
        assert!(matches!(
            GpuConv3x3::new(ctx, 3, 4, &[0.0; 10], &[0.0; 4]),
            Err(GpuError::Shape(_))
        ));
        ctx.wait()
    }
}

/// The engine: a short capture on the GPU against the CPU engine on the same problem.
mod engine_cases {
    use super::*;
    use swatch_gpu::GpuEngine;
    use swatch_optim::GramLoss;
    use swatch_optim::engine::{CpuEngine, Engine, initial_state};
    use swatch_optim::vgg::{Vgg, VggArch};

    /// Smooth periodic patterns with a little noise (the prior's inputs).
    fn inputs(n: usize, r: usize, seed: u64) -> Tensor<f32> {
        let mut rng = StdRng::seed_from_u64(seed);
        let mut t = Tensor::zeros(n, r, r);
        for c in 0..n {
            let (fx, fy, ph): (f32, f32, f32) = (
                rng.random_range(1..4) as f32,
                rng.random_range(1..4) as f32,
                rng.random(),
            );
            for y in 0..r {
                for x in 0..r {
                    let (u, v) = (x as f32 / r as f32, y as f32 / r as f32);
                    let a = std::f32::consts::TAU * (fx * u + fy * v + ph);
                    t.data[(c * r + y) * r + x] = 0.5 + 0.3 * a.sin() + 0.1 * rng.random::<f32>();
                }
            }
        }
        t
    }

    fn target(arch: &Architecture, r: usize) -> Tensor<f32> {
        let mut p = initial_state(arch, 77).params;
        let n = p.len();
        p[n - 2] = -6.0;
        p[n - 1] = 0.8;
        swatch_optim::pipeline::render_image(arch, &p, &inputs(arch.inputs as usize, r, 3))
    }

    pub fn a_twenty_step_capture_follows_the_cpu_engine(
        ctx: Arc<GpuContext>,
    ) -> Result<(), GpuError> {
        let arch = Architecture::default();
        let r = 32;
        let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 5, [4, 8, 8, 8, 8]);
        let x = inputs(arch.inputs as usize, r, 1);
        let photo = target(&arch, r);
        let state = initial_state(&arch, 4);
        let loss = GramLoss::new(vgg.clone(), &photo).expect("valid target");
        let mut cpu = CpuEngine::new(arch, x.clone(), loss, state.clone());
        let mut gpu = GpuEngine::new(ctx, arch, &x, &photo, &vgg, state)?;
        assert_eq!(gpu.name(), "gpu");
        let (mut hc, mut hg) = (Vec::new(), Vec::new());
        for _ in 0..20 {
            cpu.run(1, &mut hc).expect("cpu step");
            gpu.run(1, &mut hg).expect("gpu step");
        }
        assert_eq!(hg.len(), 20);
        let mut worst = 0.0f64;
        for (c, g) in hc.iter().zip(&hg) {
            assert_eq!(c.iteration, g.iteration);
            let rel = (c.terms.total - g.terms.total).abs() / c.terms.total.abs();
            worst = worst.max(rel);
            assert!(
                rel < 1e-3,
                "iteration {}: cpu loss {} vs gpu {} (rel {rel:.1e})",
                c.iteration,
                c.terms.total,
                g.terms.total
            );
        }
        assert!(
            hc[19].terms.total < hc[0].terms.total,
            "the capture does not descend"
        );
        let (sc, sg) = (cpu.state(), gpu.state());
        assert_eq!(sg.adam.step, 20);
        let dp = sc
            .params
            .iter()
            .zip(&sg.params)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        // 20 Adam steps of lr 0.005 move each parameter by at most 0.1.
        assert!(dp < 2e-3, "final parameters differ by up to {dp}");
        println!("engine: worst loss rel error {worst:.1e}, params max diff {dp:.1e}");
        Ok(())
    }

    pub fn state_round_trips_and_a_bad_state_is_refused(
        ctx: Arc<GpuContext>,
    ) -> Result<(), GpuError> {
        let arch = Architecture::default();
        let r = 32;
        let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 5, [2, 2, 2, 2, 2]);
        let x = inputs(arch.inputs as usize, r, 1);
        let photo = target(&arch, r);
        let state = initial_state(&arch, 4);
        let mut gpu = GpuEngine::new(ctx, arch, &x, &photo, &vgg, state.clone())?;
        let mut h = Vec::new();
        gpu.run(3, &mut h).expect("three steps");
        assert_eq!(h.len(), 1, "one record per run");
        assert_eq!(h[0].iteration, 3);
        let after = gpu.state();
        assert_ne!(after.params, state.params);
        gpu.set_state(state.clone()).expect("same shape");
        assert_eq!(gpu.state(), state);
        let mut bad = state;
        bad.params.pop();
        assert!(gpu.set_state(bad).is_err());
        Ok(())
    }
}

fn run_engine(name: &str, f: fn(Arc<GpuContext>) -> Result<(), GpuError>) {
    if context().is_none() {
        return;
    }
    let Some(ctx) = CONTEXT.get().and_then(Clone::clone) else {
        return;
    };
    let t0 = Instant::now();
    if let Err(e) = f(ctx) {
        panic!("{name}: {e}");
    }
    println!("{name}: {:.1} ms", t0.elapsed().as_secs_f64() * 1e3);
}

#[test]
fn a_twenty_step_capture_follows_the_cpu_engine() {
    run_engine(
        "a_twenty_step_capture_follows_the_cpu_engine",
        engine_cases::a_twenty_step_capture_follows_the_cpu_engine,
    );
}

#[test]
fn state_round_trips_and_a_bad_state_is_refused() {
    run_engine(
        "state_round_trips_and_a_bad_state_is_refused",
        engine_cases::state_round_trips_and_a_bad_state_is_refused,
    );
}
