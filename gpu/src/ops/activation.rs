//! LeakyReLU(0.2) and sigmoid (`leaky_relu.wgsl`, `sigmoid.wgsl`), twins of
//! `swatch_core::prior::activation`. Forward passes work in place; backward passes multiply
//! the incoming gradient in place by the derivative judged from the output.

use bytemuck::{Pod, Zeroable};

use super::{need, u32_of};
use crate::shaders::{Kernel, LEAKY_RELU, SIGMOID};
use crate::{GpuArray, GpuContext, GpuError};

const LEAKY_FWD: Kernel = Kernel {
    shader: &LEAKY_RELU,
    entry: "leaky_relu_fwd",
};
const LEAKY_BWD: Kernel = Kernel {
    shader: &LEAKY_RELU,
    entry: "leaky_relu_bwd",
};
const SIGMOID_FWD: Kernel = Kernel {
    shader: &SIGMOID,
    entry: "sigmoid_fwd",
};
const SIGMOID_BWD: Kernel = Kernel {
    shader: &SIGMOID,
    entry: "sigmoid_bwd",
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    _pad: [u32; 3],
}

fn in_place(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    kernel: &Kernel,
    x: &GpuArray,
) -> Result<(), GpuError> {
    let p = Params {
        n: u32_of(x.len(), "activation length")?,
        _pad: [0; 3],
    };
    ctx.dispatch(enc, kernel, &p, &[(1, x)], ctx.grid(x.len())?)
}

fn backward(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    kernel: &Kernel,
    y: &GpuArray,
    g: &GpuArray,
) -> Result<(), GpuError> {
    need(y, g.len(), "activation output")?;
    let p = Params {
        n: u32_of(g.len(), "activation length")?,
        _pad: [0; 3],
    };
    ctx.dispatch(enc, kernel, &p, &[(2, y), (3, g)], ctx.grid(g.len())?)
}

/// Records LeakyReLU(0.2) over all of `x`, in place.
pub fn leaky_relu(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    x: &GpuArray,
) -> Result<(), GpuError> {
    in_place(ctx, enc, &LEAKY_FWD, x)
}

/// Records `g *= LeakyReLU'` judged from the output `y` (as long as `g`).
pub fn leaky_relu_backward(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    y: &GpuArray,
    g: &GpuArray,
) -> Result<(), GpuError> {
    backward(ctx, enc, &LEAKY_BWD, y, g)
}

/// Records the sigmoid over all of `x`, in place.
pub fn sigmoid(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    x: &GpuArray,
) -> Result<(), GpuError> {
    in_place(ctx, enc, &SIGMOID_FWD, x)
}

/// Records `g *= y·(1 − y)` from the sigmoid's output `y` (as long as `g`).
pub fn sigmoid_backward(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    y: &GpuArray,
    g: &GpuArray,
) -> Result<(), GpuError> {
    backward(ctx, enc, &SIGMOID_BWD, y, g)
}
