//! 1×1 convolution (`pointwise.wgsl`), twin of `swatch_core::prior::pointwise`.
//!
//! Forward `z[o][q] = b[o] + Σᵢ W[o][i]·x[i][q]`; backward `∂L/∂x[i][q] = Σₒ W[o][i]·g[o][q]`,
//! `∂L/∂W[o][i] = Σ_q g[o][q]·x[i][q]`, `∂L/∂b[o] = Σ_q g[o][q]` with `g = ∂L/∂z`.

use bytemuck::{Pod, Zeroable};

use super::reduce::{self, CHUNK};
use super::{mul, need, u32_of};
use crate::shaders::{Kernel, POINTWISE};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &POINTWISE,
    entry: "pointwise_fwd",
};
const BWD: Kernel = Kernel {
    shader: &POINTWISE,
    entry: "pointwise_bwd",
};
const BWD_PARAMS: Kernel = Kernel {
    shader: &POINTWISE,
    entry: "pointwise_bwd_params",
};

/// The shape of one 1×1 convolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pointwise {
    /// Input channels.
    pub cin: usize,
    /// Output channels.
    pub cout: usize,
    /// Pixels per channel.
    pub pixels: usize,
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    cin: u32,
    cout: u32,
    at: u32,
    chunks: u32,
    _pad: [u32; 3],
}

impl Pointwise {
    /// Weights and biases: `cout·cin + cout`, W first, as in the prior's layout.
    pub fn param_len(&self) -> usize {
        self.cout * self.cin + self.cout
    }

    /// Scratch values [`backward_params`] needs: one partial per parameter and pixel chunk.
    pub fn scratch_len(&self) -> usize {
        self.param_len() * self.pixels.div_ceil(CHUNK)
    }

    fn params(&self, at: usize) -> Result<Params, GpuError> {
        if self.cin == 0 || self.cout == 0 || self.pixels == 0 {
            return Err(GpuError::Shape(format!("empty 1×1 convolution {self:?}")));
        }
        let widest = mul(self.pixels, self.cin.max(self.cout), "1×1 convolution size")?;
        u32_of(widest, "1×1 convolution size")?;
        u32_of(at + self.param_len(), "weight offset")?;
        u32_of(self.scratch_len(), "partial sums")?;
        Ok(Params {
            n: self.pixels as u32,
            cin: self.cin as u32,
            cout: self.cout as u32,
            at: at as u32,
            chunks: self.pixels.div_ceil(CHUNK) as u32,
            _pad: [0; 3],
        })
    }
}

/// Records `z = W·x + b` (`x`: `cin × n`, `z`: `cout × n`); W and b are read from
/// `weights` at `at` (W) and `at + cout·cin` (b).
pub fn forward(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Pointwise,
    x: &GpuArray,
    weights: &GpuArray,
    at: usize,
    z: &GpuArray,
) -> Result<(), GpuError> {
    let p = shape.params(at)?;
    need(x, shape.cin * shape.pixels, "1×1 input")?;
    need(weights, at + shape.param_len(), "1×1 weights")?;
    need(z, shape.cout * shape.pixels, "1×1 output")?;
    let grid = ctx.grid(shape.cout * shape.pixels)?;
    ctx.dispatch(enc, &FWD, &p, &[(1, x), (2, weights), (3, z)], grid)
}

/// Records `dx = Wᵀ·g` (`g`: `cout × n`, `dx`: `cin × n`).
pub fn backward_input(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Pointwise,
    weights: &GpuArray,
    at: usize,
    g: &GpuArray,
    dx: &GpuArray,
) -> Result<(), GpuError> {
    let p = shape.params(at)?;
    need(weights, at + shape.param_len(), "1×1 weights")?;
    need(g, shape.cout * shape.pixels, "1×1 output gradient")?;
    need(dx, shape.cin * shape.pixels, "1×1 input gradient")?;
    let grid = ctx.grid(shape.cin * shape.pixels)?;
    ctx.dispatch(enc, &BWD, &p, &[(2, weights), (4, g), (5, dx)], grid)
}

/// Records `∂L/∂W` then `∂L/∂b` into `grad[grad_at ..]` (`param_len` values, W first),
/// summed deterministically through `scratch` (at least [`Pointwise::scratch_len`]).
#[allow(clippy::too_many_arguments)]
pub fn backward_params(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Pointwise,
    x: &GpuArray,
    g: &GpuArray,
    scratch: &GpuArray,
    grad: &GpuArray,
    grad_at: usize,
) -> Result<(), GpuError> {
    let p = shape.params(0)?;
    need(x, shape.cin * shape.pixels, "1×1 input")?;
    need(g, shape.cout * shape.pixels, "1×1 output gradient")?;
    need(scratch, shape.scratch_len(), "1×1 scratch")?;
    need(grad, grad_at + shape.param_len(), "1×1 parameter gradient")?;
    let rows = shape.param_len();
    let groups = [p.chunks, u32_of(rows, "parameter rows")?, 1];
    ctx.dispatch(
        enc,
        &BWD_PARAMS,
        &p,
        &[(1, x), (4, g), (6, scratch)],
        groups,
    )?;
    reduce::rows(
        ctx,
        enc,
        scratch,
        0,
        rows,
        p.chunks as usize,
        grad,
        grad_at,
        1.0,
    )
}
