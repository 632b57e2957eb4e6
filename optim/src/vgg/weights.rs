//! Reading VGG weights from a safetensors file in torchvision's `features.N` layout.
//!
//! Tensors: `features.N.weight` (`[out, in, 3, 3]`) and `features.N.bias` (`[out]`), F32,
//! F64, F16 or BF16, for every convolution index of the architecture. Metadata: `arch` (`vgg16`/`vgg19`),
//! `preprocess` (`torchvision`/`caffe`) and `gram_scale` (a float written as a string).
//! `swatch weights import` writes such a file; every error says so.

use std::path::{Path, PathBuf};

use safetensors::{Dtype, SafeTensors};
use thiserror::Error;

use super::{Preprocess, Vgg, VggArch};
use crate::cpu::conv3x3::Conv3x3;

/// What to tell the user whenever the weights cannot be used.
const HINT: &str = "run `swatch weights import` to create it";

/// Largest weights file read (VGG19's convolutions are 80 MB as f32; a whole torchvision
/// VGG19 with its classifier is 550 MB).
pub const MAX_WEIGHTS_BYTES: u64 = 1 << 30;

/// Widest convolution accepted from a file.
const MAX_CHANNELS: usize = 4096;

/// Why a VGG weights file could not be used.
#[derive(Debug, Error)]
pub enum WeightsError {
    /// No file at the path.
    #[error("VGG weights not found at {path}; {HINT}")]
    NotFound {
        /// Where we looked.
        path: PathBuf,
    },
    /// The file exists but could not be read.
    #[error("cannot read VGG weights at {path}: {source}; {HINT}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is larger than [`MAX_WEIGHTS_BYTES`].
    #[error(
        "VGG weights file is {bytes} bytes, more than the {MAX_WEIGHTS_BYTES} accepted; {HINT}"
    )]
    TooLarge {
        /// Its size.
        bytes: u64,
    },
    /// Not a safetensors file.
    #[error("VGG weights are not a valid safetensors file ({0}); {HINT}")]
    Format(String),
    /// A metadata key is missing or has a value we do not know.
    #[error("VGG weights metadata `{key}` is {problem}; {HINT}")]
    Metadata {
        /// The key.
        key: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// A tensor the architecture needs is absent.
    #[error("VGG weights lack tensor `{0}`; {HINT}")]
    MissingTensor(String),
    /// A tensor has the wrong shape, type or values.
    #[error("VGG weights tensor `{name}` is unusable: {problem}; {HINT}")]
    BadTensor {
        /// The tensor.
        name: String,
        /// What is wrong with it.
        problem: String,
    },
}

impl Vgg<f32> {
    /// Loads weights from a safetensors file (see the module docs for the layout).
    pub fn load_safetensors(path: impl AsRef<Path>) -> Result<Self, WeightsError> {
        let path = path.as_ref();
        let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => WeightsError::NotFound {
                path: path.to_path_buf(),
            },
            _ => WeightsError::Io {
                path: path.to_path_buf(),
                source: e,
            },
        })?;
        if meta.len() > MAX_WEIGHTS_BYTES {
            return Err(WeightsError::TooLarge { bytes: meta.len() });
        }
        let bytes = std::fs::read(path).map_err(|e| WeightsError::Io {
            path: path.to_path_buf(),
            source: e,
        })?;
        Self::from_safetensors_bytes(&bytes)
    }

    /// Loads weights from the bytes of a safetensors file.
    pub fn from_safetensors_bytes(bytes: &[u8]) -> Result<Self, WeightsError> {
        if bytes.len() as u64 > MAX_WEIGHTS_BYTES {
            return Err(WeightsError::TooLarge {
                bytes: bytes.len() as u64,
            });
        }
        let (_, header) =
            SafeTensors::read_metadata(bytes).map_err(|e| WeightsError::Format(e.to_string()))?;
        let st =
            SafeTensors::deserialize(bytes).map_err(|e| WeightsError::Format(e.to_string()))?;
        let md = header.metadata().clone().unwrap_or_default();
        let get = |key: &'static str| {
            md.get(key).ok_or(WeightsError::Metadata {
                key,
                problem: "missing".into(),
            })
        };
        let arch_s = get("arch")?;
        let arch = VggArch::parse(arch_s).ok_or_else(|| WeightsError::Metadata {
            key: "arch",
            problem: format!("`{arch_s}`, not vgg16 or vgg19"),
        })?;
        let pre_s = get("preprocess")?;
        let preprocess = Preprocess::parse(pre_s).ok_or_else(|| WeightsError::Metadata {
            key: "preprocess",
            problem: format!("`{pre_s}`, not torchvision or caffe"),
        })?;
        let gs = get("gram_scale")?;
        let gram_scale = gs
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v > 0.0)
            .ok_or_else(|| WeightsError::Metadata {
                key: "gram_scale",
                problem: format!("`{gs}`, not a positive number"),
            })?;

        let mut convs = Vec::new();
        let mut cin = 3;
        for idx in arch.conv_indices() {
            let wname = format!("features.{idx}.weight");
            let bname = format!("features.{idx}.bias");
            let (wshape, w) = read_f32(&st, &wname)?;
            let (bshape, b) = read_f32(&st, &bname)?;
            let bad = |name: &str, problem: String| WeightsError::BadTensor {
                name: name.to_string(),
                problem,
            };
            if wshape.len() != 4 || wshape[2] != 3 || wshape[3] != 3 {
                return Err(bad(
                    &wname,
                    format!("shape {wshape:?}, expected [out, {cin}, 3, 3]"),
                ));
            }
            let cout = wshape[0];
            if wshape[1] != cin || cout == 0 || cout > MAX_CHANNELS {
                return Err(bad(
                    &wname,
                    format!("shape {wshape:?}, expected [out, {cin}, 3, 3]"),
                ));
            }
            if bshape != [cout] {
                return Err(bad(&bname, format!("shape {bshape:?}, expected [{cout}]")));
            }
            let layer = Conv3x3::new(cin, cout, w, b)
                .ok_or_else(|| bad(&wname, "inconsistent sizes".into()))?;
            convs.push(layer);
            cin = cout;
        }
        Ok(Vgg::from_parts(arch, preprocess, gram_scale, convs))
    }
}

/// Reads one tensor (F32, F64, F16 or BF16) as f32 values with its shape; rejects other types
/// and non-finite values.
fn read_f32(st: &SafeTensors<'_>, name: &str) -> Result<(Vec<usize>, Vec<f32>), WeightsError> {
    let view = st
        .tensor(name)
        .map_err(|_| WeightsError::MissingTensor(name.to_string()))?;
    let bad = |problem: String| WeightsError::BadTensor {
        name: name.to_string(),
        problem,
    };
    let data = view.data();
    let values: Vec<f32> = match view.dtype() {
        Dtype::F32 => data
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
        Dtype::F64 => data
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]) as f32)
            .collect(),
        // Half-precision files are half the size (for carrying weights to a benchmark
        // machine); the loss still computes in f32.
        Dtype::F16 => data
            .chunks_exact(2)
            .map(|c| half::f16::from_le_bytes([c[0], c[1]]).to_f32())
            .collect(),
        Dtype::BF16 => data
            .chunks_exact(2)
            .map(|c| half::bf16::from_le_bytes([c[0], c[1]]).to_f32())
            .collect(),
        other => {
            return Err(bad(format!(
                "type {other:?}, expected F32, F64, F16 or BF16"
            )));
        }
    };
    let shape = view.shape().to_vec();
    if shape.iter().product::<usize>() != values.len() {
        return Err(bad("data length does not match its shape".into()));
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err(bad("holds non-finite values".into()));
    }
    Ok((shape, values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// A safetensors file of `vgg`'s tensors, written by hand (8-byte header length, JSON
    /// header, raw little-endian data) like `scripts/import_hed_weights.py` does.
    pub(crate) fn to_safetensors(
        vgg: &Vgg<f32>,
        meta: &HashMap<&str, &str>,
        skip: Option<&str>,
    ) -> Vec<u8> {
        let mut header = serde_json::Map::new();
        let mut data: Vec<u8> = Vec::new();
        for (layer, idx) in vgg.convs().iter().zip(vgg.arch().conv_indices()) {
            let tensors = [
                (
                    format!("features.{idx}.weight"),
                    vec![layer.cout(), layer.cin(), 3, 3],
                    layer.weight(),
                ),
                (
                    format!("features.{idx}.bias"),
                    vec![layer.cout()],
                    layer.bias(),
                ),
            ];
            for (name, shape, values) in tensors {
                if skip == Some(name.as_str()) {
                    continue;
                }
                let start = data.len();
                values
                    .iter()
                    .for_each(|v| data.extend_from_slice(&v.to_le_bytes()));
                header.insert(
                    name,
                    serde_json::json!({"dtype": "F32", "shape": shape, "data_offsets": [start, data.len()]}),
                );
            }
        }
        header.insert("__metadata__".into(), serde_json::json!(meta));
        let mut h = serde_json::to_vec(&serde_json::Value::Object(header)).expect("json");
        while !h.len().is_multiple_of(8) {
            h.push(b' ');
        }
        let mut out = (h.len() as u64).to_le_bytes().to_vec();
        out.extend_from_slice(&h);
        out.extend_from_slice(&data);
        out
    }

    fn good_meta() -> HashMap<&'static str, &'static str> {
        HashMap::from([
            ("arch", "vgg16"),
            ("preprocess", "caffe"),
            ("gram_scale", "0.0003"),
        ])
    }

    #[test]
    fn a_written_file_loads_back_with_the_same_numbers_and_metadata() {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]);
        let bytes = to_safetensors(&vgg, &good_meta(), None);
        let back = Vgg::from_safetensors_bytes(&bytes).expect("loads");
        assert_eq!(back.arch(), VggArch::Vgg16);
        assert_eq!(back.preprocess(), Preprocess::Caffe);
        assert!((back.gram_scale() - 0.0003).abs() < 1e-12);
        for (a, b) in back.convs().iter().zip(vgg.convs()) {
            assert_eq!(a.weight(), b.weight());
            assert_eq!(a.bias(), b.bias());
        }
    }

    /// `vgg`'s tensors in half precision, written by the safetensors crate's own serializer
    /// (a writer independent of the hand-rolled one above).
    fn to_half_safetensors(vgg: &Vgg<f32>, dtype: Dtype) -> Vec<u8> {
        let encode = |v: &[f32]| -> Vec<u8> {
            v.iter()
                .flat_map(|&x| match dtype {
                    Dtype::F16 => half::f16::from_f32(x).to_le_bytes(),
                    _ => half::bf16::from_f32(x).to_le_bytes(),
                })
                .collect()
        };
        let mut tensors = Vec::new();
        for (layer, idx) in vgg.convs().iter().zip(vgg.arch().conv_indices()) {
            let shape = vec![layer.cout(), layer.cin(), 3, 3];
            tensors.push((
                format!("features.{idx}.weight"),
                shape,
                encode(layer.weight()),
            ));
            let shape = vec![layer.cout()];
            tensors.push((format!("features.{idx}.bias"), shape, encode(layer.bias())));
        }
        let views: Vec<(String, safetensors::tensor::TensorView<'_>)> = tensors
            .iter()
            .map(|(n, shape, bytes)| {
                let view = safetensors::tensor::TensorView::new(dtype, shape.clone(), bytes)
                    .expect("view");
                (n.clone(), view)
            })
            .collect();
        let meta = good_meta()
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        safetensors::serialize(views, Some(meta)).expect("serialize")
    }

    #[test]
    fn half_precision_files_load_as_their_values_widened_to_f32() {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]);
        for dtype in [Dtype::F16, Dtype::BF16] {
            let back = Vgg::from_safetensors_bytes(&to_half_safetensors(&vgg, dtype))
                .unwrap_or_else(|e| panic!("{dtype:?} loads: {e}"));
            let round = |x: f32| match dtype {
                Dtype::F16 => half::f16::from_f32(x).to_f32(),
                _ => half::bf16::from_f32(x).to_f32(),
            };
            let mut changed = false;
            for (a, b) in back.convs().iter().zip(vgg.convs()) {
                for (got, want) in a
                    .weight()
                    .iter()
                    .chain(a.bias())
                    .zip(b.weight().iter().chain(b.bias()))
                {
                    assert_eq!(*got, round(*want), "{dtype:?}");
                    changed |= got != want;
                }
            }
            // The rounding is real: the file did not carry f32 values.
            assert!(changed, "{dtype:?}");
        }
    }

    #[test]
    fn a_missing_file_says_how_to_create_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        let err = Vgg::load_safetensors(dir.path().join("nope.safetensors")).expect_err("missing");
        assert!(matches!(err, WeightsError::NotFound { .. }));
        assert!(err.to_string().contains("swatch weights import"), "{err}");
    }

    #[test]
    fn malformed_files_give_typed_errors_that_say_how_to_fix_them() {
        let vgg = Vgg::<f32>::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]);
        let cases: Vec<(Vec<u8>, &str)> = vec![
            (b"not a safetensors file".to_vec(), "format"),
            (
                to_safetensors(&vgg, &good_meta(), Some("features.7.bias")),
                "missing tensor",
            ),
            (
                to_safetensors(
                    &vgg,
                    &HashMap::from([("arch", "vgg16"), ("preprocess", "caffe")]),
                    None,
                ),
                "gram_scale",
            ),
            (
                to_safetensors(
                    &vgg,
                    &HashMap::from([
                        ("arch", "vgg11"),
                        ("preprocess", "caffe"),
                        ("gram_scale", "1"),
                    ]),
                    None,
                ),
                "arch",
            ),
            (
                to_safetensors(
                    &vgg,
                    &HashMap::from([
                        ("arch", "vgg16"),
                        ("preprocess", "bgr"),
                        ("gram_scale", "1"),
                    ]),
                    None,
                ),
                "preprocess",
            ),
            (
                to_safetensors(
                    &vgg,
                    &HashMap::from([
                        ("arch", "vgg16"),
                        ("preprocess", "caffe"),
                        ("gram_scale", "-1"),
                    ]),
                    None,
                ),
                "gram_scale",
            ),
            // VGG19 needs more layers than this VGG16 file has.
            (
                to_safetensors(
                    &vgg,
                    &HashMap::from([
                        ("arch", "vgg19"),
                        ("preprocess", "caffe"),
                        ("gram_scale", "1"),
                    ]),
                    None,
                ),
                "missing tensor",
            ),
        ];
        for (bytes, what) in cases {
            let err = Vgg::from_safetensors_bytes(&bytes).expect_err(what);
            assert!(
                err.to_string().contains("swatch weights import"),
                "{what}: {err}"
            );
            let ok = match what {
                "format" => matches!(err, WeightsError::Format(_)),
                "missing tensor" => matches!(err, WeightsError::MissingTensor(_)),
                key => matches!(err, WeightsError::Metadata { key: k, .. } if k == key),
            };
            assert!(ok, "{what}: {err:?}");
        }
    }

    #[test]
    fn a_layer_whose_input_width_does_not_chain_is_rejected() {
        // A VGG16 whose second block expects 8 inputs, fed by a first block of width 4, is
        // built by writing two differently sized networks' layers under one header.
        let a = Vgg::<f32>::random(VggArch::Vgg16, 3, [4, 8, 8, 8, 8]);
        let b = Vgg::<f32>::random(VggArch::Vgg16, 3, [6, 8, 8, 8, 8]);
        let mut convs: Vec<Conv3x3<f32>> = a.convs().to_vec();
        convs[2] = b.convs()[2].clone();
        let mixed = Vgg::from_parts(VggArch::Vgg16, Preprocess::Caffe, 1.0, convs);
        let bytes = to_safetensors(&mixed, &good_meta(), None);
        let err = Vgg::from_safetensors_bytes(&bytes).expect_err("does not chain");
        assert!(
            matches!(err, WeightsError::BadTensor { ref name, .. } if name == "features.5.weight"),
            "{err:?}"
        );
    }

    /// `SWATCH_VGG_WEIGHTS` when it names a file; otherwise `None`, after
    /// [`swatch_testkit::unavailable`] (a skip, or a failure where the weights are demanded).
    fn real_weights() -> Option<String> {
        let why = match std::env::var("SWATCH_VGG_WEIGHTS") {
            Ok(p) if std::path::Path::new(&p).is_file() => return Some(p),
            Ok(p) => format!("SWATCH_VGG_WEIGHTS={p} is not a file"),
            Err(_) => {
                "set SWATCH_VGG_WEIGHTS to a file written by scripts/import_hed_weights.py".into()
            }
        };
        swatch_testkit::unavailable(swatch_testkit::Need::Weights, why);
        None
    }

    /// Checks a real converted HED file (`scripts/import_hed_weights.py`) against values read
    /// from `hed_bsds500.weights.h5` with h5py (kernel `[:, :, in, out]`, so torch
    /// `[out][in][r][s]` is h5 `[r][s][in][out]`). Skipped unless `SWATCH_VGG_WEIGHTS` names
    /// a file; fails instead where the weights are demanded (`swatch_testkit`).
    #[test]
    fn imported_hed_weights_hold_the_numbers_h5py_reads() {
        let Some(path) = real_weights() else { return };
        let vgg = Vgg::load_safetensors(&path).expect("weights load");
        assert_eq!(vgg.arch(), VggArch::Vgg16);
        assert_eq!(vgg.preprocess(), Preprocess::Caffe);
        assert!((vgg.gram_scale() - 1.0 / (255.0f64 * 0.226).powi(2)).abs() < 1e-12);
        let widths: Vec<usize> = vgg.convs().iter().map(|c| c.cout()).collect();
        assert_eq!(
            widths,
            vec![
                64, 64, 128, 128, 256, 256, 256, 512, 512, 512, 512, 512, 512
            ]
        );
        // block1/layers/conv2d/vars/0[:, :, 0, 0] and [:, :, 2, 5].
        let first: [f32; 9] = [
            0.38976404,
            0.32390952,
            -0.05974345,
            0.24112347,
            0.03296976,
            -0.32783952,
            -0.05343985,
            -0.23035051,
            -0.31402108,
        ];
        let other: [f32; 9] = [
            -0.02204924,
            -0.05912904,
            -0.01509844,
            -0.05297879,
            -0.08230375,
            -0.06145106,
            -0.0284633,
            -0.04130369,
            -0.02969984,
        ];
        let w0 = vgg.convs()[0].weight();
        for k in 0..9 {
            assert!(
                (w0[k] - first[k]).abs() < 1e-7,
                "features.0.weight[0][0] tap {k}"
            );
            assert!(
                (w0[(5 * 3 + 2) * 9 + k] - other[k]).abs() < 1e-7,
                "features.0.weight[5][2] tap {k}"
            );
        }
        assert!((vgg.convs()[0].bias()[0] - 0.6998734).abs() < 1e-6);
        // block5/layers/conv2d_2/vars/0[1, 2, 100, 7] and vars/1[511].
        let last = &vgg.convs()[12];
        assert!((last.weight()[((7 * 512 + 100) * 3 + 1) * 3 + 2] - -0.0030769645).abs() < 1e-9);
        assert!((last.bias()[511] - -0.022572141).abs() < 1e-8);
    }
}
