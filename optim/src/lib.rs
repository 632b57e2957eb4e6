//! # swatch-optim
//!
//! Fits the prior to a photo: VGG Gram loss, L1 on 32×32 thumbnails, Adam, and the engines
//! that run it. [`engine::CpuEngine`] runs everything on the CPU (gemm + rayon);
//! [`capture::optimise`] drives any [`engine::Engine`] with progress and cancellation.
#![deny(missing_docs)]

pub mod adam;
pub mod capture;
pub mod cpu;
pub mod engine;
pub mod loss;
pub mod metrics;
pub mod pipeline;
pub mod vgg;

pub use loss::{GramLoss, LossError, LossEval};
pub use vgg::{Preprocess, Vgg, VggArch, VggWorkspace, WeightsError};
