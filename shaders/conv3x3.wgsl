// 3×3 convolution, stride 1, zero padding 1: the VGG layers, twin of
// swatch_optim::cpu::conv3x3 (direct_forward, direct_input_grad). Arrays are channel-major.
//
// Forward:   y[k][p] = b[k] + Σ_c Σ_(r,s) W[k][c][r][s] · x[c][p + (r−1, s−1)]   (x = 0 outside)
// Input gradient (VGG is frozen, no weight gradient):
//   ∂L/∂x[c][q] = Σ_k Σ_(r,s) W[k][c][r][s] · ∂L/∂y[k][q − (r−1, s−1)]
// which is the same convolution of ∂L/∂y with W'[c][k][r][s] = W[k][c][2−r][2−s] (filters
// rotated by 180°, input and output channels swapped). The host builds both filter sets once,
// in the layout wt[(ci·9 + tap)·co_stride + co] (tap = 3r + s, output channels innermost,
// padded to co_stride), so conv3x3_fwd and conv3x3_bwd run the same loop and differ only in
// their epilogue: bias and ReLU forward, the mask [a > 0] of the ReLU that produced this
// layer's input backward.
//
// Tiling. A workgroup of 256 invocations computes a 16×16 tile of output pixels for 32 output
// channels. Input channels are taken in chunks of 8: the chunk's 18×18 input halo and its
// 8 × 9 × 32 filter taps are staged in workgroup memory, then every invocation accumulates
// 4 horizontally adjacent pixels × 8 output channels (32 accumulators as 8 vec4s). Per
// channel and filter row it reads 6 inputs and, per tap, two vec4 filter values that all
// invocations of a subgroup share (a broadcast), for 96 multiply-adds per 9 loads.
//
// Channel parts. An activation larger than one storage binding is split into parts of whole
// channels; a dispatch reads one input part (channels ci_off … ci_off + cin_g − 1 of the
// layer's input) and writes one output part (channels co_off … co_off + cout_g − 1). With
// several input parts the host accumulates (ACCUM) over them, adding the bias in the first
// dispatch and applying ReLU or the mask in the last.
//
// Precision. gpu/src/shaders.rs builds two modules from this file, appending the two
// definitions it leaves out: `stage`, the type of the staged inputs, filters and products,
// and SPLIT:
//   f32: stage = f32, SPLIT false: every tap is added straight onto the f32 accumulators.
//   f16 (`enable f16;` in front): stage = f16, SPLIT true: each input channel's 9 taps are
//   summed in f16 and then added to the f32 accumulators, so sums over channels stay in f32.

struct Params {
    h: u32,          // rows
    w: u32,          // columns
    cin_g: u32,      // input channels in the bound input part
    ci_off: u32,     // layer channel of the part's first input channel
    cout_g: u32,     // output channels in the bound output part
    co_off: u32,     // layer channel of the part's first output channel
    co_stride: u32,  // values per (ci, tap) row of wt
    flags: u32,      // ACCUM | BIAS | RELU | MASK
}

const TILE: u32 = 16u;
const HALO: u32 = 18u;
const HALO2: u32 = 324u;
const CI: u32 = 8u;
const CO: u32 = 32u;
const WG: u32 = 256u;
const ACCUM: u32 = 1u;
const BIAS: u32 = 2u;
const RELU: u32 = 4u;
const MASK: u32 = 8u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> x: array<f32>;
@group(0) @binding(2) var<storage, read> wt: array<f32>;
@group(0) @binding(3) var<storage, read> bias: array<f32>;
@group(0) @binding(4) var<storage, read> mask: array<f32>;
@group(0) @binding(5) var<storage, read_write> y: array<f32>;

// CI × 18 × 18 inputs, then CI × 9 taps × 8 vec4s of output channels.
var<workgroup> s_in: array<stage, 2592>;
var<workgroup> s_w: array<vec4<stage>, 576>;

// Accumulators: a(2·px + half) holds pixel px's output channels 4·half … 4·half + 3.
var<private> a0: vec4<f32>;
var<private> a1: vec4<f32>;
var<private> a2: vec4<f32>;
var<private> a3: vec4<f32>;
var<private> a4: vec4<f32>;
var<private> a5: vec4<f32>;
var<private> a6: vec4<f32>;
var<private> a7: vec4<f32>;
// One input channel's taps, h(i) going to a(i) (see begin_channel).
var<private> h0: vec4<stage>;
var<private> h1: vec4<stage>;
var<private> h2: vec4<stage>;
var<private> h3: vec4<stage>;
var<private> h4: vec4<stage>;
var<private> h5: vec4<stage>;
var<private> h6: vec4<stage>;
var<private> h7: vec4<stage>;

// One filter tap for the 4 pixels, whose inputs under this tap are v0 … v3.
fn tap4(v0: stage, v1: stage, v2: stage, v3: stage, k: u32) {
    let wa = s_w[k];
    let wb = s_w[k + 1u];
    h0 = fma(vec4<stage>(v0), wa, h0);
    h1 = fma(vec4<stage>(v0), wb, h1);
    h2 = fma(vec4<stage>(v1), wa, h2);
    h3 = fma(vec4<stage>(v1), wb, h3);
    h4 = fma(vec4<stage>(v2), wa, h4);
    h5 = fma(vec4<stage>(v2), wb, h5);
    h6 = fma(vec4<stage>(v3), wa, h6);
    h7 = fma(vec4<stage>(v3), wb, h7);
}

// Before an input channel's taps. SPLIT: its sums start from zero. Otherwise h continues
// a, so the f32 module rounds exactly as accumulating into a directly (the copies compile
// away; SPLIT is a constant).
fn begin_channel() {
    if SPLIT {
        h0 = vec4<stage>(0.0);
        h1 = vec4<stage>(0.0);
        h2 = vec4<stage>(0.0);
        h3 = vec4<stage>(0.0);
        h4 = vec4<stage>(0.0);
        h5 = vec4<stage>(0.0);
        h6 = vec4<stage>(0.0);
        h7 = vec4<stage>(0.0);
    } else {
        h0 = vec4<stage>(a0);
        h1 = vec4<stage>(a1);
        h2 = vec4<stage>(a2);
        h3 = vec4<stage>(a3);
        h4 = vec4<stage>(a4);
        h5 = vec4<stage>(a5);
        h6 = vec4<stage>(a6);
        h7 = vec4<stage>(a7);
    }
}

// After an input channel's taps: SPLIT adds its sums to a, otherwise a takes h back.
fn end_channel() {
    if SPLIT {
        a0 += vec4<f32>(h0);
        a1 += vec4<f32>(h1);
        a2 += vec4<f32>(h2);
        a3 += vec4<f32>(h3);
        a4 += vec4<f32>(h4);
        a5 += vec4<f32>(h5);
        a6 += vec4<f32>(h6);
        a7 += vec4<f32>(h7);
    } else {
        a0 = vec4<f32>(h0);
        a1 = vec4<f32>(h1);
        a2 = vec4<f32>(h2);
        a3 = vec4<f32>(h3);
        a4 = vec4<f32>(h4);
        a5 = vec4<f32>(h5);
        a6 = vec4<f32>(h6);
        a7 = vec4<f32>(h7);
    }
}

fn weight(row: u32, co: u32, end: u32) -> f32 {
    if co < end {
        return wt[row + co];
    }
    return 0.0;
}

// Runs the channel loop of the tile `wid` and leaves the sums in a0 … a7.
fn accumulate(wid: vec3<u32>, lid: u32) {
    let tx0 = wid.x * TILE;
    let ty0 = wid.y * TILE;
    let cz = wid.z * CO;
    let cg = lid & 3u;
    let row = (lid >> 2u) & 15u;
    let grp = lid >> 6u;
    let hw = p.h * p.w;
    let co_end = p.co_off + p.cout_g;
    a0 = vec4<f32>(0.0);
    a1 = vec4<f32>(0.0);
    a2 = vec4<f32>(0.0);
    a3 = vec4<f32>(0.0);
    a4 = vec4<f32>(0.0);
    a5 = vec4<f32>(0.0);
    a6 = vec4<f32>(0.0);
    a7 = vec4<f32>(0.0);
    for (var c0 = 0u; c0 < p.cin_g; c0 += CI) {
        let nci = min(CI, p.cin_g - c0);
        // The previous chunk's reads are done before it is overwritten.
        workgroupBarrier();
        for (var e = lid; e < nci * HALO2; e += WG) {
            let ci = e / HALO2;
            let r = e % HALO2;
            let gy = i32(ty0 + r / HALO) - 1;
            let gx = i32(tx0 + r % HALO) - 1;
            var v = 0.0;
            if gy >= 0 && gy < i32(p.h) && gx >= 0 && gx < i32(p.w) {
                v = x[(c0 + ci) * hw + u32(gy) * p.w + u32(gx)];
            }
            s_in[e] = stage(v);
        }
        for (var e = lid; e < nci * 72u; e += WG) {
            let t = e / 8u;
            let q = e % 8u;
            let ci = t / 9u;
            let tap = t % 9u;
            let row_at = ((p.ci_off + c0 + ci) * 9u + tap) * p.co_stride;
            let co = p.co_off + cz + 4u * q;
            let v = vec4<f32>(
                weight(row_at, co, co_end),
                weight(row_at, co + 1u, co_end),
                weight(row_at, co + 2u, co_end),
                weight(row_at, co + 3u, co_end),
            );
            s_w[e] = vec4<stage>(v);
        }
        workgroupBarrier();
        for (var ci = 0u; ci < nci; ci++) {
            begin_channel();
            for (var r = 0u; r < 3u; r++) {
                let b = ci * HALO2 + (row + r) * HALO + 4u * cg;
                let v0 = s_in[b];
                let v1 = s_in[b + 1u];
                let v2 = s_in[b + 2u];
                let v3 = s_in[b + 3u];
                let v4 = s_in[b + 4u];
                let v5 = s_in[b + 5u];
                let k = (ci * 9u + 3u * r) * 8u + 2u * grp;
                tap4(v0, v1, v2, v3, k);
                tap4(v1, v2, v3, v4, k + 8u);
                tap4(v2, v3, v4, v5, k + 16u);
            }
            end_channel();
        }
    }
}

// Accumulator a(2·px + half).
fn pick(i: u32) -> vec4<f32> {
    switch i {
        case 0u: { return a0; }
        case 1u: { return a1; }
        case 2u: { return a2; }
        case 3u: { return a3; }
        case 4u: { return a4; }
        case 5u: { return a5; }
        case 6u: { return a6; }
        default: { return a7; }
    }
}

// Flat index into y of output value (px, j) of this invocation, or NONE when it falls
// outside the image or the output part.
const NONE: u32 = 0xffffffffu;
fn out_index(wid: vec3<u32>, lid: u32, px: u32, j: u32) -> u32 {
    let gy = wid.y * TILE + ((lid >> 2u) & 15u);
    let gx = wid.x * TILE + 4u * (lid & 3u) + px;
    let co = wid.z * CO + 8u * (lid >> 6u) + j;
    if gy >= p.h || gx >= p.w || co >= p.cout_g {
        return NONE;
    }
    return (co * p.h + gy) * p.w + gx;
}

@compute @workgroup_size(256)
fn conv3x3_fwd(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    accumulate(wid, lid);
    for (var px = 0u; px < 4u; px++) {
        for (var j = 0u; j < 8u; j++) {
            let o = out_index(wid, lid, px, j);
            if o == NONE {
                continue;
            }
            var v = pick(2u * px + j / 4u)[j % 4u];
            if (p.flags & ACCUM) != 0u {
                v += y[o];
            }
            if (p.flags & BIAS) != 0u {
                v += bias[p.co_off + wid.z * CO + 8u * (lid >> 6u) + j];
            }
            if (p.flags & RELU) != 0u {
                v = max(v, 0.0);
            }
            y[o] = v;
        }
    }
}

@compute @workgroup_size(256)
fn conv3x3_bwd(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    accumulate(wid, lid);
    for (var px = 0u; px < 4u; px++) {
        for (var j = 0u; j < 8u; j++) {
            let o = out_index(wid, lid, px, j);
            if o == NONE {
                continue;
            }
            var v = pick(2u * px + j / 4u)[j % 4u];
            if (p.flags & ACCUM) != 0u {
                v += y[o];
            }
            if (p.flags & MASK) != 0u && mask[o] <= 0.0 {
                v = 0.0;
            }
            y[o] = v;
        }
    }
}
