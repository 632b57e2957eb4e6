//! The 5 maps of one material at one size (height, albedo RGB linear, roughness), held plane
//! by plane in the precision their size affords: `f32` up to [`EXACT_MAX_SIZE`], 16-bit fixed
//! point above it (half the memory; every value is in [0, 1], and one step, 1/65535, is a
//! 16-bit PNG's own). Large maps are written into it band by band and read out row by row,
//! so no other whole-map buffer is needed (issue 46, item 5; `docs/method.md`, "Large maps").

use crate::Tensor;

/// Largest side held in `f32`: 5 planes of 2048² are 80 MiB. Above it planes are `u16`
/// (8192²: 640 MiB for the five).
pub const EXACT_MAX_SIZE: usize = 2048;

/// One map plane.
#[derive(Clone, Debug)]
enum Plane {
    Exact(Vec<f32>),
    Fixed(Vec<u16>),
}

const FIXED_ONE: f32 = 65535.0;

/// The 5 maps at one size.
#[derive(Clone, Debug)]
pub struct MapPlanes {
    size: usize,
    planes: Vec<Plane>,
}

impl MapPlanes {
    /// Zeroed planes of side `size`, `f32` up to [`EXACT_MAX_SIZE`], `u16` above.
    pub fn zeros(size: usize) -> Self {
        let n = size * size;
        let plane = || {
            if size <= EXACT_MAX_SIZE {
                Plane::Exact(vec![0.0; n])
            } else {
                Plane::Fixed(vec![0; n])
            }
        };
        Self {
            size,
            planes: (0..crate::Architecture::OUTPUTS).map(|_| plane()).collect(),
        }
    }

    /// Zeroed 16-bit planes whatever the size, for tests of the fixed-point path on small maps.
    #[cfg(test)]
    pub(crate) fn zeros_fixed(size: usize) -> Self {
        Self {
            size,
            planes: (0..crate::Architecture::OUTPUTS)
                .map(|_| Plane::Fixed(vec![0; size * size]))
                .collect(),
        }
    }

    /// The planes of a `5 × size × size` tensor, in the precision of [`MapPlanes::zeros`].
    pub fn from_tensor(t: &Tensor<f32>) -> Self {
        let mut out = Self::zeros(t.h);
        out.set_band(0, &t.data);
        out
    }

    /// Side in pixels.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Whether the planes hold `f32` values as they were written.
    pub fn is_exact(&self) -> bool {
        matches!(self.planes.first(), Some(Plane::Exact(_)))
    }

    /// Writes rows `y0..` of every plane from `band` (`5 × rows × size`, channel-major).
    pub fn set_band(&mut self, y0: usize, band: &[f32]) {
        let per = band.len() / self.planes.len().max(1);
        let at = y0 * self.size;
        for (plane, src) in self.planes.iter_mut().zip(band.chunks(per.max(1))) {
            match plane {
                Plane::Exact(p) => p[at..at + src.len()].copy_from_slice(src),
                Plane::Fixed(p) => p[at..at + src.len()]
                    .iter_mut()
                    .zip(src)
                    .for_each(|(d, &v)| *d = to_fixed(v)),
            }
        }
    }

    /// Row `y` of plane `ch` into `out` (`size` values).
    pub fn row(&self, ch: usize, y: usize, out: &mut [f32]) {
        let s = self.size;
        match &self.planes[ch] {
            Plane::Exact(p) => out.copy_from_slice(&p[y * s..(y + 1) * s]),
            Plane::Fixed(p) => out
                .iter_mut()
                .zip(&p[y * s..(y + 1) * s])
                .for_each(|(d, &v)| *d = v as f32 / FIXED_ONE),
        }
    }

    /// Writes row `y` of plane `ch` from `values`.
    pub fn set_row(&mut self, ch: usize, y: usize, values: &[f32]) {
        let s = self.size;
        match &mut self.planes[ch] {
            Plane::Exact(p) => p[y * s..(y + 1) * s].copy_from_slice(values),
            Plane::Fixed(p) => p[y * s..(y + 1) * s]
                .iter_mut()
                .zip(values)
                .for_each(|(d, &v)| *d = to_fixed(v)),
        }
    }

    /// Plane `ch` as `f32` values.
    pub fn plane(&self, ch: usize) -> Vec<f32> {
        match &self.planes[ch] {
            Plane::Exact(p) => p.clone(),
            Plane::Fixed(p) => p.iter().map(|&v| v as f32 / FIXED_ONE).collect(),
        }
    }

    /// The maps as one `5 × size × size` tensor.
    pub fn to_tensor(&self) -> Tensor<f32> {
        let s = self.size;
        let data = (0..self.planes.len()).flat_map(|c| self.plane(c)).collect();
        Tensor::from_vec(self.planes.len(), s, s, data)
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        self.planes
            .iter()
            .map(|p| match p {
                Plane::Exact(v) => 4 * v.len(),
                Plane::Fixed(v) => 2 * v.len(),
            })
            .sum()
    }
}

fn to_fixed(v: f32) -> u16 {
    (v.clamp(0.0, 1.0) * FIXED_ONE).round() as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_maps_are_held_exactly_and_large_ones_to_a_sixteen_bit_step() {
        let t = Tensor::from_vec(5, 4, 4, (0..80).map(|i| i as f32 / 79.0 + 1e-7).collect());
        let p = MapPlanes::from_tensor(&t);
        assert!(p.is_exact());
        assert_eq!(p.to_tensor().data, t.data);
        let big = EXACT_MAX_SIZE + 1;
        let mut q = MapPlanes::zeros(big);
        assert!(!q.is_exact());
        assert_eq!(q.bytes(), 5 * 2 * big * big);
        let row: Vec<f32> = (0..big).map(|i| i as f32 / big as f32).collect();
        q.set_row(2, 7, &row);
        let mut back = vec![0f32; big];
        q.row(2, 7, &mut back);
        let worst = row
            .iter()
            .zip(&back)
            .fold(0f32, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst <= 0.5 / FIXED_ONE + 1e-7, "{worst}");
        // Out-of-range values are clamped, as every map is in [0, 1].
        q.set_row(0, 0, &vec![1.5; big]);
        q.row(0, 0, &mut back);
        assert!(back.iter().all(|&v| v == 1.0));
    }
}
