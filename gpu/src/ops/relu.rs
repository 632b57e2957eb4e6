//! ReLU (`relu.wgsl`), twin of `swatch_optim::cpu::relu`: `y = max(x, 0)` in place, and
//! `g ← g · [y > 0]` from the output. The VGG passes fuse both into the convolutions; these
//! stand-alone forms serve other graphs.

use bytemuck::{Pod, Zeroable};

use super::u32_of;
use crate::context::Plan;
use crate::maps::GpuMaps;
use crate::shaders::{Kernel, RELU};
use crate::{GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &RELU,
    entry: "relu_fwd",
};
const BWD: Kernel = Kernel {
    shader: &RELU,
    entry: "relu_bwd",
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    _pad: [u32; 3],
}

/// Appends `x ← max(x, 0)` over every part of `x`.
pub fn forward(ctx: &GpuContext, plan: &mut Plan, x: &GpuMaps) -> Result<(), GpuError> {
    for part in x.parts() {
        let n = part.cn * x.plane();
        let p = Params {
            n: u32_of(n, "ReLU length")?,
            _pad: [0; 3],
        };
        plan.push(ctx.prepare(&FWD, &p, &[(1, part.array)], ctx.grid(n)?)?);
    }
    Ok(())
}

/// Appends `g ← g · [y > 0]`, with `y` the ReLU's output laid out like `g`.
pub fn backward(
    ctx: &GpuContext,
    plan: &mut Plan,
    y: &GpuMaps,
    g: &GpuMaps,
) -> Result<(), GpuError> {
    if !y.same_layout(g) {
        return Err(GpuError::Shape(
            "ReLU gradient laid out unlike its activation".into(),
        ));
    }
    for (py, pg) in y.parts().zip(g.parts()) {
        let n = pg.cn * g.plane();
        let p = Params {
            n: u32_of(n, "ReLU length")?,
            _pad: [0; 3],
        };
        plan.push(ctx.prepare(&BWD, &p, &[(2, py.array), (3, pg.array)], ctx.grid(n)?)?);
    }
    Ok(())
}
