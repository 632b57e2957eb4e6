// One Adam step (Kingma & Ba) as PyTorch's torch.optim.Adam computes it, per parameter:
//   m ← β₁·m + (1 − β₁)·g
//   v ← β₂·v + (1 − β₂)·g²
//   p ← p − (lr / bc₁) · m / (√v / √bc₂ + ε),   bc₁ = 1 − β₁ᵗ, bc₂ = 1 − β₂ᵗ
// which is p − lr·m̂/(√v̂ + ε) with m̂ = m/bc₁, v̂ = v/bc₂. The step count t lives on the
// host, so the bias corrections are computed there (in f64) and arrive as uniforms.
// Adam is an update, not a differentiable op: its one entry point is adam_step.

struct Params {
    n: u32,               // parameters
    beta1: f32,
    beta2: f32,
    one_minus_beta1: f32,
    one_minus_beta2: f32,
    step_size: f32,       // lr / bc₁
    inv_sqrt_bc2: f32,    // 1 / √bc₂
    eps: f32,
}

const WG: u32 = 256u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read_write> params: array<f32>;
@group(0) @binding(2) var<storage, read> grad: array<f32>;
@group(0) @binding(3) var<storage, read_write> m: array<f32>;
@group(0) @binding(4) var<storage, read_write> v: array<f32>;

@compute @workgroup_size(256)
fn adam_step(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let idx = gid.x + gid.y * nwg.x * WG;
    if idx >= p.n {
        return;
    }
    let gv = grad[idx];
    let m1 = p.beta1 * m[idx] + p.one_minus_beta1 * gv;
    let v1 = p.beta2 * v[idx] + p.one_minus_beta2 * gv * gv;
    m[idx] = m1;
    v[idx] = v1;
    let denom = sqrt(v1) * p.inv_sqrt_bc2 + p.eps;
    params[idx] = params[idx] - p.step_size * (m1 / denom);
}
