//! One Adam step on the device (`adam.wgsl`), PyTorch's `torch.optim.Adam` semantics:
//! `m ← β₁m + (1−β₁)g`, `v ← β₂v + (1−β₂)g²`, `p ← p − (lr/bc₁)·m/(√v/√bc₂ + ε)` with
//! `bc₁ = 1 − β₁ᵗ`, `bc₂ = 1 − β₂ᵗ` computed on the host in f64.

use bytemuck::{Pod, Zeroable};

use super::{need, u32_of};
use crate::shaders::{ADAM, Kernel};
use crate::{GpuArray, GpuContext, GpuError};

const STEP: Kernel = Kernel {
    shader: &ADAM,
    entry: "adam_step",
};

/// Adam's hyper-parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdamHyper {
    /// Learning rate.
    pub lr: f64,
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Denominator guard.
    pub eps: f64,
}

impl Default for AdamHyper {
    /// SPEC.md's values.
    fn default() -> Self {
        Self {
            lr: 0.005,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    beta1: f32,
    beta2: f32,
    one_minus_beta1: f32,
    one_minus_beta2: f32,
    step_size: f32,
    inv_sqrt_bc2: f32,
    eps: f32,
}

/// Records step `t` (1-based: the first update is `t = 1`) over all of `params`, updating
/// `m` and `v` (each at least as long as `params`) in place.
#[allow(clippy::too_many_arguments)]
pub fn step(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    hyper: &AdamHyper,
    t: u64,
    params: &GpuArray,
    grad: &GpuArray,
    m: &GpuArray,
    v: &GpuArray,
) -> Result<(), GpuError> {
    let AdamHyper {
        lr,
        beta1,
        beta2,
        eps,
    } = *hyper;
    if t == 0 {
        return Err(GpuError::Invalid("Adam steps count from 1".into()));
    }
    let ok = |b: f64| (0.0..1.0).contains(&b);
    if !(ok(beta1) && ok(beta2) && lr.is_finite() && lr >= 0.0 && eps.is_finite() && eps > 0.0) {
        return Err(GpuError::Invalid(format!(
            "Adam hyper-parameters {hyper:?}"
        )));
    }
    let n = params.len();
    need(grad, n, "Adam gradient")?;
    need(m, n, "Adam first moments")?;
    need(v, n, "Adam second moments")?;
    // β^t underflows to 0 long before t leaves i32, so clamping t changes nothing.
    let t = t.min(i32::MAX as u64) as i32;
    let bc1 = 1.0 - beta1.powi(t);
    let bc2 = 1.0 - beta2.powi(t);
    let p = Params {
        n: u32_of(n, "parameter count")?,
        beta1: beta1 as f32,
        beta2: beta2 as f32,
        one_minus_beta1: (1.0 - beta1) as f32,
        one_minus_beta2: (1.0 - beta2) as f32,
        step_size: (lr / bc1) as f32,
        inv_sqrt_bc2: (1.0 / bc2.sqrt()) as f32,
        eps: eps as f32,
    };
    ctx.dispatch(
        enc,
        &STEP,
        &p,
        &[(1, params), (2, grad), (3, m), (4, v)],
        ctx.grid(n)?,
    )
}
