//! The GPU engine against the CPU engine.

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
    let n = p.len() - swatch_optim::pipeline::SCALAR_COUNT;
    // H, S and a glossier F0 than the start's, so all three have somewhere to go.
    p[n..].copy_from_slice(&[-6.0, 0.8, 0.12]);
    swatch_optim::pipeline::render_image(arch, &p, &inputs(arch.inputs as usize, r, 3))
}

pub fn a_twenty_step_capture_follows_the_cpu_engine(ctx: Arc<GpuContext>) -> Result<(), GpuError> {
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
    let (sc, sg) = (
        cpu.state().expect("cpu state"),
        gpu.state().expect("gpu state"),
    );
    assert_eq!(sg.adam.step, 20);
    // The loss at the reached weights (a material's own), the state left as it was.
    let (ec, eg) = (
        cpu.evaluate().expect("cpu evaluate"),
        gpu.evaluate().expect("gpu evaluate"),
    );
    let rel = (ec.total - eg.total).abs() / ec.total.abs();
    assert!(
        rel < 1e-3,
        "evaluated: cpu {} vs gpu {}",
        ec.total,
        eg.total
    );
    assert_eq!(gpu.state().expect("gpu state"), sg);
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

pub fn state_round_trips_and_a_bad_state_is_refused(ctx: Arc<GpuContext>) -> Result<(), GpuError> {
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
    let after = gpu.state().expect("read back");
    assert_ne!(after.params, state.params);
    gpu.set_state(state.clone()).expect("same shape");
    assert_eq!(gpu.state().expect("read back"), state);
    for cut in 0..3 {
        let mut bad = state.clone();
        match cut {
            0 => drop(bad.params.pop()),
            1 => drop(bad.adam.m.pop()),
            _ => drop(bad.adam.v.pop()),
        }
        assert!(gpu.set_state(bad).is_err(), "cut {cut}");
    }
    assert_eq!(
        gpu.state().expect("read back"),
        state,
        "a refused state changes nothing"
    );
    Ok(())
}

/// A read-back that fails is an error from `state`, never the last state read or set: a
/// checkpoint taken then must not go backwards.
pub fn a_failed_read_back_is_an_error_not_a_stale_state(
    ctx: Arc<GpuContext>,
) -> Result<(), GpuError> {
    let arch = Architecture::default();
    let r = 32;
    let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 5, [2, 2, 2, 2, 2]);
    let x = inputs(arch.inputs as usize, r, 1);
    let photo = target(&arch, r);
    let state = initial_state(&arch, 4);
    let mut gpu = GpuEngine::new(ctx.clone(), arch, &x, &photo, &vgg, state.clone())?;
    gpu.run(2, &mut Vec::new()).expect("two steps");
    ctx.fail_next_reads(1);
    let err = gpu.state().expect_err("the injected failure is reported");
    assert!(err.to_string().contains("injected"), "{err}");
    assert_eq!(gpu.iteration(), 2);
    // The next read-back works again and shows the steps taken, not the state set at start.
    let now = gpu.state().expect("read back");
    assert_eq!(now.iteration(), 2);
    assert_ne!(now.params, state.params);
    Ok(())
}

/// The f16 paths' effect on 20-step captures: final loss relative to the f32 engine's, over
/// a few starts. One trajectory can drift by several percent where its neighbours do not (a
/// step that lands just across a saturation edge), so the median over starts is what must stay
/// small, and no start may drift far.
pub fn f16_convolutions_change_the_final_loss_little(ctx: Arc<GpuContext>) -> Result<(), GpuError> {
    use swatch_gpu::ops::conv3x3::Precision;
    use swatch_gpu::vgg::VggOptions;
    if !ctx.has_f16() {
        println!("skipped: the adapter has no SHADER_F16");
        return Ok(());
    }
    let arch = Architecture::default();
    let r = 32;
    let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 5, [8, 16, 16, 16, 16]);
    let x = inputs(arch.inputs as usize, r, 1);
    let photo = target(&arch, r);
    let final_loss = |precision, seed| -> Result<f64, GpuError> {
        let options = VggOptions {
            precision,
            ..VggOptions::default()
        };
        let mut e = GpuEngine::with_options(
            ctx.clone(),
            arch,
            &x,
            &photo,
            &vgg,
            initial_state(&arch, seed),
            options,
            swatch_optim::loss::PhotoTerm::PAPER,
            &[],
        )?;
        let mut h = Vec::new();
        Ok(e.run(20, &mut h)
            .map_err(|e| GpuError::Invalid(e.to_string()))?
            .total)
    };
    let seeds = 0..5u64;
    let base = seeds
        .clone()
        .map(|seed| final_loss(Precision::F32, seed))
        .collect::<Result<Vec<_>, _>>()?;
    for (precision, tol) in [(Precision::F16Forward, 0.02), (Precision::F16, 0.05)] {
        let mut drift = Vec::new();
        for (seed, &b) in seeds.clone().zip(&base) {
            let l = final_loss(precision, seed)?;
            println!(
                "  {precision:?} seed {seed}: final loss {l:.6} vs f32 {b:.6} ({:+.2e} relative)",
                (l - b) / b
            );
            drift.push((l - b).abs() / b);
        }
        drift.sort_by(f64::total_cmp);
        let (median, worst) = (drift[drift.len() / 2], drift[drift.len() - 1]);
        assert!(
            median < tol,
            "{precision:?}: median drift {median} (tolerance {tol})"
        );
        assert!(
            worst < 5.0 * tol,
            "{precision:?}: worst drift {worst} (tolerance {})",
            5.0 * tol
        );
    }
    Ok(())
}

/// An edit's guided fine-tune (albedo and roughness guides, the captures' photo term with its
/// tap balance and spectrum part) on both engines, holding the specular level as edits do:
/// the same losses, guide terms included, the same parameters after ten steps, and the level
/// unmoved on both.
pub fn a_guided_fine_tune_follows_the_cpu_engine(ctx: Arc<GpuContext>) -> Result<(), GpuError> {
    use swatch_core::guide::{Guide, GuideMap, map_image};
    use swatch_optim::engine::Problem;
    use swatch_optim::loss::PhotoTerm;
    let arch = Architecture::default();
    let r = 32;
    let vgg = Arc::new(Vgg::<f32>::random(VggArch::Vgg16, 5, [4, 8, 8, 8, 8]));
    let x = inputs(arch.inputs as usize, r, 1);
    let photo = target(&arch, r);
    // Guides drawn from another material's maps.
    let other = initial_state(&arch, 91).params;
    let weights = swatch_optim::pipeline::split(&other).0;
    let maps =
        swatch_core::prior::forward(&arch, weights, &inputs(arch.inputs as usize, r, 8)).maps;
    let guides: Vec<Guide> = [GuideMap::Albedo, GuideMap::Roughness]
        .into_iter()
        .map(|map| Guide {
            map,
            image: map_image(&maps, map),
        })
        .collect();
    let state = initial_state(&arch, 4);
    let problem = |guides: Vec<Guide>| Problem {
        arch,
        inputs: x.clone(),
        photo: photo.clone(),
        vgg: vgg.clone(),
        state: state.clone(),
        guides,
        photo_term: PhotoTerm::CAPTURE,
        fit_specular: false,
    };
    const { assert!(PhotoTerm::CAPTURE.spectrum_weight > 0.0 && PhotoTerm::CAPTURE.tap_balance > 0.0) };
    let mut cpu = CpuEngine::for_problem(problem(guides.clone())).expect("cpu engine");
    let mut plain = CpuEngine::for_problem(problem(Vec::new())).expect("cpu engine");
    let mut gpu = GpuEngine::with_options(
        ctx,
        arch,
        &x,
        &photo,
        &vgg,
        state.clone(),
        Default::default(),
        PhotoTerm::CAPTURE,
        &guides,
    )?
    .fitting_specular(false);
    let (mut hc, mut hg, mut hp) = (Vec::new(), Vec::new(), Vec::new());
    plain.run(1, &mut hp).expect("plain step");
    for _ in 0..10 {
        cpu.run(1, &mut hc).expect("cpu step");
        gpu.run(1, &mut hg).expect("gpu step");
    }
    assert!(
        hc[0].terms.total > 1.5 * hp[0].terms.total,
        "the guide terms add little: {} guided vs {} plain",
        hc[0].terms.total,
        hp[0].terms.total
    );
    let mut worst = 0.0f64;
    for (c, g) in hc.iter().zip(&hg) {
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
    let (sc, sg) = (
        cpu.state().expect("cpu state"),
        gpu.state().expect("gpu state"),
    );
    let dp = sc
        .params
        .iter()
        .zip(&sg.params)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f32, f32::max);
    assert!(dp < 2e-3, "final parameters differ by up to {dp}");
    let level = |p: &[f32]| p[p.len() - 1].to_bits();
    let start = level(&state.params);
    assert_eq!(
        (level(&sc.params), level(&sg.params)),
        (start, start),
        "the held specular level moved"
    );
    println!("guided engine: worst loss rel error {worst:.1e}, params max diff {dp:.1e}");
    Ok(())
}
