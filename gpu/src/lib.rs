//! # swatch-gpu
//!
//! The GPU side of Swatch: WGSL twins of `swatch_core`'s prior and renderer ops (forward and
//! backward), of the Adam update and of `swatch_optim`'s VGG Gram loss ([`vgg`]), driven
//! through [`wgpu`].
//!
//! * [`GpuContext`] is built once per device: instance, adapter, device, queue, a pipeline
//!   cache keyed by shader and entry point, buffer helpers and the one readback path.
//!   Adapter choice ([`Device`], [`choose_adapter`]) is separate from the work:
//!   [`Device::Auto`] takes a real GPU and otherwise gives no context, so the
//!   caller falls back to the CPU engine; a software adapter (llvmpipe, lavapipe) is used
//!   only when asked for ([`GpuContext::new_for_tests`]).
//! * [`ops`] holds one Rust driver per op, each recording dispatches into a
//!   [`wgpu::CommandEncoder`]; [`ops::prior::GpuPrior`] and [`ops::render::GpuRenderer`]
//!   chain them with their buffers allocated once. Data stays on the device between ops.
//! * [`vgg::GpuVgg`] and [`vgg::GpuLoss`] run the texture loss on prepared [`Plan`]s over
//!   [`GpuMaps`] (feature maps split into channel parts where one binding cannot hold them).
//! * [`synth`] renders a material's maps at any resolution in tiles (kernel-resampling rule,
//!   separable depth-wise layers), so 8192² maps fit in a few hundred MB of device memory.
//! * [`shaders`] compiles in the WGSL files of the workspace's `shaders/` folder, one file
//!   per op (`<op>.wgsl`, entry points `<op>_fwd` and `<op>_bwd`).
//!
//! Every reduction runs in a fixed tree order without float atomics, so results are the
//! same on every run.
//!
//! ```no_run
//! use swatch_gpu::{Device, GpuContext};
//! # fn main() -> Result<(), swatch_gpu::GpuError> {
//! match GpuContext::new(Device::Auto)? {
//!     Some(ctx) => {
//!         let x = ctx.upload(&[-1.0, 2.0])?;
//!         let mut enc = ctx.encoder();
//!         swatch_gpu::ops::activation::leaky_relu(&ctx, &mut enc, &x)?;
//!         ctx.submit(enc)?;
//!         assert_eq!(ctx.read(&x)?, vec![-0.2, 2.0]);
//!     }
//!     None => println!("no GPU: use the CPU engine"),
//! }
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod context;
mod engine;
pub mod engines;
mod error;
mod maps;
pub mod ops;
pub mod shaders;
pub mod synth;
pub mod vgg;

pub use context::{AdapterOptions, Dispatch, GpuArray, GpuContext, Plan, choose_adapter};
pub use engine::GpuEngine;
pub use error::GpuError;
pub use maps::{GpuMaps, Part, channels_per_part};
/// The device choice every engine and map synthesis takes (defined with the engines).
pub use swatch_optim::engine::Device;
pub use wgpu;
