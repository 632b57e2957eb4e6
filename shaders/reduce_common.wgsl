// Shared by the deterministic chunked reductions (pointwise, depthwise, l1 first stages and
// reduce_rows): gpu/src/shaders.rs appends this file to each of them, as WGSL has no includes.
//
// A first stage gives each workgroup one chunk of CHUNK values: invocation `lid` adds the
// values chunk·CHUNK + s·WG + lid for s = 0 … STEPS − 1 in that order, then tree_sum adds the
// WG invocation sums in a fixed binary tree. The order of every addition depends only on the
// sizes, never on timing: no float atomics, the same bits on every run.

const WG: u32 = 256u;
// Values per reduction chunk: 256 invocations × 16 steps each (CHUNK in gpu/src/ops/reduce.rs).
const STEPS: u32 = 16u;
const CHUNK: u32 = 4096u;

var<workgroup> tree: array<f32, 256>;

// The sum of `v` over the workgroup, added pairwise with stride 128, 64, …, 1. Every
// invocation must call it (it holds barriers), and only once per dispatch: a second call's
// first store could overwrite tree[0] while others still read the first result.
fn tree_sum(lid: u32, v: f32) -> f32 {
    tree[lid] = v;
    workgroupBarrier();
    for (var s = WG / 2u; s > 0u; s >>= 1u) {
        if lid < s {
            tree[lid] += tree[lid + s];
        }
        workgroupBarrier();
    }
    return tree[0];
}
