//! Height to normal (forward differences with wrap-around, SPEC "Height to normal"), its
//! backward pass, and the conversions used when exporting height and normal maps.
//!
//! # Sign convention for export
//! The rendered normal depends on `s·dx` and `s·dy` only, with `s = H·R/768`. When the
//! optimiser drives H negative, [`export_height`] writes `h' = 1 − h` and
//! [`export_normal_scale`] gives `|H|`; then `dx' = −dx`, `dy' = −dy` and `s' = −s`, so
//! `s'·dx' = s·dx`: a tool that rebuilds normals from the exported height with the exported
//! (positive) scale gets exactly the normals we rendered with.

use rayon::prelude::*;

use crate::{Real, Tensor};

/// The resolution at which the height scale H is defined: `s = H·R/768`, so slopes stay the
/// same when one material is rendered at another resolution.
const REFERENCE_RESOLUTION: f64 = 768.0;

/// Which way the green channel of an exported normal map points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalConvention {
    /// Green up (+Y): glTF, Blender, the renderer's own convention.
    OpenGl,
    /// Green down (−Y): Unreal, 3ds Max, Substance's DirectX preset.
    DirectX,
}

/// The slope factor `s = H·R/768`.
pub(crate) fn slope_scale<T: Real>(r: usize, h_scale: T) -> T {
    h_scale * T::c(r as f64 / REFERENCE_RESOLUTION)
}

/// Forward differences at row `i`, column `j` with wrap-around: `(dx, dy)`.
#[inline]
pub(crate) fn differences<T: Real>(height: &[T], r: usize, i: usize, j: usize) -> (T, T) {
    let h = height[i * r + j];
    let right = height[i * r + (j + 1) % r];
    let below = height[((i + 1) % r) * r + j];
    (right - h, below - h)
}

/// The unit normal for differences `(dx, dy)` and slope factor `s`.
#[inline]
pub(crate) fn normal_from_differences<T: Real>(dx: T, dy: T, s: T) -> [T; 3] {
    let u = [-s * dx, s * dy, T::one()];
    let inv = T::one() / (u[0] * u[0] + u[1] * u[1] + T::one()).sqrt();
    [u[0] * inv, u[1] * inv, inv]
}

/// Backward of [`normal_from_differences`]: from `d n` to `(d dx, d dy, d s)`.
#[inline]
pub(crate) fn normal_from_differences_backward<T: Real>(
    dx: T,
    dy: T,
    s: T,
    dn: [T; 3],
) -> (T, T, T) {
    let u = [-s * dx, s * dy, T::one()];
    let inv = T::one() / (u[0] * u[0] + u[1] * u[1] + T::one()).sqrt();
    let n = [u[0] * inv, u[1] * inv, inv];
    // d u = (d n − n (n·d n)) / |u|: the Jacobian of normalisation.
    let ndn = n[0] * dn[0] + n[1] * dn[1] + n[2] * dn[2];
    let du0 = (dn[0] - n[0] * ndn) * inv;
    let du1 = (dn[1] - n[1] * ndn) * inv;
    (-s * du0, s * du1, -dx * du0 + dy * du1)
}

/// Scatters per-pixel difference gradients back onto the height map (the adjoint of
/// [`differences`]), one output row per task: `d h[i][j] = ddx[i][j−1] − ddx[i][j] +
/// ddy[i−1][j] − ddy[i][j]`, indices wrapping.
pub(crate) fn gather_height_gradient<T: Real>(ddx: &[T], ddy: &[T], r: usize, out: &mut [T]) {
    if r == 0 {
        return;
    }
    out.par_chunks_mut(r).enumerate().for_each(|(i, row)| {
        let up = (i + r - 1) % r;
        for (j, v) in row.iter_mut().enumerate() {
            let left = (j + r - 1) % r;
            *v = ddx[i * r + left] - ddx[i * r + j] + ddy[up * r + j] - ddy[i * r + j];
        }
    });
}

/// Unit normals (3×R×R, OpenGL convention) of an R×R height map at height scale `h_scale`.
///
/// # Panics
/// If `height.len() != r * r` (a programming error: maps come from the prior).
pub fn height_to_normal<T: Real>(height: &[T], r: usize, h_scale: T) -> Tensor<T> {
    assert_eq!(height.len(), r * r, "height map must hold r*r values");
    let mut out = Tensor::zeros(3, r, r);
    if r == 0 {
        return out;
    }
    let s = slope_scale(r, h_scale);
    let plane = r * r;
    let (nx, rest) = out.data.split_at_mut(plane);
    let (ny, nz) = rest.split_at_mut(plane);
    nx.par_chunks_mut(r)
        .zip(ny.par_chunks_mut(r))
        .zip(nz.par_chunks_mut(r))
        .enumerate()
        .for_each(|(i, ((rx, ry), rz))| {
            for j in 0..r {
                let (dx, dy) = differences(height, r, i, j);
                let n = normal_from_differences(dx, dy, s);
                rx[j] = n[0];
                ry[j] = n[1];
                rz[j] = n[2];
            }
        });
    out
}

/// Backward of [`height_to_normal`]: from `d_normal` (3×R×R) to the gradient of the height
/// map and of the height scale H.
///
/// # Panics
/// If `height.len() != r * r` or `d_normal` is not 3×R×R.
pub fn height_to_normal_backward<T: Real>(
    height: &[T],
    r: usize,
    h_scale: T,
    d_normal: &Tensor<T>,
) -> (Vec<T>, T) {
    assert_eq!(height.len(), r * r, "height map must hold r*r values");
    assert!(
        d_normal.c == 3 && d_normal.h == r && d_normal.w == r,
        "normal gradient must be 3×R×R"
    );
    let mut d_height = vec![T::zero(); r * r];
    if r == 0 {
        return (d_height, T::zero());
    }
    let s = slope_scale(r, h_scale);
    let mut ddx = vec![T::zero(); r * r];
    let mut ddy = vec![T::zero(); r * r];
    let (gx, gy, gz) = (d_normal.plane(0), d_normal.plane(1), d_normal.plane(2));
    // Per-row partial sums of d s, summed in row order afterwards, keep the result independent
    // of the thread count.
    let row_ds: Vec<T> = ddx
        .par_chunks_mut(r)
        .zip(ddy.par_chunks_mut(r))
        .enumerate()
        .map(|(i, (rx, ry))| {
            let mut ds = T::zero();
            for j in 0..r {
                let (dx, dy) = differences(height, r, i, j);
                let k = i * r + j;
                let (a, b, c) = normal_from_differences_backward(dx, dy, s, [gx[k], gy[k], gz[k]]);
                rx[j] = a;
                ry[j] = b;
                ds += c;
            }
            ds
        })
        .collect();
    gather_height_gradient(&ddx, &ddy, r, &mut d_height);
    let ds = row_ds.into_iter().fold(T::zero(), |acc, v| acc + v);
    (d_height, ds * T::c(r as f64 / REFERENCE_RESOLUTION))
}

/// Encodes unit normals (3×R×R) as a normal-map image in [0, 1]: `(n + 1)/2` per channel, with
/// green flipped for [`NormalConvention::DirectX`].
///
/// # Panics
/// If `n` does not have 3 channels.
pub fn encode_normal_map(n: &Tensor<f32>, conv: NormalConvention) -> Tensor<f32> {
    assert_eq!(n.c, 3, "normals must have 3 channels");
    let mut out = n.clone();
    let flip_green = conv == NormalConvention::DirectX;
    for c in 0..3 {
        let sign = if c == 1 && flip_green { -1.0 } else { 1.0 };
        for v in out.plane_mut(c) {
            *v = ((sign * *v + 1.0) * 0.5).clamp(0.0, 1.0);
        }
    }
    out
}

/// The height map to export: `h` as stored, or `1 − h` when H < 0, so that the exported height
/// with scale [`export_normal_scale`] rebuilds the rendered normals (see the module docs).
pub fn export_height(height: &[f32], h_scale: f32) -> Vec<f32> {
    if h_scale < 0.0 {
        height.iter().map(|h| 1.0 - h).collect()
    } else {
        height.to_vec()
    }
}

/// The height scale to export with [`export_height`]: `|H|`.
pub fn export_normal_scale(h_scale: f32) -> f32 {
    h_scale.abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng, rngs::StdRng};

    fn random_height(r: usize, seed: u64) -> Vec<f64> {
        let mut rng = StdRng::seed_from_u64(seed);
        (0..r * r).map(|_| rng.random_range(0.05..0.95)).collect()
    }

    #[test]
    fn flat_height_gives_normals_straight_up() {
        let n = height_to_normal(&vec![0.37f64; 36], 6, 10.0);
        for k in 0..36 {
            assert_eq!([n.data[k], n.data[36 + k], n.data[72 + k]], [0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn normals_have_unit_length_and_follow_the_slope_signs() {
        let r = 8;
        // A ramp rising to the right (+x) and downwards (+i, i.e. −y in the render).
        let h: Vec<f64> = (0..r * r)
            .map(|k| 0.01 * (k % r) as f64 + 0.02 * (k / r) as f64)
            .collect();
        let n = height_to_normal(&h, r, 10.0);
        let k = 2 * r + 3;
        let len = (n.data[k].powi(2) + n.data[64 + k].powi(2) + n.data[128 + k].powi(2)).sqrt();
        assert!((len - 1.0).abs() < 1e-12);
        // Height rising towards +x tilts the normal towards −x; rising towards −y tilts it to +y.
        assert!(n.data[k] < 0.0);
        assert!(n.data[64 + k] > 0.0);
    }

    #[test]
    fn forward_differences_wrap_around_the_edges() {
        let r = 4;
        let h = random_height(r, 3);
        let (hs, s) = (7.0, slope_scale(r, 7.0));
        let n = height_to_normal(&h, r, hs);
        // Bottom-right pixel: its right neighbour is column 0, its lower neighbour row 0.
        let (i, j) = (r - 1, r - 1);
        let dx = h[i * r] - h[i * r + j];
        let dy = h[j] - h[i * r + j];
        let u = [-s * dx, s * dy, 1.0];
        let len = (u[0] * u[0] + u[1] * u[1] + 1.0).sqrt();
        let k = i * r + j;
        for (c, u) in u.into_iter().enumerate() {
            assert!((n.data[c * r * r + k] - u / len).abs() < 1e-14);
        }
    }

    #[test]
    fn tiled_height_gives_tiled_normals_when_scale_tracks_resolution() {
        let r = 6;
        let h = Tensor::from_vec(1, r, r, random_height(r, 4));
        let n = height_to_normal(&h.data, r, 8.0);
        // Tiling doubles R, so H is halved to keep s = H·R/768 the same.
        let tiled = h.tile(2, 2);
        let nt = height_to_normal(&tiled.data, 2 * r, 4.0);
        let expect = n.tile(2, 2);
        for (a, b) in nt.data.iter().zip(&expect.data) {
            assert!((a - b).abs() < 1e-14);
        }
    }

    fn check_backward(h_scale: f64, seed: u64) {
        let r = 8;
        let h = random_height(r, seed);
        let mut rng = StdRng::seed_from_u64(seed + 100);
        let w: Vec<f64> = (0..3 * r * r)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let loss = |h: &[f64], hs: f64| -> f64 {
            height_to_normal(h, r, hs)
                .data
                .iter()
                .zip(&w)
                .map(|(a, b)| a * b)
                .sum()
        };
        let dn = Tensor::from_vec(3, r, r, w.clone());
        let (dh, dhs) = height_to_normal_backward(&h, r, h_scale, &dn);
        let eps = 1e-5;
        let rel = |a: f64, f: f64| (a - f).abs() / a.abs().max(f.abs()).max(1e-3);
        for k in 0..r * r {
            let (mut hp, mut hm) = (h.clone(), h.clone());
            hp[k] += eps;
            hm[k] -= eps;
            let fd = (loss(&hp, h_scale) - loss(&hm, h_scale)) / (2.0 * eps);
            assert!(rel(dh[k], fd) < 1e-6, "height {k}: {} vs {fd}", dh[k]);
        }
        let fd = (loss(&h, h_scale + eps) - loss(&h, h_scale - eps)) / (2.0 * eps);
        assert!(rel(dhs, fd) < 1e-6, "H: {dhs} vs {fd}");
    }

    #[test]
    fn backward_matches_finite_differences_for_positive_height_scale() {
        check_backward(30.0, 1);
    }

    #[test]
    fn backward_matches_finite_differences_for_negative_height_scale() {
        check_backward(-45.0, 2);
    }

    #[test]
    fn opengl_encoding_maps_minus_one_to_zero_and_up_to_one() {
        let n = Tensor::from_vec(3, 1, 2, vec![0.0f32, -0.6, 0.0, 0.8, 1.0, 0.0]);
        let e = encode_normal_map(&n, NormalConvention::OpenGl);
        let expect = [0.5, 0.2, 0.5, 0.9, 1.0, 0.5];
        for (a, b) in e.data.iter().zip(expect) {
            assert!((a - b).abs() < 1e-6);
        }
    }

    #[test]
    fn directx_encoding_flips_only_green() {
        let r = 5;
        let h: Vec<f32> = random_height(r, 7).iter().map(|&v| v as f32).collect();
        let n = height_to_normal(&h, r, 40.0f32);
        let gl = encode_normal_map(&n, NormalConvention::OpenGl);
        let dx = encode_normal_map(&n, NormalConvention::DirectX);
        assert_eq!(gl.plane(0), dx.plane(0));
        assert_eq!(gl.plane(2), dx.plane(2));
        for (a, b) in gl.plane(1).iter().zip(dx.plane(1)) {
            assert!((a + b - 1.0).abs() < 1e-6);
        }
        assert!(
            gl.plane(1).iter().any(|&g| (g - 0.5).abs() > 1e-3),
            "test needs tilted normals"
        );
    }

    #[test]
    fn exported_height_and_scale_rebuild_the_rendered_normals_when_h_is_negative() {
        let r = 8;
        let h: Vec<f32> = random_height(r, 9).iter().map(|&v| v as f32).collect();
        for hs in [-25.0f32, 25.0] {
            let rendered = height_to_normal(&h, r, hs);
            let eh = export_height(&h, hs);
            assert!(eh.iter().all(|v| (0.0..=1.0).contains(v)));
            let es = export_normal_scale(hs);
            assert!(es >= 0.0);
            let rebuilt = height_to_normal(&eh, r, es);
            for (a, b) in rendered.data.iter().zip(&rebuilt.data) {
                assert!((a - b).abs() < 1e-6, "H = {hs}");
            }
        }
        // Without the flip the rebuilt normals would disagree.
        let naive = height_to_normal(&h, r, export_normal_scale(-25.0));
        let rendered = height_to_normal(&h, r, -25.0f32);
        assert!(
            naive
                .data
                .iter()
                .zip(&rendered.data)
                .any(|(a, b)| (a - b).abs() > 1e-3)
        );
        assert_eq!(export_height(&h, 25.0), h);
    }
}
