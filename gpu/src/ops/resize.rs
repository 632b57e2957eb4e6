//! Bilinear resizing with align-corners sampling and its adjoint (`resize.wgsl`), twin of
//! `swatch_optim::cpu::resize`: output sample `o` of `d` reads the input at
//! `u = o·(n − 1)/(d − 1)`, rows then columns; the adjoint `Rᵀ` gathers each input value's
//! share of the output gradient.
//!
//! The taps are computed once on the host, in f64 as the CPU computes them, and uploaded
//! together with their inverse (per input index, the outputs that read it).

use bytemuck::{Pod, Zeroable};

use super::{need, u32_of};
use crate::context::Plan;
use crate::shaders::{Kernel, RESIZE};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &RESIZE,
    entry: "resize_fwd",
};
const BWD: Kernel = Kernel {
    shader: &RESIZE,
    entry: "resize_bwd",
};

/// Largest side accepted on either end: indices are stored as exact f32 integers.
pub const MAX_SIDE: usize = 1 << 20;

const ACCUM: u32 = 1;

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Params {
    c: u32,
    h: u32,
    w: u32,
    d: u32,
    ty_at: u32,
    tx_at: u32,
    iy_at: u32,
    ey_at: u32,
    ix_at: u32,
    ex_at: u32,
    flags: u32,
    _pad: u32,
}

/// `(i0, i1, f)` of each of the `d` output samples along an axis of `n`, as the CPU has them.
fn taps(n: usize, d: usize) -> Vec<(usize, usize, f64)> {
    (0..d)
        .map(|o| {
            let u = if d <= 1 || n <= 1 {
                0.0
            } else {
                o as f64 * (n - 1) as f64 / (d - 1) as f64
            };
            let i0 = (u.floor() as usize).min(n - 1);
            let i1 = (i0 + 1).min(n - 1);
            (i0, i1, u - i0 as f64)
        })
        .collect()
}

/// Appends one axis's forward taps `(i0, i1, 1 − f, f)` to `tab`; returns their offset.
fn push_forward(tab: &mut Vec<f32>, taps: &[(usize, usize, f64)]) -> usize {
    let at = tab.len();
    for &(i0, i1, f) in taps {
        tab.extend([i0 as f32, i1 as f32, (1.0 - f) as f32, f as f32]);
    }
    at
}

/// Appends one axis's inverse taps (CSR offsets, then `(o, weight)` pairs); returns the two
/// offsets.
fn push_inverse(tab: &mut Vec<f32>, taps: &[(usize, usize, f64)], n: usize) -> (usize, usize) {
    let mut lists: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    for (o, &(i0, i1, f)) in taps.iter().enumerate() {
        lists[i0].push((o, 1.0 - f));
        if i1 == i0 {
            // Both taps on one input value: one entry with the summed weight.
            if let Some(last) = lists[i0].last_mut() {
                last.1 += f;
            }
        } else {
            lists[i1].push((o, f));
        }
    }
    let starts = tab.len();
    let mut total = 0usize;
    tab.push(0.0);
    for l in &lists {
        total += l.len();
        tab.push(total as f32);
    }
    let entries = tab.len();
    for l in &lists {
        for &(o, wgt) in l {
            tab.extend([o as f32, wgt as f32]);
        }
    }
    (starts, entries)
}

/// Resizing of `c × h × w` maps to `c × d × d`, with its tap tables on the device.
#[derive(Debug)]
pub struct GpuResize {
    c: usize,
    h: usize,
    w: usize,
    d: usize,
    table: GpuArray,
    params: Params,
}

impl GpuResize {
    /// Builds and uploads the tables for `c × h × w → c × d × d`.
    pub fn new(ctx: &GpuContext, c: usize, h: usize, w: usize, d: usize) -> Result<Self, GpuError> {
        if c == 0 || h == 0 || w == 0 || d == 0 || h.max(w).max(d) > MAX_SIDE {
            return Err(GpuError::Shape(format!(
                "resizing {c}×{h}×{w} to {d}×{d}: sides must be between 1 and {MAX_SIDE}"
            )));
        }
        super::mul(super::mul(c, h, "resize input")?, w, "resize input")?;
        let (ty, tx) = (taps(h, d), taps(w, d));
        let mut tab = Vec::new();
        let ty_at = push_forward(&mut tab, &ty);
        let tx_at = push_forward(&mut tab, &tx);
        let (iy_at, ey_at) = push_inverse(&mut tab, &ty, h);
        let (ix_at, ex_at) = push_inverse(&mut tab, &tx, w);
        let params = Params {
            c: u32_of(c, "channels")?,
            h: u32_of(h, "rows")?,
            w: u32_of(w, "columns")?,
            d: u32_of(d, "side")?,
            ty_at: u32_of(ty_at, "table")?,
            tx_at: u32_of(tx_at, "table")?,
            iy_at: u32_of(iy_at, "table")?,
            ey_at: u32_of(ey_at, "table")?,
            ix_at: u32_of(ix_at, "table")?,
            ex_at: u32_of(ex_at, "table")?,
            flags: 0,
            _pad: 0,
        };
        Ok(Self {
            c,
            h,
            w,
            d,
            table: ctx.upload(&tab)?,
            params,
        })
    }

    /// Values of the input (`c·h·w`).
    pub fn input_len(&self) -> usize {
        self.c * self.h * self.w
    }

    /// Values of the output (`c·d·d`).
    pub fn output_len(&self) -> usize {
        self.c * self.d * self.d
    }

    /// Appends `y = R x`.
    pub fn forward(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        x: &GpuArray,
        y: &GpuArray,
    ) -> Result<(), GpuError> {
        need(x, self.input_len(), "resize input")?;
        need(y, self.output_len(), "resize output")?;
        plan.push(ctx.prepare(
            &FWD,
            &self.params,
            &[(1, &self.table), (2, x), (3, y)],
            ctx.grid(self.output_len())?,
        )?);
        Ok(())
    }

    /// Appends `dx = Rᵀ dy`, or `dx += Rᵀ dy` when `accumulate`.
    pub fn adjoint(
        &self,
        ctx: &GpuContext,
        plan: &mut Plan,
        dy: &GpuArray,
        dx: &GpuArray,
        accumulate: bool,
    ) -> Result<(), GpuError> {
        need(dy, self.output_len(), "resize gradient")?;
        need(dx, self.input_len(), "resize input gradient")?;
        let p = Params {
            flags: if accumulate { ACCUM } else { 0 },
            ..self.params
        };
        plan.push(ctx.prepare(
            &BWD,
            &p,
            &[(1, &self.table), (4, dy), (5, dx)],
            ctx.grid(self.input_len())?,
        )?);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_taps_carry_every_forward_weight_exactly_once() {
        for (n, d) in [(7, 3), (3, 7), (1, 4), (32, 32), (50, 32)] {
            let t = taps(n, d);
            let mut tab = Vec::new();
            let (s, e) = push_inverse(&mut tab, &t, n);
            let total: f64 = (0..n)
                .flat_map(|i| tab[s + i] as usize..tab[s + i + 1] as usize)
                .map(|k| tab[e + 2 * k + 1] as f64)
                .sum();
            // Each output sample spreads a total weight of 1 over its taps.
            assert!((total - d as f64).abs() < 1e-5, "{n}→{d}: {total}");
        }
    }
}
