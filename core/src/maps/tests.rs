use super::*;
use crate::prior::{self, depthwise, init_weights};
use crate::{Architecture, Material};

fn material(r0: u32, seed: u64) -> Material {
    let arch = Architecture::default();
    Material {
        arch,
        r0,
        weights: init_weights(&arch, seed).iter().map(|v| v * 3.0).collect(),
        height_scale: 10.0,
        light_scale: 1.0,
        specular: crate::render::DEFAULT_SPECULAR,
        patterns: Vec::new(),
        detail: None,
    }
}

/// Smooth periodic inputs sampled at `r`: the same functions at any resolution.
fn smooth_inputs(r: usize) -> Tensor<f32> {
    let mut t = Tensor::zeros(5, r, r);
    for ch in 0..5 {
        for y in 0..r {
            for x in 0..r {
                let (u, v) = ((x as f32 + 0.5) / r as f32, (y as f32 + 0.5) / r as f32);
                let f = (ch + 1) as f32 * std::f32::consts::TAU;
                t.data[(ch * r + y) * r + x] =
                    0.5 + 0.25 * (f * u).sin() + 0.25 * (f * v + ch as f32).cos();
            }
        }
    }
    t
}

#[test]
fn synthesis_at_the_optimised_resolution_is_the_prior_in_several_bands() {
    let m = material(320, 1); // 320 rows: three bands of the synthesis
    let inputs = smooth_inputs(320);
    let want = prior::forward(&m.arch, &m.weights, &inputs).maps;
    let got = synthesize(&m, &inputs);
    let worst = want
        .data
        .iter()
        .zip(&got.data)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f32::max);
    assert!(worst < 1e-6, "banded synthesis differs by {worst}");
}

#[test]
fn separable_and_direct_correlation_agree() {
    let kernel: Vec<f32> = (0..25)
        .map(|i| ((i * 37 % 17) as f32 - 8.0) / 20.0)
        .collect();
    // 11 taps on rows wider than the kernel; 37 and 129 taps on rows it wraps around
    // several times (the running sums must follow the circular padding).
    for (factor, w, rows_out) in [(2.4, 23, 9), (9.3, 23, 5), (32.0, 50, 3)] {
        let rs = [
            kernel::resample(&kernel, 5, factor),
            kernel::resample(&kernel, 5, factor),
        ];
        let size = rs[0].size;
        let input: Vec<f32> = (0..2 * (rows_out + size - 1) * w)
            .map(|i| ((i * 13 % 29) as f32) / 29.0)
            .collect();
        let taps: Vec<f32> = rs.iter().flat_map(|k| k.taps.clone()).collect();
        let direct = depthwise::correlate_rows(&input, 2, w, &taps, size, Some(&[0.1, -0.2]));
        let sep = separable::correlate_rows(&input, 2, w, &rs, &[0.1, -0.2]);
        let scale = direct.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        let worst = direct
            .iter()
            .zip(&sep)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max);
        assert!(
            worst < 1e-5 * scale.max(1.0),
            "{size} taps: separable differs by {worst} (scale {scale})"
        );
    }
}

#[test]
fn resampled_kernels_blur_at_high_resolution_as_the_original_did_at_r0() {
    // A smooth (Gaussian, sigma 1 px) kernel on a periodic signal: at 4x resolution the
    // resampled kernel, then a 4x4 box average, must reproduce the R0 result far better than
    // the unresampled kernel does.
    let k0: Vec<f32> = (0..25)
        .map(|i| {
            let (u, v) = ((i / 5) as f32 - 2.0, (i % 5) as f32 - 2.0);
            (-(u * u + v * v) / 2.0).exp()
        })
        .collect();
    let signal = |r: usize| -> Vec<f32> {
        (0..r * r)
            .map(|p| {
                let (y, x) = ((p / r) as f32 + 0.5, (p % r) as f32 + 0.5);
                let t = std::f32::consts::TAU * 8.0 / r as f32;
                (t * x).sin() * (t * y).cos()
            })
            .collect()
    };
    let conv = |x: &[f32], r: usize, kern: &[f32], size: usize| -> Tensor<f32> {
        let wrapped = depthwise::wrap_rows(x, 1, r, r, size / 2);
        Tensor::from_vec(
            1,
            r,
            r,
            depthwise::correlate_rows(&wrapped, 1, r, kern, size, None),
        )
    };
    let base = conv(&signal(64), 64, &k0, 5);
    let rs = kernel::resample(&k0, 5, 4.0);
    let high = downsample(&conv(&signal(256), 256, &rs.taps, rs.size), 64);
    let naive = downsample(&conv(&signal(256), 256, &k0, 5), 64);
    let err = |t: &Tensor<f32>| {
        t.data
            .iter()
            .zip(&base.data)
            .map(|(a, b)| (a - b).abs())
            .sum::<f32>()
            / t.data.len() as f32
    };
    let (e_high, e_naive) = (err(&high), err(&naive));
    assert!(
        e_high < 0.25 * e_naive,
        "resampled {e_high} vs naive {e_naive}"
    );
}

#[test]
fn downsampling_averages_areas() {
    let t = Tensor::from_vec(1, 2, 4, vec![1.0f64, 3.0, 5.0, 7.0, 3.0, 5.0, 7.0, 9.0]);
    let d = downsample(&t, 1);
    assert!((d.data[0] - 5.0).abs() < 1e-12);
    let t3 = Tensor::from_vec(1, 3, 3, vec![2.0f64; 9]);
    assert!(
        downsample(&t3, 2)
            .data
            .iter()
            .all(|v| (v - 2.0).abs() < 1e-12)
    );
    let t4 = Tensor::from_vec(1, 4, 4, (0..16).map(|v| v as f64).collect());
    let d4 = downsample(&t4, 2);
    assert_eq!(d4.data, vec![2.5, 4.5, 10.5, 12.5]);
}

/// A stone material with a user image among its inputs, fitted at 64² with a detail law.
fn banded_material() -> (Material, crate::patterns::ImageInputs) {
    use crate::patterns::{ImageInputs, MaterialClass, PatternSpec, class_defaults, sha256};
    let side = 90u32;
    let gray = image::GrayImage::from_fn(side, side + 7, |x, y| {
        image::Luma([((x * 7 + y * 3) % 255) as u8])
    });
    let mut png = Vec::new();
    image::DynamicImage::ImageLuma8(gray)
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    let digest = sha256(&png);
    let mut images = ImageInputs::new();
    images.insert(digest, crate::patterns::decode_gray(&png).unwrap());
    let mut m = material(64, 4);
    m.patterns = class_defaults(MaterialClass::Stone, 4);
    m.patterns[2] = PatternSpec::Image { sha256: digest };
    m.detail = Some(DetailLaw {
        at: 32,
        levels: vec![2e-4, 1e-4, 5e-5],
    });
    (m, images)
}

#[test]
fn maps_made_in_bands_are_the_whole_stacks_maps_bit_for_bit() {
    let (m, images) = banded_material();
    // 300²: odd halves, several synthesis bands, kernels resampled by 4.7.
    for size in [48, 64, 300] {
        let got = maps_at(&m, size, &images).unwrap();
        let r0 = m.r0 as usize;
        let whole = synthesize(&m, &inputs_at(&m, size.max(r0), &images).unwrap());
        let want = if size > r0 {
            let base = synthesize(&m, &inputs_at(&m, r0, &images).unwrap());
            extend(&base, whole, m.detail.as_ref())
        } else if size < r0 {
            downsample(&whole, size)
        } else {
            whole
        };
        assert_eq!(got.data, want.data, "size {size}");
    }
}

#[test]
fn sixteen_bit_planes_extend_as_the_exact_ones_within_their_step() {
    let (m, images) = banded_material();
    let size = 160;
    let exact = planes_at(&m, size, &images).unwrap();
    let continued = synthesize(&m, &inputs_at(&m, size, &images).unwrap());
    let base = synthesize(&m, &inputs_at(&m, 64, &images).unwrap());
    let mut fixed = MapPlanes::zeros_fixed(size);
    fixed.set_band(0, &continued.data);
    extend_planes(&base, &mut fixed, m.detail.as_ref());
    let (a, b) = (exact.to_tensor(), fixed.to_tensor());
    let diffs: Vec<f32> = a
        .data
        .iter()
        .zip(&b.data)
        .map(|(x, y)| (x - y).abs())
        .collect();
    let worst = diffs.iter().fold(0f32, |w, &d| w.max(d));
    let mean = diffs.iter().sum::<f32>() / diffs.len() as f32;
    // Input rounding (half a step) lifted by at most LAW_GAIN_RANGE.1 in the detail, and in
    // the albedo by a saturated colour's channel-to-luminance ratio as well; half a step on
    // the way out.
    assert!(worst < 2e-3 && mean < 1e-4, "worst {worst}, mean {mean}");
    assert!(worst > 0.0, "the fixed-point planes must round");
}

#[test]
fn every_image_streamed_from_the_planes_decodes_to_the_map_sets() {
    use crate::render::NormalConvention;
    let (mut m, images) = banded_material();
    let t = maps_at(&m, 96, &images).unwrap();
    for h_scale in [10.0, -7.0] {
        m.height_scale = h_scale;
        let planes = MapPlanes::from_tensor(&t);
        let view = MapView::new(&m, &planes);
        let set = MapSet::new(&m, &t);
        let image = m.render(&t);
        for conv in [NormalConvention::OpenGl, NormalConvention::DirectX] {
            for format in [MapFormat::Png, MapFormat::Png16, MapFormat::Exr] {
                for target in Target::ALL {
                    let got = view.encode(target, format, conv).unwrap();
                    let want = match target {
                        Target::Map(kind) => set.encode(kind, format, conv).unwrap(),
                        Target::Render => match format {
                            MapFormat::Png => crate::export::png_rgb8(&image).unwrap(),
                            MapFormat::Png16 => crate::export::png_rgb16(&image).unwrap(),
                            MapFormat::Exr => crate::export::exr_rgb32(&image).unwrap(),
                        },
                    };
                    let what = format!("{target:?} {format:?} {conv:?} H {h_scale}");
                    assert_eq!(decoded(&got, format), decoded(&want, format), "{what}");
                }
            }
        }
    }
}

/// The samples of a PNG or an EXR, as f32 bits in channel order.
fn decoded(bytes: &[u8], format: MapFormat) -> Vec<u32> {
    if format == MapFormat::Exr {
        use exr::prelude::*;
        let img = read()
            .no_deep_data()
            .largest_resolution_level()
            .all_channels()
            .all_layers()
            .all_attributes()
            .non_parallel()
            .from_buffered(std::io::Cursor::new(bytes))
            .unwrap();
        let layer = &img.layer_data[0];
        layer
            .channel_data
            .list
            .iter()
            .flat_map(|c| {
                c.sample_data
                    .values_as_f32()
                    .map(f32::to_bits)
                    .collect::<Vec<_>>()
            })
            .collect()
    } else {
        let img = image::load_from_memory(bytes).unwrap();
        img.to_rgb32f()
            .into_raw()
            .into_iter()
            .map(f32::to_bits)
            .collect()
    }
}
