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
mod planes;
mod request;
mod separable;
mod set;
mod spectrum;
mod synth;
mod view;

use crate::{Material, Real, Tensor};

pub use extend::{
    DETAIL_GAIN_MAX, HEIGHT_LAW_POWER, LAW_GAIN_RANGE, extend, extend_planes, extend_with,
};
pub use kernel::{KernelRule, Resampled};
pub use law::{DetailLaw, MAX_BANDS, MEASURE_MAX_FACTOR};
pub use planes::{EXACT_MAX_SIZE, MapPlanes};
pub use request::{
    DEFAULT_SIZE, DrawError, EncodedMap, MapRequest, MapRequestError, Target, content_type, draw,
    encode, encode_planes, strong_etag,
};
pub use set::{MapFormat, MapKind, MapSet};
pub use synth::{Prior, synthesize, synthesize_with};
pub use view::{MAP_FILES, MapView, WriteFileError};

/// Version of the synthesis rules (inputs and kernels above R0): part of every cached
/// render's key, so a render made under older rules is not served for a new request.
/// 2: the noises' detail continued and [`KernelRule::Detail`] above R0.
/// 3: above R0, the R0 maps plus the synthesis's detail scaled to continue their spectrum
/// ([`extend`]).
/// 4: made in bands into [`MapPlanes`] (16-bit above [`EXACT_MAX_SIZE`]), the extension on
/// real-input FFTs, the albedo's detail lifted in its lightness only.
pub const SYNTHESIS_VERSION: u32 = 4;

/// Largest map side we synthesise.
pub const MAX_SIZE: usize = crate::limits::MAX_MAP_SIZE as usize;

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
    Ok(planes_at(material, size, images)?.to_tensor())
}

/// [`maps_at`] as [`MapPlanes`], made in bands: the inputs are sampled a band at a time and
/// the maps extended one plane at a time, so that besides the planes themselves (see
/// [`EXACT_MAX_SIZE`]) a map of any size holds one band's activations or one half spectrum.
pub fn planes_at(
    material: &Material,
    size: usize,
    images: &crate::patterns::ImageInputs,
) -> Result<MapPlanes, MapsError> {
    if size == 0 || size > MAX_SIZE {
        return Err(MapsError::Size(size));
    }
    let r0 = material.r0 as usize;
    if size <= r0 {
        let maps = synthesize(material, &inputs_at(material, r0, images)?);
        return Ok(MapPlanes::from_tensor(&if size < r0 {
            downsample(&maps, size)
        } else {
            maps
        }));
    }
    let sampler = crate::patterns::InputSampler::new(&material.patterns, size, r0, images)?;
    let prior = Prior::new(material, size, KernelRule::default());
    let mut planes = MapPlanes::zeros(size);
    let done: Result<(), std::convert::Infallible> = prior.bands_from(&sampler, |y0, band| {
        planes.set_band(y0, band);
        Ok(())
    });
    let Ok(()) = done;
    let base = synthesize(material, &inputs_at(material, r0, images)?);
    extend_planes(&base, &mut planes, material.detail.as_ref());
    Ok(planes)
}
