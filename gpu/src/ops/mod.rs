//! The GPU twins of `swatch_core`'s ops. Each function records its dispatches into a
//! command encoder and returns; nothing is read back. Sizes and array lengths are checked
//! before anything is recorded, so a bad call is a [`GpuError::Shape`], never a device error.
//!
//! Arrays follow the CPU layout: channel-major `c × h × w`, weights in
//! [`swatch_core::prior::Layout`] order (each layer's weight, then its bias).
//!
//! The VGG ops (`conv3x3`, `relu`, `avgpool`, `gram`, `l1`, `resize`, `preprocess`) append
//! prepared dispatches to a [`crate::Plan`] instead, which is built once and replayed on
//! every evaluation; their feature maps are [`crate::GpuMaps`], split into channel parts
//! where one binding could not hold them.

pub mod activation;
pub mod adam;
pub mod avgpool;
pub mod conv3x3;
pub mod depthwise;
pub mod gram;
pub mod guide;
pub mod l1;
pub mod pointwise;
pub mod preprocess;
pub mod prior;
pub(crate) mod reduce;
pub mod relu;
pub mod render;
pub mod resize;
pub mod separable;
pub mod spectrum;

use crate::GpuArray;
use crate::error::GpuError;

/// Checks that `array` holds at least `len` values.
pub(crate) fn need(array: &GpuArray, len: usize, what: &str) -> Result<(), GpuError> {
    if array.len() < len {
        return Err(GpuError::Shape(format!(
            "{what} holds {} values, needs {len}",
            array.len()
        )));
    }
    Ok(())
}

/// Converts a size or offset to the `u32` the shaders index with.
pub(crate) fn u32_of(v: usize, what: &str) -> Result<u32, GpuError> {
    u32::try_from(v).map_err(|_| GpuError::Shape(format!("{what} = {v} does not fit in 32 bits")))
}

/// `a · b`, or a shape error when it overflows.
pub(crate) fn mul(a: usize, b: usize, what: &str) -> Result<usize, GpuError> {
    a.checked_mul(b)
        .ok_or_else(|| GpuError::Shape(format!("{what} overflows")))
}
