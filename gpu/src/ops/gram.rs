//! Gram matrices (`gram.wgsl`), twin of `swatch_optim::cpu::gram`: `G = s · F Fᵀ / n` for a
//! `c × n` feature map F, and `∂L/∂F = (s / n) · (∂L/∂G + (∂L/∂G)ᵀ) · F`.
//!
//! The forward splits the pixel sum into chunks (a first stage of tiled partial products,
//! then an in-order sum per entry), so the result is deterministic without atomics.

use bytemuck::{Pod, Zeroable};

use super::{need, u32_of};
use crate::context::Plan;
use crate::maps::GpuMaps;
use crate::shaders::{GRAM, Kernel};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &GRAM,
    entry: "gram_fwd",
};
const REDUCE: Kernel = Kernel {
    shader: &GRAM,
    entry: "gram_reduce",
};
const SYM: Kernel = Kernel {
    shader: &GRAM,
    entry: "gram_sym",
};
const BWD: Kernel = Kernel {
    shader: &GRAM,
    entry: "gram_bwd",
};

/// Output tile side of the matrix-product kernels (must match `T` in gram.wgsl).
const TILE: usize = 64;
/// Pixels per chunk are a multiple of the staged depth (`KB`).
const DEPTH: usize = 16;
/// At most this many partials in all, so the scratch stays small for wide maps.
const MAX_PARTIALS: usize = 1 << 20;

const ACCUM: u32 = 1;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable, Default)]
struct Params {
    n: u32,
    c: u32,
    ia: u32,
    ca: u32,
    jb: u32,
    cb: u32,
    chunk: u32,
    chunks: u32,
    rows: u32,
    at: u32,
    k: f32,
    flags: u32,
}

/// `(pixels per chunk, chunks)` of the forward for `c` channels and `n` pixels: chunks of
/// about 1024 pixels, fewer where c² partials per chunk would grow past [`MAX_PARTIALS`].
fn chunking(c: usize, n: usize) -> (usize, usize) {
    let n = n.max(1);
    let cap = (MAX_PARTIALS / (c * c).max(1)).max(1);
    let want = n.div_ceil(1024).clamp(1, cap);
    let chunk = n.div_ceil(want).next_multiple_of(DEPTH);
    (chunk, n.div_ceil(chunk))
}

/// Scratch values [`forward`] needs for a `c`-channel map of `n` pixels.
pub fn partials_len(c: usize, n: usize) -> usize {
    c * c * chunking(c, n).1
}

/// Appends `out[out_at ..][i·c + j] = scale · Σ_q F[i][q]·F[j][q] / n` for the map `f`
/// (`c × h × w`, any parts, `n = h·w`); `partials` holds at least [`partials_len`] values.
pub fn forward(
    ctx: &GpuContext,
    plan: &mut Plan,
    f: &GpuMaps,
    scale: f32,
    partials: &GpuArray,
    out: &GpuArray,
    out_at: usize,
) -> Result<(), GpuError> {
    let (c, n) = (f.channels(), f.plane());
    let (chunk, chunks) = chunking(c, n);
    need(partials, c * c * chunks, "Gram partial sums")?;
    need(out, out_at + c * c, "Gram output")?;
    let base = Params {
        n: u32_of(n, "pixels")?,
        c: u32_of(c, "channels")?,
        chunk: u32_of(chunk, "chunk")?,
        chunks: u32_of(chunks, "chunks")?,
        ..Params::default()
    };
    for a in f.parts() {
        for b in f.parts() {
            let p = Params {
                ia: a.c0 as u32,
                ca: a.cn as u32,
                jb: b.c0 as u32,
                cb: b.cn as u32,
                ..base
            };
            let groups = [
                base.chunks,
                u32_of(a.cn.div_ceil(TILE), "tiles")?,
                u32_of(b.cn.div_ceil(TILE), "tiles")?,
            ];
            plan.push(ctx.prepare(
                &FWD,
                &p,
                &[(1, a.array), (2, b.array), (3, partials)],
                groups,
            )?);
        }
    }
    let p = Params {
        rows: u32_of(c * c, "Gram entries")?,
        at: u32_of(out_at, "Gram offset")?,
        k: scale / n as f32,
        ..base
    };
    plan.push(ctx.prepare(&REDUCE, &p, &[(3, partials), (4, out)], ctx.grid(c * c)?)?);
    Ok(())
}

/// Appends `df (+)= (scale / n) · (dG + dGᵀ) · F`, with `dG` the `c × c` values of `dg`
/// from `dg_at`; `sym` holds at least `c²` values of scratch, `df` is laid out like `f`.
/// With `accumulate` the result is added onto `df`, otherwise it replaces it.
#[allow(clippy::too_many_arguments)]
pub fn backward(
    ctx: &GpuContext,
    plan: &mut Plan,
    f: &GpuMaps,
    scale: f32,
    dg: &GpuArray,
    dg_at: usize,
    sym: &GpuArray,
    df: &GpuMaps,
    accumulate: bool,
) -> Result<(), GpuError> {
    let (c, n) = (f.channels(), f.plane());
    if !f.same_layout(df) {
        return Err(GpuError::Shape(
            "Gram backward: the gradient is laid out unlike the features".into(),
        ));
    }
    need(dg, dg_at + c * c, "Gram gradient")?;
    need(sym, c * c, "Gram scratch")?;
    let base = Params {
        n: u32_of(n, "pixels")?,
        c: u32_of(c, "channels")?,
        at: u32_of(dg_at, "Gram offset")?,
        k: scale / n as f32,
        ..Params::default()
    };
    plan.push(ctx.prepare(&SYM, &base, &[(5, dg), (6, sym)], ctx.grid(c * c)?)?);
    let [gx, gy, _] = ctx.groups_2d(n.div_ceil(TILE))?;
    for (a, out) in f.parts().zip(df.parts()) {
        let out = out.array;
        for (gb, b) in f.parts().enumerate() {
            let p = Params {
                ia: a.c0 as u32,
                ca: a.cn as u32,
                jb: b.c0 as u32,
                cb: b.cn as u32,
                flags: if accumulate || gb > 0 { ACCUM } else { 0 },
                ..base
            };
            let groups = [gx, gy, u32_of(a.cn.div_ceil(TILE), "tiles")?];
            plan.push(ctx.prepare(&BWD, &p, &[(2, b.array), (6, sym), (7, out)], groups)?);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_cover_every_pixel_in_multiples_of_the_staged_depth() {
        for (c, n) in [(4, 1), (64, 65536), (512, 256), (512, 65536), (3, 1000)] {
            let (chunk, chunks) = chunking(c, n);
            assert_eq!(chunk % DEPTH, 0);
            assert!(chunk * chunks >= n && chunk * (chunks - 1) < n, "{c} {n}");
            assert!(c * c * chunks <= MAX_PARTIALS.max(c * c));
        }
    }
}
