//! Second stage of the deterministic reductions: sums rows of partials (`reduce.wgsl`).

use bytemuck::{Pod, Zeroable};

use super::{need, u32_of};
use crate::context::Dispatch;
use crate::shaders::{Kernel, REDUCE};
use crate::{GpuArray, GpuContext, GpuError};

const ROWS: Kernel = Kernel {
    shader: &REDUCE,
    entry: "reduce_rows",
};

/// Values per first-stage partial in the chunked reductions (must match `CHUNK` in
/// reduce_common.wgsl).
pub(crate) const CHUNK: usize = 4096;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    m: u32,
    rows: u32,
    src_at: u32,
    out_at: u32,
    scale: f32,
    _pad: [u32; 3],
}

/// `out[out_at + row] = scale · Σ_t src[src_at + row·m + t]` for `row < rows`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn rows(
    ctx: &GpuContext,
    enc: &mut wgpu::CommandEncoder,
    src: &GpuArray,
    src_at: usize,
    rows: usize,
    m: usize,
    out: &GpuArray,
    out_at: usize,
    scale: f32,
) -> Result<(), GpuError> {
    let d = prepare_rows(ctx, src, src_at, rows, m, out, out_at, scale)?;
    let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
    d.record(&mut pass);
    Ok(())
}

/// [`rows`] as a prepared dispatch, for plans.
#[allow(clippy::too_many_arguments)]
pub(crate) fn prepare_rows(
    ctx: &GpuContext,
    src: &GpuArray,
    src_at: usize,
    rows: usize,
    m: usize,
    out: &GpuArray,
    out_at: usize,
    scale: f32,
) -> Result<Dispatch, GpuError> {
    need(src, src_at + rows * m, "partial sums")?;
    need(out, out_at + rows, "reduction output")?;
    let params = Params {
        m: u32_of(m, "partials per row")?,
        rows: u32_of(rows, "rows")?,
        src_at: u32_of(src_at, "partials offset")?,
        out_at: u32_of(out_at, "output offset")?,
        scale,
        _pad: [0; 3],
    };
    let groups = ctx.groups_2d(rows)?;
    ctx.prepare(&ROWS, &params, &[(1, src), (2, out)], groups)
}
