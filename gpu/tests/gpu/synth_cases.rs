//! Map synthesis on the GPU against `swatch_core::maps` (the CPU's bands and kernels).

use super::*;
use swatch_core::Material;
use swatch_core::maps;
use swatch_core::patterns::{ImageInputs, MaterialClass, class_defaults};
use swatch_core::prior::init_weights;
use swatch_gpu::synth::{self, SynthOptions};

/// A material with a strong random prior (kernels scaled up so the resampled layers matter)
/// on the wood class's default patterns, optimised at `r0`.
fn material(r0: u32, seed: u64) -> Material {
    let arch = Architecture::default();
    Material {
        arch,
        r0,
        weights: init_weights(&arch, seed).iter().map(|v| v * 3.0).collect(),
        height_scale: 10.0,
        light_scale: 1.0,
        specular: swatch_core::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Wood, seed),
        detail: None,
    }
}

fn compare(
    ctx: &GpuContext,
    m: &Material,
    size: usize,
    options: SynthOptions,
) -> Result<(), GpuError> {
    let images = ImageInputs::new();
    let want = maps::maps_at(m, size, &images).expect("cpu maps");
    let got = synth::maps_at(ctx, m, size, &images, options).map_err(|e| match e {
        synth::SynthError::Gpu(g) => g,
        other => GpuError::Invalid(other.to_string()),
    })?;
    assert_eq!((got.c, got.h, got.w), (5, size, size));
    // Sigmoid outputs lie in (0, 1): agreement relative to 1.
    assert_close_to(
        &format!("maps at {size} (r0 {}, {options:?})", m.r0),
        &got.data,
        &want.data,
        1.0,
    );
    Ok(())
}

pub fn synthesis_at_r0_matches_the_cpu_in_one_tile_and_in_many(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    let m = material(24, 1);
    compare(ctx, &m, 24, SynthOptions::default())?;
    // 24 = 10 + 10 + 4: edge tiles smaller than the rest, halos wrapping around.
    compare(
        ctx,
        &m,
        24,
        SynthOptions {
            tile: Some(10),
            ..Default::default()
        },
    )
}

pub fn synthesis_above_r0_follows_the_resampling_rule_on_direct_and_separable_kernels(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    let m = material(16, 2);
    // 40/16 = 2.5: 11-tap kernels (the CPU applies them directly); 64/16 = 4: 17 taps
    // (the CPU's separable path); 72/16 = 4.5: 19 taps on tiles that do not divide the map.
    compare(
        ctx,
        &m,
        40,
        SynthOptions {
            tile: Some(16),
            ..Default::default()
        },
    )?;
    compare(ctx, &m, 64, SynthOptions::default())?;
    compare(
        ctx,
        &m,
        72,
        SynthOptions {
            tile: Some(20),
            ..Default::default()
        },
    )
}

pub fn maps_below_r0_are_made_at_r0_and_downsampled_like_the_cpu(
    ctx: &GpuContext,
) -> Result<(), GpuError> {
    compare(ctx, &material(32, 3), 12, SynthOptions::default())
}

pub fn the_buffer_cap_bounds_device_memory_whatever_the_map_size(
    _shared: &GpuContext,
) -> Result<(), GpuError> {
    // A context of its own: the shared one's allocation count moves with the other tests.
    let own = GpuContext::new_for_tests()?.ok_or_else(|| GpuError::Invalid("no adapter".into()))?;
    let ctx = &own;
    let m = material(16, 4);
    let cap: u64 = 320 << 10;
    let before = ctx.storage_bytes_allocated();
    let options = SynthOptions {
        tile: None,
        buffer_cap: Some(cap),
    };
    compare(ctx, &m, 96, options)?;
    let used = ctx.storage_bytes_allocated() - before;
    // Four tile buffers at most `cap` each, plus weights and taps; a whole 96² map would
    // take 16 · 96² · 4 B = 590 KB per activation, 2.3 MB for the four.
    assert!(
        used <= 4 * cap + (64 << 10),
        "synthesis allocated {used} bytes with a cap of {cap} per buffer"
    );
    // A cap too small for even a 16-pixel tile and its halo is an error, not a panic.
    let tiny = SynthOptions {
        tile: None,
        buffer_cap: Some(4 << 10),
    };
    let inputs = swatch_core::patterns::generate_inputs(&m.patterns, 96, &ImageInputs::new())
        .expect("inputs");
    assert!(matches!(
        synth::synthesize(ctx, &m, &inputs, tiny),
        Err(GpuError::TooLarge { .. })
    ));
    Ok(())
}

pub fn wrong_inputs_and_sizes_are_errors(ctx: &GpuContext) -> Result<(), GpuError> {
    let m = material(16, 5);
    let wrong = Tensor::zeros(3, 16, 16);
    assert!(matches!(
        synth::synthesize(ctx, &m, &wrong, SynthOptions::default()),
        Err(GpuError::Shape(_))
    ));
    for size in [0, maps::MAX_SIZE + 1] {
        assert!(matches!(
            synth::maps_at(ctx, &m, size, &ImageInputs::new(), SynthOptions::default()),
            Err(synth::SynthError::Size(_))
        ));
    }
    Ok(())
}
