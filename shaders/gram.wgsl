// Gram matrix of a feature map and its backward, twin of swatch_optim::cpu::gram.
//
// With F the c × n feature matrix (n = h·w pixels, channel-major as stored) and s a scale:
//   G = s · F Fᵀ / n                       (c × c)
//   ∂L/∂F = (s / n) · (∂L/∂G + (∂L/∂G)ᵀ) · F
//
// Both are tiled matrix products: a workgroup of 16 × 16 invocations computes a 64 × 64
// output tile, 4 × 4 values per invocation, staging 16-deep slices of both operands in
// workgroup memory.
//
// Channel parts. F may be split into parts of whole channels (one storage binding each); a
// dispatch takes rows ia … ia + ca − 1 from the part bound as fa and rows jb … jb + cb − 1
// from the part bound as fb (the same buffer may be bound twice).
//
// Forward is deterministic without atomics: gram_fwd splits the pixel sum into `chunks`
// chunks and leaves partials[(i·c + j)·chunks + chunk]; gram_reduce then adds each entry's
// partials in order and scales by s/n. Backward: gram_sym forms S = dG + dGᵀ, gram_bwd
// computes dF_A = (s/n) · Σ_b S[A][B] · F_B, accumulating over the parts B (ACCUM) and onto
// a gradient already there (VGG adds it to the gradient flowing back from deeper layers).

struct Params {
    n: u32,       // pixels
    c: u32,       // channels of the whole map (row stride of G and S)
    ia: u32,      // first row (channel) of the A part
    ca: u32,      // rows in the A part
    jb: u32,      // first row of the B part
    cb: u32,      // rows in the B part
    chunk: u32,   // gram_fwd: pixels per chunk (a multiple of 16)
    chunks: u32,  // gram_fwd: chunks; gram_reduce: partials per entry
    rows: u32,    // gram_reduce, gram_sym: entries
    at: u32,      // gram_reduce: first output entry; gram_sym: first entry of dG
    k: f32,       // gram_reduce, gram_bwd: the factor s/n
    flags: u32,   // gram_bwd: ACCUM
}

const WG: u32 = 256u;
const T: u32 = 64u;   // tile side
const KB: u32 = 16u;  // staged depth
const ACCUM: u32 = 1u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> fa: array<f32>;
@group(0) @binding(2) var<storage, read> fb: array<f32>;
@group(0) @binding(3) var<storage, read_write> partials: array<f32>;
@group(0) @binding(4) var<storage, read_write> grams: array<f32>;
@group(0) @binding(5) var<storage, read> dg: array<f32>;
@group(0) @binding(6) var<storage, read_write> sym: array<f32>;
@group(0) @binding(7) var<storage, read_write> df: array<f32>;

// Operand slices, [depth][64].
var<workgroup> sa: array<f32, 1024>;
var<workgroup> sb: array<f32, 1024>;

var<private> c0: vec4<f32>;
var<private> c1: vec4<f32>;
var<private> c2: vec4<f32>;
var<private> c3: vec4<f32>;

// c(ii) += sa[kk][4·ty + ii] · sb[kk][4·tx … 4·tx + 3] over the staged depth.
fn multiply(tx: u32, ty: u32) {
    for (var kk = 0u; kk < KB; kk++) {
        let a = kk * T + 4u * ty;
        let b = kk * T + 4u * tx;
        let bv = vec4<f32>(sb[b], sb[b + 1u], sb[b + 2u], sb[b + 3u]);
        c0 = fma(vec4<f32>(sa[a]), bv, c0);
        c1 = fma(vec4<f32>(sa[a + 1u]), bv, c1);
        c2 = fma(vec4<f32>(sa[a + 2u]), bv, c2);
        c3 = fma(vec4<f32>(sa[a + 3u]), bv, c3);
    }
}

fn row_of(ii: u32) -> vec4<f32> {
    switch ii {
        case 0u: { return c0; }
        case 1u: { return c1; }
        case 2u: { return c2; }
        default: { return c3; }
    }
}

// Workgroup (chunk, i tile, j tile): partial sums of F_A F_Bᵀ over one pixel chunk.
@compute @workgroup_size(256)
fn gram_fwd(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let chunk = wid.x;
    let i0 = wid.y * T;
    let j0 = wid.z * T;
    let tx = lid % 16u;
    let ty = lid / 16u;
    c0 = vec4<f32>(0.0);
    c1 = vec4<f32>(0.0);
    c2 = vec4<f32>(0.0);
    c3 = vec4<f32>(0.0);
    let start = chunk * p.chunk;
    let end = min(p.n, start + p.chunk);
    for (var p0 = start; p0 < end; p0 += KB) {
        workgroupBarrier();
        for (var e = lid; e < T * KB; e += WG) {
            let r = e / KB;
            let kk = e % KB;
            let q = p0 + kk;
            var va = 0.0;
            var vb = 0.0;
            if q < end {
                if i0 + r < p.ca {
                    va = fa[(i0 + r) * p.n + q];
                }
                if j0 + r < p.cb {
                    vb = fb[(j0 + r) * p.n + q];
                }
            }
            sa[kk * T + r] = va;
            sb[kk * T + r] = vb;
        }
        workgroupBarrier();
        multiply(tx, ty);
    }
    for (var ii = 0u; ii < 4u; ii++) {
        let i = i0 + 4u * ty + ii;
        let v = row_of(ii);
        for (var jj = 0u; jj < 4u; jj++) {
            let j = j0 + 4u * tx + jj;
            if i < p.ca && j < p.cb {
                partials[((p.ia + i) * p.c + p.jb + j) * p.chunks + chunk] = v[jj];
            }
        }
    }
}

// One invocation per Gram entry: grams[at + row] = k · Σ_t partials[row·chunks + t], in order.
@compute @workgroup_size(256)
fn gram_reduce(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let row = gid.x + gid.y * nwg.x * WG;
    if row >= p.rows {
        return;
    }
    var acc = 0.0;
    for (var t = 0u; t < p.chunks; t++) {
        acc += partials[row * p.chunks + t];
    }
    grams[p.at + row] = p.k * acc;
}

// sym[i·c + j] = dg[at + i·c + j] + dg[at + j·c + i].
@compute @workgroup_size(256)
fn gram_sym(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.c * p.c {
        return;
    }
    let i = idx / p.c;
    let j = idx % p.c;
    sym[idx] = dg[p.at + idx] + dg[p.at + j * p.c + i];
}

// Workgroup (pixel tile, row tile): df[i][q] (+)= k · Σ_(j in B) S[ia + i][jb + j] · F_B[j][q].
@compute @workgroup_size(256)
fn gram_bwd(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
    @builtin(local_invocation_index) lid: u32,
) {
    let q0 = (wid.x + wid.y * nwg.x) * T;
    let i0 = wid.z * T;
    let tx = lid % 16u;
    let ty = lid / 16u;
    c0 = vec4<f32>(0.0);
    c1 = vec4<f32>(0.0);
    c2 = vec4<f32>(0.0);
    c3 = vec4<f32>(0.0);
    for (var j0 = 0u; j0 < p.cb; j0 += KB) {
        workgroupBarrier();
        for (var e = lid; e < T * KB; e += WG) {
            // S slice: [kk][i], read along kk.
            let i = e / KB;
            let kk = e % KB;
            var vs = 0.0;
            if i0 + i < p.ca && j0 + kk < p.cb {
                vs = sym[(p.ia + i0 + i) * p.c + p.jb + j0 + kk];
            }
            sa[kk * T + i] = vs;
            // F slice: [kk][q], read along q.
            let fk = e / T;
            let fq = e % T;
            var vf = 0.0;
            if j0 + fk < p.cb && q0 + fq < p.n {
                vf = fb[(j0 + fk) * p.n + q0 + fq];
            }
            sb[fk * T + fq] = vf;
        }
        workgroupBarrier();
        multiply(tx, ty);
    }
    if q0 >= p.n {
        return;
    }
    for (var ii = 0u; ii < 4u; ii++) {
        let i = i0 + 4u * ty + ii;
        let v = row_of(ii);
        for (var jj = 0u; jj < 4u; jj++) {
            let q = q0 + 4u * tx + jj;
            if i < p.ca && q < p.n {
                let o = i * p.n + q;
                var r = p.k * v[jj];
                if (p.flags & ACCUM) != 0u {
                    r += df[o];
                }
                df[o] = r;
            }
        }
    }
}
