// The capture loss total, L = w_td · TD + w_l1 · L1₃₂ (swatch_optim::loss), from the two
// terms already reduced into values[1] (TD) and values[2] (L1), written to values[0].

struct Params {
    w_td: f32,
    w_l1: f32,
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read_write> values: array<f32>;

@compute @workgroup_size(1)
fn loss_total() {
    values[0] = p.w_td * values[1] + p.w_l1 * values[2];
}
