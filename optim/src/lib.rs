//! # swatch-optim
//!
//! Fits the prior to a photo: VGG Gram loss, L1 on 32×32 thumbnails, Adam, and the engines
//! that run it. [`engine::CpuEngine`] runs everything on the CPU (gemm + rayon); the GPU
//! engine lives in `swatch-gpu` behind the same [`engine::Engine`] trait. [`capture`] is the
//! one capture recipe (prepare, choose a start, optimise with progress and cancellation, make
//! the material) that the CLI, the worker and the benchmark share; [`edit`] prepares an edit
//! of a captured material as a capture that starts from its parent.
#![deny(missing_docs)]

pub mod adam;
pub mod capture;
pub mod cpu;
pub mod edit;
pub mod engine;
pub mod loss;
pub mod metrics;
pub mod pipeline;
pub mod spectrum;
pub mod vgg;

pub use loss::{GramLoss, LossError, LossEval};
pub use vgg::{Preprocess, Vgg, VggArch, VggWorkspace, WeightsError};
