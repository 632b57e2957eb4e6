// Sigmoid, twin of swatch_core::prior::activation::{sigmoid, sigmoid_backward}.
//
// Forward: y = 1 / (1 + e^{−x}) (in place).
// Backward: ∂L/∂x = g · y · (1 − y), from the output y.

struct Params {
    n: u32,  // values
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

const WG: u32 = 256u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read_write> x: array<f32>;
@group(0) @binding(2) var<storage, read> y: array<f32>;
@group(0) @binding(3) var<storage, read_write> g: array<f32>;

@compute @workgroup_size(256)
fn sigmoid_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    x[idx] = 1.0 / (1.0 + exp(-x[idx]));
}

@compute @workgroup_size(256)
fn sigmoid_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    let v = y[idx];
    g[idx] = g[idx] * (v * (1.0 - v));
}
