// Deterministic row sums: the second stage of every parameter-gradient reduction.
//
// A first-stage kernel (pointwise_bwd_params, depthwise_bwd_params, render_bwd) leaves one
// partial sum per chunk of pixels, laid out as `rows` rows of `m` partials. Here one
// workgroup of 256 threads sums one row:
//
//   out[out_at + row] = scale · Σ_t src[src_at + row·m + t]
//
// Thread `lid` first adds the partials t = lid, lid + 256, lid + 512, … in that order, then
// the 256 thread sums are added pairwise in a fixed binary tree (stride 128, 64, …, 1).
// The order of every addition depends only on `m`, never on timing: no float atomics, the
// same bits on every run and every GPU that rounds f32 the same way. WG and tree_sum come
// from reduce_common.wgsl.

struct Params {
    m: u32,        // partials per row
    rows: u32,     // rows to reduce
    src_at: u32,   // first partial of row 0 in `src`
    out_at: u32,   // where row 0's sum goes in `out`
    scale: f32,    // factor applied to each sum (1 for plain sums)
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> src: array<f32>;
@group(0) @binding(2) var<storage, read_write> out: array<f32>;

@compute @workgroup_size(256)
fn reduce_rows(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let row = wid.x + wid.y * nwg.x;
    let valid = row < p.rows;
    var acc = 0.0;
    if valid {
        for (var t = lid; t < p.m; t += WG) {
            acc += src[p.src_at + row * p.m + t];
        }
    }
    let sum = tree_sum(lid, acc);
    if valid && lid == 0u {
        out[p.out_at + row] = sum * p.scale;
    }
}
