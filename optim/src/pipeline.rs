//! One evaluation of the whole differentiable pipeline, generic over the scalar so the very
//! code the CPU engine runs in `f32` is checked in `f64` by directional derivatives:
//! patterns → prior → maps → flash render → VGG Gram + L1₃₂ loss, and back.

use std::sync::Arc;

use swatch_core::guide::{self, GUIDE_WEIGHT, Guide, GuideMap};
use swatch_core::prior::{self, Layout};
use swatch_core::render::{self, DEFAULT_SPECULAR, RenderGrad};
use swatch_core::{Architecture, Real, Tensor};

use crate::loss::{GUIDE_L1_WEIGHT, GUIDE_TAP_BALANCE, GramLoss, LossError};
use crate::vgg::Vgg;

/// The loss terms of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LossTerms {
    /// `TD + 0.1·L1₃₂ + w_s·S` (and an edit's guide terms).
    pub total: f64,
    /// Gram (texture) distance.
    pub td: f64,
    /// L1 between 32×32 thumbnails.
    pub l1: f64,
    /// The spectrum term S, unweighted (0 when the photo term has it off, and in records
    /// made before it existed).
    #[serde(default)]
    pub spectrum: f64,
}

/// How many optimised scalars follow the prior's weights: height scale H, light scale S and
/// specular level F0.
pub const SCALAR_COUNT: usize = 3;

/// Splits the optimised vector into prior weights, height scale H, light scale S and
/// specular level F0 (held as [`specular_param`]; returned as the level itself).
pub fn split<T: Real>(params: &[T]) -> (&[T], T, T, T) {
    let n = params.len() - SCALAR_COUNT;
    (
        &params[..n],
        params[n],
        params[n + 1],
        specular_of(params[n + 2]),
    )
}

/// The specular level F0 of its optimised parameter `u = ln(F0 / 0.04)`. Adam moves every
/// parameter by about `lr` a step whatever its gradient's size: F0 itself would change by an
/// eighth of SPEC.md's 0.04 each step, where S changes by 0.5%; in `u` it moves as S does,
/// and it never reaches zero.
pub fn specular_of<T: Real>(u: T) -> T {
    T::c(f64::from(DEFAULT_SPECULAR)) * u.exp()
}

/// Zeroes the specular level's entry of a gradient, so that Adam leaves the level as it is
/// (zero moments give a zero step).
pub fn hold_specular<T: Real>(grad: &mut [T]) {
    if let Some(g) = grad.last_mut() {
        *g = T::c(0.0);
    }
}

/// The optimised parameter that gives specular level `f0` (0 for SPEC.md's).
pub fn specular_param(f0: f32) -> f32 {
    (f0 / DEFAULT_SPECULAR).ln()
}

/// The rendered image for `params` (no gradient).
pub fn render_image<T: Real>(arch: &Architecture, params: &[T], inputs: &Tensor<T>) -> Tensor<T> {
    let (w, h, s, f0) = split(params);
    let fwd = prior::forward(arch, w, inputs);
    render::render(&fwd.maps, h, s, f0)
}

/// One guide's term of an edit's loss: `λe · (TD + 0.1·L1₃₂)(map, guide)`, the paper's eq. 4
/// with the photo term's thumbnail L1 (see [`crate::loss::GUIDE_L1_WEIGHT`]), against the
/// guide's prepared Grams and thumbnail.
#[derive(Debug)]
pub struct GuideTerm<T> {
    /// The map it steers.
    pub map: GuideMap,
    loss: GramLoss<T>,
}

impl<T: Real> GuideTerm<T> {
    /// Prepares the term of `guide` under `vgg`.
    pub fn new(vgg: Arc<Vgg<T>>, guide: &Guide) -> Result<Self, LossError> {
        let loss = GramLoss::with_balance(vgg, &guide.image.cast(), GUIDE_TAP_BALANCE)?
            .with_weights(GUIDE_WEIGHT, GUIDE_L1_WEIGHT);
        Ok(Self {
            map: guide.map,
            loss,
        })
    }

    /// The term's value for `maps`, and its gradient added to `d_maps`.
    fn add(&mut self, maps: &Tensor<T>, d_maps: &mut Tensor<T>) -> Result<f64, LossError> {
        let eval = self.loss.evaluate(&guide::map_image(maps, self.map))?;
        guide::map_image_backward(&eval.grad, self.map, d_maps);
        Ok(eval.total.f64())
    }

    /// The term's value for `maps`.
    pub fn value(&mut self, maps: &Tensor<T>) -> Result<f64, LossError> {
        Ok(self
            .loss
            .value_only(&guide::map_image(maps, self.map))?
            .0
            .f64())
    }
}

/// Loss and its gradient w.r.t. `params` (weights, then H, S and F0).
pub fn loss_and_grad<T: Real>(
    arch: &Architecture,
    params: &[T],
    inputs: &Tensor<T>,
    loss: &mut GramLoss<T>,
) -> Result<(LossTerms, Vec<T>), LossError> {
    loss_and_grad_guided(arch, params, inputs, loss, &mut [])
}

/// [`loss_and_grad`] with an edit's guide terms: `total` then includes them (`td` and `l1`
/// stay the photo's), and their gradients reach the maps directly, not through the render.
pub fn loss_and_grad_guided<T: Real>(
    arch: &Architecture,
    params: &[T],
    inputs: &Tensor<T>,
    loss: &mut GramLoss<T>,
    guides: &mut [GuideTerm<T>],
) -> Result<(LossTerms, Vec<T>), LossError> {
    let (w, h, s, f0) = split(params);
    debug_assert_eq!(w.len(), Layout::new(arch).len());
    let fwd = prior::forward(arch, w, inputs);
    let image = render::render(&fwd.maps, h, s, f0);
    let eval = loss.evaluate(&image)?;
    let RenderGrad {
        mut d_maps,
        d_h_scale,
        d_light,
        d_specular,
    } = render::render_backward(&fwd.maps, h, s, f0, &eval.grad);
    let mut guided = 0.0;
    for g in guides.iter_mut() {
        guided += g.add(&fwd.maps, &mut d_maps)?;
    }
    let mut grad = prior::backward(arch, w, &fwd, &d_maps);
    grad.push(d_h_scale);
    grad.push(d_light);
    // ∂F0/∂u = F0.
    grad.push(d_specular * f0);
    let terms = LossTerms {
        total: eval.total.f64() + guided,
        td: eval.td.f64(),
        l1: eval.l1.f64(),
        spectrum: eval.spectrum.f64(),
    };
    Ok((terms, grad))
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use swatch_core::prior::init_weights;
    use swatch_core::{Architecture, Tensor};

    use super::*;
    use crate::vgg::{Vgg, VggArch};

    fn params(arch: &Architecture, seed: u64, h: f64, s: f64) -> Vec<f64> {
        let mut p: Vec<f64> = init_weights(arch, seed).iter().map(|&v| v as f64).collect();
        p.push(h);
        p.push(s);
        // Off SPEC.md's 0.04, so a gradient that ignored F0's value would show.
        p.push(specular_param(0.07) as f64);
        p
    }

    fn smooth_inputs(n: usize, r: usize, seed: u64) -> Tensor<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut t = Tensor::zeros(n, r, r);
        for c in 0..n {
            let (fx, fy, ph): (f64, f64, f64) = (
                rng.random_range(1..4) as f64,
                rng.random_range(1..4) as f64,
                rng.random(),
            );
            for y in 0..r {
                for x in 0..r {
                    let (u, v) = (x as f64 / r as f64, y as f64 / r as f64);
                    let a = std::f64::consts::TAU * (fx * u + fy * v + ph);
                    t.data[(c * r + y) * r + x] = 0.5 + 0.3 * a.sin() + 0.1 * rng.random::<f64>();
                }
            }
        }
        t
    }

    #[test]
    fn the_specular_parameter_is_the_log_of_the_level_over_specs() {
        assert_eq!(specular_param(DEFAULT_SPECULAR), 0.0);
        assert_eq!(specular_of(0.0f32), DEFAULT_SPECULAR);
        for f0 in [0.02f32, 0.1, 0.5] {
            assert!((specular_of(specular_param(f0)) - f0).abs() < 1e-6, "{f0}");
        }
        // A step of Adam's lr (0.005) changes the level by 0.5%, as it does S near 1.
        let step = specular_of(0.005f64) / specular_of(0.0f64);
        assert!((step - 1.005).abs() < 1e-4);
    }

    #[test]
    fn whole_pipeline_gradient_matches_directional_derivatives() {
        let arch = Architecture::default();
        let r = 32;
        let vgg: Vgg<f64> = Vgg::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]);
        let inputs = smooth_inputs(5, r, 1);
        let target = render_image(&arch, &params(&arch, 9, -6.0, 0.7), &smooth_inputs(5, r, 2));
        let mut loss = GramLoss::new(vgg, &target).expect("valid target");
        let p = params(&arch, 4, 8.0, 0.6);
        // Stay away from the renderer's clamps: every pixel strictly inside them.
        let image = render_image(&arch, &p, &inputs);
        assert!(
            image.data.iter().all(|&v| v > 0.01 && v < 0.99),
            "image touches a clamp"
        );
        let (_, grad) = loss_and_grad(&arch, &p, &inputs, &mut loss).expect("loss");
        let mut f = |q: &[f64]| -> f64 {
            loss.value_only(&render_image(&arch, q, &inputs))
                .expect("loss")
                .0
        };
        check_directions(&p, &grad, &mut f, 5);
    }

    /// Checks `grad` of `f` at `p` against central differences along ten random directions
    /// (seeded by `seed`), skipping those where two step sizes disagree (a ReLU or |·| kink
    /// lies in between); at least three must be checked.
    fn check_directions(p: &[f64], grad: &[f64], f: &mut dyn FnMut(&[f64]) -> f64, seed: u64) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut checked = 0;
        for _ in 0..10 {
            let dir: Vec<f64> = (0..p.len()).map(|_| rng.random_range(-1.0..1.0)).collect();
            let at = |e: f64| -> Vec<f64> { p.iter().zip(&dir).map(|(a, d)| a + e * d).collect() };
            let mut fd = |e: f64| (f(&at(e)) - f(&at(-e))) / (2.0 * e);
            let (d1, d2) = (fd(1e-6), fd(1e-7));
            if (d1 - d2).abs() > 1e-6 * d1.abs().max(1e-9) {
                continue;
            }
            let an: f64 = grad.iter().zip(&dir).map(|(g, d)| g * d).sum();
            let rel = (an - d1).abs() / an.abs().max(d1.abs());
            assert!(
                rel < 1e-5,
                "directional derivative {d1} vs analytic {an} (rel {rel})"
            );
            checked += 1;
        }
        assert!(
            checked >= 3,
            "only {checked} of 10 directions were free of kinks"
        );
    }

    #[test]
    fn guided_gradient_matches_directional_derivatives() {
        use swatch_core::guide::{Guide, GuideMap};
        let arch = Architecture::default();
        let r = 32;
        let vgg = std::sync::Arc::new(Vgg::<f64>::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]));
        let inputs = smooth_inputs(5, r, 1);
        let other = smooth_inputs(5, r, 2);
        let target = render_image(&arch, &params(&arch, 9, -6.0, 0.7), &other);
        let mut loss = GramLoss::new(vgg.clone(), &target).expect("valid target");
        // Guides drawn from another material's maps: far from the current ones.
        let maps = swatch_core::prior::forward(&arch, split(&params(&arch, 9, 0.0, 0.0)).0, &other)
            .maps
            .cast::<f32>();
        let mut guides: Vec<GuideTerm<f64>> =
            [GuideMap::Albedo, GuideMap::Roughness, GuideMap::Height]
                .into_iter()
                .map(|map| {
                    let g = Guide {
                        map,
                        image: guide::map_image(&maps, map),
                    };
                    GuideTerm::new(vgg.clone(), &g).expect("guide")
                })
                .collect();
        let p = params(&arch, 4, 8.0, 0.6);
        let (plain, _) = loss_and_grad(&arch, &p, &inputs, &mut loss).expect("loss");
        let (terms, grad) =
            loss_and_grad_guided(&arch, &p, &inputs, &mut loss, &mut guides).expect("loss");
        assert!(terms.total > plain.total, "the guides add to the loss");
        assert_eq!((terms.td, terms.l1), (plain.td, plain.l1));
        let mut f = |q: &[f64]| -> f64 {
            let (w, h, s, f0) = split(q);
            let fwd = prior::forward(&arch, w, &inputs);
            let mut v = loss
                .value_only(&render::render(&fwd.maps, h, s, f0))
                .expect("loss")
                .0;
            for g in guides.iter_mut() {
                v += g.value(&fwd.maps).expect("guide");
            }
            v
        };
        check_directions(&p, &grad, &mut f, 6);
    }
}
