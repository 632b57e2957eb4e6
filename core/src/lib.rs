//! # swatch-core
//!
//! The semi-procedural material prior of Zhou et al. (2023), as this product builds it:
//! procedural [`patterns`], the [`prior`] network of 1×1 and depth-wise circular
//! convolutions, the differentiable flash [`render`]er, the material [`blob`] format, map
//! synthesis at any resolution ([`maps`]), image I/O ([`image_io`], [`export`]), exports for
//! other tools ([`package`]: glTF, GLB, MaterialX, zip) and the bounds
//! on every user request ([`limits`]).
//!
//! Every numerical routine is generic over [`Real`] so that the same code runs in `f32` for
//! work and in `f64` for finite-difference gradient checks.
#![deny(missing_docs)]

pub mod blob;
pub mod export;
pub mod guide;
pub mod icc;
pub mod image_io;
pub mod limits;
pub mod maps;
pub mod material;
pub mod package;
pub mod paths;
pub mod patterns;
pub mod prior;
mod real;
pub mod render;
pub mod schedule;
mod tensor;

pub use material::{Architecture, Material};
pub use real::Real;
pub use tensor::Tensor;
