//! Ambient occlusion estimated from the height map, and the packed textures glTF reads
//! roughness from: metallic-roughness (R unused, G roughness, B metallic) and ORM (R occlusion).
//!
//! The occlusion is a horizon-based estimate on the height field, with wrap-around so the
//! result tiles like the maps: for each pixel and each of [`DIRECTIONS`] azimuths, the highest
//! elevation angle θ of the surface within [`RADIUS`] of the tile, then
//! `AO = 1 − mean(sin² θ)`, which is the cosine-weighted sky visibility of a point whose
//! horizon is at θ all round that azimuth. Elevations use the same physical slope as the normal
//! map (SPEC "Height to normal": `s = |H|·R/768` per pixel), so a shallow material stays light
//! and a deep one darkens in its pits. A flat map gives exactly 1.

use rayon::prelude::*;

use crate::Tensor;

/// Azimuths sampled around each pixel.
const DIRECTIONS: usize = 8;
/// Farthest occluder considered, as a fraction of the tile's side.
const RADIUS: f32 = 1.0 / 8.0;
/// Ratio between successive sample distances along an azimuth (geometric steps: near detail
/// densely, far occluders sparsely).
const STEP_RATIO: f32 = 1.5;
/// SPEC's reference resolution of the height scale: `s = H·R/768`.
const REFERENCE_RESOLUTION: f32 = 768.0;

/// One sample: a wrapped offset and the slope weight `s / distance`.
#[derive(Clone, Copy)]
struct Tap {
    dx: usize,
    dy: usize,
    weight: f32,
}

/// The taps of each azimuth for a `size` map with slope factor `s`.
fn taps(size: usize, s: f32) -> Vec<Vec<Tap>> {
    let max = (RADIUS * size as f32).max(1.0);
    (0..DIRECTIONS)
        .map(|j| {
            let phi = std::f32::consts::TAU * j as f32 / DIRECTIONS as f32;
            let mut out: Vec<Tap> = Vec::new();
            let mut seen = Vec::new();
            let mut d = 1.0f32;
            while d <= max {
                let (ox, oy) = ((d * phi.cos()).round(), (d * phi.sin()).round());
                let dist = (ox * ox + oy * oy).sqrt();
                if dist > 0.0 && !seen.contains(&(ox as i64, oy as i64)) {
                    seen.push((ox as i64, oy as i64));
                    let wrap = |o: f32| (o as i64).rem_euclid(size as i64) as usize;
                    out.push(Tap {
                        dx: wrap(ox),
                        dy: wrap(oy),
                        weight: s / dist,
                    });
                }
                d = (d * STEP_RATIO).max(d + 1.0);
            }
            out
        })
        .collect()
}

/// Ambient occlusion in [0, 1] of a row-major `size × size` exported height map (values in
/// [0, 1]) whose height scale is `height_scale` (the material's H; its sign is irrelevant
/// because exported height is already flipped where H < 0). Tiles: the map wraps around.
pub fn ambient_occlusion(height: &[f32], size: usize, height_scale: f32) -> Vec<f32> {
    let n = size * size;
    if size == 0 || height.len() != n {
        return vec![1.0; height.len()];
    }
    let s = height_scale.abs() * size as f32 / REFERENCE_RESOLUTION;
    let dirs = taps(size, s);
    let mut out = vec![1.0f32; n];
    out.par_chunks_mut(size).enumerate().for_each(|(y, row)| {
        for (x, ao) in row.iter_mut().enumerate() {
            let h0 = height[y * size + x];
            let mut occlusion = 0.0f32;
            for dir in &dirs {
                // tan of the horizon: the steepest rise seen along this azimuth, 0 when none.
                let mut tan = 0.0f32;
                for t in dir {
                    let mut xi = x + t.dx;
                    if xi >= size {
                        xi -= size;
                    }
                    let mut yi = y + t.dy;
                    if yi >= size {
                        yi -= size;
                    }
                    tan = tan.max((height[yi * size + xi] - h0) * t.weight);
                }
                occlusion += tan * tan / (1.0 + tan * tan);
            }
            let v = 1.0 - occlusion / DIRECTIONS as f32;
            // NaN heights must not leak into a texture.
            *ao = if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) };
        }
    });
    out
}

/// A `3 × size × size` ORM texture: R ambient occlusion, G roughness, B metallic (0).
pub fn pack_orm(ao: &[f32], roughness: &[f32], size: usize) -> Tensor<f32> {
    pack(ao, roughness, size)
}

/// A `3 × size × size` glTF metallic-roughness texture: G roughness, B metallic (0), and R
/// (which glTF ignores) 1, so a tool that reads it as ORM sees no occlusion.
pub fn pack_metallic_roughness(roughness: &[f32], size: usize) -> Tensor<f32> {
    pack(&vec![1.0; size * size], roughness, size)
}

fn pack(r: &[f32], g: &[f32], size: usize) -> Tensor<f32> {
    let n = size * size;
    let mut data = Vec::with_capacity(3 * n);
    data.extend(r.iter().copied().chain(std::iter::repeat(1.0)).take(n));
    data.extend(g.iter().copied().chain(std::iter::repeat(1.0)).take(n));
    data.resize(3 * n, 0.0);
    Tensor::from_vec(3, size, size, data)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bumps(size: usize) -> Vec<f32> {
        (0..size * size)
            .map(|i| {
                let (x, y) = ((i % size) as f32, (i / size) as f32);
                let t = std::f32::consts::TAU / size as f32;
                0.5 + 0.25 * (3.0 * t * x).sin() * (2.0 * t * y).cos() + 0.1 * (7.0 * t * y).sin()
            })
            .collect()
    }

    #[test]
    fn a_flat_map_is_fully_unoccluded() {
        for (size, h) in [(1, 0.0), (8, 0.3), (64, 1.0)] {
            let ao = ambient_occlusion(&vec![h; size * size], size, 40.0);
            assert!(ao.iter().all(|&v| v == 1.0), "{size}");
        }
        // No height scale: no relief, whatever the map.
        let ao = ambient_occlusion(&bumps(32), 32, 0.0);
        assert!(ao.iter().all(|&v| v == 1.0));
    }

    #[test]
    fn a_pit_is_darker_than_a_ridge_and_values_stay_in_range() {
        let size = 64;
        let mut h = vec![0.5f32; size * size];
        for y in 10..13 {
            for x in 10..13 {
                h[y * size + x] = 0.0; // pit
            }
        }
        for y in 0..size {
            h[y * size + 40] = 1.0; // ridge along a column
        }
        let ao = ambient_occlusion(&h, size, 30.0);
        let pit = ao[11 * size + 11];
        let ridge = ao[30 * size + 40];
        let plain = ao[45 * size + 20];
        assert!(pit < 0.9, "pit {pit}");
        assert_eq!(ridge, 1.0, "nothing rises above a ridge");
        assert!(pit < plain && plain <= ridge, "{pit} {plain} {ridge}");
        // Beside the ridge the sky is partly hidden.
        assert!(ao[30 * size + 41] < 1.0);
        assert!(ao.iter().all(|v| (0.0..=1.0).contains(v)));
        // Deeper relief (a larger height scale) occludes more.
        let deeper = ambient_occlusion(&h, size, 120.0);
        assert!(deeper[11 * size + 11] < pit);
    }

    #[test]
    fn it_tiles_shifting_the_input_shifts_the_output() {
        let size = 48;
        let h = bumps(size);
        let ao = ambient_occlusion(&h, size, 60.0);
        let (sx, sy) = (17, 29);
        let shifted: Vec<f32> = (0..size * size)
            .map(|i| {
                let (x, y) = (i % size, i / size);
                h[((y + sy) % size) * size + (x + sx) % size]
            })
            .collect();
        let ao2 = ambient_occlusion(&shifted, size, 60.0);
        for y in 0..size {
            for x in 0..size {
                assert_eq!(
                    ao2[y * size + x],
                    ao[((y + sy) % size) * size + (x + sx) % size],
                    "({x}, {y})"
                );
            }
        }
        assert!(ao.iter().any(|&v| v < 0.99), "the bumps occlude somewhere");
    }

    #[test]
    fn nan_and_bad_shapes_do_not_panic() {
        let mut h = bumps(16);
        h[5] = f32::NAN;
        let ao = ambient_occlusion(&h, 16, 50.0);
        assert!(ao.iter().all(|v| (0.0..=1.0).contains(v)));
        assert_eq!(ambient_occlusion(&[0.5; 3], 2, 1.0), vec![1.0; 3]);
    }

    #[test]
    fn packed_textures_put_each_map_in_its_channel() {
        let ao = [0.1, 0.2, 0.3, 0.4];
        let rough = [0.5, 0.6, 0.7, 0.8];
        let orm = pack_orm(&ao, &rough, 2);
        assert_eq!((orm.c, orm.h, orm.w), (3, 2, 2));
        assert_eq!(orm.plane(0), ao);
        assert_eq!(orm.plane(1), rough);
        assert_eq!(orm.plane(2), [0.0; 4]);
        let mr = pack_metallic_roughness(&rough, 2);
        assert_eq!(mr.plane(0), [1.0; 4]);
        assert_eq!(mr.plane(1), rough);
        assert_eq!(mr.plane(2), [0.0; 4]);
    }
}
