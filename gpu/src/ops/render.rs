//! The flash renderer with height to normal (`render.wgsl`), twin of
//! `swatch_core::render::{render, render_backward}`: same maths, same clamp conventions
//! (see the shader's header for the formulas).
//!
//! H, S and the specular level's parameter `u = ln(F0 / 0.04)` (as
//! `swatch_optim::pipeline::specular_of` reads it) are read from a flat array at given
//! offsets (in the optimiser they sit after the prior's weights), and their gradients are
//! written to another at given offsets.

use bytemuck::{Pod, Zeroable};

use super::{mul, need, reduce, u32_of};
use crate::shaders::{Kernel, RENDER};
use crate::{GpuArray, GpuContext, GpuError};
use swatch_core::render::{DEFAULT_SPECULAR, SPECULAR_RANGE};

const FWD: Kernel = Kernel {
    shader: &RENDER,
    entry: "render_fwd",
};
const BWD: Kernel = Kernel {
    shader: &RENDER,
    entry: "render_bwd",
};
const BWD_HEIGHT: Kernel = Kernel {
    shader: &RENDER,
    entry: "render_bwd_height",
};

/// The resolution at which H is defined (`s = H·R/768`, as in `swatch_core::render`).
const REFERENCE_RESOLUTION: f64 = 768.0;

/// Where the height scale H, the light scale S and the specular level's parameter
/// `u = ln(F0 / 0.04)` sit in a flat array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScalarsAt {
    /// Offset of H.
    pub h: usize,
    /// Offset of S.
    pub s: usize,
    /// Offset of u.
    pub f0: usize,
}

impl ScalarsAt {
    /// The three in a row from `at`: H, S, u (the optimiser's order).
    pub fn from(at: usize) -> Self {
        Self {
            h: at,
            s: at + 1,
            f0: at + 2,
        }
    }

    /// The values an array must hold to have all three.
    fn len(self) -> usize {
        self.h.max(self.s).max(self.f0) + 1
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    r: u32,
    n: u32,
    h_at: u32,
    s_at: u32,
    inv_r: f32,
    r_over_ref: f32,
    groups: u32,
    f0_at: u32,
    f0_lo: f32,
    f0_hi: f32,
    f0_base: f32,
    _pad: u32,
}

/// The renderer's scratch buffers for one resolution R, allocated once.
#[derive(Debug)]
pub struct GpuRenderer {
    r: usize,
    grid: [u32; 3],
    /// Per-pixel gradients of the forward differences (dx plane, then dy plane).
    ddxy: GpuArray,
    /// Per-workgroup partial sums of ∂L/∂s, ∂L/∂S and ∂L/∂u.
    partials: GpuArray,
}

impl GpuRenderer {
    /// Scratch for R×R maps.
    pub fn new(ctx: &GpuContext, r: usize) -> Result<Self, GpuError> {
        if r == 0 {
            return Err(GpuError::Shape("the renderer needs R > 0".into()));
        }
        let n = mul(r, r, "image size")?;
        u32_of(mul(n, 5, "map size")?, "map size")?;
        let grid = ctx.grid(n)?;
        let groups = grid[0] as usize * grid[1] as usize;
        Ok(Self {
            r,
            grid,
            ddxy: ctx.zeros(2 * n)?,
            partials: ctx.zeros(3 * groups)?,
        })
    }

    /// The resolution R.
    pub fn resolution(&self) -> usize {
        self.r
    }

    fn groups(&self) -> usize {
        self.grid[0] as usize * self.grid[1] as usize
    }

    fn params(&self, scalars: &GpuArray, at: ScalarsAt) -> Result<Params, GpuError> {
        need(scalars, at.len(), "scalars (H, S, u)")?;
        let r = self.r;
        Ok(Params {
            r: r as u32,
            n: (r * r) as u32,
            h_at: u32_of(at.h, "offset of H")?,
            s_at: u32_of(at.s, "offset of S")?,
            // Rounded on the host exactly as the CPU code rounds them.
            inv_r: 1.0 / r as f32,
            r_over_ref: (r as f64 / REFERENCE_RESOLUTION) as f32,
            groups: u32_of(self.groups(), "workgroups")?,
            f0_at: u32_of(at.f0, "offset of F0")?,
            f0_lo: SPECULAR_RANGE.0,
            f0_hi: SPECULAR_RANGE.1,
            f0_base: DEFAULT_SPECULAR,
            _pad: 0,
        })
    }

    /// Records the render of `maps` (5 × R × R) under H, S and u read from `scalars` at `at`
    /// into `image` (3 × R × R, display-referred, in [0, 1]).
    pub fn forward(
        &self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        maps: &GpuArray,
        scalars: &GpuArray,
        at: ScalarsAt,
        image: &GpuArray,
    ) -> Result<(), GpuError> {
        let p = self.params(scalars, at)?;
        let n = self.r * self.r;
        need(maps, 5 * n, "maps")?;
        need(image, 3 * n, "image")?;
        ctx.dispatch(
            enc,
            &FWD,
            &p,
            &[(1, maps), (2, scalars), (3, image)],
            self.grid,
        )
    }

    /// Records the backward pass: from `d_image` (3 × R × R) to `d_maps` (5 × R × R,
    /// overwritten) and ∂L/∂H, ∂L/∂S, ∂L/∂u, written into `grad` at `grad_at` (∂L/∂u as 0
    /// unless `fit_specular`, so Adam holds the level). Sums are deterministic (fixed
    /// reduction trees).
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        maps: &GpuArray,
        scalars: &GpuArray,
        at: ScalarsAt,
        d_image: &GpuArray,
        d_maps: &GpuArray,
        grad: &GpuArray,
        grad_at: ScalarsAt,
        fit_specular: bool,
    ) -> Result<(), GpuError> {
        let p = self.params(scalars, at)?;
        let n = self.r * self.r;
        need(maps, 5 * n, "maps")?;
        need(d_image, 3 * n, "image gradient")?;
        need(d_maps, 5 * n, "map gradient")?;
        need(grad, grad_at.len(), "scalar gradient")?;
        ctx.dispatch(
            enc,
            &BWD,
            &p,
            &[
                (1, maps),
                (2, scalars),
                (4, d_image),
                (5, d_maps),
                (6, &self.ddxy),
                (8, &self.partials),
            ],
            self.grid,
        )?;
        ctx.dispatch(
            enc,
            &BWD_HEIGHT,
            &p,
            &[(5, d_maps), (7, &self.ddxy)],
            self.grid,
        )?;
        let groups = self.groups();
        // ∂L/∂H = (R/768)·Σ ∂L/∂s, scaled after summing as the CPU code does.
        reduce::rows(
            ctx,
            enc,
            &self.partials,
            0,
            1,
            groups,
            grad,
            grad_at.h,
            p.r_over_ref,
        )?;
        reduce::rows(
            ctx,
            enc,
            &self.partials,
            groups,
            1,
            groups,
            grad,
            grad_at.s,
            1.0,
        )?;
        reduce::rows(
            ctx,
            enc,
            &self.partials,
            2 * groups,
            1,
            groups,
            grad,
            grad_at.f0,
            if fit_specular { 1.0 } else { 0.0 },
        )
    }
}
