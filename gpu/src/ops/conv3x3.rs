//! 3×3 convolution, stride 1, zero padding 1 (`conv3x3.wgsl`, in f32 and f16), twin of
//! `swatch_optim::cpu::conv3x3`: forward with bias and fused ReLU, and the input gradient
//! (the network is frozen) with the fused mask of the ReLU that fed the layer.
//!
//! Forward `y[k][p] = b[k] + Σ_c Σ_{r,s} W[k][c][r][s]·x[c][p + (r−1, s−1)]`; input
//! gradient `∂L/∂x[c][q] = Σ_k Σ_{r,s} W[k][c][r][s]·∂L/∂y[k][q − (r−1, s−1)]`, run as the
//! forward convolution with the 180°-rotated, channel-transposed filters built once in
//! [`GpuConv3x3::new`].

use bytemuck::{Pod, Zeroable};
use swatch_optim::cpu::conv3x3::Conv3x3;

use super::u32_of;
use crate::context::Plan;
use crate::maps::GpuMaps;
use crate::shaders::{CONV3X3, CONV3X3_F16, Kernel};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &CONV3X3,
    entry: "conv3x3_fwd",
};
const BWD: Kernel = Kernel {
    shader: &CONV3X3,
    entry: "conv3x3_bwd",
};
const FWD_F16: Kernel = Kernel {
    shader: &CONV3X3_F16,
    entry: "conv3x3_fwd",
};
const BWD_F16: Kernel = Kernel {
    shader: &CONV3X3_F16,
    entry: "conv3x3_bwd",
};

/// Output tile side of a workgroup (must match `TILE` in the shaders).
const TILE: usize = 16;
/// Output channels per workgroup (must match `CO`).
const CO: usize = 32;
/// Workgroup memory of the f32 kernel: 8 × 18 × 18 inputs and 8 × 9 × 32 taps.
const F32_WORKGROUP_BYTES: u32 = (8 * 18 * 18 + 8 * 9 * 32) * 4;

const ACCUM: u32 = 1;
const BIAS: u32 = 2;
const RELU: u32 = 4;
const MASK: u32 = 8;

/// Arithmetic of the convolution kernels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// f32 staging, products and sums.
    #[default]
    F32,
    /// f16 staging and products, each input channel's 9 taps summed in f16, channel sums
    /// in f32. Needs [`GpuContext::has_f16`]; values beyond ±65504 overflow, and gradients
    /// below f16's smallest normal (6e-5) lose precision.
    F16,
    /// The forward pass as [`Precision::F16`], the input gradients in f32: half of the
    /// convolution work in f16 without flushing small gradients.
    F16Forward,
}

impl Precision {
    /// The names `f32`, `f16` and `f16-forward`.
    pub const NAMES: [&'static str; 3] = ["f32", "f16", "f16-forward"];

    /// True when some kernel needs [`GpuContext::has_f16`].
    pub fn needs_f16(self) -> bool {
        self != Precision::F32
    }
}

impl std::str::FromStr for Precision {
    type Err = GpuError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "f32" => Ok(Self::F32),
            "f16" => Ok(Self::F16),
            "f16-forward" => Ok(Self::F16Forward),
            other => Err(GpuError::Invalid(format!(
                "unknown precision {other:?}: expected f32, f16 or f16-forward"
            ))),
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    h: u32,
    w: u32,
    cin_g: u32,
    ci_off: u32,
    cout_g: u32,
    co_off: u32,
    co_stride: u32,
    flags: u32,
}

/// One frozen 3×3 layer on the device: forward and input-gradient filters and biases.
#[derive(Debug)]
pub struct GpuConv3x3 {
    cin: usize,
    cout: usize,
    /// `[ci][tap][co]`, `cin · 9 · cout` values.
    forward_filters: GpuArray,
    /// `[k][tap][c]` with the tap rotated by 180°, `cout · 9 · cin` values.
    backward_filters: GpuArray,
    bias: GpuArray,
}

impl GpuConv3x3 {
    /// Uploads a layer from its filters (`[cout][cin][3][3]`) and biases (`[cout]`).
    pub fn new(
        ctx: &GpuContext,
        cin: usize,
        cout: usize,
        weight: &[f32],
        bias: &[f32],
    ) -> Result<Self, GpuError> {
        if cin == 0 || cout == 0 || weight.len() != cin * cout * 9 || bias.len() != cout {
            return Err(GpuError::Shape(format!(
                "3×3 layer {cin}→{cout}: {} filter values and {} biases",
                weight.len(),
                bias.len()
            )));
        }
        let mut fwd = vec![0.0f32; weight.len()];
        let mut bwd = vec![0.0f32; weight.len()];
        for k in 0..cout {
            for c in 0..cin {
                for tap in 0..9 {
                    let v = weight[(k * cin + c) * 9 + tap];
                    fwd[(c * 9 + tap) * cout + k] = v;
                    bwd[(k * 9 + (8 - tap)) * cin + c] = v;
                }
            }
        }
        Ok(Self {
            cin,
            cout,
            forward_filters: ctx.upload(&fwd)?,
            backward_filters: ctx.upload(&bwd)?,
            bias: ctx.upload(bias)?,
        })
    }

    /// Uploads a CPU layer.
    pub fn from_cpu(ctx: &GpuContext, conv: &Conv3x3<f32>) -> Result<Self, GpuError> {
        Self::new(ctx, conv.cin(), conv.cout(), conv.weight(), conv.bias())
    }

    /// Input channels.
    pub fn cin(&self) -> usize {
        self.cin
    }

    /// Output channels.
    pub fn cout(&self) -> usize {
        self.cout
    }

    /// Appends `y = conv(x) + b` (then ReLU when `relu`) to `plan`; `x` is `cin × h × w`,
    /// `y` `cout × h × w`, each in any channel parts.
    pub fn forward(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        x: &GpuMaps,
        y: &GpuMaps,
        relu: bool,
        precision: Precision,
    ) -> Result<(), GpuError> {
        let kernel = match precision {
            Precision::F32 => &FWD,
            Precision::F16 | Precision::F16Forward => &FWD_F16,
        };
        let last = if relu { RELU } else { 0 };
        self.record(ctx, plan, kernel, x, y, None, false, last)
    }

    /// Appends the input gradient `dx = convᵀ(dy)` to `plan` (`dy`: `cout × h × w`, `dx`:
    /// `cin × h × w`); with `relu_of` (the ReLU output that fed this layer, laid out like
    /// `dx`) the gradient is multiplied by `[relu_of > 0]`.
    pub fn backward(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        dy: &GpuMaps,
        dx: &GpuMaps,
        relu_of: Option<&GpuMaps>,
        precision: Precision,
    ) -> Result<(), GpuError> {
        let kernel = match precision {
            Precision::F32 | Precision::F16Forward => &BWD,
            Precision::F16 => &BWD_F16,
        };
        if let Some(m) = relu_of
            && !m.same_layout(dx)
        {
            return Err(GpuError::Shape(
                "3×3 input gradient: the ReLU mask is laid out unlike the gradient".into(),
            ));
        }
        let last = if relu_of.is_some() { MASK } else { 0 };
        self.record(ctx, plan, kernel, dy, dx, relu_of, true, last)
    }

    /// One dispatch per (output part, input part), accumulating over the input parts.
    #[allow(clippy::too_many_arguments)]
    fn record(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        kernel: &Kernel,
        x: &GpuMaps,
        y: &GpuMaps,
        mask: Option<&GpuMaps>,
        backward: bool,
        last: u32,
    ) -> Result<(), GpuError> {
        // The input gradient is a convolution from the layer's outputs to its inputs.
        let (cin, cout, first, filters) = if backward {
            (self.cout, self.cin, 0, &self.backward_filters)
        } else {
            (self.cin, self.cout, BIAS, &self.forward_filters)
        };
        let (h, w) = (x.height(), x.width());
        if x.channels() != cin || y.channels() != cout || (y.height(), y.width()) != (h, w) {
            return Err(GpuError::Shape(format!(
                "3×3 layer {cin}→{cout}: input {}×{h}×{w}, output {}×{}×{}",
                x.channels(),
                y.channels(),
                y.height(),
                y.width()
            )));
        }
        // By name: each use of a `const` may have its own address.
        if kernel.shader.name == CONV3X3_F16.name {
            if !ctx.has_f16() {
                return Err(GpuError::Invalid(
                    "the f16 convolution needs an adapter with SHADER_F16".into(),
                ));
            }
        } else if ctx.limits().max_compute_workgroup_storage_size < F32_WORKGROUP_BYTES {
            return Err(GpuError::Invalid(format!(
                "the 3×3 convolution needs {F32_WORKGROUP_BYTES} bytes of workgroup memory, \
                 the adapter offers {}",
                ctx.limits().max_compute_workgroup_storage_size
            )));
        }
        let nin = x.part_count();
        for (go, out) in y.parts().enumerate() {
            let mask_part = mask.and_then(|m| m.part(go));
            let groups = [
                u32_of(w.div_ceil(TILE), "tiles")?,
                u32_of(h.div_ceil(TILE), "tiles")?,
                u32_of(out.cn.div_ceil(CO), "channel blocks")?,
            ];
            for (gi, inp) in x.parts().enumerate() {
                let mut flags = if gi == 0 { first } else { ACCUM };
                if gi + 1 == nin {
                    flags |= last;
                }
                let params = Params {
                    h: u32_of(h, "rows")?,
                    w: u32_of(w, "columns")?,
                    cin_g: u32_of(inp.cn, "channels")?,
                    ci_off: u32_of(inp.c0, "channels")?,
                    cout_g: u32_of(out.cn, "channels")?,
                    co_off: u32_of(out.c0, "channels")?,
                    co_stride: u32_of(cout, "channels")?,
                    flags,
                };
                // The forward binds its biases, the backward its mask (or, without one, the
                // input again as an unread stand-in: the entry point uses the binding).
                let extra = match mask_part {
                    Some(m) => (4, m.array),
                    None if !backward => (3, &self.bias),
                    None => (4, inp.array),
                };
                let d = ctx.prepare(
                    kernel,
                    &params,
                    &[(1, inp.array), (2, filters), extra, (5, out.array)],
                    groups,
                )?;
                plan.push(d);
            }
        }
        Ok(())
    }
}
