// The differentiable flash renderer with its height-to-normal step, twin of
// swatch_core::render::{render, render_backward} (SPEC "Height to normal", "Flash renderer").
//
// Maps are 5 × R × R (height, albedo RGB, roughness); the image is 3 × R × R.
//
// Height to normal: forward differences with wrap-around,
//   dx = h[i][j+1] − h[i][j],  dy = h[i+1][j] − h[i][j],  s = H·R/768,
//   n = normalize(−s·dx, s·dy, 1).
// Geometry: pixel (i, j) sits at x = ((j + ½)/R − ½)·4, y = −((i + ½)/R − ½)·4 on a 4×4
// plane; camera and flash at (0, 0, 4): l = v = normalize(c − p), d² = |c − p|².
// Shading (GGX / Smith-Schlick / Schlick with v·h = 1, so F = F0, the specular level: the
// optimiser holds u = ln(F0 / f0_base), so F0 = clamp(f0_base·exp(u), f0_lo, f0_hi)),
// t = max(n·l, 0):
//   α = ρ², D = α² / (π·(t²(α² − 1) + 1)² + ε), k = max(α/2, ε), G1 = t / (t(1 − k) + k),
//   spec = D·F0·G1² / (4t² + ε), E = t · 16π·S / (d² + ε),
//   I_lin,c = (albedo_c/π + spec) · E,  I_c = clamp(I_lin,c, 1e-6, 1)^(1/2.2).
// Every clamp passes the gradient inside its closed interval, bounds included, and none
// strictly outside it (PyTorch's clamp convention).
//
// Backward, per pixel: the chain rule through the expressions above (written out in
// shade_backward) gives ∂L/∂albedo, ∂L/∂ρ, ∂L/∂S and ∂L/∂n; the normalisation Jacobian
// gives ∂L/∂u = (∂L/∂n − n(n·∂L/∂n))/|u| with u = (−s·dx, s·dy, 1), hence
//   ∂L/∂dx = −s·∂L/∂u₀,  ∂L/∂dy = s·∂L/∂u₁,  ∂L/∂s = −dx·∂L/∂u₀ + dy·∂L/∂u₁.
// The adjoint of the differences scatters onto the height (render_bwd_height):
//   ∂L/∂h[i][j] = ddx[i][j−1] − ddx[i][j] + ddy[i−1][j] − ddy[i][j]   (indices wrap),
// and ∂L/∂H = (R/768)·Σ ∂L/∂s, ∂L/∂S = Σ per-pixel ∂L/∂S, ∂L/∂u = F0·Σ per-pixel ∂L/∂F0
// (zero where F0 lies outside its range), summed deterministically: one partial per
// workgroup of 256 pixels (fixed tree), then reduce_rows (reduce.wgsl).
//
// H, S and u are read from (and their gradients written to) flat arrays at given offsets,
// so they can live beside the prior weights in the optimiser's parameter array.

struct Params {
    r: u32,            // resolution R
    n: u32,            // R·R
    h_at: u32,         // offset of H in `scalars`
    s_at: u32,         // offset of S in `scalars`
    inv_r: f32,        // 1/R, rounded once on the host as the CPU code does
    r_over_ref: f32,   // R/768
    groups: u32,       // workgroups of render_bwd (partials per row)
    f0_at: u32,        // offset of u = ln(F0 / f0_base) in `scalars`
    f0_lo: f32,        // F0's range (swatch_core::render::SPECULAR_RANGE)
    f0_hi: f32,
    f0_base: f32,      // SPEC.md's F0, where u = 0
    _pad0: u32,
}

const WG: u32 = 256u;
const PI = 3.141592653589793;
const PLANE_SIDE = 4.0;
const CAMERA_Z = 4.0;
const EPS = 1e-6;
const I_MIN = 1e-6;
const INV_GAMMA = 1.0 / 2.2;
const FLASH_POWER = 16.0 * 3.141592653589793;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> maps: array<f32>;
@group(0) @binding(2) var<storage, read> scalars: array<f32>;
@group(0) @binding(3) var<storage, read_write> image: array<f32>;
@group(0) @binding(4) var<storage, read> d_image: array<f32>;
@group(0) @binding(5) var<storage, read_write> d_maps: array<f32>;
// Per-pixel ∂L/∂dx (first R·R values) and ∂L/∂dy (next R·R), written by render_bwd…
@group(0) @binding(6) var<storage, read_write> ddxy: array<f32>;
// …and read back by render_bwd_height.
@group(0) @binding(7) var<storage, read> ddxy_in: array<f32>;
// Per-workgroup partial sums: ∂L/∂s in [0, groups), ∂L/∂S in [groups, 2·groups), ∂L/∂F0 in
// [2·groups, 3·groups).
@group(0) @binding(8) var<storage, read_write> partials: array<f32>;

var<workgroup> tree_s: array<f32, 256>;
var<workgroup> tree_light: array<f32, 256>;
var<workgroup> tree_f0: array<f32, 256>;

struct Pixel {
    n: vec3<f32>,
    albedo: vec3<f32>,
    rough: f32,
    l: vec3<f32>,
    inv_d2: f32,
    light: f32,
    f0: f32,
    dx: f32,
    dy: f32,
}

// The unit normal for differences (dx, dy) and slope factor s.
fn normal_from_differences(dx: f32, dy: f32, s: f32) -> vec3<f32> {
    let u0 = -s * dx;
    let u1 = s * dy;
    let inv = 1.0 / sqrt(u0 * u0 + u1 * u1 + 1.0);
    return vec3<f32>(u0 * inv, u1 * inv, inv);
}

// Backward of normal_from_differences: (∂L/∂dx, ∂L/∂dy, ∂L/∂s) from ∂L/∂n.
fn normal_from_differences_backward(dx: f32, dy: f32, s: f32, dn: vec3<f32>) -> vec3<f32> {
    let u0 = -s * dx;
    let u1 = s * dy;
    let inv = 1.0 / sqrt(u0 * u0 + u1 * u1 + 1.0);
    let n = vec3<f32>(u0 * inv, u1 * inv, inv);
    let ndn = n.x * dn.x + n.y * dn.y + n.z * dn.z;
    let du0 = (dn.x - n.x * ndn) * inv;
    let du1 = (dn.y - n.y * ndn) * inv;
    return vec3<f32>(-s * du0, s * du1, -dx * du0 + dy * du1);
}

// Pixel (i, j): its normal from the height plane, its material, its light.
fn load_pixel(i: u32, j: u32) -> Pixel {
    let r = p.r;
    let k = i * r + j;
    let hv = maps[k];
    let dx = maps[i * r + (j + 1u) % r] - hv;
    let dy = maps[((i + 1u) % r) * r + j] - hv;
    let s = scalars[p.h_at] * p.r_over_ref;
    let x = ((f32(j) + 0.5) * p.inv_r - 0.5) * PLANE_SIDE;
    let y = -((f32(i) + 0.5) * p.inv_r - 0.5) * PLANE_SIDE;
    let cx = -x;
    let cy = -y;
    let cz = f32(CAMERA_Z);
    let d2 = cx * cx + cy * cy + cz * cz;
    let inv = 1.0 / sqrt(d2);
    var px: Pixel;
    px.n = normal_from_differences(dx, dy, s);
    px.albedo = vec3<f32>(maps[p.n + k], maps[2u * p.n + k], maps[3u * p.n + k]);
    px.rough = maps[4u * p.n + k];
    px.l = vec3<f32>(cx * inv, cy * inv, cz * inv);
    px.inv_d2 = 1.0 / (d2 + EPS);
    px.light = scalars[p.s_at];
    px.f0 = clamp(p.f0_base * exp(scalars[p.f0_at]), p.f0_lo, p.f0_hi);
    px.dx = dx;
    px.dy = dy;
    return px;
}

fn n_dot_l(px: Pixel) -> f32 {
    return px.n.x * px.l.x + px.n.y * px.l.y + px.n.z * px.l.z;
}

// The display curve clamp(x, 1e-6, 1)^(1/2.2).
fn tone(x: f32) -> f32 {
    return pow(min(max(x, I_MIN), 1.0), INV_GAMMA);
}

// Backward of tone for an incoming gradient d.
fn tone_backward(x: f32, d: f32) -> f32 {
    if x >= I_MIN && x <= 1.0 {
        return d * pow(x, INV_GAMMA - 1.0) * INV_GAMMA;
    }
    return 0.0;
}

// Linear intensity per colour channel.
fn shade(px: Pixel) -> vec3<f32> {
    let t = max(n_dot_l(px), 0.0);
    let alpha = px.rough * px.rough;
    let a2 = alpha * alpha;
    let b = t * t * (a2 - 1.0) + 1.0;
    let d = a2 / (PI * b * b + EPS);
    let k = max(alpha * 0.5, EPS);
    let g1 = t / (t * (1.0 - k) + k);
    let spec = d * px.f0 * g1 * g1 / (4.0 * t * t + EPS);
    let e = t * px.inv_d2 * FLASH_POWER * px.light;
    return vec3<f32>(
        (px.albedo.x / PI + spec) * e,
        (px.albedo.y / PI + spec) * e,
        (px.albedo.z / PI + spec) * e,
    );
}

struct ShadeGrad {
    dn: vec3<f32>,
    d_albedo: vec3<f32>,
    d_rough: f32,
    d_light: f32,
    d_f0: f32,
}

// Backward of tone ∘ shade: from ∂L/∂I to (∂L/∂n, ∂L/∂albedo, ∂L/∂ρ, ∂L/∂S, ∂L/∂F0).
fn shade_backward(px: Pixel, di: vec3<f32>) -> ShadeGrad {
    let ndl = n_dot_l(px);
    let t = max(ndl, 0.0);
    let alpha = px.rough * px.rough;
    let a2 = alpha * alpha;
    let b = t * t * (a2 - 1.0) + 1.0;
    let den_d = PI * b * b + EPS;
    let d = a2 / den_d;
    let k_raw = alpha * 0.5;
    let k = max(k_raw, EPS);
    let den_g = t * (1.0 - k) + k;
    let g1 = t / den_g;
    let g = g1 * g1;
    let q = 4.0 * t * t + EPS;
    let spec = d * px.f0 * g / q;
    let power = px.inv_d2 * FLASH_POWER;
    let e = t * power * px.light;

    // I_lin,c = f_c · e with f_c = albedo_c/π + spec.
    var d_e = 0.0;
    var d_spec = 0.0;
    var d_albedo = vec3<f32>(0.0);
    for (var c = 0u; c < 3u; c++) {
        let f = px.albedo[c] / PI + spec;
        let dl = tone_backward(f * e, di[c]);
        d_e += dl * f;
        d_spec += dl * e;
        d_albedo[c] = dl * e / PI;
    }
    var d_t = d_e * power * px.light;
    let d_light = d_e * t * power;
    // spec = D·F0·G / q.
    let d_d = d_spec * px.f0 * g / q;
    let d_g = d_spec * d * px.f0 / q;
    let d_f0 = d_spec * d * g / q;
    d_t += -d_spec * spec / q * 8.0 * t;
    // G = g1², g1 = t / (t(1 − k) + k).
    let d_g1 = d_g * 2.0 * g1;
    let den_g2 = den_g * den_g;
    d_t += d_g1 * k / den_g2;
    let d_k = -d_g1 * t * (1.0 - t) / den_g2;
    var d_alpha = 0.0;
    if k_raw >= EPS {
        d_alpha = d_k * 0.5;
    }
    // D = a2 / (π b² + ε), b = t²(a2 − 1) + 1.
    let d_den = -d_d * d / den_d;
    let d_b = d_den * 2.0 * PI * b;
    d_t += d_b * 2.0 * t * (a2 - 1.0);
    let d_a2 = d_d / den_d + d_b * t * t;
    d_alpha += d_a2 * 2.0 * alpha;
    var out: ShadeGrad;
    out.d_rough = d_alpha * 2.0 * px.rough;
    var d_ndl = 0.0;
    if ndl >= 0.0 {
        d_ndl = d_t;
    }
    out.dn = vec3<f32>(d_ndl * px.l.x, d_ndl * px.l.y, d_ndl * px.l.z);
    out.d_albedo = d_albedo;
    out.d_light = d_light;
    out.d_f0 = d_f0;
    return out;
}

// One thread per pixel: the tone-mapped colour.
@compute @workgroup_size(256)
fn render_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    let lin = shade(load_pixel(idx / p.r, idx % p.r));
    image[idx] = tone(lin.x);
    image[p.n + idx] = tone(lin.y);
    image[2u * p.n + idx] = tone(lin.z);
}

// One thread per pixel: albedo and roughness gradients into d_maps planes 1–4, difference
// gradients into ddxy, and this workgroup's partial sums of ∂L/∂s, ∂L/∂S and ∂L/∂F0.
@compute @workgroup_size(256)
fn render_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    var ds = 0.0;
    var dsl = 0.0;
    var df0 = 0.0;
    // No early return: every thread must reach the barriers below.
    if idx < p.n {
        let px = load_pixel(idx / p.r, idx % p.r);
        let gi = vec3<f32>(d_image[idx], d_image[p.n + idx], d_image[2u * p.n + idx]);
        let sg = shade_backward(px, gi);
        d_maps[p.n + idx] = sg.d_albedo.x;
        d_maps[2u * p.n + idx] = sg.d_albedo.y;
        d_maps[3u * p.n + idx] = sg.d_albedo.z;
        d_maps[4u * p.n + idx] = sg.d_rough;
        let s = scalars[p.h_at] * p.r_over_ref;
        let nb = normal_from_differences_backward(px.dx, px.dy, s, sg.dn);
        ddxy[idx] = nb.x;
        ddxy[p.n + idx] = nb.y;
        ds = nb.z;
        dsl = sg.d_light;
        // ∂F0/∂u = F0, inside the clamp only.
        let f0 = p.f0_base * exp(scalars[p.f0_at]);
        if f0 >= p.f0_lo && f0 <= p.f0_hi {
            df0 = sg.d_f0 * f0;
        }
    }
    tree_s[lid] = ds;
    tree_light[lid] = dsl;
    tree_f0[lid] = df0;
    workgroupBarrier();
    for (var st = WG / 2u; st > 0u; st >>= 1u) {
        if lid < st {
            tree_s[lid] += tree_s[lid + st];
            tree_light[lid] += tree_light[lid + st];
            tree_f0[lid] += tree_f0[lid + st];
        }
        workgroupBarrier();
    }
    if lid == 0u {
        let group = wid.x + wid.y * nwg.x;
        partials[group] = tree_s[0];
        partials[p.groups + group] = tree_light[0];
        partials[2u * p.groups + group] = tree_f0[0];
    }
}

// One thread per pixel: the adjoint of the forward differences, into d_maps plane 0.
@compute @workgroup_size(256)
fn render_bwd_height(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    let r = p.r;
    let i = idx / r;
    let j = idx % r;
    let up = (i + r - 1u) % r;
    let left = (j + r - 1u) % r;
    d_maps[idx] = ddxy_in[i * r + left] - ddxy_in[idx] + ddxy_in[p.n + up * r + j]
        - ddxy_in[p.n + idx];
}
