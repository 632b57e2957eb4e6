//! The whole prior on the GPU, twin of `swatch_core::prior::{forward, backward}`:
//! `P1 · LReLU · C1 · LReLU · P2 · LReLU · C2 · LReLU · P3 · sigmoid`, and its backward pass
//! chained through the same buffers, with the weight gradient written in
//! [`Layout`] order.

use swatch_core::Architecture;
use swatch_core::prior::Layout;

use super::activation::{leaky_relu, leaky_relu_backward, sigmoid, sigmoid_backward};
use super::depthwise::{self, Depthwise};
use super::pointwise::{self, Pointwise};
use super::{mul, need};
use crate::{GpuArray, GpuContext, GpuError};

/// Largest kernel side accepted (the paper uses 5; larger ones cost k² per pixel).
pub const MAX_KERNEL: usize = 63;

/// The prior's device buffers for one architecture and resolution, allocated once.
#[derive(Debug)]
pub struct GpuPrior {
    arch: Architecture,
    layout: Layout,
    /// Shapes of P1, P2, P3.
    pointwise: [Pointwise; 3],
    /// Shape of C1 and C2.
    depthwise: Depthwise,
    /// Post-activation outputs of the four hidden layers, each `C × h × w`.
    hidden: [GpuArray; 4],
    /// The maps (5 × h × w), after the sigmoid.
    maps: GpuArray,
    /// Ping-pong gradients of the hidden layers.
    grad_a: GpuArray,
    grad_b: GpuArray,
    /// Gradient at the sigmoid's input.
    grad_out: GpuArray,
    /// Partial sums of the parameter reductions.
    scratch: GpuArray,
}

impl GpuPrior {
    /// Buffers for `arch` at `height × width`.
    pub fn new(
        ctx: &GpuContext,
        arch: &Architecture,
        height: usize,
        width: usize,
    ) -> Result<Self, GpuError> {
        let (n, c, k) = (
            arch.inputs as usize,
            arch.channels as usize,
            arch.kernel as usize,
        );
        if n == 0 || c == 0 || k % 2 == 0 || k > MAX_KERNEL || height == 0 || width == 0 {
            return Err(GpuError::Shape(format!(
                "prior {arch:?} at {height}×{width}: needs inputs, channels, an odd kernel of \
                 at most {MAX_KERNEL} and a non-empty plane"
            )));
        }
        let pixels = mul(height, width, "plane size")?;
        let hidden_len = mul(c, pixels, "hidden layer size")?;
        let layout = Layout::new(arch);
        // The kernels read a layer's bias right after its weight, as Layout places it.
        let blocks = [&layout.p1, &layout.c1, &layout.p2, &layout.c2, &layout.p3];
        if blocks.iter().any(|(w, b)| w.end != b.start) {
            return Err(GpuError::Shape(
                "prior layout: bias not after weight".into(),
            ));
        }
        let pointwise = [(n, c), (c, c), (c, Architecture::OUTPUTS)].map(|(cin, cout)| Pointwise {
            cin,
            cout,
            pixels,
        });
        let depthwise = Depthwise {
            channels: c,
            height,
            width,
            kernel: k,
        };
        let scratch_len = pointwise
            .iter()
            .map(Pointwise::scratch_len)
            .chain([depthwise.scratch_len()])
            .max()
            .unwrap_or(1);
        Ok(Self {
            arch: *arch,
            layout,
            pointwise,
            depthwise,
            hidden: [
                ctx.zeros(hidden_len)?,
                ctx.zeros(hidden_len)?,
                ctx.zeros(hidden_len)?,
                ctx.zeros(hidden_len)?,
            ],
            maps: ctx.zeros(mul(Architecture::OUTPUTS, pixels, "map size")?)?,
            grad_a: ctx.zeros(hidden_len)?,
            grad_b: ctx.zeros(hidden_len)?,
            grad_out: ctx.zeros(Architecture::OUTPUTS * pixels)?,
            scratch: ctx.zeros(scratch_len)?,
        })
    }

    /// The maps of the last [`GpuPrior::forward`] (5 × h × w: height, albedo RGB, roughness).
    pub fn maps(&self) -> &GpuArray {
        &self.maps
    }

    /// The hidden layers of the last forward pass (post-activation, `C × h × w` each).
    pub fn hidden(&self) -> &[GpuArray; 4] {
        &self.hidden
    }

    /// The weight layout (offsets into the weight and gradient arrays).
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    fn check(&self, weights: &GpuArray, inputs: &GpuArray) -> Result<(), GpuError> {
        need(weights, self.layout.len(), "prior weights")?;
        need(
            inputs,
            self.arch.inputs as usize * self.depthwise.plane(),
            "prior inputs",
        )
    }

    /// Records the forward pass of `inputs` (N × h × w) with `weights` (in [`Layout`] order
    /// from offset 0; the array may hold more, such as H and S) into [`GpuPrior::maps`].
    pub fn forward(
        &self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        weights: &GpuArray,
        inputs: &GpuArray,
    ) -> Result<(), GpuError> {
        self.check(weights, inputs)?;
        let l = &self.layout;
        let [a1, a2, a3, a4] = &self.hidden;
        pointwise::forward(
            ctx,
            enc,
            self.pointwise[0],
            inputs,
            weights,
            l.p1.0.start,
            a1,
        )?;
        leaky_relu(ctx, enc, a1)?;
        depthwise::forward(ctx, enc, self.depthwise, a1, weights, l.c1.0.start, a2)?;
        leaky_relu(ctx, enc, a2)?;
        pointwise::forward(ctx, enc, self.pointwise[1], a2, weights, l.p2.0.start, a3)?;
        leaky_relu(ctx, enc, a3)?;
        depthwise::forward(ctx, enc, self.depthwise, a3, weights, l.c2.0.start, a4)?;
        leaky_relu(ctx, enc, a4)?;
        pointwise::forward(
            ctx,
            enc,
            self.pointwise[2],
            a4,
            weights,
            l.p3.0.start,
            &self.maps,
        )?;
        sigmoid(ctx, enc, &self.maps)
    }

    /// Records the backward pass of the last forward pass: from `d_maps = ∂L/∂maps`
    /// (5 × h × w, left unchanged) to `∂L/∂weights`, written into `grad` in [`Layout`] order
    /// from offset 0 (every weight's slot is overwritten; anything after is left alone).
    pub fn backward(
        &self,
        ctx: &GpuContext,
        enc: &mut wgpu::CommandEncoder,
        weights: &GpuArray,
        inputs: &GpuArray,
        d_maps: &GpuArray,
        grad: &GpuArray,
    ) -> Result<(), GpuError> {
        self.check(weights, inputs)?;
        need(d_maps, self.maps.len(), "map gradient")?;
        need(grad, self.layout.len(), "weight gradient")?;
        let l = &self.layout;
        let [a1, a2, a3, a4] = &self.hidden;
        let (ga, gb, s) = (&self.grad_a, &self.grad_b, &self.scratch);
        enc.copy_buffer_to_buffer(
            d_maps.buffer(),
            0,
            self.grad_out.buffer(),
            0,
            self.grad_out.byte_len(),
        );
        sigmoid_backward(ctx, enc, &self.maps, &self.grad_out)?;
        let p3 = l.p3.0.start;
        pointwise::backward_params(ctx, enc, self.pointwise[2], a4, &self.grad_out, s, grad, p3)?;
        pointwise::backward_input(ctx, enc, self.pointwise[2], weights, p3, &self.grad_out, ga)?;
        leaky_relu_backward(ctx, enc, a4, ga)?;
        let c2 = l.c2.0.start;
        depthwise::backward_params(ctx, enc, self.depthwise, a3, ga, s, grad, c2)?;
        depthwise::backward_input(ctx, enc, self.depthwise, weights, c2, ga, gb)?;
        leaky_relu_backward(ctx, enc, a3, gb)?;
        let p2 = l.p2.0.start;
        pointwise::backward_params(ctx, enc, self.pointwise[1], a2, gb, s, grad, p2)?;
        pointwise::backward_input(ctx, enc, self.pointwise[1], weights, p2, gb, ga)?;
        leaky_relu_backward(ctx, enc, a2, ga)?;
        let c1 = l.c1.0.start;
        depthwise::backward_params(ctx, enc, self.depthwise, a1, ga, s, grad, c1)?;
        depthwise::backward_input(ctx, enc, self.depthwise, weights, c1, ga, gb)?;
        leaky_relu_backward(ctx, enc, a1, gb)?;
        // The first layer's input is a fixed pattern: no input gradient.
        pointwise::backward_params(
            ctx,
            enc,
            self.pointwise[0],
            inputs,
            gb,
            s,
            grad,
            l.p1.0.start,
        )
    }
}
