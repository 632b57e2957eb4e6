//! The loss's spectrum term (`spectrum.wgsl`), twin of `swatch_optim::spectrum`: the render's
//! radial log power spectrum against the photo's, `S = mean_b |log10 P_b − t_b|`, and its
//! image gradient.
//!
//! The bands and the photo's `t_b` are computed once on the host by the CPU's own code
//! ([`RadialBins`], [`SpectrumLoss`]) and uploaded; the render's DFTs, band powers and
//! gradient run on the device, appended to a [`Plan`].

use bytemuck::{Pod, Zeroable};
use swatch_core::Tensor;
use swatch_optim::spectrum::{RadialBins, SpectrumLoss};

use super::{need, u32_of};
use crate::context::Plan;
use crate::shaders::{Kernel, SPECTRUM};
use crate::{GpuArray, GpuContext, GpuError};

const LUMA: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_luma",
};
const DFT: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_dft",
};
const POWER: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_power",
};
const VALUE: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_value",
};
const SCALE: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_scale",
};
const ACCUMULATE: Kernel = Kernel {
    shader: &SPECTRUM,
    entry: "spectrum_accumulate",
};

/// Where the term's value lands in the loss's values (`[total, TD, L1, S]`).
pub const VALUE_AT: usize = 3;

/// Largest side: frequency indices are exact f32 integers (h·w ≤ 2²⁴).
pub const MAX_SIDE: usize = 4096;

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Params {
    h: u32,
    w: u32,
    bands: u32,
    len: u32,
    stride: u32,
    lines: u32,
    line_stride: u32,
    offsets_at: u32,
    freqs_at: u32,
    target_at: u32,
    sign: f32,
    weight: f32,
}

/// The spectrum term against one photo, for `h × w` renders, with its buffers on the device.
#[derive(Debug)]
pub struct GpuSpectrum {
    h: usize,
    w: usize,
    bands: usize,
    table: GpuArray,
    a: GpuArray,
    b: GpuArray,
    stats: GpuArray,
    params: Params,
}

impl GpuSpectrum {
    /// The term `weight · S` against `photo` (`3 × h × w`).
    pub fn new(ctx: &GpuContext, photo: &Tensor<f32>, weight: f32) -> Result<Self, GpuError> {
        let (h, w) = (photo.h, photo.w);
        if h < 2 || w < 2 || h.max(w) > MAX_SIDE {
            return Err(GpuError::Shape(format!(
                "spectrum of a {h}×{w} image: sides must be between 2 and {MAX_SIDE}"
            )));
        }
        let bins = RadialBins::new(h, w);
        let target = SpectrumLoss::new(photo);
        let bands = bins.bands();
        // Per frequency its band, then the bands' CSR offsets and frequencies, then t_b.
        let mut table: Vec<f32> = bins.band_of().iter().map(|&b| b as f32).collect();
        let offsets_at = table.len();
        let mut lists: Vec<Vec<usize>> = vec![Vec::new(); bands + 1];
        for (k, &b) in bins.band_of().iter().enumerate() {
            lists[b as usize].push(k);
        }
        // Offsets of bands 0..=bands and the end: band 0 (no band) is listed empty.
        table.push(0.0);
        table.push(0.0);
        let mut total = 0usize;
        for l in &lists[1..] {
            total += l.len();
            table.push(total as f32);
        }
        let freqs_at = table.len();
        for l in &lists[1..] {
            table.extend(l.iter().map(|&k| k as f32));
        }
        let target_at = table.len();
        table.extend(target.target().iter().map(|&t| t as f32));
        let params = Params {
            h: u32_of(h, "rows")?,
            w: u32_of(w, "columns")?,
            bands: u32_of(bands, "bands")?,
            len: 0,
            stride: 0,
            lines: 0,
            line_stride: 0,
            offsets_at: u32_of(offsets_at, "table")?,
            freqs_at: u32_of(freqs_at, "table")?,
            target_at: u32_of(target_at, "table")?,
            sign: -1.0,
            weight,
        };
        Ok(Self {
            h,
            w,
            bands,
            table: ctx.upload(&table)?,
            a: ctx.zeros(2 * h * w)?,
            b: ctx.zeros(2 * h * w)?,
            stats: ctx.zeros(2 * bands + 3)?,
            params,
        })
    }

    /// The term's weight.
    pub fn weight(&self) -> f32 {
        self.params.weight
    }

    /// The `(h, w)` of the renders it scores.
    pub fn size(&self) -> (usize, usize) {
        (self.h, self.w)
    }

    /// Appends the 2-D DFT of `src` into `dst` (rows into `via`, then columns).
    fn dft2(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        (src, via, dst): (&GpuArray, &GpuArray, &GpuArray),
        sign: f32,
    ) -> Result<(), GpuError> {
        let n = self.h * self.w;
        let rows = Params {
            len: self.params.w,
            stride: 1,
            lines: self.params.h,
            line_stride: self.params.w,
            sign,
            ..self.params
        };
        let cols = Params {
            len: self.params.h,
            stride: self.params.w,
            lines: self.params.w,
            line_stride: 1,
            sign,
            ..self.params
        };
        plan.push(ctx.prepare(&DFT, &rows, &[(2, src), (3, via)], ctx.grid(n)?)?);
        plan.push(ctx.prepare(&DFT, &cols, &[(2, via), (3, dst)], ctx.grid(n)?)?);
        Ok(())
    }

    /// Appends `values[VALUE_AT] = S(image)` (`image`: `3 × h × w`); the spectrum stays for
    /// [`GpuSpectrum::gradient`].
    pub fn value(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        image: &GpuArray,
        values: &GpuArray,
    ) -> Result<(), GpuError> {
        let n = self.h * self.w;
        need(image, 3 * n, "spectrum image")?;
        need(values, VALUE_AT + 1, "loss values")?;
        plan.push(ctx.prepare(
            &LUMA,
            &self.params,
            &[(1, image), (3, &self.a)],
            ctx.grid(n)?,
        )?);
        self.dft2(ctx, plan, (&self.a, &self.b, &self.a), -1.0)?;
        plan.push(ctx.prepare(
            &POWER,
            &self.params,
            &[(2, &self.a), (4, &self.table), (5, &self.stats)],
            [u32_of(self.bands.max(1), "bands")?, 1, 1],
        )?);
        plan.push(ctx.prepare(
            &VALUE,
            &self.params,
            &[(4, &self.table), (5, &self.stats), (6, values)],
            [1, 1, 1],
        )?);
        Ok(())
    }

    /// Appends `grad += weight · ∂S/∂image`, after [`GpuSpectrum::value`] in the same plan.
    pub fn gradient(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        grad: &GpuArray,
    ) -> Result<(), GpuError> {
        let n = self.h * self.w;
        need(grad, 3 * n, "spectrum gradient")?;
        plan.push(ctx.prepare(
            &SCALE,
            &self.params,
            &[
                (2, &self.a),
                (3, &self.b),
                (4, &self.table),
                (5, &self.stats),
            ],
            ctx.grid(n)?,
        )?);
        self.dft2(ctx, plan, (&self.b, &self.a, &self.b), 1.0)?;
        plan.push(ctx.prepare(
            &ACCUMULATE,
            &self.params,
            &[(2, &self.b), (7, grad)],
            ctx.grid(n)?,
        )?);
        Ok(())
    }
}
