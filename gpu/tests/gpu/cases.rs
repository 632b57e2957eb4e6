//! The prior's and renderer's ops and Adam against their CPU twins.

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
    if let Some(auto) = GpuContext::new(Device::Auto)? {
        assert!(
            !auto.is_software(),
            "auto chose {}",
            auto.adapter_info().name
        );
    } else {
        assert!(ctx.is_software(), "a real GPU exists but auto found none");
        assert!(matches!(
            GpuContext::new(Device::Gpu),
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

pub fn activations_match_the_cpu_forward_and_backward(ctx: &GpuContext) -> Result<(), GpuError> {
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

/// What the GPU renderer gives for one set of maps: the image, the map gradients, and the
/// gradients of H, S and u = ln(F0 / 0.04), the optimiser's parameter of F0.
struct GpuRender {
    image: Vec<f32>,
    d_maps: Vec<f32>,
    scalars: [f32; 3],
}

/// GPU render and its backward for maps `m` under H, S and F0 (passed as the optimiser holds
/// it, u), the level fitted.
fn gpu_render(
    ctx: &GpuContext,
    m: &Tensor<f32>,
    scalars: [f32; 3],
    d_image: &Tensor<f32>,
) -> Result<GpuRender, GpuError> {
    gpu_render_fitting(ctx, m, scalars, d_image, true)
}

/// [`gpu_render`] with the specular level fitted or held (`fit`).
fn gpu_render_fitting(
    ctx: &GpuContext,
    m: &Tensor<f32>,
    [hs, light, f0]: [f32; 3],
    d_image: &Tensor<f32>,
    fit: bool,
) -> Result<GpuRender, GpuError> {
    let r = m.w;
    let rend = GpuRenderer::new(ctx, r)?;
    let maps = ctx.upload(&m.data)?;
    // The scalars at the end of a longer array, as in the optimiser's parameters.
    let u = swatch_optim::pipeline::specular_param(f0);
    let scalars = ctx.upload(&[1.0, 2.0, 3.0, hs, light, u])?;
    let at = ScalarsAt::from(3);
    let image = ctx.zeros(3 * r * r)?;
    let di = ctx.upload(&d_image.data)?;
    let d_maps = ctx.zeros(5 * r * r)?;
    let grad = ctx.upload(&[5.0; 5])?;
    // Out of order in the gradient array, so a swapped offset shows.
    let gat = ScalarsAt { h: 2, s: 0, f0: 4 };
    let mut enc = ctx.encoder();
    rend.forward(ctx, &mut enc, &maps, &scalars, at, &image)?;
    rend.backward(
        ctx, &mut enc, &maps, &scalars, at, &di, &d_maps, &grad, gat, fit,
    )?;
    ctx.submit(enc)?;
    let g = ctx.read(&grad)?;
    assert_eq!(
        [g[1], g[3]],
        [5.0, 5.0],
        "other gradient slots were touched"
    );
    Ok(GpuRender {
        image: ctx.read(&image)?,
        d_maps: ctx.read(&d_maps)?,
        scalars: [g[2], g[0], g[4]],
    })
}

fn check_render(ctx: &GpuContext, r: usize, scalars: [f32; 3], seed: u64) -> Result<(), GpuError> {
    let [hs, light, f0] = scalars;
    let m = random_maps(r, seed);
    let d_image = Tensor::from_vec(3, r, r, random(3 * r * r, -1.0, 1.0, seed + 1));
    let cpu_img = render::render(&m, hs, light, f0);
    let cpu = render::render_backward(&m, hs, light, f0, &d_image);
    let gpu = gpu_render(ctx, &m, scalars, &d_image)?;
    let what = format!("render R = {r}, H = {hs}, S = {light}, F0 = {f0}");
    assert_close(&format!("{what}: image"), &gpu.image, &cpu_img.data);
    let names = ["height", "albedo R", "albedo G", "albedo B", "roughness"];
    let n = r * r;
    for (c, name) in names.iter().enumerate() {
        let plane = &gpu.d_maps[c * n..(c + 1) * n];
        assert_close(&format!("{what}: d {name}"), plane, cpu.d_maps.plane(c));
    }
    // The scalar gradients are sums over pixels whose terms cancel; measured against the
    // size of the terms, Σ|term|, not against the (possibly tiny) sum itself.
    // The GPU's third is ∂L/∂u = F0·∂L/∂F0.
    let mut sizes = scalar_term_sizes(&m, scalars, &d_image);
    sizes[2] *= f64::from(f0);
    let cpu_scalars = [cpu.d_h_scale, cpu.d_light, cpu.d_specular * f0];
    for (k, name) in ["dH", "dS", "du"].iter().enumerate() {
        if sizes[k] == 0.0 {
            // Outside F0's range: no pixel passes a gradient, on either engine.
            assert_eq!(gpu.scalars[k], 0.0, "{what}: {name}");
            continue;
        }
        assert_close_to(
            &format!("{what}: {name}"),
            &[gpu.scalars[k]],
            &[cpu_scalars[k]],
            sizes[k],
        );
    }
    Ok(())
}

/// `Σ_p |∂L/∂x from pixel p|` for x = H, S, F0, in f64: the CPU backward with the image
/// gradient kept at one pixel at a time gives that pixel's terms alone.
fn scalar_term_sizes(
    m: &Tensor<f32>,
    [hs, light, f0]: [f32; 3],
    d_image: &Tensor<f32>,
) -> [f64; 3] {
    let (m, di) = (m.cast::<f64>(), d_image.cast::<f64>());
    let n = m.w * m.w;
    let mut sizes = [0.0; 3];
    for k in 0..n {
        let mut one = Tensor::zeros(3, m.w, m.w);
        for c in 0..3 {
            one.data[c * n + k] = di.data[c * n + k];
        }
        let g = render::render_backward(&m, hs as f64, light as f64, f0 as f64, &one);
        sizes[0] += g.d_h_scale.abs();
        sizes[1] += g.d_light.abs();
        sizes[2] += g.d_specular.abs();
    }
    sizes
}

pub fn render_forward_matches_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
    // 20² = 400 pixels: the last workgroup is partial.
    check_render(ctx, 16, [10.0, 0.8, 0.04], 60)?;
    check_render(ctx, 20, [25.0, 1.0, 0.3], 61)
}

pub fn render_backward_matches_the_cpu_with_positive_and_negative_height_scale(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    check_render(ctx, 16, [10.0, 0.8, 0.04], 62)?;
    check_render(ctx, 16, [-60.0, 0.6, 0.12], 63)
}

pub fn render_backward_matches_the_cpu_where_pixels_saturate(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    // A bright light clamps part of the image at 1, where no gradient may flow.
    let r = 16;
    let m = random_maps(r, 64);
    let lin = render::render(&m, 10.0, 3.0, 0.04);
    let saturated = lin.data.iter().filter(|&&v| v >= 1.0).count();
    assert!(
        saturated > 0 && saturated < lin.data.len(),
        "test needs some clamped pixels"
    );
    check_render(ctx, r, [10.0, 3.0, 0.04], 64)
}

pub fn render_clamps_the_specular_level_as_the_cpu_does(ctx: &GpuContext) -> Result<(), GpuError> {
    // Below and above the range: clamped in the render, no F0 gradient.
    check_render(ctx, 16, [10.0, 0.8, 0.01], 65)?;
    check_render(ctx, 16, [10.0, 0.8, 2.0], 66)
}

pub fn render_backward_holds_the_specular_level_when_asked(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    let r = 16;
    let m = random_maps(r, 67);
    let di = Tensor::from_vec(3, r, r, random(3 * r * r, -1.0, 1.0, 68));
    let fitted = gpu_render_fitting(ctx, &m, [10.0, 0.8, 0.1], &di, true)?;
    let held = gpu_render_fitting(ctx, &m, [10.0, 0.8, 0.1], &di, false)?;
    assert_ne!(
        fitted.scalars[2], 0.0,
        "the level has a gradient to hold back"
    );
    assert_eq!(held.scalars[2], 0.0, "a held level's gradient");
    // Everything else as when fitted.
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&held.scalars[..2]), bits(&fitted.scalars[..2]));
    assert_eq!(bits(&held.d_maps), bits(&fitted.d_maps));
    Ok(())
}

pub fn render_backward_is_bitwise_deterministic(ctx: &GpuContext) -> Result<(), GpuError> {
    let r = 24;
    let m = random_maps(r, 70);
    let di = Tensor::from_vec(3, r, r, random(3 * r * r, -1.0, 1.0, 71));
    let a = gpu_render(ctx, &m, [12.0, 0.9, 0.1], &di)?;
    let b = gpu_render(ctx, &m, [12.0, 0.9, 0.1], &di)?;
    assert!(
        a.d_maps
            .iter()
            .zip(&b.d_maps)
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
    assert_eq!(a.scalars.map(f32::to_bits), b.scalars.map(f32::to_bits));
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
    let e = rend.forward(ctx, &mut enc, &small, &small, ScalarsAt::from(0), &small);
    assert!(matches!(e, Err(GpuError::Shape(_))), "{e:?}");
    // Nothing invalid reached the device.
    ctx.submit(enc)?;
    ctx.wait()
}
