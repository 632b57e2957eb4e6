//! A bounds-checked front door to `gemm::gemm`.
//!
//! `gemm` takes raw pointers and strides; every call in this crate goes through [`matmul`],
//! which checks that each strided matrix lies inside its slice before handing it over.

use gemm::Parallelism;
use swatch_core::Real;

/// The shape and element strides of a matrix stored in a slice.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Distance between consecutive rows.
    pub rs: usize,
    /// Distance between consecutive columns.
    pub cs: usize,
}

impl Layout {
    /// A row-major `rows × cols` matrix.
    pub fn row_major(rows: usize, cols: usize) -> Self {
        Self { rows, cols, rs: cols, cs: 1 }
    }

    /// One past the largest offset the matrix touches (0 when empty).
    fn extent(&self) -> usize {
        if self.rows == 0 || self.cols == 0 {
            0
        } else {
            (self.rows - 1) * self.rs + (self.cols - 1) * self.cs + 1
        }
    }

    /// The transposed view of the same storage.
    pub fn t(self) -> Self {
        Self { rows: self.cols, cols: self.rows, rs: self.cs, cs: self.rs }
    }
}

/// `dst = scale · a · b` (or `dst += scale · a · b` when `accumulate`), single-threaded.
///
/// Panics if a layout does not fit its slice or the shapes do not chain: both are bugs in
/// this crate, never consequences of user input.
pub(crate) fn matmul<T: Real>(
    dst: &mut [T],
    dl: Layout,
    a: &[T],
    al: Layout,
    b: &[T],
    bl: Layout,
    accumulate: bool,
    scale: T,
) {
    assert!(dl.extent() <= dst.len() && al.extent() <= a.len() && bl.extent() <= b.len());
    // SAFETY: the three extents were just checked against their slices; `dst` is borrowed
    // mutably, so it cannot alias `a` or `b`.
    unsafe { matmul_raw(dst.as_mut_ptr(), dl, a.as_ptr(), al, b.as_ptr(), bl, accumulate, scale) }
}

/// The unchecked core of [`matmul`], for callers that run several products into disjoint
/// parts of one buffer from different threads.
///
/// # Safety
/// Every element the three layouts address must be in bounds of its allocation, and no other
/// thread may touch the destination elements during the call.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn matmul_raw<T: Real>(
    dst: *mut T,
    dl: Layout,
    a: *const T,
    al: Layout,
    b: *const T,
    bl: Layout,
    accumulate: bool,
    scale: T,
) {
    assert!(dl.rows == al.rows && dl.cols == bl.cols && al.cols == bl.rows);
    if dl.rows == 0 || dl.cols == 0 {
        return;
    }
    if al.cols == 0 {
        if !accumulate {
            for i in 0..dl.rows {
                for j in 0..dl.cols {
                    // SAFETY: in bounds by the caller's contract.
                    unsafe { *dst.add(i * dl.rs + j * dl.cs) = T::zero() };
                }
            }
        }
        return;
    }
    // SAFETY: forwarded from the caller's contract; gemm reads `dst` only when `accumulate`.
    unsafe {
        gemm::gemm(
            dl.rows,
            dl.cols,
            al.cols,
            dst,
            dl.cs as isize,
            dl.rs as isize,
            accumulate,
            a,
            al.cs as isize,
            al.rs as isize,
            b,
            bl.cs as isize,
            bl.rs as isize,
            T::one(),
            scale,
            false,
            false,
            false,
            Parallelism::None,
        )
    }
}

/// A raw pointer that may cross threads; users promise disjoint access.
#[derive(Clone, Copy)]
pub(crate) struct SendPtr<T>(pub *mut T);
// SAFETY: only used for writes to disjoint elements from different threads (see users).
unsafe impl<T: Send> Send for SendPtr<T> {}
// SAFETY: as above.
unsafe impl<T: Send> Sync for SendPtr<T> {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matmul_matches_a_naive_product_with_strided_operands() {
        let (m, n, k) = (5, 4, 3);
        let a: Vec<f64> = (0..m * k).map(|i| (i as f64 * 0.37).sin()).collect();
        let b: Vec<f64> = (0..k * n).map(|i| (i as f64 * 0.91).cos()).collect();
        // a is stored column-major, b row-major, dst column-major.
        let al = Layout { rows: m, cols: k, rs: 1, cs: m };
        let bl = Layout::row_major(k, n);
        let dl = Layout { rows: m, cols: n, rs: 1, cs: m };
        let mut d = vec![1.0; m * n];
        matmul(&mut d, dl, &a, al, &b, bl, true, 2.0);
        for i in 0..m {
            for j in 0..n {
                let s: f64 = (0..k).map(|t| a[t * m + i] * b[t * n + j]).sum();
                assert!((d[j * m + i] - (1.0 + 2.0 * s)).abs() < 1e-12);
            }
        }
    }
}
