//! Mean absolute difference (`l1.wgsl`), twin of `swatch_optim::cpu::l1`:
//! `L = (1/n) Σ |a − b|`, `∂(s·L)/∂a = (s/n)·sign(a − b)` with sign(0) = 0. The texture
//! distance TD of the loss is this mean over the concatenated Gram entries.
//!
//! The value is a two-stage deterministic sum (fixed trees, no atomics).

use bytemuck::{Pod, Zeroable};

use super::reduce::{self, CHUNK};
use super::{need, u32_of};
use crate::context::Plan;
use crate::shaders::{Kernel, L1};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &L1,
    entry: "l1_fwd",
};
const BWD: Kernel = Kernel {
    shader: &L1,
    entry: "l1_bwd",
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    a_at: u32,
    b_at: u32,
    out_at: u32,
    k: f32,
    _pad: [u32; 3],
}

/// `n` values of `a` from `a_at` compared with `n` of `b` from `b_at`.
#[derive(Clone, Copy, Debug)]
pub struct Operands<'a> {
    /// First operand (the one the gradient is taken for).
    pub a: &'a GpuArray,
    /// Its first value.
    pub a_at: usize,
    /// Second operand.
    pub b: &'a GpuArray,
    /// Its first value.
    pub b_at: usize,
    /// Values compared (at least one).
    pub n: usize,
}

impl Operands<'_> {
    fn params(&self, out_at: usize, k: f32) -> Result<Params, GpuError> {
        if self.n == 0 {
            return Err(GpuError::Shape("L1 of no values".into()));
        }
        need(self.a, self.a_at + self.n, "L1 operand a")?;
        need(self.b, self.b_at + self.n, "L1 operand b")?;
        Ok(Params {
            n: u32_of(self.n, "L1 length")?,
            a_at: u32_of(self.a_at, "L1 offset")?,
            b_at: u32_of(self.b_at, "L1 offset")?,
            out_at: u32_of(out_at, "L1 offset")?,
            k,
            _pad: [0; 3],
        })
    }
}

/// Scratch values [`forward`] needs for `n` values.
pub fn partials_len(n: usize) -> usize {
    n.div_ceil(CHUNK).max(1)
}

/// Appends `out[out_at] = (1/n) Σ |a − b|`; `partials` holds [`partials_len`] values.
pub fn forward(
    ctx: &GpuContext,
    plan: &mut Plan,
    ops: Operands<'_>,
    partials: &GpuArray,
    out: &GpuArray,
    out_at: usize,
) -> Result<(), GpuError> {
    let p = ops.params(0, 0.0)?;
    let chunks = partials_len(ops.n);
    need(partials, chunks, "L1 partial sums")?;
    plan.push(ctx.prepare(
        &FWD,
        &p,
        &[(1, ops.a), (2, ops.b), (3, partials)],
        ctx.groups_2d(chunks)?,
    )?);
    plan.push(reduce::prepare_rows(
        ctx,
        partials,
        0,
        1,
        chunks,
        out,
        out_at,
        1.0 / ops.n as f32,
    )?);
    Ok(())
}

/// Appends `grad[grad_at + i] = (scale/n) · sign(a_i − b_i)`.
pub fn backward(
    ctx: &GpuContext,
    plan: &mut Plan,
    ops: Operands<'_>,
    scale: f32,
    grad: &GpuArray,
    grad_at: usize,
) -> Result<(), GpuError> {
    let p = ops.params(grad_at, scale / ops.n.max(1) as f32)?;
    need(grad, grad_at + ops.n, "L1 gradient")?;
    plan.push(ctx.prepare(
        &BWD,
        &p,
        &[(1, ops.a), (2, ops.b), (4, grad)],
        ctx.grid(ops.n)?,
    )?);
    Ok(())
}
