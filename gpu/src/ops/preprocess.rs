//! The VGG input preprocessing (`preprocess.wgsl`), twin of `swatch_optim::vgg::Preprocess`:
//! network channel `k` is `a_k · image[src_k] + b_k` (torchvision: `(x − mean)/std`; caffe:
//! BGR, `255·x − mean`), and its backward `∂L/∂image[src_k] = a_k · ∂L/∂input[k]`.

use bytemuck::{Pod, Zeroable};
use swatch_optim::Preprocess;

use super::{need, u32_of};
use crate::context::Plan;
use crate::maps::GpuMaps;
use crate::shaders::{Kernel, PREPROCESS};
use crate::{GpuArray, GpuContext, GpuError};

const FWD: Kernel = Kernel {
    shader: &PREPROCESS,
    entry: "preprocess_fwd",
};
const BWD: Kernel = Kernel {
    shader: &PREPROCESS,
    entry: "preprocess_bwd",
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Params {
    a: [f32; 4],
    b: [f32; 4],
    src: [u32; 4],
    c0: u32,
    cn: u32,
    hw: u32,
    _pad: u32,
}

/// `(source channel, scale, offset)` of network channel `k`, as `Preprocess::apply` has them.
pub fn affine(pre: Preprocess, k: usize) -> (usize, f64, f64) {
    match pre {
        Preprocess::Torchvision => {
            let s = Preprocess::TORCHVISION_STD[k];
            (k, 1.0 / s, -Preprocess::TORCHVISION_MEAN[k] / s)
        }
        Preprocess::Caffe => (2 - k, 255.0, -Preprocess::CAFFE_MEAN_BGR[k]),
    }
}

fn params(pre: Preprocess, c0: usize, cn: usize, hw: usize) -> Result<Params, GpuError> {
    let mut p = Params {
        a: [0.0; 4],
        b: [0.0; 4],
        src: [0; 4],
        c0: c0 as u32,
        cn: cn as u32,
        hw: u32_of(hw, "pixels")?,
        _pad: 0,
    };
    for k in 0..3 {
        let (s, a, b) = affine(pre, k);
        p.src[k] = s as u32;
        p.a[k] = a as f32;
        p.b[k] = b as f32;
    }
    Ok(p)
}

fn check(image: &GpuArray, net: &GpuMaps) -> Result<(), GpuError> {
    if net.channels() != 3 {
        return Err(GpuError::Shape(format!(
            "the VGG input has 3 channels, not {}",
            net.channels()
        )));
    }
    super::mul(3, net.plane(), "image size")?;
    need(image, 3 * net.plane(), "RGB image")
}

/// Appends `net = preprocess(image)`; `image` is `3 × h × w` with `h × w` the plane of `net`.
pub fn forward(
    ctx: &GpuContext,
    plan: &mut Plan,
    pre: Preprocess,
    image: &GpuArray,
    net: &GpuMaps,
) -> Result<(), GpuError> {
    check(image, net)?;
    for part in net.parts() {
        let p = params(pre, part.c0, part.cn, net.plane())?;
        let grid = ctx.grid(part.cn * net.plane())?;
        plan.push(ctx.prepare(&FWD, &p, &[(1, image), (2, part.array)], grid)?);
    }
    Ok(())
}

/// Appends `d_image = preprocessᵀ(d_net)` (every value of `d_image` is written).
pub fn backward(
    ctx: &GpuContext,
    plan: &mut Plan,
    pre: Preprocess,
    d_net: &GpuMaps,
    d_image: &GpuArray,
) -> Result<(), GpuError> {
    check(d_image, d_net)?;
    for part in d_net.parts() {
        let p = params(pre, part.c0, part.cn, d_net.plane())?;
        let grid = ctx.grid(part.cn * d_net.plane())?;
        plan.push(ctx.prepare(&BWD, &p, &[(3, part.array), (4, d_image)], grid)?);
    }
    Ok(())
}
