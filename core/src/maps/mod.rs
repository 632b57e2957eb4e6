//! Map synthesis: the material maps at any resolution from a fitted material.
//!
//! At the optimised resolution R0 this is the prior's forward pass. Above it, the inputs are
//! regenerated at the new resolution and each depth-wise kernel is resampled (see [`kernel`]),
//! and the result is rebuilt on the R0 maps with its detail scaled to the photo's detail law,
//! measured at capture time and stored with the material (see [`extend`] and [`DetailLaw`]);
//! below it, maps are made at R0 and area-downsampled. Work proceeds in horizontal bands with a
//! halo, so memory stays bounded at 8192² whatever the kernel size. [`MapRequest`] names one map
//! at one size in one format, as the API and the render jobs ask for it.

pub mod detail;
mod extend;
pub mod kernel;
mod law;
mod request;
mod separable;
mod set;

use std::ops::Range;

use crate::prior::{Layout, activation, depthwise, pointwise};
use crate::{Material, Real, Tensor};

pub use extend::{DETAIL_GAIN_MAX, HEIGHT_LAW_POWER, LAW_GAIN_RANGE, extend, extend_with};
pub use kernel::{KernelRule, Resampled};
pub use law::{DetailLaw, MAX_BANDS, MEASURE_MAX_FACTOR};
pub use request::{
    DEFAULT_SIZE, DrawError, EncodedMap, MapRequest, MapRequestError, Target, content_type, draw,
    encode, strong_etag,
};
pub use set::{MapFormat, MapKind, MapSet};

/// Version of the synthesis rules (inputs and kernels above R0): part of every cached
/// render's key, so a render made under older rules is not served for a new request.
/// 2: the noises' detail continued and [`KernelRule::Detail`] above R0.
/// 3: above R0, the R0 maps plus the synthesis's detail scaled to continue their spectrum
/// ([`extend`]).
pub const SYNTHESIS_VERSION: u32 = 3;

/// Largest map side we synthesise.
pub const MAX_SIZE: usize = crate::limits::MAX_MAP_SIZE as usize;

/// Kernels larger than this are applied as separable terms rather than directly.
const DIRECT_MAX: usize = 11;

/// Output rows per band (a floor; bands grow to keep the halo overhead at most half).
const BAND_ROWS: usize = 128;

/// Pixels per band worth aiming for: narrow maps take taller bands, so less of the work goes
/// into the halo, while a band's activations stay near 2M pixels × 16 channels.
const BAND_PIXELS: usize = 1 << 21;

/// Runs the (resampled) prior on `inputs`, which are the material's inputs sampled at
/// `R = inputs.h` (≥ R0). Returns the 5 maps (height, albedo RGB linear, roughness).
pub fn synthesize(material: &Material, inputs: &Tensor<f32>) -> Tensor<f32> {
    synthesize_with(material, inputs, KernelRule::default())
}

/// [`synthesize`] with the depth-wise kernels carried above R0 by `rule`.
pub fn synthesize_with(material: &Material, inputs: &Tensor<f32>, rule: KernelRule) -> Tensor<f32> {
    let arch = material.arch;
    let l = Layout::new(&arch);
    let (n, c, k) = (
        arch.inputs as usize,
        arch.channels as usize,
        arch.kernel as usize,
    );
    let (h, w) = (inputs.h, inputs.w);
    let factor = h as f64 / material.r0 as f64;
    let wts = &material.weights;
    let ws = |r: &Range<usize>| &wts[r.clone()];
    let resample = |range: &Range<usize>| -> Vec<Resampled> {
        ws(range)
            .chunks(k * k)
            .map(|kern| kernel::resample_with(kern, k, factor.max(1.0), rule))
            .collect()
    };
    let (k1, k2) = (resample(&l.c1.0), resample(&l.c2.0));
    let size = k1[0].size;
    let r = size / 2;
    let conv = |x: &[f32], kernels: &[Resampled], bias: &[f32]| -> Vec<f32> {
        if size <= DIRECT_MAX {
            let taps: Vec<f32> = kernels
                .iter()
                .flat_map(|k| k.taps.iter().copied())
                .collect();
            depthwise::correlate_rows(x, c, w, &taps, size, Some(bias))
        } else {
            separable::correlate_rows(x, c, w, kernels, bias)
        }
    };

    let o = crate::Architecture::OUTPUTS;
    let mut out = Tensor::zeros(o, h, w);
    let band = BAND_ROWS.max(4 * r).max(BAND_PIXELS / w.max(1));
    let mut y0 = 0;
    while y0 < h {
        let y1 = (y0 + band).min(h);
        // Input rows y0 − 2r .. y1 + 2r, wrapped (two depth-wise layers, r rows each side).
        let rows = (y1 - y0) + 4 * r;
        let mut x = Vec::with_capacity(n * rows * w);
        for ch in 0..n {
            let plane = inputs.plane(ch);
            for i in 0..rows {
                let y = (y0 + i + h * (2 * r / h + 1) - 2 * r) % h;
                x.extend_from_slice(&plane[y * w..(y + 1) * w]);
            }
        }
        let mut a = pointwise::forward(&x, n, ws(&l.p1.0), ws(&l.p1.1), c);
        activation::leaky_relu(&mut a);
        let mut a = conv(&a, &k1, ws(&l.c1.1));
        activation::leaky_relu(&mut a);
        let mut a = pointwise::forward(&a, c, ws(&l.p2.0), ws(&l.p2.1), c);
        activation::leaky_relu(&mut a);
        let mut a = conv(&a, &k2, ws(&l.c2.1));
        activation::leaky_relu(&mut a);
        let mut m = pointwise::forward(&a, c, ws(&l.p3.0), ws(&l.p3.1), o);
        activation::sigmoid(&mut m);
        let nb = (y1 - y0) * w;
        for ch in 0..o {
            out.plane_mut(ch)[y0 * w..y1 * w].copy_from_slice(&m[ch * nb..(ch + 1) * nb]);
        }
        y0 = y1;
    }
    out
}

/// Area-averaging resize of every channel to `size × size` (for maps below R0).
pub fn downsample<T: Real>(t: &Tensor<T>, size: usize) -> Tensor<T> {
    let mut out = Tensor::zeros(t.c, size, size);
    // Overlap of source cell [a, a+1) with destination cell [b·s, (b+1)·s), s = src/dst.
    let weights = |src: usize| -> Vec<Vec<(usize, f64)>> {
        let s = src as f64 / size as f64;
        (0..size)
            .map(|b| {
                let (lo, hi) = (b as f64 * s, (b + 1) as f64 * s);
                (lo.floor() as usize..(hi.ceil() as usize).min(src))
                    .map(|a| (a, ((a + 1) as f64).min(hi) - (a as f64).max(lo)))
                    .filter(|(_, wt)| *wt > 0.0)
                    .map(|(a, wt)| (a, wt / s))
                    .collect()
            })
            .collect()
    };
    let (wy, wx) = (weights(t.h), weights(t.w));
    for ch in 0..t.c {
        let src = t.plane(ch);
        let dst = out.plane_mut(ch);
        for (i, ry) in wy.iter().enumerate() {
            for (j, rx) in wx.iter().enumerate() {
                let mut acc = 0.0;
                for &(y, a) in ry {
                    for &(x, b) in rx {
                        acc += a * b * src[y * t.w + x].f64();
                    }
                }
                dst[i * size + j] = T::c(acc);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;

/// Errors of [`maps_at`].
#[derive(Debug, thiserror::Error)]
pub enum MapsError {
    /// Size outside 1..=[`MAX_SIZE`].
    #[error("map size {0} is outside 1..={MAX_SIZE}")]
    Size(usize),
    /// The inputs could not be generated.
    #[error(transparent)]
    Pattern(#[from] crate::patterns::PatternError),
}

/// The material's inputs sampled at `res`: regenerated there, with the noises' detail
/// continued above the fitted resolution R0 (see [`crate::patterns::Continuation`]).
pub fn inputs_at(
    material: &Material,
    res: usize,
    images: &crate::patterns::ImageInputs,
) -> Result<Tensor<f32>, crate::patterns::PatternError> {
    crate::patterns::generate_inputs_fitted(&material.patterns, res, material.r0 as usize, images)
}

/// The material's 5 maps at `size`: inputs regenerated at `max(size, R0)`, kernels resampled
/// and the result [`extend`]ed on the R0 maps above R0, area-downsampled below it.
pub fn maps_at(
    material: &Material,
    size: usize,
    images: &crate::patterns::ImageInputs,
) -> Result<Tensor<f32>, MapsError> {
    if size == 0 || size > MAX_SIZE {
        return Err(MapsError::Size(size));
    }
    let r0 = material.r0 as usize;
    let work = size.max(r0);
    let maps = synthesize(material, &inputs_at(material, work, images)?);
    Ok(if size < r0 {
        downsample(&maps, size)
    } else if size > r0 {
        let base = synthesize(material, &inputs_at(material, r0, images)?);
        extend(&base, maps, material.detail.as_ref())
    } else {
        maps
    })
}
