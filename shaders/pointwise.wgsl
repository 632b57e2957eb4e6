// 1×1 convolution ("pixconv"): a per-pixel linear map of channels plus a bias.
// Twin of swatch_core::prior::pointwise; arrays are channel-major (`c × n`, n pixels).
//
// Forward:   z[o][q] = b[o] + Σ_i W[o][i] · x[i][q]
// Backward, with g = ∂L/∂z:
//   ∂L/∂x[i][q] = Σ_o W[o][i] · g[o][q]
//   ∂L/∂W[o][i] = Σ_q g[o][q] · x[i][q]
//   ∂L/∂b[o]    = Σ_q g[o][q]
//
// W (cout × cin) sits at `at` in the flat weight array and b (cout) right after it, as in
// swatch_core::prior::Layout; the parameter gradients are written in the same order.
// The sums over pixels are deterministic: pointwise_bwd_params leaves one partial per
// chunk of 4096 pixels (fixed tree) and reduce_rows adds the partials. WG, STEPS, CHUNK and
// tree_sum come from reduce_common.wgsl.

struct Params {
    n: u32,       // pixels
    cin: u32,     // input channels
    cout: u32,    // output channels
    at: u32,      // offset of W in `weights` (b follows at at + cout·cin)
    chunks: u32,  // pixel chunks of the parameter reduction: ceil(n / CHUNK)
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> x: array<f32>;
@group(0) @binding(2) var<storage, read> weights: array<f32>;
@group(0) @binding(3) var<storage, read_write> z: array<f32>;
@group(0) @binding(4) var<storage, read> g: array<f32>;
@group(0) @binding(5) var<storage, read_write> dx: array<f32>;
@group(0) @binding(6) var<storage, read_write> partials: array<f32>;

// One thread per output value z[o][q]; the sum runs over i in order, bias first, exactly as
// the CPU loop does.
@compute @workgroup_size(256)
fn pointwise_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n * p.cout {
        return;
    }
    let o = idx / p.n;
    let q = idx % p.n;
    var acc = weights[p.at + p.cout * p.cin + o];
    for (var i = 0u; i < p.cin; i++) {
        acc += weights[p.at + o * p.cin + i] * x[i * p.n + q];
    }
    z[idx] = acc;
}

// One thread per input gradient value ∂L/∂x[i][q], summing over o in order.
@compute @workgroup_size(256)
fn pointwise_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n * p.cin {
        return;
    }
    let i = idx / p.n;
    let q = idx % p.n;
    var acc = 0.0;
    for (var o = 0u; o < p.cout; o++) {
        acc += weights[p.at + o * p.cin + i] * g[o * p.n + q];
    }
    dx[idx] = acc;
}

// First stage of ∂L/∂W and ∂L/∂b. Workgroup (chunk, row): rows 0 … cout·cin − 1 are W[o][i]
// (row = o·cin + i), the next cout rows are b[o]. Leaves partials[row · chunks + chunk].
@compute @workgroup_size(256)
fn pointwise_bwd_params(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let chunk = wid.x;
    let row = wid.y;
    let nw = p.cout * p.cin;
    let bias = row >= nw;
    var o = 0u;
    var i = 0u;
    if bias {
        o = row - nw;
    } else {
        o = row / p.cin;
        i = row % p.cin;
    }
    var acc = 0.0;
    for (var s = 0u; s < STEPS; s++) {
        let q = chunk * CHUNK + s * WG + lid;
        if q < p.n {
            let gv = g[o * p.n + q];
            if bias {
                acc += gv;
            } else {
                acc += gv * x[i * p.n + q];
            }
        }
    }
    let sum = tree_sum(lid, acc);
    if lid == 0u {
        partials[row * p.chunks + chunk] = sum;
    }
}
