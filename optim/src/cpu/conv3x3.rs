//! 3×3 convolution, stride 1, zero padding 1, with bias: forward and input gradient.
//!
//! Forward: `y[k][p] = b[k] + Σ_c Σ_{r,s ∈ 0..3} W[k][c][r][s] · x[c][p + (r−1, s−1)]`
//! (x is zero outside the image).
//!
//! Input gradient: `∂L/∂x[c][q] = Σ_k Σ_{r,s} W[k][c][r][s] · ∂L/∂y[k][q − (r−1, s−1)]`,
//! which is the same kind of convolution of `∂L/∂y` with the filters rotated by 180°
//! (`r, s → 2 − r, 2 − s`) and input and output channels swapped. The network is frozen, so
//! there is no weight gradient.
//!
//! [`Conv3x3`] runs both through Winograd tiles ([`super::winograd`]) with the filter
//! transforms cached on first use; [`direct_forward`] and [`direct_input_grad`] are the slow
//! plain loops the fast path is tested against.

use std::sync::OnceLock;

use swatch_core::{Real, Tensor};

use super::winograd::{self, Epilogue, Filters, Scratch, WinogradKind};

/// One frozen 3×3 convolution layer with its cached Winograd filter transforms.
#[derive(Clone, Debug)]
pub struct Conv3x3<T> {
    cin: usize,
    cout: usize,
    /// `[cout][cin][3][3]`.
    weight: Vec<T>,
    /// `[cout]`.
    bias: Vec<T>,
    /// Forward and input-gradient filters for F2 and F4, transformed on first use.
    cache: [OnceLock<Filters<T>>; 4],
}

impl<T: Real> Conv3x3<T> {
    /// A layer from its weights (`[cout][cin][3][3]`) and biases (`[cout]`).
    ///
    /// Returns `None` when the lengths do not match the channel counts.
    pub fn new(cin: usize, cout: usize, weight: Vec<T>, bias: Vec<T>) -> Option<Self> {
        if weight.len() != cout * cin * 9 || bias.len() != cout {
            return None;
        }
        Some(Self { cin, cout, weight, bias, cache: Default::default() })
    }

    /// Input channels.
    pub fn cin(&self) -> usize {
        self.cin
    }

    /// Output channels.
    pub fn cout(&self) -> usize {
        self.cout
    }

    /// The filters, `[cout][cin][3][3]`.
    pub fn weight(&self) -> &[T] {
        &self.weight
    }

    /// The biases, `[cout]`.
    pub fn bias(&self) -> &[T] {
        &self.bias
    }

    /// The same layer in another scalar type (caches are rebuilt lazily).
    pub fn cast<U: Real>(&self) -> Conv3x3<U> {
        Conv3x3 {
            cin: self.cin,
            cout: self.cout,
            weight: self.weight.iter().map(|v| U::c(v.f64())).collect(),
            bias: self.bias.iter().map(|v| U::c(v.f64())).collect(),
            cache: Default::default(),
        }
    }

    /// The transformed filters of one direction and tile kind, built once.
    pub fn filters(&self, kind: WinogradKind, input_gradient: bool) -> &Filters<T> {
        let slot = match (kind, input_gradient) {
            (WinogradKind::F2, false) => 0,
            (WinogradKind::F2, true) => 1,
            (WinogradKind::F4, false) => 2,
            (WinogradKind::F4, true) => 3,
        };
        self.cache[slot].get_or_init(|| {
            if input_gradient {
                Filters::input_gradient(kind, &self.weight, self.cout, self.cin)
            } else {
                Filters::forward(kind, &self.weight, self.cout, self.cin)
            }
        })
    }

    /// Forward pass on `x` (`cin × h × w`) into `out` (`cout × h × w`), adding the bias and,
    /// when `relu`, applying ReLU.
    #[allow(clippy::too_many_arguments)]
    pub fn forward(
        &self,
        kind: WinogradKind,
        x: &[T],
        h: usize,
        w: usize,
        out: &mut [T],
        relu: bool,
        scratch: &mut Scratch<T>,
    ) {
        let epi = if relu { Epilogue::BiasRelu(&self.bias) } else { Epilogue::Bias(&self.bias) };
        winograd::conv(x, h, w, self.filters(kind, false), out, epi, scratch);
    }

    /// Input gradient: `dy` (`cout × h × w`) to `dx` (`cin × h × w`). When `relu_of` is the
    /// activation that fed this layer through a ReLU, `dx` is multiplied by `[relu_of > 0]`,
    /// giving the gradient before that ReLU.
    #[allow(clippy::too_many_arguments)]
    pub fn input_grad(
        &self,
        kind: WinogradKind,
        dy: &[T],
        h: usize,
        w: usize,
        dx: &mut [T],
        relu_of: Option<&[T]>,
        scratch: &mut Scratch<T>,
    ) {
        let epi = match relu_of {
            Some(a) => Epilogue::ReluMask(a),
            None => Epilogue::Plain,
        };
        winograd::conv(dy, h, w, self.filters(kind, true), dx, epi, scratch);
    }

    /// Multiply-adds of one direct forward pass at `h × w`.
    pub fn macs(&self, h: usize, w: usize) -> f64 {
        (self.cin * self.cout * 9 * h * w) as f64
    }
}

/// The tile kind the fast path uses at a given feature-map size: F(4×4) where the map is large
/// enough that its 4× saving is not eaten by tile padding and by the larger filter transforms.
pub fn kind_for(h: usize, w: usize) -> WinogradKind {
    if h.min(w) >= 32 { WinogradKind::F4 } else { WinogradKind::F2 }
}

/// Slow direct forward convolution (plain loops), the reference for tests.
pub fn direct_forward<T: Real>(x: &Tensor<T>, weight: &[T], bias: &[T], cout: usize) -> Tensor<T> {
    let (cin, h, w) = (x.c, x.h, x.w);
    assert_eq!(weight.len(), cout * cin * 9);
    assert_eq!(bias.len(), cout);
    let mut y = Tensor::zeros(cout, h, w);
    for k in 0..cout {
        for i in 0..h {
            for j in 0..w {
                let mut s = bias[k];
                for c in 0..cin {
                    for r in 0..3 {
                        for q in 0..3 {
                            let (yy, xx) = (i as isize + r as isize - 1, j as isize + q as isize - 1);
                            if yy >= 0 && xx >= 0 && (yy as usize) < h && (xx as usize) < w {
                                s += weight[((k * cin + c) * 3 + r) * 3 + q] * x.at(c, yy as usize, xx as usize);
                            }
                        }
                    }
                }
                y.data[(k * h + i) * w + j] = s;
            }
        }
    }
    y
}

/// Slow direct input gradient (plain loops, written as the transpose of [`direct_forward`]).
pub fn direct_input_grad<T: Real>(dy: &Tensor<T>, weight: &[T], cin: usize) -> Tensor<T> {
    let (cout, h, w) = (dy.c, dy.h, dy.w);
    assert_eq!(weight.len(), cout * cin * 9);
    let mut dx = Tensor::zeros(cin, h, w);
    for k in 0..cout {
        for i in 0..h {
            for j in 0..w {
                let g = dy.at(k, i, j);
                for c in 0..cin {
                    for r in 0..3 {
                        for q in 0..3 {
                            let (yy, xx) = (i as isize + r as isize - 1, j as isize + q as isize - 1);
                            if yy >= 0 && xx >= 0 && (yy as usize) < h && (xx as usize) < w {
                                dx.data[(c * h + yy as usize) * w + xx as usize] +=
                                    weight[((k * cin + c) * 3 + r) * 3 + q] * g;
                            }
                        }
                    }
                }
            }
        }
    }
    dx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{dot, max_rel_err, rand_tensor, rand_vec};

    fn layer(cin: usize, cout: usize, seed: u64) -> Conv3x3<f64> {
        let w = rand_vec(cout * cin * 9, seed, 0.5);
        let b = rand_vec(cout, seed + 1, 0.5);
        Conv3x3::new(cin, cout, w, b).expect("shapes match")
    }

    #[test]
    fn direct_input_grad_is_the_adjoint_of_direct_forward() {
        // <dy, conv(x) − b> = <conv_inputgrad(dy), x> for a linear map.
        let (cin, cout, h, w) = (3, 4, 7, 5);
        let l = layer(cin, cout, 1);
        let x = rand_tensor(cin, h, w, 2);
        let dy = rand_tensor(cout, h, w, 3);
        let zero = vec![0.0; cout];
        let y = direct_forward(&x, l.weight(), &zero, cout);
        let dx = direct_input_grad(&dy, l.weight(), cin);
        let (a, b) = (dot(&dy.data, &y.data), dot(&dx.data, &x.data));
        assert!((a - b).abs() < 1e-10 * a.abs().max(1.0), "{a} vs {b}");
    }

    #[test]
    fn direct_input_grad_matches_central_finite_differences() {
        let (cin, cout, h, w) = (2, 3, 5, 4);
        let l = layer(cin, cout, 4);
        let x = rand_tensor(cin, h, w, 5);
        let dy = rand_tensor(cout, h, w, 6);
        let f = |x: &Tensor<f64>| dot(&dy.data, &direct_forward(x, l.weight(), l.bias(), cout).data);
        let dx = direct_input_grad(&dy, l.weight(), cin);
        let eps = 1e-6;
        for i in 0..x.data.len() {
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp.data[i] += eps;
            xm.data[i] -= eps;
            let fd = (f(&xp) - f(&xm)) / (2.0 * eps);
            assert!((fd - dx.data[i]).abs() <= 1e-5 * fd.abs().max(1.0), "entry {i}: {fd} vs {}", dx.data[i]);
        }
    }

    fn check_winograd_matches_direct(kind: WinogradKind, cin: usize, cout: usize, h: usize, w: usize, threads: usize) {
        let l = layer(cin, cout, 7);
        let x = rand_tensor(cin, h, w, 8);
        let dy = rand_tensor(cout, h, w, 9);
        let want = direct_forward(&x, l.weight(), l.bias(), cout);
        let want_dx = direct_input_grad(&dy, l.weight(), cin);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            for chunk in [None, Some(1), Some(5)] {
                let mut s = Scratch::new();
                s.set_chunk_tiles(chunk);
                let mut y = vec![0.0; cout * h * w];
                l.forward(kind, &x.data, h, w, &mut y, false, &mut s);
                let e = max_rel_err(&y, &want.data);
                assert!(e < 1e-10, "{kind:?} forward {cin}->{cout} {h}x{w} chunk {chunk:?}: {e}");
                let mut dx = vec![0.0; cin * h * w];
                l.input_grad(kind, &dy.data, h, w, &mut dx, None, &mut s);
                let e = max_rel_err(&dx, &want_dx.data);
                assert!(e < 1e-10, "{kind:?} input grad {h}x{w} chunk {chunk:?}: {e}");
            }
        });
    }

    #[test]
    fn winograd_f2_matches_direct_convolution_in_f64() {
        for (h, w) in [(8, 8), (7, 5), (1, 1), (3, 10)] {
            for threads in [1, 2, 3] {
                check_winograd_matches_direct(WinogradKind::F2, 3, 5, h, w, threads);
            }
        }
    }

    #[test]
    fn winograd_f4_matches_direct_convolution_in_f64() {
        for (h, w) in [(8, 8), (9, 6), (1, 2), (13, 4)] {
            for threads in [1, 2, 3] {
                check_winograd_matches_direct(WinogradKind::F4, 4, 3, h, w, threads);
            }
        }
    }

    #[test]
    fn fused_relu_epilogues_equal_separate_relu_and_mask() {
        let (cin, cout, h, w) = (3, 4, 9, 7);
        let l = layer(cin, cout, 10);
        let x = rand_tensor(cin, h, w, 11);
        let mut s = Scratch::new();
        for kind in [WinogradKind::F2, WinogradKind::F4] {
            let mut lin = vec![0.0; cout * h * w];
            let mut act = vec![0.0; cout * h * w];
            l.forward(kind, &x.data, h, w, &mut lin, false, &mut s);
            l.forward(kind, &x.data, h, w, &mut act, true, &mut s);
            for (a, b) in act.iter().zip(&lin) {
                assert_eq!(*a, b.max(0.0));
            }
            // Backward of a layer fed through a ReLU of `mask`: plain gradient times [mask > 0].
            let dy = rand_tensor(cout, h, w, 12);
            let mask = rand_tensor(cin, h, w, 13);
            let mut plain = vec![0.0; cin * h * w];
            let mut masked = vec![0.0; cin * h * w];
            l.input_grad(kind, &dy.data, h, w, &mut plain, None, &mut s);
            l.input_grad(kind, &dy.data, h, w, &mut masked, Some(&mask.data), &mut s);
            for ((m, p), a) in masked.iter().zip(&plain).zip(&mask.data) {
                assert_eq!(*m, if *a > 0.0 { *p } else { 0.0 });
            }
        }
    }

    #[test]
    fn winograd_in_f32_stays_within_1e_4_of_the_direct_convolution() {
        // VGG-like magnitudes: 64 channels, He-scaled weights, inputs in [0, 1].
        let (cin, cout, h, w) = (64, 32, 20, 20);
        let bound = (6.0 / (cin as f64 * 9.0)).sqrt();
        let l64 = Conv3x3::new(cin, cout, rand_vec(cout * cin * 9, 14, bound), rand_vec(cout, 15, 0.1)).expect("shapes");
        let x64 = rand_tensor::<f64>(cin, h, w, 16).data.iter().map(|v| 0.5 + 0.5 * v).collect::<Vec<_>>();
        let x64 = Tensor::from_vec(cin, h, w, x64);
        let want = direct_forward(&x64, l64.weight(), l64.bias(), cout);
        let l32: Conv3x3<f32> = l64.cast();
        let x32: Tensor<f32> = x64.cast();
        let mut s = Scratch::new();
        for kind in [WinogradKind::F2, WinogradKind::F4] {
            let mut y = vec![0.0f32; cout * h * w];
            l32.forward(kind, &x32.data, h, w, &mut y, false, &mut s);
            let y: Vec<f64> = y.iter().map(|v| *v as f64).collect();
            let e = max_rel_err(&y, &want.data);
            assert!(e < 1e-4, "{kind:?} f32 relative error {e}");
        }
    }
}
