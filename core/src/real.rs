//! The floating-point scalar every numerical routine is generic over.
//!
//! Production code runs in `f32`; gradient checks run the very same code in `f64`
//! so that central finite differences are accurate enough to judge a backward pass.

use std::fmt::Debug;
use std::iter::Sum;

/// A real scalar: `f32` for work, `f64` for gradient checks.
pub trait Real:
    num_traits::Float
    + num_traits::FromPrimitive
    + num_traits::NumAssign
    + Copy
    + Default
    + Debug
    + Send
    + Sync
    + Sum
    + 'static
{
    /// Converts from an `f64` constant.
    fn c(v: f64) -> Self {
        <Self as num_traits::FromPrimitive>::from_f64(v).unwrap_or_else(Self::nan)
    }
    /// Converts to `f64`.
    fn f64(self) -> f64 {
        num_traits::ToPrimitive::to_f64(&self).unwrap_or(f64::NAN)
    }
}

impl Real for f32 {}
impl Real for f64 {}
