//! The VGG Gram loss on the GPU, twin of `swatch_optim::vgg::Vgg` and
//! `swatch_optim::loss::GramLoss`.
//!
//! * [`GpuVgg`] holds the frozen network's filters on the device, uploaded once.
//! * [`VggPass`] holds every buffer of one evaluation at one image size, and two prepared
//!   [`Plan`]s: forward (preprocessing, the network to pool5, the five Gram matrices) and
//!   backward (from the Gram gradients to the image gradient). Nothing is allocated when a
//!   plan is replayed.
//! * [`GpuLoss`] is `L = 1.0 · TD + 0.1 · L1₃₂` against one target photo, whose Grams and
//!   32×32 thumbnail are computed once.
//!
//! Feature maps are split into channel parts where a map would exceed the adapter's storage
//! binding limit (or [`VggOptions::max_binding_bytes`]), so any size the CPU loss accepts
//! runs on any adapter with memory enough.

use swatch_core::Tensor;
use swatch_optim::loss::{
    L1_WEIGHT, LossEval, MAX_SIDE, MIN_SIDE, TAP_BALANCE, TD_WEIGHT, THUMB_SIDE, tap_weights,
};
use swatch_optim::{Preprocess, Vgg, VggArch};

use crate::context::Plan;
use crate::maps::{GpuMaps, Shape, channels_per_part, part_limit};
use crate::ops::conv3x3::{GpuConv3x3, Precision};
use crate::ops::l1::{self, Operands};
use crate::ops::resize::GpuResize;
use crate::ops::spectrum::{self, GpuSpectrum};
use crate::ops::{avgpool, gram, mul, preprocess};
use crate::shaders::{Kernel, LOSS};
use crate::{GpuArray, GpuContext, GpuError};

/// Number of taps (pooling outputs) and Gram matrices.
pub const TAPS: usize = 5;

const TOTAL: Kernel = Kernel {
    shader: &LOSS,
    entry: "loss_total",
};

/// How the network runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VggOptions {
    /// Arithmetic of the convolutions.
    pub precision: Precision,
    /// Largest buffer per binding, in bytes, below the adapter's own limit (tests use it to
    /// force channel parts at small sizes); `None` takes the adapter's.
    pub max_binding_bytes: Option<u64>,
}

/// One step of the network.
#[derive(Clone, Copy, Debug)]
enum Node {
    /// Convolution `layer` (with its ReLU), `index` within its block.
    Conv { layer: usize, index: usize },
    /// The pooling closing a block; its output is a tap.
    Pool,
}

/// A frozen VGG with average pooling, its filters on the device.
#[derive(Debug)]
pub struct GpuVgg {
    arch: VggArch,
    preprocess: Preprocess,
    gram_scale: f32,
    /// The loss's tap balance (`swatch_optim::loss::tap_weights`).
    tap_balance: f64,
    convs: Vec<GpuConv3x3>,
    nodes: Vec<Node>,
    options: VggOptions,
}

impl GpuVgg {
    /// Uploads the filters of `vgg`.
    pub fn new(ctx: &GpuContext, vgg: &Vgg<f32>, options: VggOptions) -> Result<Self, GpuError> {
        if options.precision.needs_f16() && !ctx.has_f16() {
            return Err(GpuError::Invalid(
                "f16 convolutions need an adapter with SHADER_F16".into(),
            ));
        }
        let mut nodes = Vec::new();
        let mut layer = 0;
        let mut cin = 3;
        for n in vgg.arch().block_sizes() {
            for index in 0..n {
                let conv = vgg.convs().get(layer).ok_or_else(|| {
                    GpuError::Shape(format!("{} needs more layers", vgg.arch().name()))
                })?;
                if conv.cin() != cin {
                    return Err(GpuError::Shape(format!(
                        "VGG layer {layer} takes {} channels, the previous gives {cin}",
                        conv.cin()
                    )));
                }
                cin = conv.cout();
                nodes.push(Node::Conv { layer, index });
                layer += 1;
            }
            nodes.push(Node::Pool);
        }
        let convs = vgg
            .convs()
            .iter()
            .map(|c| GpuConv3x3::from_cpu(ctx, c))
            .collect::<Result<Vec<_>, _>>()?;
        if convs.len() != layer {
            return Err(GpuError::Shape(format!(
                "{} has {layer} convolutions, the weights {}",
                vgg.arch().name(),
                convs.len()
            )));
        }
        Ok(Self {
            arch: vgg.arch(),
            preprocess: vgg.preprocess(),
            gram_scale: vgg.gram_scale() as f32,
            tap_balance: TAP_BALANCE,
            convs,
            nodes,
            options,
        })
    }

    /// The same network with its taps weighted by `balance` (0 is the paper's TD).
    pub fn with_tap_balance(mut self, balance: f64) -> Self {
        self.tap_balance = balance;
        self
    }

    /// The architecture.
    pub fn arch(&self) -> VggArch {
        self.arch
    }

    /// The input preprocessing.
    pub fn preprocess(&self) -> Preprocess {
        self.preprocess
    }

    /// The weights' Gram scale; tap t's Gram is multiplied by it times the loss's tap weight
    /// (`swatch_optim::loss::tap_weights`).
    pub fn gram_scale(&self) -> f32 {
        self.gram_scale
    }

    /// The options it runs with.
    pub fn options(&self) -> VggOptions {
        self.options
    }

    /// Channels of each tap.
    pub fn tap_channels(&self) -> [usize; TAPS] {
        let mut out = [0; TAPS];
        let mut t = 0;
        let mut c = 3;
        for node in &self.nodes {
            match *node {
                Node::Conv { layer, .. } => c = self.convs[layer].cout(),
                Node::Pool => {
                    out[t] = c;
                    t += 1;
                }
            }
        }
        out
    }

    /// Allocates the buffers of an evaluation at `h × w` and prepares its plans.
    pub fn pass(&self, ctx: &GpuContext, h: usize, w: usize) -> Result<VggPass, GpuError> {
        VggPass::new(ctx, self, h, w)
    }
}

/// Buffers and prepared plans of one network evaluation at one image size.
#[derive(Debug)]
pub struct VggPass {
    h: usize,
    w: usize,
    image: GpuArray,
    input: GpuMaps,
    fmaps: Vec<GpuMaps>,
    taps: [usize; TAPS],
    gram_at: [usize; TAPS],
    gram_c: [usize; TAPS],
    grams: GpuArray,
    d_grams: GpuArray,
    d_input: GpuMaps,
    d_image: GpuArray,
    forward: Plan,
    backward: Plan,
}

impl VggPass {
    fn new(ctx: &GpuContext, vgg: &GpuVgg, h: usize, w: usize) -> Result<Self, GpuError> {
        let smallest = 1 << TAPS;
        if h < smallest || w < smallest {
            return Err(GpuError::Shape(format!(
                "a {h}×{w} image: five 2×2 poolings need {smallest} pixels a side"
            )));
        }
        let limit = part_limit(ctx, vgg.options.max_binding_bytes);
        let plane = mul(h, w, "image size")?;
        let image = ctx.zeros(mul(3, plane, "image size")?)?;
        let d_image = ctx.zeros(3 * plane)?;
        let input = GpuMaps::new(ctx, 3, h, w, limit)?;
        let d_input = GpuMaps::new(ctx, 3, h, w, limit)?;

        // Node shapes and part sizes; a pooling keeps its input's parts.
        let mut shapes = Vec::with_capacity(vgg.nodes.len());
        let (mut c, mut hh, mut ww) = (3, h, w);
        let mut per = input.per();
        for node in &vgg.nodes {
            match *node {
                Node::Conv { layer, .. } => {
                    c = vgg.convs[layer].cout();
                    per = channels_per_part(c, hh * ww, limit)?;
                }
                Node::Pool => (hh, ww) = (hh / 2, ww / 2),
            }
            shapes.push((c, hh, ww, per));
        }
        let fmaps = shapes
            .iter()
            .map(|&(c, hh, ww, per)| GpuMaps::with_per(ctx, c, hh, ww, per))
            .collect::<Result<Vec<_>, _>>()?;

        // Gradient banks: part g of any node's gradient lives in buffer g of a bank.
        let mut bank_len: Vec<usize> = Vec::new();
        for &(c, hh, ww, per) in &shapes {
            let s = Shape::new(c, hh, ww, per)?;
            for g in 0..s.count() {
                if bank_len.len() <= g {
                    bank_len.push(0);
                }
                bank_len[g] = bank_len[g].max(s.part_len(g));
            }
        }
        let banks = [0, 1].map(|_| {
            bank_len
                .iter()
                .map(|&n| ctx.zeros(n))
                .collect::<Result<Vec<_>, _>>()
        });
        let [bank_a, bank_b] = banks;
        let banks = [bank_a?, bank_b?];
        let grad_view = |node: usize, bank: usize| {
            let (c, hh, ww, per) = shapes[node];
            GpuMaps::view(c, hh, ww, per, &banks[bank])
        };

        let mut taps = [0; TAPS];
        let mut t = 0;
        for (i, node) in vgg.nodes.iter().enumerate() {
            if matches!(node, Node::Pool) {
                taps[t] = i;
                t += 1;
            }
        }
        let gram_c = taps.map(|i| shapes[i].0);
        let mut gram_at = [0; TAPS];
        let mut total = 0;
        for t in 0..TAPS {
            gram_at[t] = total;
            total += gram_c[t] * gram_c[t];
        }
        let grams = ctx.zeros(total)?;
        let d_grams = ctx.zeros(total)?;
        let partials_len = taps
            .iter()
            .map(|&i| gram::partials_len(shapes[i].0, shapes[i].1 * shapes[i].2))
            .max()
            .unwrap_or(1);
        let partials = ctx.zeros(partials_len)?;
        let sym = ctx.zeros(gram_c.iter().map(|c| c * c).max().unwrap_or(1))?;
        let precision = vgg.options.precision;
        // The loss's per-tap weights ride on the Gram scale, as on the CPU (loss::tap_weights).
        let weights = tap_weights(&gram_c.map(|c| c * c), vgg.tap_balance);
        let scales: [f32; TAPS] =
            std::array::from_fn(|t| (f64::from(vgg.gram_scale) * weights[t]) as f32);

        let mut forward = Plan::new();
        preprocess::forward(ctx, &mut forward, vgg.preprocess, &image, &input)?;
        let mut t = 0;
        for (i, node) in vgg.nodes.iter().enumerate() {
            let x = if i == 0 { &input } else { &fmaps[i - 1] };
            match *node {
                Node::Conv { layer, .. } => {
                    vgg.convs[layer].forward(ctx, &mut forward, x, &fmaps[i], true, precision)?
                }
                Node::Pool => {
                    avgpool::forward(ctx, &mut forward, x, &fmaps[i])?;
                    gram::forward(
                        ctx,
                        &mut forward,
                        &fmaps[i],
                        scales[t],
                        &partials,
                        &grams,
                        gram_at[t],
                    )?;
                    t += 1;
                }
            }
        }

        // Backward, as Vgg::backward: `cur` is the gradient at node i's output (at the
        // pre-activation for a convolution, whose ReLU the next step's mask folds in).
        let mut backward = Plan::new();
        let last = vgg.nodes.len() - 1;
        let mut cur = 0;
        gram::backward(
            ctx,
            &mut backward,
            &fmaps[last],
            scales[TAPS - 1],
            &d_grams,
            gram_at[TAPS - 1],
            &sym,
            &grad_view(last, cur)?,
            false,
        )?;
        for i in (0..vgg.nodes.len()).rev() {
            let g = grad_view(i, cur)?;
            let dst = if i == 0 {
                d_input.clone()
            } else {
                grad_view(i - 1, 1 - cur)?
            };
            match vgg.nodes[i] {
                Node::Pool => avgpool::backward(ctx, &mut backward, &g, &dst, Some(&fmaps[i - 1]))?,
                Node::Conv { layer, index } => {
                    let relu_of = (i > 0 && index > 0).then(|| &fmaps[i - 1]);
                    vgg.convs[layer].backward(ctx, &mut backward, &g, &dst, relu_of, precision)?
                }
            }
            if i > 0
                && let Some(t) = taps.iter().position(|&n| n == i - 1)
            {
                gram::backward(
                    ctx,
                    &mut backward,
                    &fmaps[i - 1],
                    scales[t],
                    &d_grams,
                    gram_at[t],
                    &sym,
                    &dst,
                    true,
                )?;
            }
            cur = 1 - cur;
        }
        preprocess::backward(ctx, &mut backward, vgg.preprocess, &d_input, &d_image)?;

        Ok(Self {
            h,
            w,
            image,
            input,
            fmaps,
            taps,
            gram_at,
            gram_c,
            grams,
            d_grams,
            d_input,
            d_image,
            forward,
            backward,
        })
    }

    /// `(h, w)` of the images this pass takes.
    pub fn size(&self) -> (usize, usize) {
        (self.h, self.w)
    }

    /// The RGB image (`3 × h × w`, values in [0, 1]) the forward plan reads.
    pub fn image(&self) -> &GpuArray {
        &self.image
    }

    /// The preprocessed network input of the last forward pass.
    pub fn input(&self) -> &GpuMaps {
        &self.input
    }

    /// Tap `t` (pooling output `t`, `t < TAPS`) of the last forward pass.
    pub fn tap(&self, t: usize) -> Option<&GpuMaps> {
        self.taps.get(t).map(|&i| &self.fmaps[i])
    }

    /// The five Gram matrices of the last forward pass, concatenated (`Σ c_t²` values).
    pub fn grams(&self) -> &GpuArray {
        &self.grams
    }

    /// Where Gram `t` starts in [`VggPass::grams`] and [`VggPass::d_grams`].
    pub fn gram_offsets(&self) -> [usize; TAPS] {
        self.gram_at
    }

    /// Channels of each tap (Gram `t` is `c_t × c_t`).
    pub fn gram_channels(&self) -> [usize; TAPS] {
        self.gram_c
    }

    /// `∂L/∂G` for every Gram, laid out like [`VggPass::grams`], read by the backward plan.
    pub fn d_grams(&self) -> &GpuArray {
        &self.d_grams
    }

    /// `∂L/∂image` left by the backward plan (`3 × h × w`).
    pub fn d_image(&self) -> &GpuArray {
        &self.d_image
    }

    /// `∂L/∂input` (the preprocessed input) left by the backward plan.
    pub fn d_input(&self) -> &GpuMaps {
        &self.d_input
    }

    /// Image to Grams: preprocessing, the network to pool5, the five Grams.
    pub fn forward(&self) -> &Plan {
        &self.forward
    }

    /// Gram gradients to the image gradient, using the activations of the last forward.
    pub fn backward(&self) -> &Plan {
        &self.backward
    }
}

/// `(total, TD, L1)` as the loss reports them.
pub type LossValues = (f32, f32, f32);

/// The loss buffers and plans at one image size.
#[derive(Debug)]
struct LossPass {
    pass: VggPass,
    /// [total, TD, L1, S] (S 0 when the spectrum term is off).
    values: GpuArray,
    /// Everything up to the four values.
    value: Plan,
    /// The values, then the image gradient into `pass.d_image`.
    gradient: Plan,
}

/// `L = w_td · TD + w_l1 · L1₃₂` against one target photo, on the GPU.
#[derive(Debug)]
pub struct GpuLoss {
    vgg: GpuVgg,
    target_grams: GpuArray,
    target_thumb: GpuArray,
    td_weight: f32,
    l1_weight: f32,
    /// The spectrum term (its weight inside), when on.
    spectrum: Option<GpuSpectrum>,
    state: Option<LossPass>,
}

/// Checks an image as `swatch_optim::GramLoss` does: RGB, sides in `MIN_SIDE..=MAX_SIDE`.
fn check_size(c: usize, h: usize, w: usize) -> Result<(), GpuError> {
    if c != 3 {
        return Err(GpuError::Shape(format!(
            "the loss needs an RGB image, got {c} channels"
        )));
    }
    if !(MIN_SIDE..=MAX_SIDE).contains(&h) || !(MIN_SIDE..=MAX_SIDE).contains(&w) {
        return Err(GpuError::Shape(format!(
            "image is {h}×{w}; both sides must be between {MIN_SIDE} and {MAX_SIDE} pixels"
        )));
    }
    Ok(())
}

fn check_tensor(image: &Tensor<f32>) -> Result<(), GpuError> {
    check_size(image.c, image.h, image.w)?;
    if image.data.len() != 3 * image.h * image.w {
        return Err(GpuError::Shape(format!(
            "image data holds {} values, its shape needs {}",
            image.data.len(),
            3 * image.h * image.w
        )));
    }
    if image.data.iter().any(|v| !v.is_finite()) {
        return Err(GpuError::Invalid("image holds non-finite values".into()));
    }
    Ok(())
}

impl GpuLoss {
    /// Prepares the loss against `target` (3 × h × w in [0, 1]): runs it through the network
    /// once and keeps its Grams and 32×32 thumbnail on the device.
    pub fn new(ctx: &GpuContext, vgg: GpuVgg, target: &Tensor<f32>) -> Result<Self, GpuError> {
        Self::with_target_spectrum(ctx, vgg, target, 0.0)
    }

    /// [`GpuLoss::new`] plus `weight · S` against the target (0: off), its plans built once.
    pub fn with_target_spectrum(
        ctx: &GpuContext,
        vgg: GpuVgg,
        target: &Tensor<f32>,
        weight: f32,
    ) -> Result<Self, GpuError> {
        check_tensor(target)?;
        let pass = vgg.pass(ctx, target.h, target.w)?;
        ctx.write(pass.image(), &target.data)?;
        let target_grams = ctx.zeros(pass.grams().len())?;
        let target_thumb = ctx.zeros(3 * THUMB_SIDE * THUMB_SIDE)?;
        let resize = GpuResize::new(ctx, 3, target.h, target.w, THUMB_SIDE)?;
        let mut plan = pass.forward().clone();
        resize.forward(ctx, &mut plan, pass.image(), &target_thumb)?;
        let mut enc = ctx.encoder();
        ctx.record(&mut enc, &plan);
        enc.copy_buffer_to_buffer(
            pass.grams().buffer(),
            0,
            target_grams.buffer(),
            0,
            pass.grams().byte_len(),
        );
        ctx.submit(enc)?;
        let mut me = Self {
            vgg,
            target_grams,
            target_thumb,
            td_weight: TD_WEIGHT as f32,
            l1_weight: L1_WEIGHT as f32,
            spectrum: if weight != 0.0 {
                Some(GpuSpectrum::new(ctx, target, weight)?)
            } else {
                None
            },
            state: None,
        };
        me.state = Some(me.loss_pass(ctx, pass)?);
        Ok(me)
    }

    /// The same loss with other term weights (e.g. a pure Gram loss for guided edits).
    pub fn with_weights(
        mut self,
        ctx: &GpuContext,
        td_weight: f32,
        l1_weight: f32,
    ) -> Result<Self, GpuError> {
        self.td_weight = td_weight;
        self.l1_weight = l1_weight;
        if let Some(s) = self.state.take() {
            self.state = Some(self.loss_pass(ctx, s.pass)?);
        }
        Ok(self)
    }

    /// The same loss plus `weight · S`, S the spectrum term against `photo` (the target, as
    /// `swatch_optim::GramLoss::with_spectrum` has it); a weight of 0 leaves it off.
    pub fn with_spectrum(
        mut self,
        ctx: &GpuContext,
        photo: &Tensor<f32>,
        weight: f32,
    ) -> Result<Self, GpuError> {
        check_tensor(photo)?;
        self.spectrum = if weight != 0.0 {
            Some(GpuSpectrum::new(ctx, photo, weight)?)
        } else {
            None
        };
        if let Some(s) = self.state.take() {
            self.state = Some(self.loss_pass(ctx, s.pass)?);
        }
        Ok(self)
    }

    /// The network.
    pub fn vgg(&self) -> &GpuVgg {
        &self.vgg
    }

    /// The target's Grams, concatenated as in [`VggPass::grams`].
    pub fn target_grams(&self) -> &GpuArray {
        &self.target_grams
    }

    /// The target's 32×32 thumbnail (`3 × 32 × 32`).
    pub fn target_thumb(&self) -> &GpuArray {
        &self.target_thumb
    }

    /// Builds the loss plans around a network pass.
    fn loss_pass(&self, ctx: &GpuContext, pass: VggPass) -> Result<LossPass, GpuError> {
        let (h, w) = pass.size();
        let n_grams = pass.grams().len();
        let thumb_len = 3 * THUMB_SIDE * THUMB_SIDE;
        let resize = GpuResize::new(ctx, 3, h, w, THUMB_SIDE)?;
        let thumb = ctx.zeros(thumb_len)?;
        let d_thumb = ctx.zeros(thumb_len)?;
        let values = ctx.zeros(spectrum::VALUE_AT + 1)?;
        let partials = ctx.zeros(l1::partials_len(n_grams).max(l1::partials_len(thumb_len)))?;
        let td = Operands {
            a: pass.grams(),
            a_at: 0,
            b: &self.target_grams,
            b_at: 0,
            n: n_grams,
        };
        let l1v = Operands {
            a: &thumb,
            a_at: 0,
            b: &self.target_thumb,
            b_at: 0,
            n: thumb_len,
        };
        let spectrum = match &self.spectrum {
            Some(s) if s.size() != (h, w) => {
                return Err(GpuError::Shape(format!(
                    "image is {h}×{w}; the loss was prepared for {}×{}",
                    s.size().0,
                    s.size().1
                )));
            }
            s => s.as_ref(),
        };
        let s_weight = spectrum.map_or(0.0, GpuSpectrum::weight);
        let weights = [self.td_weight, self.l1_weight, s_weight, 0.0];
        let mut value = pass.forward().clone();
        l1::forward(ctx, &mut value, td, &partials, &values, 1)?;
        resize.forward(ctx, &mut value, pass.image(), &thumb)?;
        l1::forward(ctx, &mut value, l1v, &partials, &values, 2)?;
        if let Some(s) = spectrum {
            s.value(ctx, &mut value, pass.image(), &values)?;
        }
        value.push(ctx.prepare(&TOTAL, &weights, &[(1, &values)], [1, 1, 1])?);

        let mut gradient = value.clone();
        l1::backward(ctx, &mut gradient, td, self.td_weight, pass.d_grams(), 0)?;
        l1::backward(ctx, &mut gradient, l1v, self.l1_weight, &d_thumb, 0)?;
        gradient.extend(pass.backward());
        resize.adjoint(ctx, &mut gradient, &d_thumb, pass.d_image(), true)?;
        if let Some(s) = spectrum {
            s.gradient(ctx, &mut gradient, pass.d_image())?;
        }
        Ok(LossPass {
            pass,
            values,
            value,
            gradient,
        })
    }

    /// The loss state for `h × w` images, rebuilt when the size changes.
    fn state_for(&mut self, ctx: &GpuContext, h: usize, w: usize) -> Result<&LossPass, GpuError> {
        let fits = self.state.as_ref().is_some_and(|s| s.pass.size() == (h, w));
        if !fits {
            // Free the old buffers before allocating the new ones.
            self.state = None;
            let pass = self.vgg.pass(ctx, h, w)?;
            self.state = Some(self.loss_pass(ctx, pass)?);
        }
        self.state
            .as_ref()
            .ok_or_else(|| GpuError::Invalid("loss state missing".into()))
    }

    /// Records the loss of `image` (`3 × h × w` on the device) into `enc`: the values
    /// `[total, TD, L1, S]` land in [`GpuLoss::values`] and, when `grad` is given, `∂L/∂image`
    /// in it (`3·h·w` values, overwritten). The image is not checked for non-finite values.
    pub fn record(
        &mut self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        image: &GpuArray,
        (h, w): (usize, usize),
        grad: Option<&GpuArray>,
    ) -> Result<(), GpuError> {
        check_size(3, h, w)?;
        let len = 3 * h * w;
        crate::ops::need(image, len, "image")?;
        if let Some(g) = grad {
            crate::ops::need(g, len, "image gradient")?;
        }
        let s = self.state_for(ctx, h, w)?;
        let bytes = len as u64 * 4;
        enc.copy_buffer_to_buffer(image.buffer(), 0, s.pass.image().buffer(), 0, bytes);
        match grad {
            Some(g) => {
                ctx.record(enc, &s.gradient);
                enc.copy_buffer_to_buffer(s.pass.d_image().buffer(), 0, g.buffer(), 0, bytes);
            }
            None => ctx.record(enc, &s.value),
        }
        Ok(())
    }

    /// `[total, TD, L1, S]` of the last recorded evaluation (4 values), if any.
    pub fn values(&self) -> Option<&GpuArray> {
        self.state.as_ref().map(|s| &s.values)
    }

    /// The network pass of the current image size, if any (for inspecting taps and Grams).
    pub fn pass(&self) -> Option<&VggPass> {
        self.state.as_ref().map(|s| &s.pass)
    }

    /// `[total, TD, L1, S]` of the last evaluation, read back.
    fn read_all(&self, ctx: &GpuContext) -> Result<Vec<f32>, GpuError> {
        ctx.read(
            self.values()
                .ok_or_else(|| GpuError::Invalid("no evaluation yet".into()))?,
        )
    }

    fn read_values(&self, ctx: &GpuContext) -> Result<LossValues, GpuError> {
        let v = self.read_all(ctx)?;
        Ok((v[0], v[1], v[2]))
    }

    /// Loss value and terms without the gradient: `(total, TD, L1)`. The image goes
    /// straight into the pass's own buffer: nothing is allocated after the first call at a
    /// size.
    pub fn value_only(
        &mut self,
        ctx: &GpuContext,
        image: &Tensor<f32>,
    ) -> Result<LossValues, GpuError> {
        check_tensor(image)?;
        let s = self.state_for(ctx, image.h, image.w)?;
        ctx.write(s.pass.image(), &image.data)?;
        ctx.run(&s.value)?;
        self.read_values(ctx)
    }

    /// Loss value, terms and `∂L/∂image`, read back to the host.
    pub fn evaluate(
        &mut self,
        ctx: &GpuContext,
        image: &Tensor<f32>,
    ) -> Result<LossEval<f32>, GpuError> {
        check_tensor(image)?;
        let s = self.state_for(ctx, image.h, image.w)?;
        ctx.write(s.pass.image(), &image.data)?;
        ctx.run(&s.gradient)?;
        let g = ctx.read(s.pass.d_image())?;
        let v = self.read_all(ctx)?;
        Ok(LossEval {
            total: v[0],
            td: v[1],
            l1: v[2],
            spectrum: v[spectrum::VALUE_AT],
            grad: Tensor::from_vec(3, image.h, image.w, g),
        })
    }
}
