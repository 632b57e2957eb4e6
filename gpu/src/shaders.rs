//! The WGSL sources, one file per op in the workspace's `shaders/` folder, compiled in.
//!
//! An op's name names its file and its entry points (`pointwise.wgsl`: `pointwise_fwd`,
//! `pointwise_bwd`, `pointwise_bwd_params`), so a [`Kernel`] is a shader plus an entry point.

/// One WGSL source file.
#[derive(Debug)]
pub struct Shader {
    /// File name, also the pipeline cache key.
    pub name: &'static str,
    /// WGSL source.
    pub source: &'static str,
}

/// One compute entry point of a shader.
#[derive(Debug)]
pub struct Kernel {
    /// The shader that holds it.
    pub shader: &'static Shader,
    /// Entry point name.
    pub entry: &'static str,
}

macro_rules! shader {
    ($(#[$doc:meta])* $konst:ident, $file:literal) => {
        $(#[$doc])*
        pub const $konst: Shader = Shader {
            name: $file,
            source: include_str!(concat!("../../shaders/", $file)),
        };
    };
}

shader!(
    /// Deterministic row sums, the second stage of every parameter-gradient reduction.
    REDUCE,
    "reduce.wgsl"
);
shader!(
    /// 1×1 convolution forward, input gradient, weight and bias gradient.
    POINTWISE,
    "pointwise.wgsl"
);
shader!(
    /// Circular depth-wise convolution forward, input gradient, kernel and bias gradient.
    DEPTHWISE,
    "depthwise.wgsl"
);
shader!(
    /// LeakyReLU(0.2) forward and backward.
    LEAKY_RELU,
    "leaky_relu.wgsl"
);
shader!(
    /// Sigmoid forward and backward.
    SIGMOID,
    "sigmoid.wgsl"
);
shader!(
    /// Flash renderer with height to normal, forward and backward.
    RENDER,
    "render.wgsl"
);
shader!(
    /// One Adam step.
    ADAM,
    "adam.wgsl"
);

shader!(
    /// Separable depth-wise correlation on a haloed tile (map synthesis above R0).
    SEPARABLE,
    "separable.wgsl"
);

shader!(
    /// 3×3 convolution (VGG) forward and input gradient.
    CONV3X3,
    "conv3x3.wgsl"
);
shader!(
    /// 3×3 convolution staged and multiplied in f16 (needs `SHADER_F16`).
    CONV3X3_F16,
    "conv3x3_f16.wgsl"
);
shader!(
    /// ReLU forward and backward.
    RELU,
    "relu.wgsl"
);
shader!(
    /// 2×2 average pooling forward and backward.
    AVGPOOL,
    "avgpool.wgsl"
);
shader!(
    /// Gram matrix forward (partials and their reduction) and backward.
    GRAM,
    "gram.wgsl"
);
shader!(
    /// Bilinear align-corners resizing and its adjoint.
    RESIZE,
    "resize.wgsl"
);
shader!(
    /// Mean absolute difference (L1 and the texture distance) and its gradient.
    L1,
    "l1.wgsl"
);
shader!(
    /// VGG input preprocessing and its backward.
    PREPROCESS,
    "preprocess.wgsl"
);
shader!(
    /// The capture loss total from its two terms.
    LOSS,
    "loss.wgsl"
);

/// Every shader, for tools that want to validate them all.
pub const ALL: [&Shader; 17] = [
    &REDUCE,
    &SEPARABLE,
    &POINTWISE,
    &DEPTHWISE,
    &LEAKY_RELU,
    &SIGMOID,
    &RENDER,
    &ADAM,
    &CONV3X3,
    &CONV3X3_F16,
    &RELU,
    &AVGPOOL,
    &GRAM,
    &RESIZE,
    &L1,
    &PREPROCESS,
    &LOSS,
];

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &Shader) -> naga::Module {
        naga::front::wgsl::parse_str(s.source)
            .unwrap_or_else(|e| panic!("{}: {}", s.name, e.emit_to_string(s.source)))
    }

    #[test]
    fn every_shader_parses_and_validates_without_a_device() {
        for s in ALL {
            let module = parse(s);
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::SHADER_FLOAT16,
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{}: {}", s.name, e.emit_to_string(s.source)));
        }
    }

    #[test]
    fn entry_points_are_named_after_their_file() {
        for s in ALL {
            let op = s.name.trim_end_matches(".wgsl");
            let module = parse(s);
            assert!(
                !module.entry_points.is_empty(),
                "{} has no entry point",
                s.name
            );
            for e in &module.entry_points {
                assert!(
                    e.name.starts_with(&format!("{op}_")),
                    "{}: entry point {} does not start with {op}_",
                    s.name,
                    e.name
                );
            }
        }
    }
}
