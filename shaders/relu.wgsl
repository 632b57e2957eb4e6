// ReLU, twin of swatch_optim::cpu::relu.
//
// Forward:  y = max(x, 0), in place.
// Backward: ∂L/∂x = g · [y > 0], judged from the output (y > 0 ⇔ x > 0; 0 at the kink).
// The VGG passes fuse both into the convolution's epilogue; these are the stand-alone forms.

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
fn relu_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    x[idx] = max(x[idx], 0.0);
}

@compute @workgroup_size(256)
fn relu_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    if y[idx] <= 0.0 {
        g[idx] = 0.0;
    }
}
