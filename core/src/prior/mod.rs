//! The prior M_θ: `P1 · LReLU · C1 · LReLU · P2 · LReLU · C2 · LReLU · P3 · sigmoid`, with
//! `P` 1×1 convolutions and `C` depth-wise circular convolutions (SPEC.md, "The prior").
//!
//! Weights live in one flat vector in [`Layout`] order (each layer's weight, then its bias,
//! as PyTorch lists them), so that Adam, the blob and the engines all see the same thing.

pub mod activation;
pub mod depthwise;
pub mod lanes;
pub mod pointwise;

use std::ops::Range;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::{Architecture, Real, Tensor};

/// Where each layer's weights sit in the flat weight vector.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    /// P1 weight (`C × N`) and bias.
    pub p1: (Range<usize>, Range<usize>),
    /// C1 kernels (`C × k × k`) and bias.
    pub c1: (Range<usize>, Range<usize>),
    /// P2 weight (`C × C`) and bias.
    pub p2: (Range<usize>, Range<usize>),
    /// C2 kernels and bias.
    pub c2: (Range<usize>, Range<usize>),
    /// P3 weight (`5 × C`) and bias.
    pub p3: (Range<usize>, Range<usize>),
}

impl Layout {
    /// The layout of `arch`.
    pub fn new(arch: &Architecture) -> Self {
        let (n, c, k) = (
            arch.inputs as usize,
            arch.channels as usize,
            arch.kernel as usize,
        );
        let o = Architecture::OUTPUTS;
        let mut at = 0;
        let mut take = |len: usize| {
            let r = at..at + len;
            at += len;
            r
        };
        let p1 = (take(c * n), take(c));
        let c1 = (take(c * k * k), take(c));
        let p2 = (take(c * c), take(c));
        let c2 = (take(c * k * k), take(c));
        let p3 = (take(o * c), take(o));
        Self { p1, c1, p2, c2, p3 }
    }

    /// Total weight count.
    pub fn len(&self) -> usize {
        self.p3.1.end
    }

    /// Never true for a real architecture; present for API completeness.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Xavier-uniform weights (fans counted as PyTorch counts them) and N(0, 0.02) biases,
/// from `seed`: the same seed gives the same weights on every machine.
pub fn init_weights(arch: &Architecture, seed: u64) -> Vec<f32> {
    let (n, c, k) = (
        arch.inputs as usize,
        arch.channels as usize,
        arch.kernel as usize,
    );
    let o = Architecture::OUTPUTS;
    let layout = Layout::new(arch);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut w = vec![0.0f32; layout.len()];
    let bias = Normal::new(0.0f32, 0.02).unwrap_or_else(|_| unreachable!("constant parameters"));
    // (weights, bias, fan_in, fan_out); a depth-wise kernel has fan_in k², fan_out C·k².
    let layers = [
        (&layout.p1, n, c),
        (&layout.c1, k * k, c * k * k),
        (&layout.p2, c, c),
        (&layout.c2, k * k, c * k * k),
        (&layout.p3, c, o),
    ];
    for ((wr, br), fan_in, fan_out) in layers {
        let bound = (6.0 / (fan_in + fan_out) as f64).sqrt() as f32;
        for v in &mut w[wr.clone()] {
            *v = rng.random_range(-bound..bound);
        }
        for v in &mut w[br.clone()] {
            *v = bias.sample(&mut rng);
        }
    }
    w
}

/// Everything the backward pass needs from a forward pass.
#[derive(Clone, Debug)]
pub struct Forward<T> {
    /// The inputs (N × R × R).
    pub inputs: Tensor<T>,
    /// Post-activation outputs of the four hidden layers, each `C × R × R`.
    pub hidden: [Vec<T>; 4],
    /// The maps: height, albedo RGB, roughness (5 × R × R), in (0, 1).
    pub maps: Tensor<T>,
}

/// Runs the prior on `inputs` (N × R × R). Panics if the inputs do not match `arch`
/// (an internal invariant: callers build inputs from the same material).
pub fn forward<T: Real>(arch: &Architecture, weights: &[T], inputs: &Tensor<T>) -> Forward<T> {
    let l = Layout::new(arch);
    let (n, c, k) = (
        arch.inputs as usize,
        arch.channels as usize,
        arch.kernel as usize,
    );
    assert_eq!(inputs.c, n, "input count does not match the architecture");
    assert_eq!(
        weights.len(),
        l.len(),
        "weight count does not match the architecture"
    );
    let (h, w) = (inputs.h, inputs.w);
    let ws = |r: &Range<usize>| &weights[r.clone()];

    let mut a1 = pointwise::forward(&inputs.data, n, ws(&l.p1.0), ws(&l.p1.1), c);
    activation::leaky_relu(&mut a1);
    let mut a2 = depthwise::forward(&a1, c, h, w, ws(&l.c1.0), k, ws(&l.c1.1));
    activation::leaky_relu(&mut a2);
    let mut a3 = pointwise::forward(&a2, c, ws(&l.p2.0), ws(&l.p2.1), c);
    activation::leaky_relu(&mut a3);
    let mut a4 = depthwise::forward(&a3, c, h, w, ws(&l.c2.0), k, ws(&l.c2.1));
    activation::leaky_relu(&mut a4);
    let o = Architecture::OUTPUTS;
    let mut out = pointwise::forward(&a4, c, ws(&l.p3.0), ws(&l.p3.1), o);
    activation::sigmoid(&mut out);
    Forward {
        inputs: inputs.clone(),
        hidden: [a1, a2, a3, a4],
        maps: Tensor::from_vec(o, h, w, out),
    }
}

/// Gradient of the loss w.r.t. the weights, given `d_maps = ∂L/∂maps`.
pub fn backward<T: Real>(
    arch: &Architecture,
    weights: &[T],
    fwd: &Forward<T>,
    d_maps: &Tensor<T>,
) -> Vec<T> {
    let l = Layout::new(arch);
    let (n, c, k) = (
        arch.inputs as usize,
        arch.channels as usize,
        arch.kernel as usize,
    );
    let o = Architecture::OUTPUTS;
    let (h, w) = (fwd.maps.h, fwd.maps.w);
    let ws = |r: &Range<usize>| &weights[r.clone()];
    let [a1, a2, a3, a4] = &fwd.hidden;
    let mut grad = vec![T::zero(); l.len()];
    let mut put = |r: &(Range<usize>, Range<usize>), dw: &[T], db: &[T]| {
        grad[r.0.clone()].copy_from_slice(dw);
        grad[r.1.clone()].copy_from_slice(db);
    };

    let mut g = d_maps.data.clone();
    activation::sigmoid_backward(&fwd.maps.data, &mut g);
    let p3 = pointwise::backward(a4, c, ws(&l.p3.0), o, &g, true);
    put(&l.p3, &p3.dw, &p3.db);
    let mut g = p3.dx;
    activation::leaky_relu_backward(a4, &mut g);
    let c2 = depthwise::backward(a3, c, h, w, ws(&l.c2.0), k, &g);
    put(&l.c2, &c2.dk, &c2.db);
    let mut g = c2.dx;
    activation::leaky_relu_backward(a3, &mut g);
    let p2 = pointwise::backward(a2, c, ws(&l.p2.0), c, &g, true);
    put(&l.p2, &p2.dw, &p2.db);
    let mut g = p2.dx;
    activation::leaky_relu_backward(a2, &mut g);
    let c1 = depthwise::backward(a1, c, h, w, ws(&l.c1.0), k, &g);
    put(&l.c1, &c1.dk, &c1.db);
    let mut g = c1.dx;
    activation::leaky_relu_backward(a1, &mut g);
    let p1 = pointwise::backward(&fwd.inputs.data, n, ws(&l.p1.0), c, &g, false);
    put(&l.p1, &p1.dw, &p1.db);
    grad
}

#[cfg(test)]
mod tests;
