// Mean absolute difference, twin of swatch_optim::cpu::l1; also the texture distance TD,
// which is the same mean over the concatenated entries of all Gram matrices.
//
// Value:    L = (1/n) Σ_i |a_i − b_i|
// Gradient: ∂(s·L)/∂a_i = (s/n) · sign(a_i − b_i), sign(0) = 0.
//
// The sum is deterministic: l1_fwd leaves one partial per chunk of 4096 values (16 steps per
// invocation, then a fixed binary tree in workgroup memory) and reduce_rows adds the
// partials in a fixed order with the factor 1/n. No float atomics. WG, STEPS, CHUNK and
// tree_sum come from reduce_common.wgsl.

struct Params {
    n: u32,      // values compared
    a_at: u32,   // first value of a
    b_at: u32,   // first value of b
    out_at: u32, // first gradient value written
    k: f32,      // gradient factor s/n
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> a: array<f32>;
@group(0) @binding(2) var<storage, read> b: array<f32>;
@group(0) @binding(3) var<storage, read_write> partials: array<f32>;
@group(0) @binding(4) var<storage, read_write> grad: array<f32>;

// Workgroup `chunk` leaves partials[chunk] = Σ_(i in chunk) |a_i − b_i|.
@compute @workgroup_size(256)
fn l1_fwd(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let chunk = wid.x + wid.y * nwg.x;
    var acc = 0.0;
    for (var s = 0u; s < STEPS; s++) {
        let i = chunk * CHUNK + s * WG + lid;
        if i < p.n {
            acc += abs(a[p.a_at + i] - b[p.b_at + i]);
        }
    }
    let sum = tree_sum(lid, acc);
    if lid == 0u {
        partials[chunk] = sum;
    }
}

// grad[out_at + i] = k · sign(a_i − b_i).
@compute @workgroup_size(256)
fn l1_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = gid.x + gid.y * nwg.x * WG;
    if i >= p.n {
        return;
    }
    let d = a[p.a_at + i] - b[p.b_at + i];
    var v = 0.0;
    if d > 0.0 {
        v = p.k;
    } else if d < 0.0 {
        v = -p.k;
    }
    grad[p.out_at + i] = v;
}
