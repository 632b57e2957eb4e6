//! Circular depth-wise k×k convolution (`depthwise.wgsl`), twin of
//! `swatch_core::prior::depthwise`, for any odd k.
//!
//! Forward `z[c][y][x] = b[c] + Σ_{u,v} K[c][u][v]·a[c][y+u−r][x+v−r]` (indices wrap,
//! `r = k/2`); backward: `∂L/∂a` is the correlation of `g` with the flipped kernel,
//! `∂L/∂K[c][u][v] = Σ g[c][y][x]·a[c][y+u−r][x+v−r]`, `∂L/∂b[c] = Σ g[c]`.

use bytemuck::{Pod, Zeroable};

use super::reduce::{self, CHUNK};
use super::{mul, need, u32_of};
use crate::shaders::{DEPTHWISE, Kernel};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &DEPTHWISE,
    entry: "depthwise_fwd",
};
const BWD: Kernel = Kernel {
    shader: &DEPTHWISE,
    entry: "depthwise_bwd",
};
const BWD_PARAMS: Kernel = Kernel {
    shader: &DEPTHWISE,
    entry: "depthwise_bwd_params",
};

/// The shape of one depth-wise convolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Depthwise {
    /// Channels.
    pub channels: usize,
    /// Rows of each plane.
    pub height: usize,
    /// Columns of each plane.
    pub width: usize,
    /// Kernel side (odd).
    pub kernel: usize,
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    c: u32,
    h: u32,
    w: u32,
    k: u32,
    at: u32,
    chunks: u32,
    _pad: [u32; 2],
}

impl Depthwise {
    /// Values per channel plane.
    pub fn plane(&self) -> usize {
        self.height * self.width
    }

    /// Kernels and biases: `c·k² + c`, kernels first, as in the prior's layout.
    pub fn param_len(&self) -> usize {
        self.channels * self.kernel * self.kernel + self.channels
    }

    /// Scratch values [`backward_params`] needs: one partial per parameter and pixel chunk.
    pub fn scratch_len(&self) -> usize {
        self.param_len() * self.plane().div_ceil(CHUNK)
    }

    fn params(&self, at: usize) -> Result<Params, GpuError> {
        let Self {
            channels,
            height,
            width,
            kernel,
        } = *self;
        if channels == 0 || height == 0 || width == 0 || kernel % 2 == 0 {
            return Err(GpuError::Shape(format!(
                "depth-wise convolution {self:?} needs non-empty planes and an odd kernel"
            )));
        }
        let total = mul(mul(channels, height, "plane size")?, width, "plane size")?;
        u32_of(total, "depth-wise size")?;
        // The wrapped index adds size·(r/size + 1) before the modulo.
        u32_of(
            mul(height.max(width), 2, "plane side")? + 2 * kernel,
            "depth-wise plane side",
        )?;
        u32_of(at + self.param_len(), "weight offset")?;
        u32_of(self.scratch_len(), "partial sums")?;
        Ok(Params {
            c: channels as u32,
            h: height as u32,
            w: width as u32,
            k: kernel as u32,
            at: at as u32,
            chunks: self.plane().div_ceil(CHUNK) as u32,
            _pad: [0; 2],
        })
    }
}

/// Records the circular correlation of `a` (`c × h × w`) with the kernels at `weights[at..]`
/// (`c × k × k`, then `c` biases) into `z`.
pub fn forward(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Depthwise,
    a: &GpuArray,
    weights: &GpuArray,
    at: usize,
    z: &GpuArray,
) -> Result<(), GpuError> {
    let p = shape.params(at)?;
    let n = shape.channels * shape.plane();
    need(a, n, "depth-wise input")?;
    need(weights, at + shape.param_len(), "depth-wise weights")?;
    need(z, n, "depth-wise output")?;
    ctx.dispatch(enc, &FWD, &p, &[(1, a), (2, weights), (3, z)], ctx.grid(n)?)
}

/// Records `dx = ∂L/∂a` from `g = ∂L/∂z`: the correlation with the flipped kernels.
pub fn backward_input(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Depthwise,
    weights: &GpuArray,
    at: usize,
    g: &GpuArray,
    dx: &GpuArray,
) -> Result<(), GpuError> {
    let p = shape.params(at)?;
    let n = shape.channels * shape.plane();
    need(weights, at + shape.param_len(), "depth-wise weights")?;
    need(g, n, "depth-wise output gradient")?;
    need(dx, n, "depth-wise input gradient")?;
    ctx.dispatch(
        enc,
        &BWD,
        &p,
        &[(2, weights), (4, g), (5, dx)],
        ctx.grid(n)?,
    )
}

/// Records `∂L/∂K` then `∂L/∂b` into `grad[grad_at ..]` (`param_len` values, kernels first),
/// summed deterministically through `scratch` (at least [`Depthwise::scratch_len`]).
#[allow(clippy::too_many_arguments)]
pub fn backward_params(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    shape: Depthwise,
    a: &GpuArray,
    g: &GpuArray,
    scratch: &GpuArray,
    grad: &GpuArray,
    grad_at: usize,
) -> Result<(), GpuError> {
    let p = shape.params(0)?;
    let n = shape.channels * shape.plane();
    need(a, n, "depth-wise input")?;
    need(g, n, "depth-wise output gradient")?;
    need(scratch, shape.scratch_len(), "depth-wise scratch")?;
    need(
        grad,
        grad_at + shape.param_len(),
        "depth-wise parameter gradient",
    )?;
    let rows = shape.param_len();
    let groups = [p.chunks, u32_of(rows, "parameter rows")?, 1];
    ctx.dispatch(
        enc,
        &BWD_PARAMS,
        &p,
        &[(1, a), (4, g), (6, scratch)],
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
