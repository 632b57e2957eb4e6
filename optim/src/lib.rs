//! # swatch-optim
//!
//! Fits the prior to a photo: VGG Gram loss, L1 on 32×32 thumbnails, Adam, and the engines
//! that run it.
#![deny(missing_docs)]

pub mod cpu;
pub mod loss;
pub mod vgg;

pub use loss::{GramLoss, LossError, LossEval};
pub use vgg::{Preprocess, Vgg, VggArch, VggWorkspace, WeightsError};
