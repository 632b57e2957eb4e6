// LeakyReLU(0.2), twin of swatch_core::prior::activation::{leaky_relu, leaky_relu_backward}.
//
// Forward: y = x for x > 0, else 0.2·x (in place).
// Backward: ∂L/∂x = g · (1 if y > 0 else 0.2). The kink at 0 takes 0.2, as PyTorch does;
// since the slope is positive, sign(y) = sign(x), so the output alone decides.

struct Params {
    n: u32,  // values
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

const WG: u32 = 256u;
const SLOPE: f32 = 0.2;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read_write> x: array<f32>;
@group(0) @binding(2) var<storage, read> y: array<f32>;
@group(0) @binding(3) var<storage, read_write> g: array<f32>;

@compute @workgroup_size(256)
fn leaky_relu_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    let v = x[idx];
    if v <= 0.0 {
        x[idx] = v * SLOPE;
    }
}

@compute @workgroup_size(256)
fn leaky_relu_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    if y[idx] <= 0.0 {
        g[idx] = g[idx] * SLOPE;
    }
}
