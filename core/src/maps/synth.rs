//! The (resampled) prior run over a map in horizontal bands with a halo: from a whole input
//! stack ([`synthesize`]) or from an [`InputSampler`] that makes each band's input rows as
//! they are needed ([`Prior::bands`]), so that neither the inputs nor the activations of a
//! large map are ever held whole.

use std::ops::Range;

use super::kernel::{self, KernelRule, Resampled};
use super::separable;
use crate::patterns::InputSampler;
use crate::prior::{Layout, activation, depthwise, pointwise};
use crate::{Material, Tensor};

/// Kernels larger than this are applied as separable terms rather than directly.
const DIRECT_MAX: usize = 11;

/// Output rows per band (a floor; bands grow to keep the halo overhead at most half).
const BAND_ROWS: usize = 128;

/// Pixels per band worth aiming for: narrow maps take taller bands, so less of the work goes
/// into the halo, while a band's activations stay near 2M pixels × 16 channels.
const BAND_PIXELS: usize = 1 << 21;

/// A material's prior prepared for one output resolution: its depth-wise kernels resampled.
pub struct Prior<'m> {
    material: &'m Material,
    layout: Layout,
    k1: Vec<Resampled>,
    k2: Vec<Resampled>,
    /// Kernel side after resampling.
    size: usize,
}

impl<'m> Prior<'m> {
    /// The prior of `material` for maps of side `res` (kernels carried above R0 by `rule`).
    pub fn new(material: &'m Material, res: usize, rule: KernelRule) -> Self {
        let arch = material.arch;
        let layout = Layout::new(&arch);
        let k = arch.kernel as usize;
        let factor = res as f64 / material.r0 as f64;
        let resample = |range: &Range<usize>| -> Vec<Resampled> {
            material.weights[range.clone()]
                .chunks(k * k)
                .map(|kern| kernel::resample_with(kern, k, factor.max(1.0), rule))
                .collect()
        };
        let (k1, k2) = (resample(&layout.c1.0), resample(&layout.c2.0));
        let size = k1[0].size;
        Self {
            material,
            layout,
            k1,
            k2,
            size,
        }
    }

    /// Rows of input each side of a band's output rows (two depth-wise layers of radius r).
    pub fn halo(&self) -> usize {
        2 * (self.size / 2)
    }

    /// Output rows per band for maps `w` wide.
    pub fn band_rows(&self, w: usize) -> usize {
        BAND_ROWS.max(2 * self.halo()).max(BAND_PIXELS / w.max(1))
    }

    /// The 5 output rows of one band from its input rows `x` (`N × (rows + 2·halo) × w`,
    /// channel-major; dropped once the first layer has read it): `5 × rows × w`,
    /// channel-major.
    pub fn band(&self, x: Vec<f32>, w: usize) -> Vec<f32> {
        let arch = self.material.arch;
        let (n, c) = (arch.inputs as usize, arch.channels as usize);
        let o = crate::Architecture::OUTPUTS;
        let wts = &self.material.weights;
        let ws = |r: &Range<usize>| &wts[r.clone()];
        let l = &self.layout;
        let size = self.size;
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
        // Each layer's input is dropped as soon as its output exists: a band holds two
        // activations at a time.
        let mut a = pointwise::forward(&x, n, ws(&l.p1.0), ws(&l.p1.1), c);
        drop(x);
        activation::leaky_relu(&mut a);
        a = conv(&a, &self.k1, ws(&l.c1.1));
        activation::leaky_relu(&mut a);
        a = pointwise::forward(&a, c, ws(&l.p2.0), ws(&l.p2.1), c);
        activation::leaky_relu(&mut a);
        a = conv(&a, &self.k2, ws(&l.c2.1));
        activation::leaky_relu(&mut a);
        let mut m = pointwise::forward(&a, c, ws(&l.p3.0), ws(&l.p3.1), o);
        drop(a);
        activation::sigmoid(&mut m);
        m
    }

    /// Runs over a map of side `h` (square) in bands: `rows(list)` gives the input rows in
    /// `list` (`N × list.len() × h`), and `sink(y0, band)` takes output rows `y0..` of each
    /// band (`5 × rows × h`) in order.
    pub fn bands<E>(
        &self,
        h: usize,
        rows: impl Fn(&[usize]) -> Tensor<f32>,
        mut sink: impl FnMut(usize, &[f32]) -> Result<(), E>,
    ) -> Result<(), E> {
        let halo = self.halo();
        let band = self.band_rows(h);
        let mut y0 = 0;
        while y0 < h {
            let y1 = (y0 + band).min(h);
            // Input rows y0 − halo .. y1 + halo, wrapped.
            let list: Vec<usize> = (0..(y1 - y0) + 2 * halo)
                .map(|i| (y0 + i + h * (halo / h + 1) - halo) % h)
                .collect();
            let maps = self.band(rows(&list).data, h);
            sink(y0, &maps)?;
            y0 = y1;
        }
        Ok(())
    }

    /// [`Prior::bands`] with the inputs made by `sampler`.
    pub fn bands_from<E>(
        &self,
        sampler: &InputSampler<'_>,
        sink: impl FnMut(usize, &[f32]) -> Result<(), E>,
    ) -> Result<(), E> {
        self.bands(sampler.res(), |list| sampler.rows(list), sink)
    }
}

/// Runs the (resampled) prior on `inputs`, which are the material's inputs sampled at
/// `R = inputs.h` (≥ R0). Returns the 5 maps (height, albedo RGB linear, roughness).
pub fn synthesize(material: &Material, inputs: &Tensor<f32>) -> Tensor<f32> {
    synthesize_with(material, inputs, KernelRule::default())
}

/// [`synthesize`] with the depth-wise kernels carried above R0 by `rule`.
pub fn synthesize_with(material: &Material, inputs: &Tensor<f32>, rule: KernelRule) -> Tensor<f32> {
    let (h, w) = (inputs.h, inputs.w);
    let prior = Prior::new(material, h, rule);
    let o = crate::Architecture::OUTPUTS;
    let mut out = Tensor::zeros(o, h, w);
    let gather = |list: &[usize]| inputs.rows(list);
    let done: Result<(), std::convert::Infallible> = prior.bands(h, gather, |y0, m| {
        let nb = m.len() / o;
        for ch in 0..o {
            out.plane_mut(ch)[y0 * w..y0 * w + nb].copy_from_slice(&m[ch * nb..(ch + 1) * nb]);
        }
        Ok(())
    });
    let Ok(()) = done;
    out
}
