//! The capture loss: `L = 1.0 · TD + 0.1 · L1₃₂ (+ w_s · S)`.
//!
//! - TD, the texture descriptor distance: both images go through the frozen [`Vgg`]; at each
//!   of its five pooling taps the Gram matrix `G = s·w_t · F Fᵀ / (h·w)` is formed (s the
//!   weights' Gram scale, w_t the tap's weight from [`tap_weights`]); TD is the mean of
//!   `|G(I) − G(target)|` over the entries of all five Grams together.
//!   `∂TD/∂G = sign(G − G_target) / N` with N the total entry count.
//! - The paper's TD has every w_t = 1, so the two deepest taps (512² entries each) hold 86% of
//!   the entries and the first (64²) under 1%: fine texture barely counts and fits stay smooth
//!   (issue 11). A balance moves part of the way towards every tap counting alike: photo
//!   terms take [`CAPTURE_TAP_BALANCE`], the paper's TD is 0.
//! - L1₃₂: both images resized to 32×32 (bilinear, align corners), mean absolute difference.
//! - S, when a photo term turns it on ([`PhotoTerm`]): the render's radial log power spectrum
//!   against the photo's ([`crate::spectrum`]), for grain and highlight speckle a Gram does
//!   not pin.
//!
//! The target's Grams and thumbnail are computed once, in [`GramLoss::new`].

use std::sync::Arc;
use std::time::Instant;

use rayon::prelude::*;
use swatch_core::{Real, Tensor};
use thiserror::Error;

use crate::cpu::{gram, l1, resize};
use crate::spectrum::SpectrumLoss;
use crate::vgg::{LayerTiming, Vgg, VggWorkspace};

/// Weight of the texture descriptor term.
pub const TD_WEIGHT: f64 = 1.0;
/// Weight of the 32×32 L1 term.
pub const L1_WEIGHT: f64 = 0.1;
/// Side of the thumbnails compared by the L1 term.
pub const THUMB_SIDE: usize = 32;
/// How far the taps' weights move from the paper's (0: every entry alike, so deep taps
/// dominate) towards every tap's mean counting alike (1); see [`tap_weights`]. The paper's 0
/// is what [`GramLoss::new`] takes.
pub const TAP_BALANCE: f64 = 0.0;

/// The balance of every photo term (captures and edits alike, so an edit fine-tunes the
/// objective its parent was fitted to; recorded in the material's metadata). Measured on the
/// ten photos at 256², 300 it., against the reference (metric.py): TD ×0.55 and spectrum ×0.47
/// in geometric mean, where the paper's 0 gives about ×0.85 and ×0.79.
pub const CAPTURE_TAP_BALANCE: f64 = 0.5;

/// Weight of the spectrum term in captures and edits (see [`crate::spectrum`]; 0 is off).
/// Measured on the ten photos at 256², 300 it., against the reference (metric.py): spectrum
/// ×0.34 in geometric mean where 0 gives ×0.47, TD unchanged (×0.56 for ×0.55), and the
/// glossy wood whose highlight the fit filled with streaks (spectrum ×1.94) at ×0.78. Tried on
/// two woods: 1e-3 and 1e-2 also fix the glossy one (spectrum 0.35, 0.29 for 0.81), 3e-2
/// raises TD on both (×1.2, ×1.9).
pub const CAPTURE_SPECTRUM_WEIGHT: f64 = 3e-3;

/// How a photo term weighs its parts; captures and edits alike use [`PhotoTerm::CAPTURE`]
/// (an edit fine-tunes the objective its parent was fitted to), recorded in the metadata.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PhotoTerm {
    /// The taps' balance (see [`tap_weights`]).
    pub tap_balance: f64,
    /// Weight of the spectrum term (see [`crate::spectrum`]); 0 leaves it off.
    pub spectrum_weight: f64,
}

impl PhotoTerm {
    /// The paper's: `TD + 0.1·L1₃₂`, every Gram entry alike.
    pub const PAPER: Self = Self {
        tap_balance: TAP_BALANCE,
        spectrum_weight: 0.0,
    };
    /// Every capture's and edit's.
    pub const CAPTURE: Self = Self {
        tap_balance: CAPTURE_TAP_BALANCE,
        spectrum_weight: CAPTURE_SPECTRUM_WEIGHT,
    };
}

/// The tap balance of guide terms: SPEC.md's λe is set for the paper's TD, so guides keep it.
pub const GUIDE_TAP_BALANCE: f64 = 0.0;

/// Weight of a guide term's 32×32 L1 (beside its `λe·TD`): the photo term's recipe,
/// `λe·(TD + 0.1·L1₃₂)`. SPEC.md's eq. 4 is the Gram distance alone, but a Gram does not pin a
/// mean colour: an albedo guide's edit of a balanced capture matched the guide's Grams with the
/// red overshooting and the blue high (54% of the way to a uniform guide's colour; 99% with
/// this term, the edit tests).
pub const GUIDE_L1_WEIGHT: f64 = swatch_core::guide::GUIDE_WEIGHT * L1_WEIGHT;

/// Each tap's Gram weight, from the taps' entry counts: `w_t = (N / (T·N_t))^balance`, with
/// N_t the entries of tap t, N their sum and T the tap count. Scaling a tap's Gram by w_t
/// weights its entries' part of the mean by w_t, so engines apply it as a per-tap Gram scale.
pub fn tap_weights(entries: &[usize], balance: f64) -> Vec<f64> {
    let n: usize = entries.iter().sum();
    let t = entries.len() as f64;
    entries
        .iter()
        .map(|&e| (n as f64 / (t * e.max(1) as f64)).powf(balance))
        .collect()
}

/// Smallest image side accepted: five 2×2 poolings need 32 pixels.
pub const MIN_SIDE: usize = 32;
/// Largest image side accepted (bounds memory: activations grow with the pixel count).
pub const MAX_SIDE: usize = 4096;

/// Why an image cannot be scored.
#[derive(Debug, Error, PartialEq)]
pub enum LossError {
    /// The image does not have 3 channels.
    #[error("the loss needs an RGB image, got {0} channels")]
    NotRgb(usize),
    /// A side is outside `MIN_SIDE..=MAX_SIDE`.
    #[error("image is {h}×{w}; both sides must be between {MIN_SIDE} and {MAX_SIDE} pixels")]
    BadSize {
        /// Rows.
        h: usize,
        /// Columns.
        w: usize,
    },
    /// The image is not the size of the photo the spectrum term was prepared for.
    #[error("image is {h}×{w}; the loss was prepared for {want_h}×{want_w}")]
    WrongSize {
        /// Rows.
        h: usize,
        /// Columns.
        w: usize,
        /// The photo's rows.
        want_h: usize,
        /// The photo's columns.
        want_w: usize,
    },
    /// The image holds NaN or infinite values.
    #[error("image holds non-finite values")]
    NonFinite,
    /// The data length does not match the stated shape.
    #[error("image data holds {len} values, its shape needs {want}")]
    BadLength {
        /// Values present.
        len: usize,
        /// Values the shape needs.
        want: usize,
    },
}

/// The loss value, its two terms and its gradient.
#[derive(Clone, Debug)]
pub struct LossEval<T> {
    /// `TD_WEIGHT · td + L1_WEIGHT · l1`, plus the spectrum term's `w_s · S` when on.
    pub total: T,
    /// The texture descriptor distance.
    pub td: T,
    /// The 32×32 mean absolute difference.
    pub l1: T,
    /// The spectrum term S, unweighted (0 when off).
    pub spectrum: T,
    /// `∂total/∂image`, same shape as the image.
    pub grad: Tensor<T>,
}

/// The capture loss against one target photo, with its buffers.
#[derive(Debug)]
pub struct GramLoss<T> {
    vgg: Arc<Vgg<T>>,
    /// Gram scale times the tap's weight, per tap.
    tap_scales: Vec<T>,
    target_grams: Vec<Vec<T>>,
    target_thumb: Tensor<T>,
    td_weight: f64,
    l1_weight: f64,
    /// The spectrum term and its weight, when on.
    spectrum: Option<(SpectrumLoss, f64)>,
    ws: VggWorkspace<T>,
    pre: Tensor<T>,
    timings: Vec<LayerTiming>,
}

fn check_image<T: Real>(image: &Tensor<T>) -> Result<(), LossError> {
    if image.c != 3 {
        return Err(LossError::NotRgb(image.c));
    }
    if !(MIN_SIDE..=MAX_SIDE).contains(&image.h) || !(MIN_SIDE..=MAX_SIDE).contains(&image.w) {
        return Err(LossError::BadSize {
            h: image.h,
            w: image.w,
        });
    }
    let want = 3 * image.h * image.w;
    if image.data.len() != want {
        return Err(LossError::BadLength {
            len: image.data.len(),
            want,
        });
    }
    if image.data.par_iter().any(|v| !v.is_finite()) {
        return Err(LossError::NonFinite);
    }
    Ok(())
}

impl<T: Real> GramLoss<T> {
    /// Prepares the loss against `target` (3 × h × w in [0, 1]): runs it through the network
    /// once and keeps its Grams and 32×32 thumbnail.
    pub fn new(vgg: impl Into<Arc<Vgg<T>>>, target: &Tensor<T>) -> Result<Self, LossError> {
        Self::with_balance(vgg, target, TAP_BALANCE)
    }

    /// The loss with the taps weighted by `balance` (see [`tap_weights`]; 0 is the paper's).
    pub fn with_balance(
        vgg: impl Into<Arc<Vgg<T>>>,
        target: &Tensor<T>,
        balance: f64,
    ) -> Result<Self, LossError> {
        check_image(target)?;
        let mut me = Self {
            vgg: vgg.into(),
            tap_scales: Vec::new(),
            target_grams: Vec::new(),
            target_thumb: resize::forward(target, THUMB_SIDE),
            td_weight: TD_WEIGHT,
            l1_weight: L1_WEIGHT,
            spectrum: None,
            ws: VggWorkspace::new(),
            pre: Tensor::zeros(0, 0, 0),
            timings: Vec::new(),
        };
        me.features(target);
        let entries: Vec<usize> = (0..me.ws.tap_count())
            .map(|i| me.ws.tap(i).1.0.pow(2))
            .collect();
        let scale = me.vgg.gram_scale();
        me.tap_scales = tap_weights(&entries, balance)
            .into_iter()
            .map(|w| T::c(scale * w))
            .collect();
        me.target_grams = me.grams();
        Ok(me)
    }

    /// The loss a photo term `term` sets against `photo`.
    pub fn for_photo(
        vgg: impl Into<Arc<Vgg<T>>>,
        photo: &Tensor<T>,
        term: PhotoTerm,
    ) -> Result<Self, LossError> {
        Ok(Self::with_balance(vgg, photo, term.tap_balance)?
            .with_spectrum(photo, term.spectrum_weight))
    }

    /// The same loss with other term weights (e.g. a pure Gram loss for guided edits).
    pub fn with_weights(mut self, td_weight: f64, l1_weight: f64) -> Self {
        self.td_weight = td_weight;
        self.l1_weight = l1_weight;
        self
    }

    /// The same loss plus `weight · S`, S the spectrum term against `photo` (the target; see
    /// [`crate::spectrum`]); a weight of 0 leaves it off.
    pub fn with_spectrum(mut self, photo: &Tensor<T>, weight: f64) -> Self {
        self.spectrum = (weight != 0.0).then(|| (SpectrumLoss::new(photo), weight));
        self
    }

    /// Refuses an image the spectrum term was not prepared for.
    fn check_spectrum_size(&self, image: &Tensor<T>) -> Result<(), LossError> {
        match &self.spectrum {
            Some((s, _)) if s.size() != (image.h, image.w) => Err(LossError::WrongSize {
                h: image.h,
                w: image.w,
                want_h: s.size().0,
                want_w: s.size().1,
            }),
            _ => Ok(()),
        }
    }

    /// The network.
    pub fn vgg(&self) -> &Vgg<T> {
        &self.vgg
    }

    /// Per-layer timings of the last evaluation.
    pub fn timings(&self) -> &[LayerTiming] {
        &self.timings
    }

    /// Mutable access to the network buffers (for tuning).
    pub fn workspace_mut(&mut self) -> &mut VggWorkspace<T> {
        &mut self.ws
    }

    /// Preprocesses `image` and runs the network forward.
    fn features(&mut self, image: &Tensor<T>) {
        self.vgg.preprocess().apply(image, &mut self.pre);
        self.vgg.forward(&self.pre, &mut self.ws);
    }

    /// The five Grams of the last forward pass, computed in parallel.
    fn grams(&self) -> Vec<Vec<T>> {
        (0..self.ws.tap_count())
            .into_par_iter()
            .map(|i| {
                let (f, (c, h, w)) = self.ws.tap(i);
                let mut g = vec![T::zero(); c * c];
                gram::forward(f, c, h * w, self.tap_scales[i], &mut g);
                g
            })
            .collect()
    }

    /// The texture distance of the Grams `grams` from the target's (summed in f64).
    fn td_of(&self, grams: &[Vec<T>]) -> f64 {
        let n: usize = grams.iter().map(Vec::len).sum();
        let s: f64 = grams
            .par_iter()
            .zip(&self.target_grams)
            .map(|(g, t)| {
                g.iter()
                    .zip(t)
                    .map(|(a, b)| (*a - *b).abs().f64())
                    .sum::<f64>()
            })
            .collect::<Vec<f64>>()
            .iter()
            .sum();
        s / n.max(1) as f64
    }

    fn l1_of(&self, image: &Tensor<T>) -> (Tensor<T>, T) {
        let thumb = resize::forward(image, THUMB_SIDE);
        let v = l1::forward(&thumb.data, &self.target_thumb.data);
        (thumb, v)
    }

    /// Loss value and terms without the gradient: `(total, td, l1)`.
    pub fn value_only(&mut self, image: &Tensor<T>) -> Result<(T, T, T), LossError> {
        check_image(image)?;
        self.check_spectrum_size(image)?;
        self.features(image);
        let td = self.td_of(&self.grams());
        let (_, l1v) = self.l1_of(image);
        let spectrum = self
            .spectrum
            .as_ref()
            .map_or(0.0, |(s, w)| w * s.value(image));
        let total = self.td_weight * td + self.l1_weight * l1v.f64() + spectrum;
        self.timings = self.ws.timings().to_vec();
        Ok((T::c(total), T::c(td), l1v))
    }

    /// Loss value, terms and `∂L/∂image`.
    pub fn evaluate(&mut self, image: &Tensor<T>) -> Result<LossEval<T>, LossError> {
        check_image(image)?;
        self.check_spectrum_size(image)?;
        self.features(image);
        let t0 = Instant::now();
        let grams = self.grams();
        let td = self.td_of(&grams);
        // ∂(w·TD)/∂G = w · sign(G − G_target) / N, sign(0) = 0.
        let n: usize = grams.iter().map(Vec::len).sum();
        let k = T::c(self.td_weight / n.max(1) as f64);
        let dgrams: Vec<Vec<T>> = grams
            .par_iter()
            .zip(&self.target_grams)
            .map(|(g, t)| {
                g.iter()
                    .zip(t)
                    .map(|(a, b)| {
                        let d = *a - *b;
                        if d > T::zero() {
                            k
                        } else if d < T::zero() {
                            -k
                        } else {
                            T::zero()
                        }
                    })
                    .collect()
            })
            .collect();
        let gram_fwd = t0.elapsed().as_secs_f64();
        let mut gram_bwd = 0.0;
        let vgg = Arc::clone(&self.vgg);
        let scales = &self.tap_scales;
        let grad_pre = vgg.backward(&self.pre, &mut self.ws, |i, f, grad| {
            let t = Instant::now();
            let c = dgrams[i].len().isqrt();
            gram::backward(f, c, f.len() / c.max(1), scales[i], &dgrams[i], grad, true);
            gram_bwd += t.elapsed().as_secs_f64();
        });
        let t1 = Instant::now();
        let mut grad = vgg.preprocess().backward(grad_pre);
        let (thumb, l1v) = self.l1_of(image);
        let mut dthumb = Tensor::zeros(3, THUMB_SIDE, THUMB_SIDE);
        l1::backward(
            &thumb.data,
            &self.target_thumb.data,
            T::c(self.l1_weight),
            &mut dthumb.data,
        );
        let up = resize::adjoint(&dthumb, image.h, image.w);
        grad.data
            .iter_mut()
            .zip(&up.data)
            .for_each(|(g, u)| *g += *u);
        let (spectrum, s_weight) = match &self.spectrum {
            Some((s, w)) => (s.evaluate(image, *w, &mut grad), *w),
            None => (0.0, 0.0),
        };
        let total = self.td_weight * td + self.l1_weight * l1v.f64() + s_weight * spectrum;
        self.timings = self.ws.timings().to_vec();
        let extra = [
            ("gram fwd", gram_fwd),
            ("gram bwd", gram_bwd),
            ("preprocess+l1 bwd", t1.elapsed().as_secs_f64()),
        ];
        self.timings.extend(extra.iter().map(|(n, s)| LayerTiming {
            name: n.to_string(),
            seconds: *s,
            direct_flops: 0.0,
        }));
        Ok(LossEval {
            total: T::c(total),
            td: T::c(td),
            l1: l1v,
            spectrum: T::c(spectrum),
            grad,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_directional, rand_image};
    use crate::vgg::VggArch;

    fn image(h: usize, w: usize, seed: u64) -> Tensor<f64> {
        rand_image(h, w, seed, 0.5)
    }

    #[test]
    fn tap_weights_balance_taps_by_their_entry_counts() {
        // VGG16's taps: 64², 128², 256², 512², 512² entries.
        let e = [64 * 64, 128 * 128, 256 * 256, 512 * 512, 512 * 512];
        let w = tap_weights(&e, CAPTURE_TAP_BALANCE);
        let n: f64 = e.iter().map(|&x| x as f64).sum();
        for (wi, &ei) in w.iter().zip(&e) {
            assert!((wi - (n / (5.0 * ei as f64)).sqrt()).abs() < 1e-12);
        }
        assert!(
            (w[0] - 5.4594).abs() < 1e-3 && (w[4] - 0.6824).abs() < 1e-3,
            "{w:?}"
        );
        // Equal taps keep the paper's weights.
        assert_eq!(tap_weights(&[9, 9, 9], CAPTURE_TAP_BALANCE), vec![1.0; 3]);
        assert_eq!(tap_weights(&e, 0.0), vec![1.0; 5]);
    }

    #[test]
    fn td_is_the_tap_weighted_mean_of_gram_differences() {
        // An independent sum: each tap's |ΔG| (Grams at the weights' plain scale) times its
        // weight, over all entries, against the loss's TD.
        let vgg = Arc::new(Vgg::<f64>::random(VggArch::Vgg16, 3, [2, 4, 4, 4, 4]));
        let (a, b) = (image(32, 32, 1), image(32, 32, 2));
        let grams = |img: &Tensor<f64>| {
            let mut pre = Tensor::zeros(0, 0, 0);
            vgg.preprocess().apply(img, &mut pre);
            let mut ws = VggWorkspace::new();
            vgg.forward(&pre, &mut ws);
            (0..ws.tap_count())
                .map(|i| {
                    let (f, (c, h, w)) = ws.tap(i);
                    let mut g = vec![0.0; c * c];
                    gram::forward(f, c, h * w, vgg.gram_scale(), &mut g);
                    g
                })
                .collect::<Vec<_>>()
        };
        let (ga, gb) = (grams(&a), grams(&b));
        let w = tap_weights(
            &ga.iter().map(Vec::len).collect::<Vec<_>>(),
            CAPTURE_TAP_BALANCE,
        );
        let n: usize = ga.iter().map(Vec::len).sum();
        let want: f64 = ga
            .iter()
            .zip(&gb)
            .zip(&w)
            .map(|((x, y), wt)| wt * x.iter().zip(y).map(|(p, q)| (p - q).abs()).sum::<f64>())
            .sum::<f64>()
            / n as f64;
        let mut loss = GramLoss::with_balance(Arc::clone(&vgg), &b, CAPTURE_TAP_BALANCE).unwrap();
        let (_, td, _) = loss.value_only(&a).unwrap();
        assert!((td - want).abs() <= 1e-12 * want.abs(), "{td} vs {want}");
        assert!(w[0] > 1.0 && w[1] < 1.0, "{w:?}");
    }

    #[test]
    fn loss_gradient_matches_directional_finite_differences() {
        for (arch, pre) in [
            (VggArch::Vgg16, crate::vgg::Preprocess::Torchvision),
            (VggArch::Vgg19, crate::vgg::Preprocess::Caffe),
        ] {
            let scale = if pre == crate::vgg::Preprocess::Caffe {
                3.0e-4
            } else {
                1.0
            };
            let vgg = Vgg::<f64>::random(arch, 7, [4, 8, 8, 8, 8]).with_preprocess(pre, scale);
            let (h, w) = (32, 48);
            let target = image(h, w, 1);
            let x = image(h, w, 2);
            let mut loss = GramLoss::new(vgg, &target).expect("valid target");
            let e = loss.evaluate(&x).expect("valid image");
            assert!((e.total - (e.td + 0.1 * e.l1)).abs() < 1e-12);
            let cell = std::cell::RefCell::new(&mut loss);
            let f = |v: &[f64]| {
                let t = Tensor::from_vec(3, h, w, v.to_vec());
                cell.borrow_mut().value_only(&t).expect("valid").0
            };
            check_directional(&f, &x.data, &e.grad.data, 4, 30, 1e-5);
        }
    }

    #[test]
    fn a_photo_term_with_the_spectrum_adds_it_to_the_total_and_the_gradient() {
        let vgg = Arc::new(Vgg::<f64>::random(VggArch::Vgg16, 10, [4, 8, 8, 8, 8]));
        let (h, w) = (32, 48);
        let (target, x) = (image(h, w, 11), image(h, w, 12));
        let term = PhotoTerm {
            tap_balance: CAPTURE_TAP_BALANCE,
            spectrum_weight: 0.3,
        };
        let mut loss = GramLoss::for_photo(Arc::clone(&vgg), &target, term).expect("valid");
        let e = loss.evaluate(&x).expect("valid image");
        let s = SpectrumLoss::new(&target).value(&x);
        assert!(s > 0.0);
        let rest = e.td + L1_WEIGHT * e.l1;
        assert!((e.total - (rest + 0.3 * s)).abs() < 1e-12 * e.total);
        assert_eq!(loss.value_only(&x).expect("valid").0, e.total);
        let cell = std::cell::RefCell::new(&mut loss);
        let f = |v: &[f64]| {
            let t = Tensor::from_vec(3, h, w, v.to_vec());
            cell.borrow_mut().value_only(&t).expect("valid").0
        };
        check_directional(&f, &x.data, &e.grad.data, 4, 40, 1e-5);
        // The bands are the photo's: another size is refused, not scored against them.
        let mut loss = GramLoss::for_photo(vgg, &target, term).expect("valid");
        assert_eq!(
            loss.evaluate(&image(64, 48, 13)).err(),
            Some(LossError::WrongSize {
                h: 64,
                w: 48,
                want_h: 32,
                want_w: 48
            })
        );
    }

    #[test]
    fn value_only_agrees_with_evaluate_and_the_target_scores_zero() {
        let vgg = Vgg::<f64>::random(VggArch::Vgg16, 8, [4, 8, 8, 8, 8]);
        let target = image(32, 32, 3);
        let mut loss = GramLoss::new(vgg, &target).expect("valid");
        let (t0, td0, l10) = loss.value_only(&target).expect("valid");
        assert_eq!((t0, td0, l10), (0.0, 0.0, 0.0));
        let x = image(32, 32, 4);
        let e = loss.evaluate(&x).expect("valid");
        let (t, td, l1v) = loss.value_only(&x).expect("valid");
        assert!(td > 0.0 && l1v > 0.0);
        assert_eq!((t, td, l1v), (e.total, e.td, e.l1));
    }

    #[test]
    fn images_of_another_size_than_the_target_are_scored() {
        // Grams and thumbnails do not depend on the image size.
        let vgg = Vgg::<f64>::random(VggArch::Vgg16, 9, [4, 8, 8, 8, 8]);
        let target = image(32, 32, 5);
        let mut loss = GramLoss::new(vgg, &target).expect("valid");
        let big = image(64, 96, 6);
        let e = loss.evaluate(&big).expect("sizes may differ");
        assert_eq!((e.grad.h, e.grad.w), (64, 96));
    }

    #[test]
    fn images_the_loss_cannot_score_are_rejected_with_reasons() {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 1, [4, 8, 8, 8, 8]);
        let target: Tensor<f32> = image(32, 32, 7).cast();
        let mut loss = GramLoss::new(vgg, &target).expect("valid");
        assert_eq!(
            loss.evaluate(&Tensor::zeros(1, 32, 32)).err(),
            Some(LossError::NotRgb(1))
        );
        assert_eq!(
            loss.evaluate(&Tensor::zeros(3, 16, 64)).err(),
            Some(LossError::BadSize { h: 16, w: 64 })
        );
        let mut nan = target.clone();
        nan.data[5] = f32::NAN;
        assert_eq!(loss.value_only(&nan).err(), Some(LossError::NonFinite));
        let bad = Tensor {
            c: 3,
            h: 32,
            w: 32,
            data: vec![0.0; 10],
        };
        assert_eq!(
            loss.evaluate(&bad).err(),
            Some(LossError::BadLength {
                len: 10,
                want: 3072
            })
        );
    }

    #[test]
    fn the_loss_is_bitwise_identical_for_any_thread_count() {
        let vgg = std::sync::Arc::new(Vgg::<f32>::random(VggArch::Vgg16, 11, [8, 16, 16, 16, 16]));
        let target: Tensor<f32> = image(128, 96, 12).cast();
        let x: Tensor<f32> = image(128, 96, 13).cast();
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool");
            pool.install(|| {
                let mut loss = GramLoss::new(vgg.clone(), &target).expect("valid");
                loss.evaluate(&x).expect("valid")
            })
        };
        let (a, b) = (run(1), run(3));
        assert_eq!((a.total, a.td, a.l1), (b.total, b.td, b.l1));
        assert!(
            a.grad.data == b.grad.data,
            "gradients differ between 1 and 3 threads"
        );
    }

    #[test]
    fn f32_and_f64_losses_agree() {
        let vgg = Vgg::<f64>::random(VggArch::Vgg16, 10, [8, 16, 16, 16, 16]);
        let target = image(64, 64, 8);
        let x = image(64, 64, 9);
        let mut l64 = GramLoss::new(vgg.clone(), &target).expect("valid");
        let mut l32 = GramLoss::new(vgg.cast::<f32>(), &target.cast()).expect("valid");
        let e64 = l64.evaluate(&x).expect("valid");
        let e32 = l32.evaluate(&x.cast()).expect("valid");
        assert!(
            ((e32.td as f64) - e64.td).abs() < 1e-3 * e64.td,
            "{} vs {}",
            e32.td,
            e64.td
        );
        let g32: Vec<f64> = e32.grad.data.iter().map(|v| *v as f64).collect();
        let err = crate::cpu::testutil::max_rel_err(&g32, &e64.grad.data);
        assert!(err < 1e-2, "gradient relative error {err}");
    }

    /// A photo, square-cropped at its centre and resized to `r × r`, in [0, 1].
    fn photo(path: &std::path::Path, r: u32) -> Option<Tensor<f32>> {
        let img = image::open(path).ok()?.to_rgb8();
        let side = img.width().min(img.height());
        let (x0, y0) = ((img.width() - side) / 2, (img.height() - side) / 2);
        let crop = image::imageops::crop_imm(&img, x0, y0, side, side).to_image();
        let small = image::imageops::resize(&crop, r, r, image::imageops::FilterType::Triangle);
        let n = (r * r) as usize;
        let mut data = vec![0.0f32; 3 * n];
        for (i, p) in small.pixels().enumerate() {
            for c in 0..3 {
                data[c * n + i] = p[c] as f32 / 255.0;
            }
        }
        Some(Tensor::from_vec(3, r as usize, r as usize, data))
    }

    /// With the HED VGG16 and its Gram scale, two different real photos are about 0.004 apart
    /// (SPEC.md); a photo is closer to a shifted crop of itself than to another material.
    /// Skipped unless `SWATCH_VGG_WEIGHTS` names a file and the shared photos (`SWATCH_PHOTOS`,
    /// default `../shared/photos`) are present; fails instead where either is demanded
    /// (`swatch_testkit`: `CI=true`, `SWATCH_REQUIRE=weights,photos`).
    #[test]
    fn real_photos_are_a_few_thousandths_apart_with_the_hed_weights() {
        use swatch_testkit::{Need, unavailable};
        let dir = std::env::var_os("SWATCH_PHOTOS")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| {
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/photos")
            });
        let weights = match std::env::var("SWATCH_VGG_WEIGHTS") {
            Ok(p) if std::path::Path::new(&p).is_file() => Ok(p),
            Ok(p) => Err(format!("SWATCH_VGG_WEIGHTS={p} is not a file")),
            Err(_) => Err(
                "set SWATCH_VGG_WEIGHTS to a file written by scripts/import_hed_weights.py".into(),
            ),
        };
        let photos = match (
            photo(&dir.join("stone/granite_floor.jpg"), 256),
            photo(&dir.join("fabric/jeans.jpg"), 256),
            photo(&dir.join("tiles/bricks10.png"), 256),
        ) {
            (Some(a), Some(b), Some(c)) => Ok((a, b, c)),
            _ => Err(format!("photos not found under {}", dir.display())),
        };
        // Both are reported, so a demanded one fails whatever the other does.
        if let Err(why) = &weights {
            unavailable(Need::Weights, why);
        }
        if let Err(why) = &photos {
            unavailable(Need::Photos, why);
        }
        let (Ok(weights), Ok((a, b, c))) = (weights, photos) else {
            return;
        };
        let vgg = std::sync::Arc::new(Vgg::load_safetensors(&weights).expect("weights load"));
        let mut loss = GramLoss::new(vgg.clone(), &a).expect("valid");
        let (_, td_ab, l1_ab) = loss.value_only(&b).expect("valid");
        let (_, td_ac, _) = loss.value_only(&c).expect("valid");
        // The same granite, cropped from the photo's other corner at the same scale.
        let a2 = {
            let img = image::open(dir.join("stone/granite_floor.jpg"))
                .expect("read")
                .to_rgb8();
            let side = img.width().min(img.height()) / 2;
            let crop = image::imageops::crop_imm(
                &img,
                img.width() - side,
                img.height() - side,
                side,
                side,
            )
            .to_image();
            let tmp =
                std::env::temp_dir().join(format!("swatch-granite-{}.png", std::process::id()));
            crop.save(&tmp).expect("write");
            let t = photo(&tmp, 256).expect("read back");
            let _ = std::fs::remove_file(&tmp);
            t
        };
        let (_, td_aa, _) = loss.value_only(&a2).expect("valid");
        eprintln!(
            "TD granite-jeans {td_ab:.5} granite-bricks {td_ac:.5} granite-granite crop {td_aa:.5}; L1 {l1_ab:.4}"
        );
        for td in [td_ab, td_ac] {
            assert!(
                (4e-4..4e-2).contains(&td),
                "TD {td} is not of the order of 0.004"
            );
        }
        assert!(
            td_aa < td_ab.min(td_ac),
            "a crop of the same stone should be closest: {td_aa}"
        );
        // The gradient at a real photo is finite and not zero.
        let e = loss.evaluate(&b).expect("valid");
        assert!(e.grad.data.iter().all(|g| g.is_finite()));
        assert!(e.grad.data.iter().any(|g| *g != 0.0));
    }
}
