//! A minimal dense `C × H × W` tensor for one image: all we need, no framework.

use crate::Real;

/// A dense channel-major (`C × H × W`, row-major planes) tensor of one image.
#[derive(Clone, Debug, PartialEq)]
pub struct Tensor<T> {
    /// Channels.
    pub c: usize,
    /// Rows.
    pub h: usize,
    /// Columns.
    pub w: usize,
    /// `c * h * w` values, channel by channel, row by row.
    pub data: Vec<T>,
}

impl<T: Real> Tensor<T> {
    /// A tensor of zeros.
    pub fn zeros(c: usize, h: usize, w: usize) -> Self {
        Self {
            c,
            h,
            w,
            data: vec![T::zero(); c * h * w],
        }
    }

    /// Wraps `data`, which must hold `c * h * w` values.
    pub fn from_vec(c: usize, h: usize, w: usize, data: Vec<T>) -> Self {
        assert_eq!(
            data.len(),
            c * h * w,
            "tensor data length does not match its shape"
        );
        Self { c, h, w, data }
    }

    /// Pixels per channel.
    pub fn plane_len(&self) -> usize {
        self.h * self.w
    }

    /// One channel as a slice.
    pub fn plane(&self, c: usize) -> &[T] {
        let n = self.plane_len();
        &self.data[c * n..(c + 1) * n]
    }

    /// Rows `list` (each below `h`) of every channel, in that order: `c × list.len() × w`.
    pub fn rows(&self, list: &[usize]) -> Self
    where
        T: Clone,
    {
        let w = self.w;
        let mut data = Vec::with_capacity(self.c * list.len() * w);
        for ch in 0..self.c {
            let plane = self.plane(ch);
            for &y in list {
                data.extend_from_slice(&plane[y * w..(y + 1) * w]);
            }
        }
        Self {
            c: self.c,
            h: list.len(),
            w,
            data,
        }
    }

    /// One channel as a mutable slice.
    pub fn plane_mut(&mut self, c: usize) -> &mut [T] {
        let n = self.plane_len();
        &mut self.data[c * n..(c + 1) * n]
    }

    /// The value at channel `c`, row `y`, column `x`.
    pub fn at(&self, c: usize, y: usize, x: usize) -> T {
        self.data[(c * self.h + y) * self.w + x]
    }

    /// Converts every value to another scalar type.
    pub fn cast<U: Real>(&self) -> Tensor<U> {
        Tensor {
            c: self.c,
            h: self.h,
            w: self.w,
            data: self.data.iter().map(|v| U::c(v.f64())).collect(),
        }
    }

    /// Stacks single- or multi-channel tensors of equal size along channels.
    pub fn stack(parts: &[Tensor<T>]) -> Self {
        let (h, w) = parts.first().map(|p| (p.h, p.w)).unwrap_or((0, 0));
        let mut data = Vec::new();
        let mut c = 0;
        for p in parts {
            assert!(
                p.h == h && p.w == w,
                "stacked tensors must have equal sizes"
            );
            data.extend_from_slice(&p.data);
            c += p.c;
        }
        Self { c, h, w, data }
    }

    /// Tiles the tensor `ny × nx` times (used to check tileability).
    pub fn tile(&self, ny: usize, nx: usize) -> Self {
        let (h, w) = (self.h * ny, self.w * nx);
        let mut out = Self::zeros(self.c, h, w);
        for c in 0..self.c {
            for y in 0..h {
                for x in 0..w {
                    out.data[(c * h + y) * w + x] = self.at(c, y % self.h, x % self.w);
                }
            }
        }
        out
    }
}
