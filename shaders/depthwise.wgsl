// Depth-wise k×k convolution ("channelconv") with circular padding, any odd k.
// Twin of swatch_core::prior::depthwise; arrays are `c × h × w`, channel-major.
//
// Forward (cross-correlation, as PyTorch's Conv2d(groups = C, padding_mode = "circular")),
// r = k/2, indices taken modulo the plane size:
//   z[c][y][x] = b[c] + Σ_{u,v} K[c][u][v] · a[c][y+u−r][x+v−r]
// Backward, with g = ∂L/∂z:
//   ∂L/∂a[c][y][x] = Σ_{u,v} K[c][k−1−u][k−1−v] · g[c][y+u−r][x+v−r]
//     (the same correlation of g with the kernel flipped in both axes)
//   ∂L/∂K[c][u][v] = Σ_{y,x} g[c][y][x] · a[c][y+u−r][x+v−r]
//   ∂L/∂b[c]       = Σ_{y,x} g[c][y][x]
// Circular padding is what makes the material exactly tileable.
//
// K (c × k × k) sits at `at` in the flat weight array and b (c) right after it, as in
// swatch_core::prior::Layout. The parameter sums are deterministic: one partial per chunk
// of 4096 pixels of a plane (fixed tree), then reduce_rows (reduce.wgsl). WG, STEPS, CHUNK
// and tree_sum come from reduce_common.wgsl.

struct Params {
    c: u32,       // channels
    h: u32,       // rows
    w: u32,       // columns
    k: u32,       // kernel side (odd)
    at: u32,      // offset of K in `weights` (b follows at at + c·k·k)
    chunks: u32,  // pixel chunks per plane of the parameter reduction
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> a: array<f32>;
@group(0) @binding(2) var<storage, read> weights: array<f32>;
@group(0) @binding(3) var<storage, read_write> z: array<f32>;
@group(0) @binding(4) var<storage, read> g: array<f32>;
@group(0) @binding(5) var<storage, read_write> dx: array<f32>;
@group(0) @binding(6) var<storage, read_write> partials: array<f32>;

// (t − r) mod size for t ≥ 0, without negative intermediates; r may exceed size at tiny
// resolutions, hence the multiple of size added first (as the CPU code does).
fn wrap(t: u32, r: u32, size: u32) -> u32 {
    return (t + size * (r / size + 1u) - r) % size;
}

// One thread per output value; bias first, then u, v in order as the CPU loop.
@compute @workgroup_size(256)
fn depthwise_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let n = p.h * p.w;
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.c * n {
        return;
    }
    let ch = idx / n;
    let y = (idx % n) / p.w;
    let x = idx % p.w;
    let r = p.k / 2u;
    let kk = p.at + ch * p.k * p.k;
    var acc = weights[p.at + p.c * p.k * p.k + ch];
    for (var u = 0u; u < p.k; u++) {
        let row = ch * n + wrap(y + u, r, p.h) * p.w;
        for (var v = 0u; v < p.k; v++) {
            acc += weights[kk + u * p.k + v] * a[row + wrap(x + v, r, p.w)];
        }
    }
    z[idx] = acc;
}

// One thread per input gradient value: correlation of g with the flipped kernel.
@compute @workgroup_size(256)
fn depthwise_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let n = p.h * p.w;
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.c * n {
        return;
    }
    let ch = idx / n;
    let y = (idx % n) / p.w;
    let x = idx % p.w;
    let r = p.k / 2u;
    let kk = p.at + ch * p.k * p.k;
    var acc = 0.0;
    for (var u = 0u; u < p.k; u++) {
        let row = ch * n + wrap(y + u, r, p.h) * p.w;
        for (var v = 0u; v < p.k; v++) {
            let flipped = weights[kk + (p.k - 1u - u) * p.k + (p.k - 1u - v)];
            acc += flipped * g[row + wrap(x + v, r, p.w)];
        }
    }
    dx[idx] = acc;
}

// First stage of ∂L/∂K and ∂L/∂b. Workgroup (chunk, row): rows 0 … c·k² − 1 are K[c][u][v]
// (row = c·k² + u·k + v), the next c rows are b[c]. Leaves partials[row · chunks + chunk].
@compute @workgroup_size(256)
fn depthwise_bwd_params(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let n = p.h * p.w;
    let chunk = wid.x;
    let row = wid.y;
    let k2 = p.k * p.k;
    let nk = p.c * k2;
    let bias = row >= nk;
    var ch = 0u;
    var u = 0u;
    var v = 0u;
    if bias {
        ch = row - nk;
    } else {
        ch = row / k2;
        u = (row % k2) / p.k;
        v = row % p.k;
    }
    let r = p.k / 2u;
    var acc = 0.0;
    for (var s = 0u; s < STEPS; s++) {
        let q = chunk * CHUNK + s * WG + lid;
        if q < n {
            let gv = g[ch * n + q];
            if bias {
                acc += gv;
            } else {
                let y = q / p.w;
                let x = q % p.w;
                acc += gv * a[ch * n + wrap(y + u, r, p.h) * p.w + wrap(x + v, r, p.w)];
            }
        }
    }
    let sum = tree_sum(lid, acc);
    if lid == 0u {
        partials[row * p.chunks + chunk] = sum;
    }
}
