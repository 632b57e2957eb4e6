// Bilinear resizing with align-corners sampling and its adjoint, twin of
// swatch_optim::cpu::resize. Output sample o of d along an axis of n reads the input at
// u = o·(n − 1)/(d − 1): y[o] = (1 − f)·x[i0] + f·x[i1], i0 = ⌊u⌋, i1 = min(i0 + 1, n − 1),
// f = u − i0; rows first, then columns. The map is linear, y = R x, and the gradient is
// its adjoint ∂L/∂x = Rᵀ ∂L/∂y.
//
// The host computes the taps in f64 as the CPU does and uploads them in `tab`:
//   forward, per output sample: (i0, i1, 1 − f, f)               at ty_at (rows), tx_at (cols)
//   adjoint, per input index: CSR start offsets (n + 1 values)   at iy_at, ix_at
//            and the (o, weight) pairs they point to              at ey_at, ex_at
// Indices are stored as exact small floats. The adjoint gathers (one invocation per input
// value, summing over the outputs that read it), so it needs no atomics and is
// deterministic.

struct Params {
    c: u32,      // channels
    h: u32,      // input rows
    w: u32,      // input columns
    d: u32,      // output side
    ty_at: u32,
    tx_at: u32,
    iy_at: u32,
    ey_at: u32,
    ix_at: u32,
    ex_at: u32,
    flags: u32,  // ACCUM (adjoint adds onto dx)
    _pad: u32,
}

const WG: u32 = 256u;
const ACCUM: u32 = 1u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> tab: array<f32>;
@group(0) @binding(2) var<storage, read> x: array<f32>;
@group(0) @binding(3) var<storage, read_write> y: array<f32>;
@group(0) @binding(4) var<storage, read> dy: array<f32>;
@group(0) @binding(5) var<storage, read_write> dx: array<f32>;

fn idx(v: f32) -> u32 {
    return u32(v);
}

// One invocation per output value.
@compute @workgroup_size(256)
fn resize_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let t = gid.x + gid.y * nwg.x * WG;
    let dd = p.d * p.d;
    if t >= p.c * dd {
        return;
    }
    let ch = t / dd;
    let o = (t % dd) / p.d;
    let k = t % p.d;
    let ry = p.ty_at + 4u * o;
    let rx = p.tx_at + 4u * k;
    let plane = ch * p.h * p.w;
    let r0 = plane + idx(tab[ry]) * p.w;
    let r1 = plane + idx(tab[ry + 1u]) * p.w;
    let j0 = idx(tab[rx]);
    let j1 = idx(tab[rx + 1u]);
    let ya = tab[ry + 2u];
    let yb = tab[ry + 3u];
    let left = ya * x[r0 + j0] + yb * x[r1 + j0];
    let right = ya * x[r0 + j1] + yb * x[r1 + j1];
    y[t] = tab[rx + 2u] * left + tab[rx + 3u] * right;
}

// One invocation per input value: the sum over the outputs whose taps include it.
@compute @workgroup_size(256)
fn resize_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let t = gid.x + gid.y * nwg.x * WG;
    let hw = p.h * p.w;
    if t >= p.c * hw {
        return;
    }
    let ch = t / hw;
    let yy = (t % hw) / p.w;
    let xx = t % p.w;
    let y_lo = idx(tab[p.iy_at + yy]);
    let y_hi = idx(tab[p.iy_at + yy + 1u]);
    let x_lo = idx(tab[p.ix_at + xx]);
    let x_hi = idx(tab[p.ix_at + xx + 1u]);
    var acc = 0.0;
    for (var a = y_lo; a < y_hi; a++) {
        let o = idx(tab[p.ey_at + 2u * a]);
        let wy = tab[p.ey_at + 2u * a + 1u];
        var row = 0.0;
        for (var b = x_lo; b < x_hi; b++) {
            let k = idx(tab[p.ex_at + 2u * b]);
            row += tab[p.ex_at + 2u * b + 1u] * dy[(ch * p.d + o) * p.d + k];
        }
        acc += wy * row;
    }
    if (p.flags & ACCUM) != 0u {
        acc += dx[t];
    }
    dx[t] = acc;
}
