// The spectrum term of the capture loss, twin of swatch_optim::spectrum:
//   S = (1/B) Σ_b |log10(P_b + ε) − t_b|,  P_b = Σ_(k in band b) |F_k|² / (h·w·N_b),
// F the 2-D DFT of the render's Rec. 709 luminance, t_b the photo's log band powers (computed
// on the host), and its gradient ∂(w·S)/∂y = Re(IDFT_unnormalised(c ⊙ F)) with
// c_k = 2w · sign(d_b) / (B · ln10 · (P_b + ε) · h·w·N_b).
//
// The DFTs are direct sums along one axis per dispatch (rows, then columns), one invocation
// per output value, twiddles from exact integer phases: O(n³) for an n² image, which is a few
// hundredths of the VGG's work at the loss's sizes. Every sum has a fixed order (no atomics).
//
// The table holds, from table_at: per frequency its band (0: none, as an exact f32), then the
// bands' CSR offsets (B + 2 values), then the frequencies of each band, then t_b (B values).
// `stats` holds P_b at 1..=B and c_b at B + 2 + b.

struct Params {
    h: u32,
    w: u32,
    bands: u32,
    // DFT: values per line, step between them, number of lines, step between lines.
    len: u32,
    stride: u32,
    lines: u32,
    line_stride: u32,
    // Offsets into the table: CSR offsets, band frequencies, targets.
    offsets_at: u32,
    freqs_at: u32,
    target_at: u32,
    // −1 forward, +1 inverse.
    sign: f32,
    weight: f32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> image: array<f32>;
@group(0) @binding(2) var<storage, read> src: array<vec2<f32>>;
@group(0) @binding(3) var<storage, read_write> dst: array<vec2<f32>>;
@group(0) @binding(4) var<storage, read> table: array<f32>;
@group(0) @binding(5) var<storage, read_write> stats: array<f32>;
@group(0) @binding(6) var<storage, read_write> values: array<f32>;
@group(0) @binding(7) var<storage, read_write> grad: array<f32>;

const LUMA = vec3<f32>(0.2126, 0.7152, 0.0722);
const EPS: f32 = 1e-12;
const TAU: f32 = 6.283185307179586;
const LN10: f32 = 2.302585092994046;

fn flat(gid: vec3<u32>, nwg: vec3<u32>) -> u32 {
    return gid.x + gid.y * nwg.x * WG;
}

// dst[p] = (Σ_c LUMA_c · image[c·n + p], 0).
@compute @workgroup_size(256)
fn spectrum_luma(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = flat(gid, nwg);
    let n = p.h * p.w;
    if i >= n {
        return;
    }
    let y = LUMA.x * image[i] + LUMA.y * image[n + i] + LUMA.z * image[2u * n + i];
    dst[i] = vec2<f32>(y, 0.0);
}

// One DFT along lines: dst[base + k·stride] = Σ_j src[base + j·stride] · e^(sign·2πi·kj/len).
@compute @workgroup_size(256)
fn spectrum_dft(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = flat(gid, nwg);
    if i >= p.len * p.lines {
        return;
    }
    let line = i / p.len;
    let k = i % p.len;
    let base = line * p.line_stride;
    var acc = vec2<f32>(0.0, 0.0);
    var phase = 0u;
    for (var j = 0u; j < p.len; j++) {
        let a = TAU * f32(phase) / f32(p.len);
        let t = vec2<f32>(cos(a), p.sign * sin(a));
        let v = src[base + j * p.stride];
        acc += vec2<f32>(v.x * t.x - v.y * t.y, v.x * t.y + v.y * t.x);
        phase += k;
        if phase >= p.len {
            phase -= p.len;
        }
    }
    dst[base + k * p.stride] = acc;
}

// Workgroup b − 1 leaves stats[b] = P_b, the band's mean power over h·w.
@compute @workgroup_size(256)
fn spectrum_power(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let b = wid.x + 1u;
    let start = u32(table[p.offsets_at + b]);
    let end = u32(table[p.offsets_at + b + 1u]);
    var acc = 0.0;
    for (var e = start + lid; e < end; e += WG) {
        let f = src[u32(table[p.freqs_at + e])];
        acc += dot(f, f);
    }
    let sum = tree_sum(lid, acc);
    if lid == 0u {
        stats[b] = sum / (f32(p.h * p.w) * f32(max(end - start, 1u)));
    }
}

// values[3] = S and stats[B + 2 + b] = c_b / n_b (one invocation: B is at most a few
// thousand).
@compute @workgroup_size(1)
fn spectrum_value() {
    let nb = f32(max(p.bands, 1u));
    let hw = f32(p.h * p.w);
    var s = 0.0;
    for (var b = 1u; b <= p.bands; b++) {
        let pw = stats[b] + EPS;
        let d = log(pw) / LN10 - table[p.target_at + b - 1u];
        s += abs(d);
        let count = f32(max(u32(table[p.offsets_at + b + 1u]) - u32(table[p.offsets_at + b]), 1u));
        stats[p.bands + 2u + b] = 2.0 * p.weight * sign(d) / (nb * LN10 * pw * hw * count);
    }
    values[3] = s / nb;
}

// dst[k] = c_(band k) · src[k]; frequencies in no band get 0.
@compute @workgroup_size(256)
fn spectrum_scale(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = flat(gid, nwg);
    if i >= p.h * p.w {
        return;
    }
    let b = u32(table[i]);
    var c = 0.0;
    if b > 0u {
        c = stats[p.bands + 2u + b];
    }
    dst[i] = c * src[i];
}

// grad[c·n + p] += LUMA_c · Re(src[p]).
@compute @workgroup_size(256)
fn spectrum_accumulate(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = flat(gid, nwg);
    let n = p.h * p.w;
    if i >= n {
        return;
    }
    let g = src[i].x;
    grad[i] += LUMA.x * g;
    grad[n + i] += LUMA.y * g;
    grad[2u * n + i] += LUMA.z * g;
}
