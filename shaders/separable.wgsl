// Separable depth-wise correlation for map synthesis above the optimised resolution.
// Twin of swatch_core::maps::separable, on one tile whose halo the host has already gathered
// (with wrap-around), so both passes are "valid": no index wraps here.
//
// A resampled kernel is K[c] = Σₐ colₐ ⊗ row[c]ₐ (swatch_core::maps::kernel): for each term a
//   rows:  t[c][y][x]  = Σ_j row[c][a][j] · in[c][y][x + j]           (width shrinks by size−1)
//   cols:  z[c][y][x] (=|+=) Σ_i colₐ[i] · t[c][y + i][x]  (+ b[c] on the first term)
// colₐ is the same for every channel (a bilinear hat) and is non-zero only on taps lo..hi,
// which the host passes so the vertical pass skips the zeros.
//
// `taps` layout: row factors (c × rank × size), then col factors (rank × size), then b (c).

struct Params {
    c: u32,       // channels
    h: u32,       // rows of the output (rows pass: rows of input and output)
    win: u32,     // columns of the input
    wout: u32,    // columns of the output
    size: u32,    // kernel side
    rank: u32,    // separable terms
    term: u32,    // this dispatch's term a
    lo: u32,      // first non-zero tap of colₐ
    hi: u32,      // one past the last non-zero tap of colₐ
    first: u32,   // 1: write bias + sum, 0: accumulate
    chunks: u32,  // rows pass: workgroups per output row
    _pad: u32,
}

const WG: u32 = 256u;
// Largest kernel side the rows pass holds in workgroup memory (r ≤ 512).
const MAX_SIZE: u32 = 1025u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> src: array<f32>;
@group(0) @binding(2) var<storage, read> taps: array<f32>;
@group(0) @binding(3) var<storage, read_write> dst: array<f32>;

var<workgroup> line: array<f32, 1280>;
var<workgroup> filt: array<f32, 1025>;

// One workgroup per 256 outputs of one row of one channel: the input segment and the
// row filter go to workgroup memory once, then each thread sums its taps from there.
@compute @workgroup_size(256)
fn separable_rows(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let group = wid.x + wid.y * nwg.x;
    let row = group / p.chunks;          // (channel, y) flattened
    if row >= p.c * p.h {
        return;                          // uniform per workgroup: the barriers stay uniform
    }
    let ch = row / p.h;
    let x0 = (group % p.chunks) * WG;
    let span = min(WG + p.size - 1u, p.win - x0);
    let base = row * p.win + x0;
    for (var i = li; i < span; i += WG) {
        line[i] = src[base + i];
    }
    let f = (ch * p.rank + p.term) * p.size;
    for (var j = li; j < p.size; j += WG) {
        filt[j] = taps[f + j];
    }
    workgroupBarrier();
    let x = x0 + li;
    if x >= p.wout {
        return;
    }
    var acc = 0.0;
    for (var j = 0u; j < p.size; j++) {
        acc += filt[j] * line[li + j];
    }
    dst[row * p.wout + x] = acc;
}

// One thread per output value; neighbouring threads read neighbouring columns.
@compute @workgroup_size(256)
fn separable_cols(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let n = p.h * p.wout;
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.c * n {
        return;
    }
    let ch = idx / n;
    let y = (idx % n) / p.wout;
    let x = idx % p.wout;
    let col = p.c * p.rank * p.size + p.term * p.size;
    var acc = 0.0;
    for (var i = p.lo; i < p.hi; i++) {
        acc += taps[col + i] * src[(ch * (p.h + p.size - 1u) + y + i) * p.wout + x];
    }
    if p.first == 1u {
        dst[idx] = taps[p.c * p.rank * p.size + p.rank * p.size + ch] + acc;
    } else {
        dst[idx] += acc;
    }
}
