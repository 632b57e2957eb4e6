//! CPU kernels of the VGG Gram loss, one file per op, each with its forward, its backward and
//! the derivative it implements.
//!
//! Every kernel is generic over [`swatch_core::Real`]: `f32` for work, `f64` for the
//! finite-difference checks in the tests. Matrix products go through the `gemm` crate;
//! parallel loops through rayon.

/// Defines `$name` as a call of the `#[inline(always)]` kernel `$body` compiled for the widest
/// vector unit the CPU has. The crate is built for baseline x86-64 (SSE2), so without this the
/// kernels would run on 128-bit vectors even on an AVX-512 machine; `gemm` does the same
/// runtime dispatch for its own kernels.
macro_rules! dispatched {
    ($(#[$m:meta])* fn $name:ident <$($gp:ident : $gb:path),*> ($($a:ident : $t:ty),* $(,)?) => $body:ident) => {
        $(#[$m])*
        fn $name<$($gp: $gb),*>($($a: $t),*) {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
                fn v4<$($gp: $gb),*>($($a: $t),*) {
                    $body::<$($gp),*>($($a),*)
                }
                #[target_feature(enable = "avx2,fma")]
                fn v3<$($gp: $gb),*>($($a: $t),*) {
                    $body::<$($gp),*>($($a),*)
                }
                if std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512vl")
                    && std::arch::is_x86_feature_detected!("avx512dq")
                {
                    // SAFETY: the CPU has every feature `v4` is compiled for.
                    return unsafe { v4::<$($gp),*>($($a),*) };
                }
                if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                    // SAFETY: the CPU has every feature `v3` is compiled for.
                    return unsafe { v3::<$($gp),*>($($a),*) };
                }
            }
            $body::<$($gp),*>($($a),*)
        }
    };
}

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
