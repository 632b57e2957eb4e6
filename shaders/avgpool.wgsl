// 2×2 average pooling, stride 2, twin of swatch_optim::cpu::avgpool. A trailing odd row or
// column is dropped, as PyTorch does. Arrays are channel-major, c planes of h × w in, of
// oh × ow = ⌊h/2⌋ × ⌊w/2⌋ out.
//
// Forward:  y[c][i][j] = ¼ ((x[c][2i][2j] + x[c][2i][2j+1]) + (x[c][2i+1][2j] + x[c][2i+1][2j+1]))
// Backward: ∂L/∂x[c][2i + a][2j + b] = ¼ ∂L/∂y[c][i][j], 0 on a dropped row or column, and,
//           with MASK, times [act > 0] where act is the ReLU output that was pooled (VGG pools
//           right after a ReLU, so this folds the ReLU's backward in).

struct Params {
    c: u32,      // channels (of the bound part)
    h: u32,
    w: u32,
    flags: u32,  // MASK
}

const WG: u32 = 256u;
const MASK: u32 = 1u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> x: array<f32>;
@group(0) @binding(2) var<storage, read_write> y: array<f32>;
@group(0) @binding(3) var<storage, read> dy: array<f32>;
@group(0) @binding(4) var<storage, read> act: array<f32>;
@group(0) @binding(5) var<storage, read_write> dx: array<f32>;

// One invocation per output value.
@compute @workgroup_size(256)
fn avgpool_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    let oh = p.h / 2u;
    let ow = p.w / 2u;
    if idx >= p.c * oh * ow {
        return;
    }
    let ch = idx / (oh * ow);
    let r = idx % (oh * ow);
    let i = r / ow;
    let j = r % ow;
    let b = (ch * p.h + 2u * i) * p.w + 2u * j;
    y[idx] = 0.25 * ((x[b] + x[b + 1u]) + (x[b + p.w] + x[b + p.w + 1u]));
}

// One invocation per input value: each input pixel has exactly one pooled output.
@compute @workgroup_size(256)
fn avgpool_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.c * p.h * p.w {
        return;
    }
    let oh = p.h / 2u;
    let ow = p.w / 2u;
    let ch = idx / (p.h * p.w);
    let r = idx % (p.h * p.w);
    let i = (r / p.w) / 2u;
    let j = (r % p.w) / 2u;
    var v = 0.0;
    if i < oh && j < ow {
        v = 0.25 * dy[(ch * oh + i) * ow + j];
    }
    if (p.flags & MASK) != 0u && act[idx] <= 0.0 {
        v = 0.0;
    }
    dx[idx] = v;
}
