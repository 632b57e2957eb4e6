//! The GPU side against its CPU twins at small sizes: the prior and renderer ops (against
//! `swatch_core`), the VGG loss (against `swatch_optim`), the engine (against the CPU engine)
//! and map synthesis (against `swatch_core::maps`).
//!
//! One context serves the whole binary. Without any adapter the tests print why and pass;
//! where Vulkan is demanded (`swatch_testkit`: `CI=true`, `SWATCH_REQUIRE=vulkan`, or the older
//! `SWATCH_REQUIRE_GPU=1`) they fail instead, so a machine that should have one (CI with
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
use swatch_gpu::{Device, GpuContext, GpuError};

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
        swatch_testkit::unavailable(
            swatch_testkit::Need::Vulkan,
            "no wgpu adapter (install mesa-vulkan-drivers and set WGPU_BACKEND=vulkan)",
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
    render_clamps_the_specular_level_as_the_cpu_does,
    render_backward_holds_the_specular_level_when_asked,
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

mod cases;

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
    gpu_loss_with_the_spectrum_term_matches_the_cpu,
    gpu_loss_is_bitwise_deterministic_and_scores_the_target_zero,
    gpu_loss_rejects_images_it_cannot_score,
);

/// The VGG Gram loss kernels against `swatch_optim`'s CPU ops, the references in f64.
mod vgg_cases;

/// The engine: a short capture on the GPU against the CPU engine on the same problem.
mod engine_cases;
mod synth_cases;

gpu_tests!(synth_cases:
    synthesis_at_r0_matches_the_cpu_in_one_tile_and_in_many,
    synthesis_above_r0_follows_the_resampling_rule_on_direct_and_separable_kernels,
    maps_below_r0_are_made_at_r0_and_downsampled_like_the_cpu,
    the_buffer_cap_bounds_device_memory_whatever_the_map_size,
    wrong_inputs_and_sizes_are_errors,
);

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
fn a_guided_fine_tune_follows_the_cpu_engine() {
    run_engine(
        "a_guided_fine_tune_follows_the_cpu_engine",
        engine_cases::a_guided_fine_tune_follows_the_cpu_engine,
    );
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

#[test]
fn a_failed_read_back_is_an_error_not_a_stale_state() {
    if context().is_none() {
        return;
    }
    // A context of its own: the failure it injects must not hit another test's read-back.
    let own = GpuContext::new_for_tests()
        .expect("device")
        .expect("an adapter exists");
    engine_cases::a_failed_read_back_is_an_error_not_a_stale_state(Arc::new(own))
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn f16_convolutions_change_the_final_loss_little() {
    run_engine(
        "f16_convolutions_change_the_final_loss_little",
        engine_cases::f16_convolutions_change_the_final_loss_little,
    );
}
