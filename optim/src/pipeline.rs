//! One evaluation of the whole differentiable pipeline, generic over the scalar so the very
//! code the CPU engine runs in `f32` is checked in `f64` by directional derivatives:
//! patterns → prior → maps → flash render → VGG Gram + L1₃₂ loss, and back.

use swatch_core::prior::{self, Layout};
use swatch_core::render::{self, RenderGrad};
use swatch_core::{Architecture, Real, Tensor};

use crate::loss::{GramLoss, LossError};

/// The loss terms of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LossTerms {
    /// `TD + 0.1·L1₃₂`.
    pub total: f64,
    /// Gram (texture) distance.
    pub td: f64,
    /// L1 between 32×32 thumbnails.
    pub l1: f64,
}

/// Splits the optimised vector into prior weights, height scale H and light scale S.
pub fn split<T: Real>(params: &[T]) -> (&[T], T, T) {
    let n = params.len() - 2;
    (&params[..n], params[n], params[n + 1])
}

/// The rendered image for `params` (no gradient).
pub fn render_image<T: Real>(arch: &Architecture, params: &[T], inputs: &Tensor<T>) -> Tensor<T> {
    let (w, h, s) = split(params);
    let fwd = prior::forward(arch, w, inputs);
    render::render(&fwd.maps, h, s)
}

/// Loss and its gradient w.r.t. `params` (weights, then H, then S).
pub fn loss_and_grad<T: Real>(
    arch: &Architecture,
    params: &[T],
    inputs: &Tensor<T>,
    loss: &mut GramLoss<T>,
) -> Result<(LossTerms, Vec<T>), LossError> {
    let (w, h, s) = split(params);
    debug_assert_eq!(w.len(), Layout::new(arch).len());
    let fwd = prior::forward(arch, w, inputs);
    let image = render::render(&fwd.maps, h, s);
    let eval = loss.evaluate(&image)?;
    let RenderGrad {
        d_maps,
        d_h_scale,
        d_light,
    } = render::render_backward(&fwd.maps, h, s, &eval.grad);
    let mut grad = prior::backward(arch, w, &fwd, &d_maps);
    grad.push(d_h_scale);
    grad.push(d_light);
    let terms = LossTerms {
        total: eval.total.f64(),
        td: eval.td.f64(),
        l1: eval.l1.f64(),
    };
    Ok((terms, grad))
}
