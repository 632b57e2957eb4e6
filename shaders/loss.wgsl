// The capture loss total, L = w_td · TD + w_l1 · L1₃₂ + w_s · S (swatch_optim::loss), from
// the terms already reduced into values[1] (TD), values[2] (L1) and values[3] (the spectrum
// term, 0 when off), written to values[0].

struct Params {
    w_td: f32,
    w_l1: f32,
    w_s: f32,
    _pad1: u32,
}

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read_write> values: array<f32>;

@compute @workgroup_size(1)
fn loss_total() {
    values[0] = p.w_td * values[1] + p.w_l1 * values[2] + p.w_s * values[3];
}
