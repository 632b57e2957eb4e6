//! The frozen VGG feature extractor of the texture loss: 3×3 convolutions with ReLU, average
//! pooling (instead of VGG's max pooling) after each of the five blocks, and the five pooling
//! outputs as taps.
//!
//! [`Vgg::forward`] runs an already preprocessed image through the network, keeping every
//! activation in a reusable [`VggWorkspace`]; [`Vgg::backward`] then takes gradients at the
//! five taps back to the input. Convolutions run through Winograd tiles (F(4×4, 3×3) on maps
//! of 32 pixels and more, F(2×2, 3×3) below), with the filter transforms cached in the layers.

mod weights;

use std::time::Instant;

use rand::{Rng, SeedableRng, rngs::StdRng};
use swatch_core::{Real, Tensor};

pub use weights::{MAX_WEIGHTS_BYTES, WeightsError};

use crate::cpu::avgpool;
use crate::cpu::conv3x3::{Conv3x3, kind_for};
use crate::cpu::winograd::Scratch;

/// Which VGG: the layer lists of torchvision's `vgg16` and `vgg19` `features`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VggArch {
    /// 13 convolutions in blocks of 2, 2, 3, 3, 3.
    Vgg16,
    /// 16 convolutions in blocks of 2, 2, 4, 4, 4.
    Vgg19,
}

impl VggArch {
    /// ImageNet VGG channel widths of the five blocks.
    pub const IMAGENET_WIDTHS: [usize; 5] = [64, 128, 256, 512, 512];

    /// Convolutions per block.
    pub fn block_sizes(self) -> [usize; 5] {
        match self {
            Self::Vgg16 => [2, 2, 3, 3, 3],
            Self::Vgg19 => [2, 2, 4, 4, 4],
        }
    }

    /// Indices of the convolutions in torchvision's `features` sequence (each convolution is
    /// followed by a ReLU, each block by a pooling layer).
    pub fn conv_indices(self) -> Vec<usize> {
        let mut out = Vec::new();
        let mut i = 0;
        for n in self.block_sizes() {
            for _ in 0..n {
                out.push(i);
                i += 2;
            }
            i += 1;
        }
        out
    }

    /// The metadata name, `vgg16` or `vgg19`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Vgg16 => "vgg16",
            Self::Vgg19 => "vgg19",
        }
    }

    /// Parses a metadata name.
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "vgg16" => Some(Self::Vgg16),
            "vgg19" => Some(Self::Vgg19),
            _ => None,
        }
    }
}

/// How an image in [0, 1] (RGB) is turned into the network's input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preprocess {
    /// `(x − mean) / std` per RGB channel, ImageNet statistics (torchvision models).
    Torchvision,
    /// BGR order, `255·x − mean` with the Caffe VGG means (HED and other Caffe ports).
    Caffe,
}

impl Preprocess {
    /// ImageNet mean, RGB.
    pub const TORCHVISION_MEAN: [f64; 3] = [0.485, 0.456, 0.406];
    /// ImageNet standard deviation, RGB.
    pub const TORCHVISION_STD: [f64; 3] = [0.229, 0.224, 0.225];
    /// Caffe VGG pixel means on a 0–255 scale, BGR.
    pub const CAFFE_MEAN_BGR: [f64; 3] = [104.00699, 116.66877, 122.67892];

    /// Parses a metadata name.
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "torchvision" => Some(Self::Torchvision),
            "caffe" => Some(Self::Caffe),
            _ => None,
        }
    }

    /// The metadata name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Torchvision => "torchvision",
            Self::Caffe => "caffe",
        }
    }

    /// Network channel `k` is `scale · image[source] + offset`: `(source, scale, offset)`.
    fn affine(self, k: usize) -> (usize, f64, f64) {
        match self {
            Self::Torchvision => {
                let s = Self::TORCHVISION_STD[k];
                (k, 1.0 / s, -Self::TORCHVISION_MEAN[k] / s)
            }
            Self::Caffe => (2 - k, 255.0, -Self::CAFFE_MEAN_BGR[k]),
        }
    }

    /// Writes the network input for a 3-channel image into `out` (resized as needed).
    pub fn apply<T: Real>(self, image: &Tensor<T>, out: &mut Tensor<T>) {
        assert_eq!(image.c, 3, "preprocessing needs an RGB image");
        out.c = 3;
        out.h = image.h;
        out.w = image.w;
        out.data.resize(image.data.len(), T::zero());
        for k in 0..3 {
            let (src, a, b) = self.affine(k);
            let (a, b) = (T::c(a), T::c(b));
            let n = image.plane_len();
            let s = &image.data[src * n..(src + 1) * n];
            out.data[k * n..(k + 1) * n].iter_mut().zip(s).for_each(|(o, x)| *o = a * *x + b);
        }
    }

    /// The backward of [`Preprocess::apply`]: `∂L/∂image[source] = scale · ∂L/∂input[k]`.
    pub fn backward<T: Real>(self, grad_input: &Tensor<T>) -> Tensor<T> {
        assert_eq!(grad_input.c, 3, "preprocessing gradient needs 3 channels");
        let mut g = Tensor::zeros(3, grad_input.h, grad_input.w);
        let n = g.plane_len();
        for k in 0..3 {
            let (src, a, _) = self.affine(k);
            let a = T::c(a);
            g.data[src * n..(src + 1) * n]
                .iter_mut()
                .zip(grad_input.plane(k))
                .for_each(|(o, d)| *o = a * *d);
        }
        g
    }
}

/// A frozen VGG feature extractor with average pooling.
#[derive(Clone, Debug)]
pub struct Vgg<T> {
    arch: VggArch,
    preprocess: Preprocess,
    gram_scale: f64,
    convs: Vec<Conv3x3<T>>,
}

/// Time and work of one layer in the last forward or backward pass.
#[derive(Clone, Debug, PartialEq)]
pub struct LayerTiming {
    /// Layer name, e.g. `conv3_2 fwd` or `pool2 bwd`.
    pub name: String,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Floating-point operations a direct convolution would need (0 for other layers).
    pub direct_flops: f64,
}

/// One step of the network: a convolution (with its ReLU) or a block's pooling.
#[derive(Clone, Copy, Debug)]
enum Node {
    Conv { layer: usize, block: usize, index: usize },
    Pool { block: usize },
}

/// Activations and buffers of one network evaluation, reused across calls.
#[derive(Debug)]
pub struct VggWorkspace<T> {
    /// Output of every node (post-ReLU for convolutions), in network order.
    fmaps: Vec<Vec<T>>,
    /// `(channels, h, w)` of every node output.
    shapes: Vec<(usize, usize, usize)>,
    /// Node index of each tap.
    taps: Vec<usize>,
    grad_a: Vec<T>,
    grad_b: Vec<T>,
    grad_input: Tensor<T>,
    scratch: Scratch<T>,
    timings: Vec<LayerTiming>,
}

impl<T: Real> Default for VggWorkspace<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real> VggWorkspace<T> {
    /// Empty buffers; they grow on first use.
    pub fn new() -> Self {
        Self {
            fmaps: Vec::new(),
            shapes: Vec::new(),
            taps: Vec::new(),
            grad_a: Vec::new(),
            grad_b: Vec::new(),
            grad_input: Tensor::zeros(0, 0, 0),
            scratch: Scratch::new(),
            timings: Vec::new(),
        }
    }

    /// Number of taps filled by the last forward pass (5 after any pass).
    pub fn tap_count(&self) -> usize {
        self.taps.len()
    }

    /// Tap `i` (0-based pooling output) of the last forward pass: its values
    /// (`channels × h × w`) and `(channels, h, w)`.
    pub fn tap(&self, i: usize) -> (&[T], (usize, usize, usize)) {
        let n = self.taps[i];
        (&self.fmaps[n], self.shapes[n])
    }

    /// Per-layer timings of the last forward and backward passes.
    pub fn timings(&self) -> &[LayerTiming] {
        &self.timings
    }

    /// Mutable access to the convolution scratch (for tuning its chunk size).
    pub fn scratch_mut(&mut self) -> &mut Scratch<T> {
        &mut self.scratch
    }
}

impl<T: Real> Vgg<T> {
    /// Assembles a network without checking that the layers chain (the loaders check).
    pub(crate) fn from_parts(arch: VggArch, preprocess: Preprocess, gram_scale: f64, convs: Vec<Conv3x3<T>>) -> Self {
        Self { arch, preprocess, gram_scale, convs }
    }

    /// A network of random He-uniform filters (`U(±√(6 / 9·cin))`, so activations keep their
    /// scale through the ReLUs) and small random biases, with `widths[b]` channels in block
    /// `b`. For timing without ImageNet weights and for tests (with narrow widths).
    /// Preprocessing is torchvision's and the Gram scale 1.
    pub fn random(arch: VggArch, seed: u64, widths: [usize; 5]) -> Self {
        let mut rng = StdRng::seed_from_u64(seed);
        let mut convs = Vec::new();
        let mut cin = 3;
        for (b, n) in arch.block_sizes().into_iter().enumerate() {
            let cout = widths[b].max(1);
            for _ in 0..n {
                let bound = (6.0 / (9.0 * cin as f64)).sqrt();
                let w = (0..cout * cin * 9).map(|_| T::c(rng.random_range(-bound..=bound))).collect();
                let bias = (0..cout).map(|_| T::c(rng.random_range(-0.05..=0.05))).collect();
                convs.push(Conv3x3::new(cin, cout, w, bias).expect("lengths are built from the shape"));
                cin = cout;
            }
        }
        Self { arch, preprocess: Preprocess::Torchvision, gram_scale: 1.0, convs }
    }

    /// The same network in another scalar type (e.g. f64 for gradient checks).
    pub fn cast<U: Real>(&self) -> Vgg<U> {
        Vgg {
            arch: self.arch,
            preprocess: self.preprocess,
            gram_scale: self.gram_scale,
            convs: self.convs.iter().map(|c| c.cast()).collect(),
        }
    }

    /// The same network with another preprocessing and Gram scale.
    pub fn with_preprocess(mut self, preprocess: Preprocess, gram_scale: f64) -> Self {
        self.preprocess = preprocess;
        self.gram_scale = gram_scale;
        self
    }

    /// The architecture.
    pub fn arch(&self) -> VggArch {
        self.arch
    }

    /// The input preprocessing these weights expect.
    pub fn preprocess(&self) -> Preprocess {
        self.preprocess
    }

    /// The factor every Gram matrix is multiplied by.
    pub fn gram_scale(&self) -> f64 {
        self.gram_scale
    }

    /// The convolutions in network order.
    pub fn convs(&self) -> &[Conv3x3<T>] {
        &self.convs
    }

    /// The network as a list of nodes.
    fn nodes(&self) -> Vec<Node> {
        let mut out = Vec::new();
        let mut layer = 0;
        for (block, n) in self.arch.block_sizes().into_iter().enumerate() {
            for index in 0..n {
                out.push(Node::Conv { layer, block, index });
                layer += 1;
            }
            out.push(Node::Pool { block });
        }
        out
    }

    /// Direct-convolution FLOPs of one forward pass at `h × w` (the backward is the same).
    pub fn forward_flops(&self, h: usize, w: usize) -> f64 {
        let (mut h, mut w) = (h, w);
        let mut f = 0.0;
        for node in self.nodes() {
            match node {
                Node::Conv { layer, .. } => f += 2.0 * self.convs[layer].macs(h, w),
                Node::Pool { .. } => (h, w) = (avgpool::out_size(h), avgpool::out_size(w)),
            }
        }
        f
    }

    /// Runs a preprocessed input (`3 × h × w`) through the network, keeping every activation
    /// in `ws`; the five pooling outputs are then [`VggWorkspace::tap`]s.
    pub fn forward(&self, x: &Tensor<T>, ws: &mut VggWorkspace<T>) {
        assert_eq!(x.c, 3, "VGG input must have 3 channels");
        let nodes = self.nodes();
        ws.timings.clear();
        ws.fmaps.resize_with(nodes.len(), Vec::new);
        ws.shapes.clear();
        ws.taps.clear();
        let (mut c, mut h, mut w) = (x.c, x.h, x.w);
        for (i, node) in nodes.iter().enumerate() {
            let t0 = Instant::now();
            let (before, after) = ws.fmaps.split_at_mut(i);
            let input: &[T] = if i == 0 { &x.data } else { &before[i - 1] };
            let out = &mut after[0];
            let (name, flops) = match *node {
                Node::Conv { layer, block, index } => {
                    let conv = &self.convs[layer];
                    assert_eq!(conv.cin(), c, "VGG layers do not chain");
                    c = conv.cout();
                    out.resize(c * h * w, T::zero());
                    conv.forward(kind_for(h, w), input, h, w, out, true, &mut ws.scratch);
                    (format!("conv{}_{} fwd", block + 1, index + 1), 2.0 * conv.macs(h, w))
                }
                Node::Pool { block } => {
                    let (oh, ow) = (avgpool::out_size(h), avgpool::out_size(w));
                    out.resize(c * oh * ow, T::zero());
                    avgpool::forward(input, c, h, w, out);
                    (h, w) = (oh, ow);
                    ws.taps.push(i);
                    (format!("pool{} fwd", block + 1), 0.0)
                }
            };
            ws.shapes.push((c, h, w));
            ws.timings.push(LayerTiming { name, seconds: t0.elapsed().as_secs_f64(), direct_flops: flops });
        }
    }

    /// Back-propagates from the taps of the last [`Vgg::forward`] on `x` to the network input.
    ///
    /// `tap_grad(i, features, grad)` must add `∂L/∂tap_i` into `grad` (same shape as tap `i`,
    /// whose values it receives as `features`). Returns `∂L/∂x`.
    pub fn backward<'w>(
        &self,
        x: &Tensor<T>,
        ws: &'w mut VggWorkspace<T>,
        mut tap_grad: impl FnMut(usize, &[T], &mut [T]),
    ) -> &'w Tensor<T> {
        let nodes = self.nodes();
        assert_eq!(ws.shapes.len(), nodes.len(), "VGG backward needs a forward pass first");
        let max = ws.fmaps.iter().map(Vec::len).max().unwrap_or(0).max(x.data.len());
        ws.grad_a.resize(max, T::zero());
        ws.grad_b.resize(max, T::zero());
        let ntaps = ws.taps.len();
        // `cur` holds the gradient w.r.t. the output of node i (w.r.t. the pre-activation when
        // node i is a convolution).
        let (mut cur, mut next) = (std::mem::take(&mut ws.grad_a), std::mem::take(&mut ws.grad_b));
        let last = nodes.len() - 1;
        {
            let n = ws.fmaps[last].len();
            cur[..n].fill(T::zero());
            tap_grad(ntaps - 1, &ws.fmaps[last], &mut cur[..n]);
        }
        ws.grad_input.c = x.c;
        ws.grad_input.h = x.h;
        ws.grad_input.w = x.w;
        ws.grad_input.data.resize(x.data.len(), T::zero());
        for i in (0..nodes.len()).rev() {
            let t0 = Instant::now();
            let (in_c, in_h, in_w) = if i == 0 { (x.c, x.h, x.w) } else { ws.shapes[i - 1] };
            let (oc, oh, ow) = ws.shapes[i];
            let n_in = in_c * in_h * in_w;
            let dst: &mut [T] = if i == 0 { &mut ws.grad_input.data } else { &mut next[..n_in] };
            let g = &cur[..oc * oh * ow];
            let (name, flops) = match nodes[i] {
                Node::Pool { block } => {
                    // The pooled map is a ReLU output: fold the ReLU's backward in.
                    avgpool::backward(g, in_c, in_h, in_w, dst, Some(&ws.fmaps[i - 1]));
                    (format!("pool{} bwd", block + 1), 0.0)
                }
                Node::Conv { layer, block, index } => {
                    let conv = &self.convs[layer];
                    let relu_of = match (i, index) {
                        (0, _) | (_, 0) => None,
                        _ => Some(&ws.fmaps[i - 1][..]),
                    };
                    conv.input_grad(kind_for(in_h, in_w), g, in_h, in_w, dst, relu_of, &mut ws.scratch);
                    (format!("conv{}_{} bwd", block + 1, index + 1), 2.0 * conv.macs(in_h, in_w))
                }
            };
            if i > 0 {
                if let Some(t) = ws.taps.iter().position(|&n| n == i - 1) {
                    tap_grad(t, &ws.fmaps[i - 1], &mut next[..n_in]);
                }
                std::mem::swap(&mut cur, &mut next);
            }
            ws.timings.push(LayerTiming { name, seconds: t0.elapsed().as_secs_f64(), direct_flops: flops });
        }
        ws.grad_a = cur;
        ws.grad_b = next;
        &ws.grad_input
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testutil::{check_directional, rand_tensor};

    #[test]
    fn torchvision_feature_indices_match_the_published_layouts() {
        assert_eq!(VggArch::Vgg16.conv_indices(), vec![0, 2, 5, 7, 10, 12, 14, 17, 19, 21, 24, 26, 28]);
        assert_eq!(
            VggArch::Vgg19.conv_indices(),
            vec![0, 2, 5, 7, 10, 12, 14, 16, 19, 21, 23, 25, 28, 30, 32, 34]
        );
    }

    #[test]
    fn preprocess_backward_is_the_adjoint_of_its_linear_part() {
        for p in [Preprocess::Torchvision, Preprocess::Caffe] {
            let x = rand_tensor::<f64>(3, 4, 5, 1);
            let zero = Tensor::<f64>::zeros(3, 4, 5);
            let (mut y, mut y0) = (Tensor::<f64>::zeros(0, 0, 0), Tensor::<f64>::zeros(0, 0, 0));
            p.apply(&x, &mut y);
            p.apply(&zero, &mut y0);
            let d = rand_tensor::<f64>(3, 4, 5, 2);
            let lhs: f64 = d.data.iter().zip(y.data.iter().zip(&y0.data)).map(|(d, (a, b))| d * (a - b)).sum();
            let g = p.backward(&d);
            let rhs: f64 = g.data.iter().zip(&x.data).map(|(a, b)| a * b).sum();
            assert!((lhs - rhs).abs() < 1e-9 * lhs.abs().max(1.0), "{p:?}: {lhs} vs {rhs}");
        }
    }

    #[test]
    fn caffe_preprocessing_swaps_to_bgr_and_subtracts_the_means() {
        let x = Tensor::from_vec(3, 1, 1, vec![1.0f64, 0.5, 0.0]);
        let mut y = Tensor::zeros(0, 0, 0);
        Preprocess::Caffe.apply(&x, &mut y);
        assert!((y.data[0] - (0.0 - 104.00699)).abs() < 1e-9);
        assert!((y.data[1] - (127.5 - 116.66877)).abs() < 1e-9);
        assert!((y.data[2] - (255.0 - 122.67892)).abs() < 1e-9);
    }

    /// `Σ_taps <R_i, tap_i>` for fixed random R: its gradient exercises every layer's backward.
    #[test]
    fn network_backward_matches_directional_finite_differences() {
        for arch in [VggArch::Vgg16, VggArch::Vgg19] {
            let vgg = Vgg::<f64>::random(arch, 5, [4, 6, 6, 8, 8]);
            let (h, w) = (32, 40);
            let x = rand_tensor::<f64>(3, h, w, 6);
            let mut ws = VggWorkspace::new();
            vgg.forward(&x, &mut ws);
            let weights: Vec<Vec<f64>> = (0..5).map(|i| rand_tensor::<f64>(1, 1, ws.tap(i).0.len(), 10 + i as u64).data).collect();
            let f = |v: &[f64]| {
                let mut ws = VggWorkspace::new();
                vgg.forward(&Tensor::from_vec(3, h, w, v.to_vec()), &mut ws);
                (0..5).map(|i| ws.tap(i).0.iter().zip(&weights[i]).map(|(a, b)| a * b).sum::<f64>()).sum::<f64>()
            };
            let g = vgg
                .backward(&x, &mut ws, |i, _, grad| grad.iter_mut().zip(&weights[i]).for_each(|(g, r)| *g += *r))
                .clone();
            check_directional(&f, &x.data, &g.data, 4, 20, 1e-5);
        }
    }

    #[test]
    fn taps_have_the_block_widths_and_halved_sizes() {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 1, [4, 8, 8, 8, 8]);
        let x = rand_tensor::<f32>(3, 64, 32, 2);
        let mut ws = VggWorkspace::new();
        vgg.forward(&x, &mut ws);
        assert_eq!(ws.tap_count(), 5);
        let widths = [4, 8, 8, 8, 8];
        for i in 0..5 {
            assert_eq!(ws.tap(i).1, (widths[i], 64 >> (i + 1), 32 >> (i + 1)));
        }
    }
}
