//! The differentiable flash renderer: height to normals, then a GGX BRDF under a flash
//! collocated with the camera, each with an explicit backward pass.

mod flash;
mod normal;

pub use flash::{
    DEFAULT_SPECULAR, Flash, RenderGrad, SPECULAR_RANGE, render, render_backward, specular_ior,
};
pub use normal::{
    NormalConvention, encode_normal_map, export_height, export_normal_scale, height_to_normal,
    height_to_normal_backward,
};
pub(crate) use normal::{normal_from_differences, slope_scale};
