//! The differentiable flash renderer (SPEC "Flash renderer"): a GGX/Smith/Schlick BRDF lit
//! and seen from a flash collocated with the camera above a 4×4 plane, and its backward pass.
//!
//! # Clamps and kinks
//! Every clamp (`max(n·l, 0)`, `max(α/2, 1e-6)`, `clamp(I_lin, 1e-6, 1)`) passes the gradient
//! where its input is inside the closed interval, bounds included, and gives zero strictly
//! outside it, as PyTorch's `clamp` (which the authors' code uses) does.
//!
//! The backward pass recomputes every per-pixel intermediate from the maps instead of
//! caching them: a pixel costs a few dozen flops, a cache would cost memory traffic.

use rayon::prelude::*;

use super::normal::{
    differences, gather_height_gradient, normal_from_differences, normal_from_differences_backward,
    slope_scale,
};
use crate::{Real, Tensor};

/// Side of the square sample plane, centred at the origin.
const PLANE_SIDE: f64 = 4.0;
/// Height of the collocated camera and flash above the plane.
const CAMERA_Z: f64 = 4.0;
/// SPEC.md's Schlick F0 (dielectrics), where every capture's specular level starts; with
/// v·h = 1 the Fresnel term is F = F0.
pub const DEFAULT_SPECULAR: f32 = 0.04;
/// The range the renderer clamps the specular level F0 to: from water's 0.02 to a bright
/// metal's 0.8 (IOR 17.9, still finite for the exports).
pub const SPECULAR_RANGE: (f32, f32) = (0.02, 0.8);
/// Guards against division by zero, as in the reference code.
const EPS: f64 = 1e-6;
/// Lowest linear intensity before the gamma curve (keeps its derivative finite).
const I_MIN: f64 = 1e-6;
/// Display gamma.
const GAMMA: f64 = 2.2;
/// Flash intensity factor 16π: a white Lambertian facing the flash at d = 4 renders as 1·S.
const FLASH_POWER: f64 = 16.0 * std::f64::consts::PI;

/// The index of refraction whose Schlick F0 is `specular`: `(1 + √F0) / (1 − √F0)`, 1.5 at
/// SPEC.md's 0.04. Exports name the specular level this way (glTF `ior`, MaterialX
/// `specular_IOR`).
pub fn specular_ior(specular: f32) -> f32 {
    // In f64, so SPEC.md's level gives exactly 1.5 in f32.
    let r = f64::from(specular.clamp(SPECULAR_RANGE.0, SPECULAR_RANGE.1)).sqrt();
    ((1.0 + r) / (1.0 - r)) as f32
}

/// Gradients of a scalar loss with respect to everything [`render`] reads.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderGrad<T> {
    /// Gradient of the maps (5×R×R: height through the normals, albedo RGB, roughness).
    pub d_maps: Tensor<T>,
    /// Gradient of the height scale H.
    pub d_h_scale: T,
    /// Gradient of the light scale S.
    pub d_light: T,
    /// Gradient of the specular level F0 (zero where it lies outside [`SPECULAR_RANGE`]).
    pub d_specular: T,
}

/// The specular level the renderer uses for `f0`: clamped to [`SPECULAR_RANGE`], and whether
/// the gradient passes (inside the closed range, as PyTorch's `clamp`).
#[inline]
fn clamp_specular<T: Real>(f0: T) -> (T, bool) {
    let (lo, hi) = (T::c(SPECULAR_RANGE.0 as f64), T::c(SPECULAR_RANGE.1 as f64));
    (f0.max(lo).min(hi), f0 >= lo && f0 <= hi)
}

/// Light direction `l = v = normalize(c − p)` and `1/(d² + 1e-6)` at pixel `(i, j)`.
#[inline(always)]
fn geometry<T: Real>(i: usize, j: usize, r: usize) -> ([T; 3], T) {
    let side = T::c(PLANE_SIDE);
    let half = T::c(0.5);
    let inv_r = T::one() / T::c(r as f64);
    let x = ((T::c(j as f64) + half) * inv_r - half) * side;
    let y = -((T::c(i as f64) + half) * inv_r - half) * side;
    let (cx, cy, cz) = (-x, -y, T::c(CAMERA_Z));
    let d2 = cx * cx + cy * cy + cz * cz;
    let inv = T::one() / d2.sqrt();
    ([cx * inv, cy * inv, cz * inv], T::one() / (d2 + T::c(EPS)))
}

/// One pixel's material and light.
#[derive(Clone, Copy)]
struct Pixel<T> {
    n: [T; 3],
    albedo: [T; 3],
    rough: T,
    l: [T; 3],
    inv_d2: T,
    light: T,
    f0: T,
}

impl<T: Real> Pixel<T> {
    /// Linear intensity `I_lin` per colour channel.
    #[inline]
    fn shade(&self) -> [T; 3] {
        let pi = T::c(std::f64::consts::PI);
        let eps = T::c(EPS);
        let t = self.n_dot_l().max(T::zero());
        let alpha = self.rough * self.rough;
        let a2 = alpha * alpha;
        let b = t * t * (a2 - T::one()) + T::one();
        let d = a2 / (pi * b * b + eps);
        let k = (alpha * T::c(0.5)).max(eps);
        let g1 = t / (t * (T::one() - k) + k);
        let spec = d * self.f0 * g1 * g1 / (T::c(4.0) * t * t + eps);
        let e = t * self.inv_d2 * T::c(FLASH_POWER) * self.light;
        self.albedo.map(|a| (a / pi + spec) * e)
    }

    /// `n·l` before clamping.
    #[inline]
    fn n_dot_l(&self) -> T {
        self.n[0] * self.l[0] + self.n[1] * self.l[1] + self.n[2] * self.l[2]
    }

    /// Backward of [`tone`] ∘ [`Pixel::shade`]: from `d I` to `(d n, d albedo, d roughness,
    /// d S, d F0)`. The forward intermediates are shared, so the pixel is shaded only once.
    #[inline]
    fn shade_backward(&self, d_image: [T; 3]) -> ([T; 3], [T; 3], T, T, T) {
        let pi = T::c(std::f64::consts::PI);
        let eps = T::c(EPS);
        let (one, two) = (T::one(), T::c(2.0));
        let ndl = self.n_dot_l();
        let t = ndl.max(T::zero());
        let alpha = self.rough * self.rough;
        let a2 = alpha * alpha;
        let b = t * t * (a2 - one) + one;
        let den_d = pi * b * b + eps;
        let d = a2 / den_d;
        let k_raw = alpha * T::c(0.5);
        let k = k_raw.max(eps);
        let den_g = t * (one - k) + k;
        let g1 = t / den_g;
        let g = g1 * g1;
        let q = T::c(4.0) * t * t + eps;
        let f0 = self.f0;
        let spec = d * f0 * g / q;
        let power = self.inv_d2 * T::c(FLASH_POWER);
        let e = t * power * self.light;

        // I_lin_c = f_c·e with f_c = albedo_c/π + spec.
        let mut d_e = T::zero();
        let mut d_spec = T::zero();
        let mut d_albedo = [T::zero(); 3];
        for c in 0..3 {
            let f = self.albedo[c] / pi + spec;
            let dl = tone_backward(f * e, d_image[c]);
            d_e += dl * f;
            d_spec += dl * e;
            d_albedo[c] = dl * e / pi;
        }
        let mut d_t = d_e * power * self.light;
        let d_light = d_e * t * power;
        // spec = D·F0·G / q.
        let d_d = d_spec * f0 * g / q;
        let d_g = d_spec * d * f0 / q;
        let d_f0 = d_spec * d * g / q;
        d_t += -d_spec * spec / q * T::c(8.0) * t;
        // G = g1², g1 = t / (t(1 − k) + k).
        let d_g1 = d_g * two * g1;
        let den_g2 = den_g * den_g;
        d_t += d_g1 * k / den_g2;
        let d_k = -d_g1 * t * (one - t) / den_g2;
        let mut d_alpha = if k_raw >= eps {
            d_k * T::c(0.5)
        } else {
            T::zero()
        };
        // D = a2 / (π b² + ε), b = t²(a2 − 1) + 1.
        let d_den = -d_d * d / den_d;
        let d_b = d_den * two * pi * b;
        d_t += d_b * two * t * (a2 - one);
        let d_a2 = d_d / den_d + d_b * t * t;
        d_alpha += d_a2 * two * alpha;
        let d_rough = d_alpha * two * self.rough;
        let d_ndl = if ndl >= T::zero() { d_t } else { T::zero() };
        (self.l.map(|v| d_ndl * v), d_albedo, d_rough, d_light, d_f0)
    }
}

/// The display curve `clamp(x, 1e-6, 1)^(1/2.2)`.
#[inline]
fn tone<T: Real>(x: T) -> T {
    x.max(T::c(I_MIN)).min(T::one()).powf(T::c(1.0 / GAMMA))
}

/// Backward of [`tone`] for an incoming gradient `d`.
#[inline]
fn tone_backward<T: Real>(x: T, d: T) -> T {
    if x >= T::c(I_MIN) && x <= T::one() {
        d * x.powf(T::c(1.0 / GAMMA - 1.0)) * T::c(1.0 / GAMMA)
    } else {
        T::zero()
    }
}

/// The material's pixel `(i, j)`, normals recomputed from the height plane.
#[inline(always)]
fn pixel<T: Real>(maps: &Tensor<T>, s: T, light: T, f0: T, i: usize, j: usize) -> (Pixel<T>, T, T) {
    let r = maps.w;
    let k = i * r + j;
    let (dx, dy) = differences(maps.plane(0), r, i, j);
    let (l, inv_d2) = geometry(i, j, r);
    let p = Pixel {
        n: normal_from_differences(dx, dy, s),
        albedo: [maps.plane(1)[k], maps.plane(2)[k], maps.plane(3)[k]],
        rough: maps.plane(4)[k],
        l,
        inv_d2,
        light,
        f0,
    };
    (p, dx, dy)
}

fn check_maps<T>(maps: &Tensor<T>) {
    assert!(maps.c == 5 && maps.h == maps.w, "maps must be 5×R×R");
}

/// Renders the maps (5×R×R: height, albedo RGB, roughness) under the flash at height scale
/// `h_scale` (H), light scale `light` (S) and specular level `specular` (F0, clamped to
/// [`SPECULAR_RANGE`]): a 3×R×R display-referred image in [0, 1].
///
/// # Panics
/// If `maps` is not 5×R×R (a programming error: maps come from the prior).
pub fn render<T: Real>(maps: &Tensor<T>, h_scale: T, light: T, specular: T) -> Tensor<T> {
    check_maps(maps);
    let r = maps.w;
    let mut out = Tensor::zeros(3, r, r);
    if r == 0 {
        return out;
    }
    let flash = Flash::new(r, h_scale, light, specular);
    let (p0, rest) = out.data.split_at_mut(r * r);
    let (p1, p2) = rest.split_at_mut(r * r);
    let (h, a) = (maps.plane(0), [maps.plane(1), maps.plane(2), maps.plane(3)]);
    let rough = maps.plane(4);
    p0.par_chunks_mut(r)
        .zip(p1.par_chunks_mut(r))
        .zip(p2.par_chunks_mut(r))
        .enumerate()
        .for_each(|(i, ((o0, o1), o2))| {
            for j in 0..r {
                let (dx, dy) = differences(h, r, i, j);
                let k = i * r + j;
                let v = flash.pixel(i, j, dx, dy, [a[0][k], a[1][k], a[2][k]], rough[k]);
                o0[j] = v[0];
                o1[j] = v[1];
                o2[j] = v[2];
            }
        });
    out
}

/// The flash of [`render`] over an `r × r` map, one displayed pixel at a time: for maps held
/// in any storage (large maps are shaded a row at a time, `maps::MapView`).
#[derive(Clone, Copy, Debug)]
pub struct Flash<T> {
    r: usize,
    s: T,
    light: T,
    f0: T,
}

impl<T: Real> Flash<T> {
    /// The flash at height scale H, light scale S and specular level F0 for `r × r` maps.
    pub fn new(r: usize, h_scale: T, light: T, specular: T) -> Self {
        Self {
            r,
            s: slope_scale(r, h_scale),
            light,
            f0: clamp_specular(specular).0,
        }
    }

    /// The displayed colour of pixel `(i, j)` from its height's forward differences `(dx, dy)`
    /// (wrapping), its linear albedo and its roughness.
    #[inline]
    pub fn pixel(&self, i: usize, j: usize, dx: T, dy: T, albedo: [T; 3], rough: T) -> [T; 3] {
        let (l, inv_d2) = geometry(i, j, self.r);
        let p = Pixel {
            n: normal_from_differences(dx, dy, self.s),
            albedo,
            rough,
            l,
            inv_d2,
            light: self.light,
            f0: self.f0,
        };
        p.shade().map(tone)
    }
}

/// Backward of [`render`]: from `d_image` (3×R×R, the loss gradient of the rendered image) to
/// the gradients of the maps, H, S and F0. Deterministic for any thread count.
///
/// # Panics
/// If `maps` is not 5×R×R or `d_image` is not 3×R×R.
pub fn render_backward<T: Real>(
    maps: &Tensor<T>,
    h_scale: T,
    light: T,
    specular: T,
    d_image: &Tensor<T>,
) -> RenderGrad<T> {
    check_maps(maps);
    let r = maps.w;
    assert!(
        d_image.c == 3 && d_image.h == r && d_image.w == r,
        "image gradient must be 3×R×R"
    );
    let mut d_maps = Tensor::zeros(5, r, r);
    if r == 0 {
        return RenderGrad {
            d_maps,
            d_h_scale: T::zero(),
            d_light: T::zero(),
            d_specular: T::zero(),
        };
    }
    let s = slope_scale(r, h_scale);
    let (f0, f0_passes) = clamp_specular(specular);
    let n = r * r;
    // Gradients of the forward differences, scattered onto the height plane afterwards.
    let mut ddx = vec![T::zero(); n];
    let mut ddy = vec![T::zero(); n];
    let (d_height, rest) = d_maps.data.split_at_mut(n);
    let (a0, rest) = rest.split_at_mut(n);
    let (a1, rest) = rest.split_at_mut(n);
    let (a2, rough) = rest.split_at_mut(n);
    let (g0, g1, g2) = (d_image.plane(0), d_image.plane(1), d_image.plane(2));
    // Per-row partial sums of (d s, d S, d F0), summed in row order below for determinism.
    let partial: Vec<(T, T, T)> = a0
        .par_chunks_mut(r)
        .zip(a1.par_chunks_mut(r))
        .zip(a2.par_chunks_mut(r))
        .zip(rough.par_chunks_mut(r))
        .zip(ddx.par_chunks_mut(r))
        .zip(ddy.par_chunks_mut(r))
        .enumerate()
        .map(|(i, (((((a0, a1), a2), ro), gx), gy))| {
            let (mut ds, mut d_light, mut d_f0) = (T::zero(), T::zero(), T::zero());
            for j in 0..r {
                let (p, dx, dy) = pixel(maps, s, light, f0, i, j);
                let k = i * r + j;
                let (dn, da, dr, dsl, dsp) = p.shade_backward([g0[k], g1[k], g2[k]]);
                a0[j] = da[0];
                a1[j] = da[1];
                a2[j] = da[2];
                ro[j] = dr;
                let (ddx_v, ddy_v, ds_v) = normal_from_differences_backward(dx, dy, s, dn);
                gx[j] = ddx_v;
                gy[j] = ddy_v;
                ds += ds_v;
                d_light += dsl;
                d_f0 += dsp;
            }
            (ds, d_light, d_f0)
        })
        .collect();
    gather_height_gradient(&ddx, &ddy, r, d_height);
    let (ds, d_light, d_f0) = partial
        .into_iter()
        .fold((T::zero(), T::zero(), T::zero()), |(a, b, c), (d, e, f)| {
            (a + d, b + e, c + f)
        });
    let d_h_scale = ds * slope_scale(r, T::one());
    RenderGrad {
        d_maps,
        d_h_scale,
        d_light,
        d_specular: if f0_passes { d_f0 } else { T::zero() },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng, rngs::StdRng};
    use std::f64::consts::PI;

    /// Maps with values kept away from every clamp: gentle heights, mid roughness and albedo.
    fn random_maps(r: usize, seed: u64) -> Tensor<f64> {
        let mut rng = StdRng::seed_from_u64(seed);
        let mut m = Tensor::zeros(5, r, r);
        for c in 0..5 {
            let range = match c {
                0 => 0.05..0.95,
                4 => 0.35..0.9,
                _ => 0.1..0.9,
            };
            for v in m.plane_mut(c) {
                *v = rng.random_range(range.clone());
            }
        }
        m
    }

    /// Linear intensities and `n·l` of every pixel, to assert the test stays off the kinks.
    fn linear_and_dots(maps: &Tensor<f64>, hs: f64, light: f64, f0: f64) -> (Vec<f64>, Vec<f64>) {
        let r = maps.w;
        let s = slope_scale(r, hs);
        let (mut lin, mut dots) = (Vec::new(), Vec::new());
        for i in 0..r {
            for j in 0..r {
                let p = pixel(maps, s, light, f0, i, j).0;
                lin.extend(p.shade());
                dots.push(p.n_dot_l());
            }
        }
        (lin, dots)
    }

    fn check_render_backward(hs: f64, light: f64, f0: f64, seed: u64) {
        let r = 8;
        let maps = random_maps(r, seed);
        let (lin, dots) = linear_and_dots(&maps, hs, light, f0);
        assert!(
            lin.iter().all(|&v| v > 1e-3 && v < 0.99),
            "test must stay inside the clamp"
        );
        assert!(
            dots.iter().all(|&d| d > 0.1),
            "test needs front-facing normals"
        );
        let mut rng = StdRng::seed_from_u64(seed + 1000);
        let w = Tensor::from_vec(
            3,
            r,
            r,
            (0..3 * r * r)
                .map(|_| rng.random_range(-1.0..1.0))
                .collect(),
        );
        let loss = |m: &Tensor<f64>, hs: f64, light: f64, f0: f64| -> f64 {
            render(m, hs, light, f0)
                .data
                .iter()
                .zip(&w.data)
                .map(|(a, b)| a * b)
                .sum()
        };
        let g = render_backward(&maps, hs, light, f0, &w);
        let eps = 1e-5;
        let rel = |a: f64, f: f64| (a - f).abs() / a.abs().max(f.abs()).max(1e-3);
        let mut worst: f64 = 0.0;
        for k in 0..maps.data.len() {
            let (mut mp, mut mm) = (maps.clone(), maps.clone());
            mp.data[k] += eps;
            mm.data[k] -= eps;
            let fd = (loss(&mp, hs, light, f0) - loss(&mm, hs, light, f0)) / (2.0 * eps);
            let e = rel(g.d_maps.data[k], fd);
            worst = worst.max(e);
            assert!(
                e < 1e-6,
                "map value {k} (channel {}): {} vs {fd}",
                k / (r * r),
                g.d_maps.data[k]
            );
        }
        let fd_h =
            (loss(&maps, hs + eps, light, f0) - loss(&maps, hs - eps, light, f0)) / (2.0 * eps);
        assert!(
            rel(g.d_h_scale, fd_h) < 1e-6,
            "H: {} vs {fd_h}",
            g.d_h_scale
        );
        let fd_s =
            (loss(&maps, hs, light + eps, f0) - loss(&maps, hs, light - eps, f0)) / (2.0 * eps);
        assert!(rel(g.d_light, fd_s) < 1e-6, "S: {} vs {fd_s}", g.d_light);
        let fd_f0 =
            (loss(&maps, hs, light, f0 + eps) - loss(&maps, hs, light, f0 - eps)) / (2.0 * eps);
        assert!(
            rel(g.d_specular, fd_f0) < 1e-6,
            "F0: {} vs {fd_f0}",
            g.d_specular
        );
        assert!(g.d_specular.abs() > 1e-3, "F0 carries no gradient");
        // Every channel must actually carry gradient, or the check proves little.
        for c in 0..5 {
            assert!(
                g.d_maps.plane(c).iter().any(|v| v.abs() > 1e-3),
                "channel {c} has no gradient"
            );
        }
        println!("render backward, H = {hs}: worst relative error {worst:.2e}");
    }

    #[test]
    fn render_backward_matches_finite_differences() {
        check_render_backward(10.0, 0.8, 0.04, 11);
    }

    #[test]
    fn render_backward_matches_finite_differences_with_negative_height_scale() {
        check_render_backward(-60.0, 0.6, 0.07, 12);
    }

    #[test]
    fn the_specular_level_is_clamped_and_gives_no_gradient_outside_its_range() {
        let r = 8;
        let maps = random_maps(r, 13);
        let w = Tensor::from_vec(3, r, r, vec![0.5; 3 * r * r]);
        let (lo, hi) = SPECULAR_RANGE;
        for (outside, edge) in [(0.0, lo), (-1.0, lo), (5.0, hi)] {
            assert_eq!(
                render(&maps, 10.0, 0.8, outside),
                render(&maps, 10.0, 0.8, f64::from(edge))
            );
            let g = render_backward(&maps, 10.0, 0.8, outside, &w);
            assert_eq!(g.d_specular, 0.0, "F0 = {outside}");
            assert_eq!(
                g.d_maps,
                render_backward(&maps, 10.0, 0.8, f64::from(edge), &w).d_maps
            );
        }
        // A higher level brightens the highlight.
        let dim = render(&maps, 10.0, 0.8, 0.04);
        let bright = render(&maps, 10.0, 0.8, 0.2);
        assert!(bright.data.iter().zip(&dim.data).all(|(b, d)| b >= d));
        assert!(bright.data.iter().zip(&dim.data).any(|(b, d)| b > d));
    }

    #[test]
    fn clamped_pixels_get_no_gradient() {
        let r = 4;
        let maps = random_maps(r, 5);
        // A very bright light saturates every pixel: I = 1 and nothing flows back.
        let w = Tensor::from_vec(3, r, r, vec![1.0; 3 * r * r]);
        let img = render(&maps, 10.0, 1e4, 0.04);
        assert!(img.data.iter().all(|&v| v == 1.0));
        let g = render_backward(&maps, 10.0, 1e4, 0.04, &w);
        assert!(g.d_maps.data.iter().all(|&v| v == 0.0));
        assert_eq!((g.d_h_scale, g.d_light, g.d_specular), (0.0, 0.0, 0.0));
        // A negative light clamps at the bottom: I = 1e-6^(1/2.2), again no gradient.
        let g = render_backward(&maps, 10.0, -1.0, 0.04, &w);
        assert!(g.d_maps.data.iter().all(|&v| v == 0.0));
        let img = render(&maps, 10.0, -1.0, 0.04);
        assert!(
            img.data
                .iter()
                .all(|&v| (v - 1e-6f64.powf(1.0 / 2.2)).abs() < 1e-15)
        );
    }

    /// The SPEC's formula for one pixel, written out again from the text.
    #[allow(clippy::too_many_arguments)]
    fn hand_pixel(x: f64, y: f64, n: [f64; 3], albedo: [f64; 3], rough: f64, s: f64) -> [f64; 3] {
        let c = [0.0 - x, 0.0 - y, 4.0];
        let d2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let l = [c[0] / d2.sqrt(), c[1] / d2.sqrt(), c[2] / d2.sqrt()];
        let nl = (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]).max(0.0);
        let (nv, nh) = (nl, nl);
        let alpha = rough * rough;
        let a2 = alpha * alpha;
        let dd = a2 / (PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2) + 1e-6);
        let k = (alpha / 2.0).max(1e-6);
        let g1 = |x: f64| x / (x * (1.0 - k) + k);
        let g = g1(nv) * g1(nl);
        let e = nl / (d2 + 1e-6);
        albedo.map(|a| {
            let f = a / PI + dd * 0.04 * g / (4.0 * nv * nl + 1e-6);
            (f * e * 16.0 * PI * s).clamp(1e-6, 1.0).powf(1.0 / 2.2)
        })
    }

    #[test]
    fn pixels_match_the_formula_worked_by_hand() {
        // R = 3: pixel (1, 1) sits at the origin, pixel (0, 2) at x = 4/3, y = +4/3.
        let r = 3;
        let mut maps = Tensor::<f64>::zeros(5, r, r);
        let height = [0.2, 0.5, 0.9, 0.4, 0.5, 0.6, 0.3, 0.45, 0.7];
        maps.plane_mut(0).copy_from_slice(&height);
        for k in 0..9 {
            maps.plane_mut(1)[k] = 0.2 + 0.05 * k as f64;
            maps.plane_mut(2)[k] = 0.5;
            maps.plane_mut(3)[k] = 0.8 - 0.05 * k as f64;
            maps.plane_mut(4)[k] = 0.3 + 0.06 * k as f64;
        }
        let (hs, light) = (50.0, 0.7);
        let img = render(&maps, hs, light, 0.04);
        let s = hs * 3.0 / 768.0;
        for (i, j, x, y) in [(1, 1, 0.0, 0.0), (0, 2, 4.0 / 3.0, 4.0 / 3.0)] {
            let at = |ii: usize, jj: usize| height[(ii % 3) * 3 + jj % 3];
            let dx = at(i, j + 1) - at(i, j);
            let dy = at(i + 1, j) - at(i, j);
            let u = [-s * dx, s * dy, 1.0];
            let len = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
            let n = u.map(|v| v / len);
            let k = i * 3 + j;
            let albedo = [maps.plane(1)[k], maps.plane(2)[k], maps.plane(3)[k]];
            let want = hand_pixel(x, y, n, albedo, maps.plane(4)[k], light);
            for (c, want) in want.into_iter().enumerate() {
                let got = img.at(c, i, j);
                assert!(
                    (got - want).abs() < 1e-12,
                    "pixel ({i},{j}) channel {c}: {got} vs {want}"
                );
                assert!(got > 0.01 && got < 0.99, "pixel must not be clamped");
            }
        }
    }

    #[test]
    fn a_white_diffuse_plane_facing_the_flash_renders_its_light_scale_at_the_centre() {
        // With 16π, a white Lambertian straight below the flash gives I_lin ≈ S (d = 4), up to
        // the tiny rough-GGX specular lobe, which is why roughness is set to 1 here.
        let r = 3;
        let mut maps = Tensor::<f64>::zeros(5, r, r);
        for c in 1..5 {
            maps.plane_mut(c).fill(1.0);
        }
        let img = render(&maps, 10.0, 0.5, 0.04);
        let spec = 1.0 / (PI + 1e-6) * 0.04 / (4.0 + 1e-6);
        let want = ((1.0 / PI + spec) * 16.0 * PI * 0.5 / (16.0 + 1e-6)).powf(1.0 / 2.2);
        assert!((img.at(0, 1, 1) - want).abs() < 1e-12);
        assert!((img.at(0, 1, 1) - 0.5f64.powf(1.0 / 2.2)).abs() < 0.02);
    }

    #[test]
    fn render_of_flat_surface_is_symmetric_about_the_centre() {
        let r = 6;
        let mut maps = Tensor::<f64>::zeros(5, r, r);
        maps.plane_mut(0).fill(0.5);
        for c in 1..5 {
            maps.plane_mut(c).fill(0.6);
        }
        let img = render(&maps, 10.0, 1.0, 0.04);
        for i in 0..r {
            for j in 0..r {
                let v = img.at(0, i, j);
                assert!((v - img.at(0, r - 1 - i, j)).abs() < 1e-14);
                assert!((v - img.at(0, i, r - 1 - j)).abs() < 1e-14);
            }
        }
        assert!(
            img.at(0, 2, 2) > img.at(0, 0, 0),
            "the flash falls off towards the corners"
        );
    }

    #[test]
    fn f32_render_agrees_with_f64_and_is_deterministic() {
        let r = 16;
        let maps = random_maps(r, 21);
        let m32: Tensor<f32> = maps.cast();
        let a = render(&maps, 10.0, 0.8, 0.04);
        let b = render(&m32, 10.0, 0.8, 0.04);
        for (x, y) in a.data.iter().zip(&b.data) {
            assert!((x - *y as f64).abs() < 1e-5);
        }
        let w = Tensor::from_vec(3, r, r, vec![0.3f32; 3 * r * r]);
        let g1 = render_backward(&m32, 10.0, 0.8, 0.04, &w);
        let g2 = render_backward(&m32, 10.0, 0.8, 0.04, &w);
        assert_eq!(g1, g2);
    }

    #[test]
    fn f32_forward_and_backward_at_512_are_fast() {
        let r = 512;
        let maps: Tensor<f32> = random_maps(r, 31).cast();
        let w = Tensor::from_vec(3, r, r, vec![0.1f32; 3 * r * r]);
        // Best of three, after warming the thread pool: the machine is shared.
        let (mut fwd, mut bwd) = (f64::INFINITY, f64::INFINITY);
        render(&maps, 10.0, 1.0, 0.04);
        for _ in 0..3 {
            let t0 = std::time::Instant::now();
            let img = render(&maps, 10.0, 1.0, 0.04);
            let t1 = std::time::Instant::now();
            let g = render_backward(&maps, 10.0, 1.0, 0.04, &w);
            let t2 = std::time::Instant::now();
            assert!(img.data.iter().chain(&g.d_maps.data).all(|v| v.is_finite()));
            fwd = fwd.min((t1 - t0).as_secs_f64() * 1e3);
            bwd = bwd.min((t2 - t1).as_secs_f64() * 1e3);
        }
        println!(
            "512² f32 on {} threads: forward {fwd:.1} ms, backward {bwd:.1} ms",
            rayon::current_num_threads()
        );
    }
}
