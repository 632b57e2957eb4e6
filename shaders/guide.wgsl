// The adjoint of showing a material map to the texture loss as an RGB image (an edit's guide
// term), twin of swatch_core::guide::map_image_backward: the image gradient is added to the
// map gradient, a gray map (roughness, height) receiving the sum of the three planes.

struct Params {
    n: u32,      // pixels of one plane
    first: u32,  // first map channel covered
    gray: u32,   // 1: one channel replicated to three; 0: three channels
    _pad: u32,
}

const WG: u32 = 256u;

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var<storage, read> d_image: array<f32>;
@group(0) @binding(2) var<storage, read_write> d_maps: array<f32>;

@compute @workgroup_size(256)
fn guide_bwd(
    @builtin(global_invocation_id) gid: vec3<u32>,
    @builtin(num_workgroups) nwg: vec3<u32>,
) {
    let i = gid.x + gid.y * nwg.x * WG;
    if i >= p.n {
        return;
    }
    if p.gray == 1u {
        let at = p.first * p.n + i;
        d_maps[at] = d_maps[at] + d_image[i] + d_image[p.n + i] + d_image[2u * p.n + i];
    } else {
        for (var c = 0u; c < 3u; c = c + 1u) {
            let at = (p.first + c) * p.n + i;
            d_maps[at] = d_maps[at] + d_image[c * p.n + i];
        }
    }
}
