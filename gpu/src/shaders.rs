//! The WGSL sources, one file per op in the workspace's `shaders/` folder, compiled in.
//!
//! An op's name names its file and its entry points (`pointwise.wgsl`: `pointwise_fwd`,
//! `pointwise_bwd`, `pointwise_bwd_params`), so a [`Kernel`] is a shader plus an entry point.
//!
//! WGSL has no includes or generics, so a module may be a file with text around it, joined
//! by `concat!` at compile time: the chunked-reduction shaders get `reduce_common.wgsl`
//! appended, and `conv3x3.wgsl` becomes two modules through the definitions appended to it,
//! which pick its staging type (f32, or f16 with `enable f16;` in front).

/// One WGSL module.
#[derive(Debug)]
pub struct Shader {
    /// Its file name (with the variant after it for a file compiled twice), also the
    /// pipeline cache key.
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

/// The text of `shaders/<file>`.
macro_rules! wgsl {
    ($file:literal) => {
        include_str!(concat!("../../shaders/", $file))
    };
}

macro_rules! shader {
    // One file as it is.
    ($(#[$doc:meta])* $konst:ident, $file:literal) => {
        shader!($(#[$doc])* $konst, $file, wgsl!($file));
    };
    // A module joined from pieces: files (`wgsl!`) and literal WGSL, in order.
    ($(#[$doc:meta])* $konst:ident, $name:literal, $($piece:expr),+) => {
        $(#[$doc])*
        pub const $konst: Shader = Shader {
            name: $name,
            source: concat!($($piece),+),
        };
    };
}

shader!(
    /// Deterministic row sums, the second stage of every parameter-gradient reduction.
    REDUCE,
    "reduce.wgsl",
    wgsl!("reduce.wgsl"),
    wgsl!("reduce_common.wgsl")
);
shader!(
    /// 1×1 convolution forward, input gradient, weight and bias gradient.
    POINTWISE,
    "pointwise.wgsl",
    wgsl!("pointwise.wgsl"),
    wgsl!("reduce_common.wgsl")
);
shader!(
    /// Circular depth-wise convolution forward, input gradient, kernel and bias gradient.
    DEPTHWISE,
    "depthwise.wgsl",
    wgsl!("depthwise.wgsl"),
    wgsl!("reduce_common.wgsl")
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

// The two precisions of conv3x3.wgsl differ only in the definitions of `stage` and `SPLIT`.
// They go after the file, so that naga's and wgpu's line numbers are the file's; `enable f16;`
// must come first and shares the file's first (comment) line.
shader!(
    /// 3×3 convolution (VGG) forward and input gradient.
    CONV3X3,
    "conv3x3.wgsl",
    wgsl!("conv3x3.wgsl"),
    "\nalias stage = f32;\nconst SPLIT: bool = false;\n"
);
shader!(
    /// 3×3 convolution staged and multiplied in f16 (needs `SHADER_F16`).
    CONV3X3_F16,
    "conv3x3.wgsl (f16)",
    "enable f16; ",
    wgsl!("conv3x3.wgsl"),
    "\nalias stage = f16;\nconst SPLIT: bool = true;\n"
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
    "l1.wgsl",
    wgsl!("l1.wgsl"),
    wgsl!("reduce_common.wgsl")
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

shader!(
    /// The loss's spectrum term: luminance DFTs, band powers and the gradient.
    SPECTRUM,
    "spectrum.wgsl",
    wgsl!("spectrum.wgsl"),
    wgsl!("reduce_common.wgsl")
);

shader!(
    /// An edit's guide term: the map-to-image adjoint.
    GUIDE,
    "guide.wgsl"
);

/// Every shader, for tools that want to validate them all.
pub const ALL: [&Shader; 19] = [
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
    &SPECTRUM,
    &GUIDE,
];

#[cfg(test)]
mod tests {
    use naga::valid::{Capabilities, ValidationFlags, Validator};

    use super::*;

    fn parse(s: &Shader) -> naga::Module {
        naga::front::wgsl::parse_str(s.source)
            .unwrap_or_else(|e| panic!("{}: {}", s.name, e.emit_to_string(s.source)))
    }

    fn validate(s: &Shader, caps: Capabilities) -> Result<(), String> {
        Validator::new(ValidationFlags::all(), caps)
            .validate(&parse(s))
            .map(drop)
            .map_err(|e| e.emit_to_string(s.source))
    }

    /// The modules as compiled in (pieces joined, headers applied), not the files alone:
    /// every one validates with no capabilities but f16, which only CONV3X3_F16 needs.
    #[test]
    fn every_module_parses_and_validates_without_a_device() {
        for s in ALL {
            let caps = if s.name == CONV3X3_F16.name {
                Capabilities::SHADER_FLOAT16
            } else {
                Capabilities::empty()
            };
            validate(s, caps).unwrap_or_else(|e| panic!("{}: {e}", s.name));
        }
    }

    #[test]
    fn the_f16_convolution_is_f16() {
        let e = validate(&CONV3X3_F16, Capabilities::empty())
            .expect_err("the f16 module validated without SHADER_FLOAT16");
        assert!(e.contains("Using `f16` values requires"), "{e}");
    }

    /// The host binds and dispatches both precisions alike.
    #[test]
    fn the_convolution_precisions_share_entry_points_and_bindings() {
        let interface = |s: &Shader| {
            let m = parse(s);
            let entries: Vec<_> = m
                .entry_points
                .iter()
                .map(|e| (e.name.clone(), e.workgroup_size))
                .collect();
            let bindings: Vec<_> = m
                .global_variables
                .iter()
                .filter_map(|(_, v)| Some((v.binding?, v.name.clone(), v.space)))
                .collect();
            (entries, bindings)
        };
        assert_eq!(interface(&CONV3X3), interface(&CONV3X3_F16));
    }

    #[test]
    fn entry_points_are_named_after_their_file() {
        for s in ALL {
            let op = s.name.split(".wgsl").next().unwrap();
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

    /// No file in shaders/ is left out, such as a hand-written twin of a generated variant.
    #[test]
    fn every_shader_file_is_compiled_in() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../shaders");
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "wgsl") {
                let text = std::fs::read_to_string(&path).unwrap();
                assert!(
                    ALL.iter().any(|s| s.source.contains(&text)),
                    "{} is in no module of shaders::ALL",
                    path.display()
                );
            }
        }
    }
}
