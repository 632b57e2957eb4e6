//! Map synthesis on the GPU: the material's maps at any resolution, twin of
//! `swatch_core::maps::synthesize` (same kernel-resampling rule, same values within f32
//! rounding).
//!
//! The image is cut into square tiles. For each tile the host gathers its inputs with a
//! halo of two kernel radii (wrapped, so the material stays tileable), and the device runs
//! the prior on it with every depth-wise layer in separable form and "valid" borders; only
//! the tile's own pixels come back. Buffers are allocated once for the largest tile, so
//! memory is bounded by the tile size, not by the map size: 8192² maps take a few hundred MB.

use swatch_core::maps::{KernelRule, MAX_SIZE, MapPlanes, downsample, kernel};
use swatch_core::patterns::{ImageInputs, InputSampler};
use swatch_core::prior::Layout;
use swatch_core::{Architecture, Material, Tensor};

use crate::ops::activation;
use crate::ops::pointwise::{self, Pointwise};
use crate::ops::separable::{self, SeparableKernels};
use crate::{GpuArray, GpuContext, GpuError};

/// The largest single buffer synthesis allocates unless told otherwise (bytes).
pub const DEFAULT_BUFFER_CAP: u64 = 128 << 20;

/// How synthesis cuts its work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SynthOptions {
    /// Output tile side; `None`: the largest whose buffers fit [`SynthOptions::buffer_cap`].
    pub tile: Option<usize>,
    /// Cap on any one buffer in bytes (also capped by the device's binding limit);
    /// `None`: [`DEFAULT_BUFFER_CAP`].
    pub buffer_cap: Option<u64>,
}

/// Device buffers sized for the largest tile.
struct Buffers {
    x: GpuArray,
    a: GpuArray,
    t: GpuArray,
    z: GpuArray,
    out: GpuArray,
    weights: GpuArray,
    taps1: GpuArray,
    taps2: GpuArray,
}

/// Runs the (resampled) prior on `inputs`, the material's inputs sampled at `R = inputs.h`
/// (≥ R0 for the rule to apply; below it the kernels are used as they are). Returns the
/// 5 maps (height, linear albedo RGB, roughness), as the CPU's `synthesize` does.
pub fn synthesize(
    ctx: &GpuContext,
    material: &Material,
    inputs: &Tensor<f32>,
    options: SynthOptions,
) -> Result<Tensor<f32>, GpuError> {
    let n = material.arch.inputs as usize;
    let (h, w) = (inputs.h, inputs.w);
    if inputs.c != n || h == 0 || w == 0 || inputs.data.len() != n * h * w {
        return Err(GpuError::Shape(format!(
            "inputs {}×{h}×{w} for a prior of {n} inputs",
            inputs.c
        )));
    }
    let o = Architecture::OUTPUTS;
    let mut out = Tensor::zeros(o, h, w);
    let rows = |list: &[usize]| inputs.rows(list);
    synthesize_bands(ctx, material, (h, w), rows, options, |y0, band| {
        for ch in 0..o {
            out.plane_mut(ch)[y0 * w..(y0 + band.h) * w].copy_from_slice(band.plane(ch));
        }
    })?;
    Ok(out)
}

/// [`synthesize`] over an `h × w` map one band of tiles at a time: `rows(list)` gives the
/// input rows in `list` (`N × list.len() × w`), and `sink(y0, band)` takes each band's 5 maps
/// (`5 × rows × w`), in order. Neither the inputs nor the maps are held whole.
pub fn synthesize_bands(
    ctx: &GpuContext,
    material: &Material,
    (h, w): (usize, usize),
    rows: impl Fn(&[usize]) -> Tensor<f32>,
    options: SynthOptions,
    mut sink: impl FnMut(usize, &Tensor<f32>),
) -> Result<(), GpuError> {
    let arch = material.arch;
    let (n, c, k) = (
        arch.inputs as usize,
        arch.channels as usize,
        arch.kernel as usize,
    );
    if h == 0 || w == 0 {
        return Err(GpuError::Shape(format!("a {h}×{w} map")));
    }
    let l = Layout::new(&arch);
    if material.weights.len() != l.len() {
        return Err(GpuError::Shape(format!(
            "{} weights for a prior of {}",
            material.weights.len(),
            l.len()
        )));
    }
    let factor = (h as f64 / material.r0.max(1) as f64).max(1.0);
    let wts = &material.weights;
    let layer = |kernels: &std::ops::Range<usize>, bias: &std::ops::Range<usize>| {
        let resampled: Vec<_> = wts[kernels.clone()]
            .chunks(k * k)
            .map(|kern| kernel::resample_with(kern, k, factor, KernelRule::default()))
            .collect();
        SeparableKernels::new(&resampled, &wts[bias.clone()])
    };
    let (k1, k2) = (layer(&l.c1.0, &l.c1.1)?, layer(&l.c2.0, &l.c2.1)?);
    let r = k1.size / 2;
    let tile = tile_side(ctx, options, c.max(n), 4 * r, h.max(w))?;
    let (hin_max, win_max) = (tile.min(h) + 4 * r, tile.min(w) + 4 * r);
    let big = c * hin_max * win_max;
    let o = Architecture::OUTPUTS;
    let buf = Buffers {
        x: ctx.zeros(n * hin_max * win_max)?,
        a: ctx.zeros(big)?,
        t: ctx.zeros(big)?,
        z: ctx.zeros(big)?,
        out: ctx.zeros(o * tile.min(h) * tile.min(w))?,
        weights: ctx.upload(wts)?,
        taps1: ctx.upload(&k1.taps)?,
        taps2: ctx.upload(&k2.taps)?,
    };
    let mut gathered = Vec::with_capacity(n * hin_max * win_max);
    for y0 in (0..h).step_by(tile) {
        let th = tile.min(h - y0);
        // Input rows y0 − 2r .. y0 + th + 2r, wrapped: the band's halo.
        let list: Vec<usize> = (0..th + 4 * r)
            .map(|i| (y0 + i + h * (2 * r / h + 1) - 2 * r) % h)
            .collect();
        let inputs = rows(&list);
        if inputs.c != n || inputs.h != list.len() || inputs.w != w {
            return Err(GpuError::Shape(format!(
                "input band {}×{}×{} for {n} inputs, {} rows of {w}",
                inputs.c,
                inputs.h,
                inputs.w,
                list.len()
            )));
        }
        let mut band = Tensor::zeros(o, th, w);
        for x0 in (0..w).step_by(tile) {
            let tw = tile.min(w - x0);
            // The band already holds the vertical halo: its row 2r is the tile's first.
            gather(
                &inputs,
                (2 * r, x0),
                (th + 4 * r, tw + 4 * r),
                2 * r,
                &mut gathered,
            );
            ctx.write(&buf.x, &gathered)?;
            let mut enc = ctx.encoder();
            run_tile(ctx, &mut enc, &l, (&k1, &k2), &buf, (n, c, o), (th, tw), r)?;
            ctx.submit(enc)?;
            let maps = ctx.read(&buf.out)?;
            for ch in 0..o {
                let plane = band.plane_mut(ch);
                for y in 0..th {
                    let src = &maps[(ch * th + y) * tw..(ch * th + y + 1) * tw];
                    plane[y * w + x0..y * w + x0 + tw].copy_from_slice(src);
                }
            }
        }
        sink(y0, &band);
    }
    Ok(())
}

/// The output tile side: as asked, or the largest whose widest buffer (`channels` planes of
/// the tile plus its `halo`) fits the buffer cap and the device's binding limit.
fn tile_side(
    ctx: &GpuContext,
    options: SynthOptions,
    channels: usize,
    halo: usize,
    side: usize,
) -> Result<usize, GpuError> {
    if let Some(t) = options.tile {
        return if t == 0 {
            Err(GpuError::Invalid("tile side 0".into()))
        } else {
            Ok(t.min(side))
        };
    }
    let cap = options
        .buffer_cap
        .unwrap_or(DEFAULT_BUFFER_CAP)
        .min(ctx.max_binding_bytes());
    let inner = ((cap / 4 / channels as u64) as f64).sqrt() as usize;
    // Tiles much smaller than their halo would spend nearly all the work on the halo.
    let least = 16.min(side);
    match inner.checked_sub(halo) {
        Some(t) if t >= least => Ok(t.min(side)),
        _ => Err(GpuError::TooLarge {
            bytes: (4 * channels * (halo + least) * (halo + least)) as u64,
            limit: cap,
        }),
    }
}

/// Copies the `rows × cols` window of every input plane whose top-left corner is
/// `halo` pixels above and left of `(y0, x0)`, wrapping around the edges.
fn gather(
    inputs: &Tensor<f32>,
    (y0, x0): (usize, usize),
    (rows, cols): (usize, usize),
    halo: usize,
    out: &mut Vec<f32>,
) {
    let (h, w) = (inputs.h, inputs.w);
    out.clear();
    // Start column, made non-negative by adding whole widths first.
    let xs = (x0 + w * (halo / w + 1) - halo) % w;
    for ch in 0..inputs.c {
        let plane = inputs.plane(ch);
        for i in 0..rows {
            let y = (y0 + i + h * (halo / h + 1) - halo) % h;
            let row = &plane[y * w..(y + 1) * w];
            let mut x = xs;
            let mut left = cols;
            while left > 0 {
                let take = left.min(w - x);
                out.extend_from_slice(&row[x..x + take]);
                left -= take;
                x = 0;
            }
        }
    }
}

/// Records the prior on one gathered tile: `th × tw` outputs from `(th + 4r) × (tw + 4r)`
/// inputs in `buf.x`, into `buf.out`.
#[allow(clippy::too_many_arguments)]
fn run_tile(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    l: &Layout,
    (k1, k2): (&SeparableKernels, &SeparableKernels),
    buf: &Buffers,
    (n, c, o): (usize, usize, usize),
    (th, tw): (usize, usize),
    r: usize,
) -> Result<(), GpuError> {
    let (h0, w0) = (th + 4 * r, tw + 4 * r);
    let (h1, w1) = (th + 2 * r, tw + 2 * r);
    let pw = |cin, cout, pixels| Pointwise { cin, cout, pixels };
    pointwise::forward(
        ctx,
        enc,
        pw(n, c, h0 * w0),
        &buf.x,
        &buf.weights,
        l.p1.0.start,
        &buf.a,
    )?;
    activation::leaky_relu(ctx, enc, &buf.a)?;
    depthwise(ctx, enc, k1, &buf.taps1, (h0, w0), buf)?;
    activation::leaky_relu(ctx, enc, &buf.z)?;
    pointwise::forward(
        ctx,
        enc,
        pw(c, c, h1 * w1),
        &buf.z,
        &buf.weights,
        l.p2.0.start,
        &buf.a,
    )?;
    activation::leaky_relu(ctx, enc, &buf.a)?;
    depthwise(ctx, enc, k2, &buf.taps2, (h1, w1), buf)?;
    activation::leaky_relu(ctx, enc, &buf.z)?;
    pointwise::forward(
        ctx,
        enc,
        pw(c, o, th * tw),
        &buf.z,
        &buf.weights,
        l.p3.0.start,
        &buf.out,
    )?;
    activation::sigmoid(ctx, enc, &buf.out)
}

/// One separable depth-wise layer from `buf.a` (`c × h × w`) into `buf.z`, through `buf.t`.
fn depthwise(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    kernels: &SeparableKernels,
    taps: &GpuArray,
    (h, w): (usize, usize),
    buf: &Buffers,
) -> Result<(), GpuError> {
    let narrow = w + 1 - kernels.size;
    for term in 0..kernels.rank {
        separable::rows(ctx, enc, kernels, taps, term, (h, w), &buf.a, &buf.t)?;
        separable::cols(ctx, enc, kernels, taps, term, (h, narrow), &buf.t, &buf.z)?;
    }
    Ok(())
}

/// Errors of [`maps_at`].
#[derive(Debug, thiserror::Error)]
pub enum SynthError {
    /// Size outside 1..=8192.
    #[error("map size {0} is outside 1..={MAX_SIZE}")]
    Size(usize),
    /// The inputs could not be generated.
    #[error(transparent)]
    Pattern(#[from] swatch_core::patterns::PatternError),
    /// The device failed.
    #[error(transparent)]
    Gpu(#[from] GpuError),
}

/// The material's 5 maps at `size` on the GPU, as `swatch_core::maps::maps_at` makes them on
/// the CPU: inputs regenerated at `max(size, R0)`, kernels resampled and the result extended
/// on the R0 maps above R0 (`swatch_core::maps::extend`, on the CPU), area-downsampled below it.
pub fn maps_at(
    ctx: &GpuContext,
    material: &Material,
    size: usize,
    images: &ImageInputs,
    options: SynthOptions,
) -> Result<Tensor<f32>, SynthError> {
    Ok(planes_at(ctx, material, size, images, options)?.to_tensor())
}

/// [`maps_at`] as planes, as `swatch_core::maps::planes_at` makes them: above R0 the inputs
/// are sampled one band of tiles at a time and the maps extended one plane at a time.
pub fn planes_at(
    ctx: &GpuContext,
    material: &Material,
    size: usize,
    images: &ImageInputs,
    options: SynthOptions,
) -> Result<MapPlanes, SynthError> {
    if size == 0 || size > MAX_SIZE {
        return Err(SynthError::Size(size));
    }
    let r0 = material.r0 as usize;
    let low = swatch_core::maps::inputs_at(material, r0, images)?;
    let base = synthesize(ctx, material, &low, options)?;
    if size <= r0 {
        return Ok(MapPlanes::from_tensor(&if size < r0 {
            downsample(&base, size)
        } else {
            base
        }));
    }
    let sampler = InputSampler::new(&material.patterns, size, r0, images)?;
    let mut planes = MapPlanes::zeros(size);
    synthesize_bands(
        ctx,
        material,
        (size, size),
        |list| sampler.rows(list),
        options,
        |y0, band| planes.set_band(y0, &band.data),
    )?;
    swatch_core::maps::extend_planes(&base, &mut planes, material.detail.as_ref());
    Ok(planes)
}
