//! 2×2 average pooling, stride 2 (`avgpool.wgsl`), twin of `swatch_optim::cpu::avgpool`:
//! `y[c][i][j] = ¼ Σ_{a,b} x[c][2i + a][2j + b]` (a trailing odd row or column is dropped),
//! backward `∂L/∂x = ¼ ∂L/∂y` on each block (0 on a dropped row or column), optionally times
//! the mask `[act > 0]` of the ReLU whose output was pooled.

use bytemuck::{Pod, Zeroable};

use super::u32_of;
use crate::context::Plan;
use crate::maps::GpuMaps;
use crate::shaders::{AVGPOOL, Kernel};
use crate::{GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &AVGPOOL,
    entry: "avgpool_fwd",
};
const BWD: Kernel = Kernel {
    shader: &AVGPOOL,
    entry: "avgpool_bwd",
};

const MASK: u32 = 1;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    c: u32,
    h: u32,
    w: u32,
    flags: u32,
}

/// Output side for an input side.
pub fn out_size(n: usize) -> usize {
    n / 2
}

/// Checks that `y` is the pooled shape of `x`, in parts of the same channels.
fn check(x: &GpuMaps, y: &GpuMaps) -> Result<(), GpuError> {
    let (h, w) = (x.height(), x.width());
    if h < 2 || w < 2 {
        return Err(GpuError::Shape(format!(
            "pooling a {h}×{w} map leaves nothing"
        )));
    }
    if y.channels() != x.channels()
        || (y.height(), y.width()) != (out_size(h), out_size(w))
        || y.per() != x.per()
    {
        return Err(GpuError::Shape(format!(
            "pooling {}×{h}×{w} (parts of {}) into {}×{}×{} (parts of {})",
            x.channels(),
            x.per(),
            y.channels(),
            y.height(),
            y.width(),
            y.per()
        )));
    }
    Ok(())
}

fn params(x: &GpuMaps, cn: usize, flags: u32) -> Result<Params, GpuError> {
    Ok(Params {
        c: u32_of(cn, "channels")?,
        h: u32_of(x.height(), "rows")?,
        w: u32_of(x.width(), "columns")?,
        flags,
    })
}

/// Appends the pooling of `x` into `y` (`c × h/2 × w/2`, parts of the same channels).
pub fn forward(
    ctx: &GpuContext,
    plan: &mut Plan,
    x: &GpuMaps,
    y: &GpuMaps,
) -> Result<(), GpuError> {
    check(x, y)?;
    for (px, py) in x.parts().zip(y.parts()) {
        let p = params(x, px.cn, 0)?;
        let grid = ctx.grid(px.cn * y.plane())?;
        plan.push(ctx.prepare(&FWD, &p, &[(1, px.array), (2, py.array)], grid)?);
    }
    Ok(())
}

/// Appends the backward from `dy` to `dx` (shape of the pooled input), times `[act > 0]`
/// when `act` (laid out like `dx`) is given.
pub fn backward(
    ctx: &GpuContext,
    plan: &mut Plan,
    dy: &GpuMaps,
    dx: &GpuMaps,
    act: Option<&GpuMaps>,
) -> Result<(), GpuError> {
    check(dx, dy)?;
    if let Some(a) = act
        && !a.same_layout(dx)
    {
        return Err(GpuError::Shape(
            "pooling backward: the ReLU mask is laid out unlike the gradient".into(),
        ));
    }
    for (g, (pdy, pdx)) in dy.parts().zip(dx.parts()).enumerate() {
        let flags = if act.is_some() { MASK } else { 0 };
        let p = params(dx, pdx.cn, flags)?;
        // Without a mask the entry point still uses the binding: bind dy as a stand-in.
        let mask = act.and_then(|a| a.part(g)).map_or(pdy.array, |a| a.array);
        let grid = ctx.grid(pdx.cn * dx.plane())?;
        plan.push(ctx.prepare(&BWD, &p, &[(3, pdy.array), (4, mask), (5, pdx.array)], grid)?);
    }
    Ok(())
}
