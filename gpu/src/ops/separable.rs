//! Separable depth-wise correlation on a haloed tile (`separable.wgsl`), twin of
//! `swatch_core::maps::separable` once the host has gathered the tile's wrapped halo.
//!
//! A kernel resampled for a higher resolution is `K[c] = Σₐ colₐ ⊗ row[c]ₐ`; each term is a
//! horizontal pass ([`rows`]) then a vertical one ([`cols`]) that adds into the output, the
//! first term writing the bias as well. Both passes are "valid": the output is `size − 1`
//! narrower (rows) or shorter (cols) than the input.

use bytemuck::{Pod, Zeroable};
use swatch_core::maps::Resampled;

use super::{mul, need, u32_of};
use crate::shaders::{Kernel, SEPARABLE};
use crate::{GpuArray, GpuContext, GpuError};

const ROWS: Kernel = Kernel {
    shader: &SEPARABLE,
    entry: "separable_rows",
};
const COLS: Kernel = Kernel {
    shader: &SEPARABLE,
    entry: "separable_cols",
};

/// Threads per workgroup in `separable.wgsl`.
const WG: usize = 256;

/// The largest kernel side the shader takes (its workgroup line holds `256 + size − 1`).
pub const MAX_SIZE: usize = 1025;

/// The kernels of one depth-wise layer, laid out for the shader.
#[derive(Clone, Debug, PartialEq)]
pub struct SeparableKernels {
    /// Channels.
    pub channels: usize,
    /// Kernel side (odd).
    pub size: usize,
    /// Separable terms.
    pub rank: usize,
    /// Per term, the taps `lo..hi` where its vertical factor is non-zero.
    pub support: Vec<(usize, usize)>,
    /// Row factors (`c × rank × size`), the shared column factors (`rank × size`), biases (`c`).
    pub taps: Vec<f32>,
}

impl SeparableKernels {
    /// Packs one resampled kernel per channel and the layer's biases. All kernels must have
    /// the same side and rank and share their column factors (the resampling rule's hats).
    pub fn new(kernels: &[Resampled], bias: &[f32]) -> Result<Self, GpuError> {
        let first = kernels
            .first()
            .ok_or_else(|| GpuError::Shape("no kernels".into()))?;
        let (size, rank) = (first.size, first.rank);
        if size == 0 || size % 2 == 0 || size > MAX_SIZE || rank == 0 {
            return Err(GpuError::Shape(format!(
                "kernel side {size} (rank {rank}) outside odd 1..={MAX_SIZE}"
            )));
        }
        if bias.len() != kernels.len() {
            return Err(GpuError::Shape(format!(
                "{} kernels but {} biases",
                kernels.len(),
                bias.len()
            )));
        }
        let mut taps = Vec::with_capacity(kernels.len() * rank * size + rank * size + bias.len());
        for k in kernels {
            if k.size != size || k.rank != rank || k.row.len() != rank * size || k.col != first.col
            {
                return Err(GpuError::Shape(
                    "kernels of one layer differ in side, rank or column factors".into(),
                ));
            }
            taps.extend_from_slice(&k.row);
        }
        taps.extend_from_slice(&first.col);
        taps.extend_from_slice(bias);
        let support = first
            .col
            .chunks(size)
            .map(|col| {
                let lo = col.iter().position(|&v| v != 0.0).unwrap_or(0);
                let hi = col.iter().rposition(|&v| v != 0.0).map_or(lo, |i| i + 1);
                (lo, hi)
            })
            .collect();
        Ok(Self {
            channels: kernels.len(),
            size,
            rank,
            support,
            taps,
        })
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    c: u32,
    h: u32,
    win: u32,
    wout: u32,
    size: u32,
    rank: u32,
    term: u32,
    lo: u32,
    hi: u32,
    first: u32,
    chunks: u32,
    _pad: u32,
}

impl SeparableKernels {
    fn params(&self, h: usize, win: usize, wout: usize, term: usize) -> Result<Params, GpuError> {
        let (lo, hi) = self.support.get(term).copied().ok_or_else(|| {
            GpuError::Shape(format!("term {term} of a rank-{} kernel", self.rank))
        })?;
        u32_of(
            mul(mul(self.channels, h, "tile")?, win, "tile")?,
            "tile values",
        )?;
        Ok(Params {
            c: self.channels as u32,
            h: u32_of(h, "tile rows")?,
            win: u32_of(win, "tile columns")?,
            wout: u32_of(wout, "tile columns")?,
            size: self.size as u32,
            rank: self.rank as u32,
            term: term as u32,
            lo: lo as u32,
            hi: hi as u32,
            first: u32::from(term == 0),
            chunks: u32_of(wout.div_ceil(WG), "row chunks")?,
            _pad: 0,
        })
    }
}

/// Records the horizontal pass of `term`: `t` (`c × h × (w − size + 1)`) from `x`
/// (`c × h × w`); `taps` holds [`SeparableKernels::taps`].
#[allow(clippy::too_many_arguments)]
pub fn rows(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    kernels: &SeparableKernels,
    taps: &GpuArray,
    term: usize,
    (h, w): (usize, usize),
    x: &GpuArray,
    t: &GpuArray,
) -> Result<(), GpuError> {
    if w < kernels.size || h == 0 {
        return Err(GpuError::Shape(format!(
            "a {h}×{w} tile is narrower than the {}-tap kernel",
            kernels.size
        )));
    }
    let wout = w + 1 - kernels.size;
    let p = kernels.params(h, w, wout, term)?;
    need(taps, kernels.taps.len(), "separable taps")?;
    need(x, kernels.channels * h * w, "separable input")?;
    need(t, kernels.channels * h * wout, "separable row output")?;
    let groups = ctx.groups_2d(mul(kernels.channels * h, p.chunks as usize, "row pass")?)?;
    ctx.dispatch(enc, &ROWS, &p, &[(1, x), (2, taps), (3, t)], groups)
}

/// Records the vertical pass of `term`: `z` (`c × (h − size + 1) × w`) from `t` (`c × h × w`),
/// written with the bias for term 0 and added to otherwise.
#[allow(clippy::too_many_arguments)]
pub fn cols(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    kernels: &SeparableKernels,
    taps: &GpuArray,
    term: usize,
    (h, w): (usize, usize),
    t: &GpuArray,
    z: &GpuArray,
) -> Result<(), GpuError> {
    if h < kernels.size || w == 0 {
        return Err(GpuError::Shape(format!(
            "a {h}×{w} tile is shorter than the {}-tap kernel",
            kernels.size
        )));
    }
    let hout = h + 1 - kernels.size;
    let p = kernels.params(hout, w, w, term)?;
    need(taps, kernels.taps.len(), "separable taps")?;
    need(t, kernels.channels * h * w, "separable column input")?;
    need(z, kernels.channels * hout * w, "separable output")?;
    let grid = ctx.grid(kernels.channels * hout * w)?;
    ctx.dispatch(enc, &COLS, &p, &[(1, t), (2, taps), (3, z)], grid)
}
