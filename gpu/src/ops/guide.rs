//! An edit's guide term on the GPU (`guide.wgsl`), twin of `swatch_optim::pipeline::GuideTerm`:
//! the guided map is copied out of the prior's maps as an RGB image, scored by a [`GpuLoss`]
//! against the guide (`λe · (TD + 0.1·L1₃₂)`), and the image gradient is added to the maps'.

use bytemuck::{Pod, Zeroable};
use swatch_core::guide::{GUIDE_WEIGHT, Guide, GuideMap};
use swatch_optim::loss::{GUIDE_L1_WEIGHT, GUIDE_TAP_BALANCE};
use swatch_optim::vgg::Vgg;

use super::u32_of;
use crate::context::Plan;
use crate::shaders::{GUIDE, Kernel};
use crate::vgg::{GpuLoss, GpuVgg, VggOptions};
use crate::{GpuArray, GpuContext, GpuError};

const BWD: Kernel = Kernel {
    shader: &GUIDE,
    entry: "guide_bwd",
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    n: u32,
    first: u32,
    gray: u32,
    _pad: u32,
}

/// One guide's term, with its buffers, for maps of `r × r`.
#[derive(Debug)]
pub struct GpuGuide {
    map: GuideMap,
    r: usize,
    loss: GpuLoss,
    image: GpuArray,
    d_image: GpuArray,
    backward: Plan,
}

impl GpuGuide {
    /// The term of `guide` (its image `3 × r × r`), adding its gradient into `d_maps`
    /// (`5 × r × r`).
    pub fn new(
        ctx: &GpuContext,
        vgg: &Vgg<f32>,
        options: VggOptions,
        guide: &Guide,
        d_maps: &GpuArray,
    ) -> Result<Self, GpuError> {
        let r = guide.image.h;
        let pixels = r * guide.image.w;
        super::need(d_maps, 5 * pixels, "map gradient")?;
        let gpu_vgg = GpuVgg::new(ctx, vgg, options)?.with_tap_balance(GUIDE_TAP_BALANCE);
        let loss = GpuLoss::new(ctx, gpu_vgg, &guide.image)?.with_weights(
            ctx,
            GUIDE_WEIGHT as f32,
            GUIDE_L1_WEIGHT as f32,
        )?;
        let image = ctx.zeros(3 * pixels)?;
        let d_image = ctx.zeros(3 * pixels)?;
        let (first, gray) = guide.map.channels();
        let params = Params {
            n: u32_of(pixels, "guide pixels")?,
            first: first as u32,
            gray: u32::from(gray),
            _pad: 0,
        };
        let mut backward = Plan::new();
        backward.push(ctx.prepare(
            &BWD,
            &params,
            &[(1, &d_image), (2, d_maps)],
            ctx.grid(pixels)?,
        )?);
        Ok(Self {
            map: guide.map,
            r,
            loss,
            image,
            d_image,
            backward,
        })
    }

    /// The map it steers.
    pub fn map(&self) -> GuideMap {
        self.map
    }

    /// Records the term for `maps` (`5 × r × r`): its value lands in [`GpuGuide::values`]
    /// and its gradient is added to the `d_maps` given at construction.
    pub fn record(
        &mut self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        maps: &GpuArray,
    ) -> Result<(), GpuError> {
        let plane = (self.r * self.r) as u64 * 4;
        super::need(maps, 5 * self.r * self.r, "maps")?;
        let (first, gray) = self.map.channels();
        for c in 0..3u64 {
            let src = if gray { first as u64 } else { first as u64 + c };
            enc.copy_buffer_to_buffer(
                maps.buffer(),
                src * plane,
                self.image.buffer(),
                c * plane,
                plane,
            );
        }
        self.loss
            .record(ctx, enc, &self.image, (self.r, self.r), Some(&self.d_image))?;
        ctx.record(enc, &self.backward);
        Ok(())
    }

    /// `[λe·(TD + 0.1·L1₃₂), TD, L1₃₂]` of the last recorded evaluation.
    pub fn values(&self) -> Option<&GpuArray> {
        self.loss.values()
    }
}
