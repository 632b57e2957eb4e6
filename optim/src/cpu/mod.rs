//! CPU kernels of the VGG Gram loss, one file per op, each with its forward, its backward and
//! the derivative it implements.
//!
//! Every kernel is generic over [`swatch_core::Real`]: `f32` for work, `f64` for the
//! finite-difference checks in the tests. Matrix products go through the `gemm` crate;
//! parallel loops through rayon.

pub mod avgpool;
pub mod conv3x3;
pub mod gram;
pub mod l1;
pub(crate) mod matmul;
pub mod relu;
pub mod resize;
pub mod winograd;

#[cfg(test)]
pub(crate) mod testutil;
