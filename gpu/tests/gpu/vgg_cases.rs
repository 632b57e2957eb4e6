//! The VGG Gram loss kernels against `swatch_optim`'s CPU loss.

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
    // Tap t's Gram carries the loss's tap weight, as GpuVgg's pass does.
    let entries: Vec<usize> = (0..TAPS).map(|t| ws.tap(t).1.0.pow(2)).collect();
    let scales: Vec<f64> =
        swatch_optim::loss::tap_weights(&entries, swatch_optim::loss::CAPTURE_TAP_BALANCE)
            .iter()
            .map(|w| vgg.gram_scale() * w)
            .collect();
    let mut grams = Vec::new();
    for (t, &scale) in scales.iter().enumerate() {
        let (f, (c, h, w)) = ws.tap(t);
        let mut g = vec![0.0; c * c];
        cpu_gram::forward(f, c, h * w, scale, &mut g);
        grams.extend(g);
    }
    let d_pre = vgg
        .backward(&pre, &mut ws, |t, f, grad| {
            let c = dg[t].len().isqrt();
            cpu_gram::backward(f, c, f.len() / c, scales[t], &dg[t], grad, true);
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
    // Unequal tap weights, so the per-tap Gram scales are checked too.
    let gv =
        GpuVgg::new(ctx, vgg, options)?.with_tap_balance(swatch_optim::loss::CAPTURE_TAP_BALANCE);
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

pub fn narrow_vgg_grams_and_image_gradient_match_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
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
    assert_eq!(values, [a.total, a.td, a.l1, 0.0]);
    // A pure Gram loss drops the L1 term.
    let mut pure = loss.with_weights(ctx, 1.0, 0.0)?;
    let p = pure.evaluate(ctx, &img)?;
    assert_eq!((p.total, p.td), (a.td, a.td));
    Ok(())
}

pub fn gpu_loss_with_the_spectrum_term_matches_the_cpu(ctx: &GpuContext) -> Result<(), GpuError> {
    let vgg = Vgg::<f32>::random(VggArch::Vgg16, 270, [4, 8, 8, 8, 8]);
    // Non-square, so rows and columns are told apart; a weight that makes the term's
    // gradient as large as the Gram's.
    for (h, w, weight) in [(32, 32, 0.5), (32, 48, 2.0)] {
        let target = image(h, w, 271);
        let img = smoothed(&image(h, w, 272));
        let mut cpu = GramLoss::new(vgg.cast::<f64>(), &target.cast())
            .unwrap_or_else(|e| panic!("CPU loss: {e}"))
            .with_spectrum(&target.cast(), weight);
        let want = cpu
            .evaluate(&img.cast())
            .unwrap_or_else(|e| panic!("CPU loss: {e}"));
        let mut plain = GpuLoss::new(ctx, GpuVgg::new(ctx, &vgg, VggOptions::default())?, &target)?;
        let without = plain.evaluate(ctx, &img)?;
        let mut loss = GpuLoss::new(ctx, GpuVgg::new(ctx, &vgg, VggOptions::default())?, &target)?
            .with_spectrum(ctx, &target, weight as f32)?;
        let got = loss.evaluate(ctx, &img)?;
        let what = format!("{h}×{w} loss with the spectrum term");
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
        // The term is there: it moves the total and the gradient.
        assert!(
            got.total > without.total * 1.3,
            "{} vs {}",
            got.total,
            without.total
        );
        let moved = got
            .grad
            .data
            .iter()
            .zip(&without.grad.data)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        let scale = without.grad.data.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        assert!(moved > 0.2 * scale, "{moved} vs {scale}");
        let values = ctx.read(loss.values().expect("evaluated"))?;
        let s = values[3] as f64;
        assert!(
            (s * weight - (want.total - cpu_without(&vgg, &target, &img))).abs()
                < 1e-4 * want.total
        );
        // An image of another size is refused, not scored against the wrong bands.
        assert!(matches!(
            loss.evaluate(ctx, &image(h, 2 * w, 3)),
            Err(GpuError::Shape(_))
        ));
    }
    Ok(())
}

/// A 2×2 circular box filter of `t`: its fine frequencies damped, so spectra differ.
fn smoothed(t: &Tensor<f32>) -> Tensor<f32> {
    let mut out = t.clone();
    for c in 0..t.c {
        for y in 0..t.h {
            for x in 0..t.w {
                let (y1, x1) = ((y + 1) % t.h, (x + 1) % t.w);
                out.data[(c * t.h + y) * t.w + x] =
                    0.25 * (t.at(c, y, x) + t.at(c, y1, x) + t.at(c, y, x1) + t.at(c, y1, x1));
            }
        }
    }
    out
}

/// The CPU loss's total without the spectrum term.
fn cpu_without(vgg: &Vgg<f32>, target: &Tensor<f32>, img: &Tensor<f32>) -> f64 {
    let mut cpu = GramLoss::new(vgg.cast::<f64>(), &target.cast())
        .unwrap_or_else(|e| panic!("CPU loss: {e}"));
    cpu.value_only(&img.cast())
        .unwrap_or_else(|e| panic!("CPU loss: {e}"))
        .0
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
