// The VGG input from an RGB image in [0, 1], twin of swatch_optim::vgg::Preprocess.
// Network channel k is a·image[src] + b with (src, a, b) per channel:
//   torchvision: src = k,     a = 1/std_k, b = −mean_k/std_k
//   caffe:       src = 2 − k, a = 255,     b = −mean_bgr_k          (BGR on a 0–255 scale)
// Backward: ∂L/∂image[src_k] = a_k · ∂L/∂input[k] (src is a permutation, so every image
// gradient value is written exactly once).
//
// The network input may be split into channel parts: a dispatch covers channels
// c0 … c0 + cn − 1, bound as `net` / `dnet`.

struct Params {
    a: vec4<f32>,
    b: vec4<f32>,
    src: vec4<u32>,
    c0: u32,
    cn: u32,
    hw: u32,
    _pad: u32,
}

const WG: u32 = 256u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> image: array<f32>;
@group(0) @binding(2) var<storage, read_write> net: array<f32>;
@group(0) @binding(3) var<storage, read> dnet: array<f32>;
@group(0) @binding(4) var<storage, read_write> dimage: array<f32>;

@compute @workgroup_size(256)
fn preprocess_fwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let t = gid.x + gid.y * nwg.x * WG;
    if t >= p.cn * p.hw {
        return;
    }
    let k = p.c0 + t / p.hw;
    let q = t % p.hw;
    net[t] = p.a[k] * image[p.src[k] * p.hw + q] + p.b[k];
}

@compute @workgroup_size(256)
fn preprocess_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let t = gid.x + gid.y * nwg.x * WG;
    if t >= p.cn * p.hw {
        return;
    }
    let k = p.c0 + t / p.hw;
    let q = t % p.hw;
    dimage[p.src[k] * p.hw + q] = p.a[k] * dnet[t];
}
