//! Maps out: encoders that return file bytes (8- and 16-bit PNG, 32-bit float OpenEXR), the
//! sRGB transfer curve, and a side-by-side helper for previews. Nothing here touches the file
//! system, so the CLI and the HTTP server share the same code.
//!
//! PNG writers store values as given, clamped to [0, 1] (NaN is written as 0): the caller
//! applies [`srgb_encode`] where a map needs it (albedo). EXR writers store values unchanged.

use crate::Tensor;
use rayon::prelude::*;
use std::io::{Cursor, Seek, Write};
use thiserror::Error;

/// Largest width or height any writer accepts (PNG's and EXR's own limit).
pub const MAX_SIDE: usize = i32::MAX as usize;

/// Why an image could not be encoded.
#[derive(Debug, Error)]
pub enum ExportError {
    /// Zero width or height.
    #[error("the image has no pixels")]
    Empty,
    /// The values do not match the stated shape.
    #[error("bad image shape: {0}")]
    Shape(String),
    /// Wider or taller than [`MAX_SIDE`].
    #[error("the image is {w}×{h}, over the {MAX_SIDE} pixel limit")]
    TooLarge {
        /// Width.
        w: usize,
        /// Height.
        h: usize,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Png(#[from] png::EncodingError),
    /// The writer failed.
    #[error("writing the image failed: {0}")]
    Io(#[from] std::io::Error),
    /// The EXR encoder failed.
    #[error("EXR encoding failed: {0}")]
    Exr(#[from] exr::error::Error),
}

/// The sRGB transfer curve (IEC 61966-2-1): linear reflectance to encoded value.
pub fn srgb_encode(linear: f32) -> f32 {
    if linear <= 0.003_130_8 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// The inverse of [`srgb_encode`]: encoded value to linear reflectance.
pub fn srgb_decode(encoded: f32) -> f32 {
    if encoded <= 0.040_45 {
        encoded / 12.92
    } else {
        ((encoded + 0.055) / 1.055).powf(2.4)
    }
}

/// Checks a `w × h` plane of `len` values and returns the pixel count.
fn check_plane(len: usize, w: usize, h: usize) -> Result<usize, ExportError> {
    if w == 0 || h == 0 {
        return Err(ExportError::Empty);
    }
    if w > MAX_SIDE || h > MAX_SIDE {
        return Err(ExportError::TooLarge { w, h });
    }
    match w.checked_mul(h) {
        Some(n) if n == len => Ok(n),
        _ => Err(ExportError::Shape(format!(
            "{len} values for a {w}×{h} plane"
        ))),
    }
}

/// Checks a 3-channel tensor and returns its pixel count.
fn check_rgb(t: &Tensor<f32>) -> Result<usize, ExportError> {
    if t.c != 3 {
        return Err(ExportError::Shape(format!(
            "{} channels, expected 3 (RGB)",
            t.c
        )));
    }
    let n = check_plane(t.data.len() / 3, t.w, t.h)?;
    if t.data.len() != 3 * n {
        return Err(ExportError::Shape(format!(
            "{} values for 3×{}×{}",
            t.data.len(),
            t.h,
            t.w
        )));
    }
    Ok(n)
}

/// Clamps to [0, 1] (NaN to 0) and rounds to `0..=max`.
fn quantize(v: f32, max: f32) -> f32 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (v * max).round()
}

fn q8(v: f32) -> u8 {
    quantize(v, 255.0) as u8
}

fn q16(v: f32) -> u16 {
    quantize(v, 65535.0) as u16
}

/// Sample depth of a PNG.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Depth {
    /// 8 bits per sample.
    Eight,
    /// 16 bits per sample.
    Sixteen,
}

/// Rows made together (in parallel) before they are compressed in order.
const ROW_BLOCK: usize = 32;

/// Above this many pixels a PNG is compressed with fdeflate's fast mode rather than balanced
/// zlib: several times faster, for files a few percent larger (`docs/method.md`, "Large
/// maps"). 2048² keeps the balanced mode.
const FAST_PNG_PIXELS: usize = 2048 * 2048;

/// Writes a `w × h` PNG of `channels` samples per pixel (1: gray, 3: RGB) to `out`, row by
/// row: `rows(y, buf)` fills row `y`'s interleaved values (`channels × w`), which are clamped
/// to [0, 1] (NaN to 0) and quantised to `depth`. Holds a few rows, whatever the size.
pub fn write_png<W: Write>(
    out: W,
    w: usize,
    h: usize,
    channels: usize,
    depth: Depth,
    rows: impl Fn(usize, &mut [f32]) + Sync,
) -> Result<(), ExportError> {
    check_plane(w * h, w, h)?;
    let color = match channels {
        1 => png::ColorType::Grayscale,
        3 => png::ColorType::Rgb,
        c => return Err(ExportError::Shape(format!("{c} channels, expected 1 or 3"))),
    };
    let (Ok(wu), Ok(hu)) = (u32::try_from(w), u32::try_from(h)) else {
        return Err(ExportError::TooLarge { w, h });
    };
    let mut enc = png::Encoder::new(out, wu, hu);
    enc.set_color(color);
    enc.set_depth(match depth {
        Depth::Eight => png::BitDepth::Eight,
        Depth::Sixteen => png::BitDepth::Sixteen,
    });
    enc.set_compression(if w * h > FAST_PNG_PIXELS {
        png::Compression::Fast
    } else {
        png::Compression::Balanced
    });
    enc.set_filter(png::Filter::Adaptive);
    let mut writer = enc.write_header()?;
    let mut stream = writer.stream_writer()?;
    let n = channels * w;
    let bytes_per = if depth == Depth::Eight { 1 } else { 2 };
    let mut block = vec![0u8; ROW_BLOCK * n * bytes_per];
    for y0 in (0..h).step_by(ROW_BLOCK) {
        let count = ROW_BLOCK.min(h - y0);
        block[..count * n * bytes_per]
            .par_chunks_mut(n * bytes_per)
            .enumerate()
            .for_each_init(
                || vec![0f32; n],
                |values, (i, bytes)| {
                    rows(y0 + i, values);
                    match depth {
                        Depth::Eight => bytes
                            .iter_mut()
                            .zip(values.iter())
                            .for_each(|(b, &v)| *b = q8(v)),
                        // PNG stores 16-bit samples big-endian.
                        Depth::Sixteen => bytes
                            .chunks_mut(2)
                            .zip(values.iter())
                            .for_each(|(b, &v)| b.copy_from_slice(&q16(v).to_be_bytes())),
                    }
                },
            );
        stream.write_all(&block[..count * n * bytes_per])?;
    }
    stream.finish()?;
    writer.finish()?;
    Ok(())
}

fn png_bytes(
    w: usize,
    h: usize,
    channels: usize,
    depth: Depth,
    rows: impl Fn(usize, &mut [f32]) + Sync,
) -> Result<Vec<u8>, ExportError> {
    let mut out = Vec::new();
    write_png(&mut out, w, h, channels, depth, rows)?;
    Ok(out)
}

/// Row `y` of a channel-major `3 × h × w` tensor, interleaved.
fn rgb_row(t: &Tensor<f32>, y: usize, buf: &mut [f32]) {
    let (n, w) = (t.h * t.w, t.w);
    for (x, px) in buf.chunks_mut(3).enumerate() {
        for (c, v) in px.iter_mut().enumerate() {
            *v = t.data[c * n + y * w + x];
        }
    }
}

/// An 8-bit RGB PNG of a `3 × h × w` tensor, values clamped to [0, 1].
pub fn png_rgb8(t: &Tensor<f32>) -> Result<Vec<u8>, ExportError> {
    check_rgb(t)?;
    png_bytes(t.w, t.h, 3, Depth::Eight, |y, buf| rgb_row(t, y, buf))
}

/// A 16-bit RGB PNG of a `3 × h × w` tensor, values clamped to [0, 1].
pub fn png_rgb16(t: &Tensor<f32>) -> Result<Vec<u8>, ExportError> {
    check_rgb(t)?;
    png_bytes(t.w, t.h, 3, Depth::Sixteen, |y, buf| rgb_row(t, y, buf))
}

/// An 8-bit grayscale PNG of a row-major `w × h` plane, values clamped to [0, 1].
pub fn png_gray8(plane: &[f32], w: usize, h: usize) -> Result<Vec<u8>, ExportError> {
    check_plane(plane.len(), w, h)?;
    png_bytes(w, h, 1, Depth::Eight, |y, buf| {
        buf.copy_from_slice(&plane[y * w..(y + 1) * w])
    })
}

/// A 16-bit grayscale PNG of a row-major `w × h` plane, values clamped to [0, 1].
pub fn png_gray16(plane: &[f32], w: usize, h: usize) -> Result<Vec<u8>, ExportError> {
    check_plane(plane.len(), w, h)?;
    png_bytes(w, h, 1, Depth::Sixteen, |y, buf| {
        buf.copy_from_slice(&plane[y * w..(y + 1) * w])
    })
}

/// Writes a ZIP-compressed scan-line EXR of `w × h` pixels to `out`: one 32-bit float channel
/// `Y` (`channels` 1) or `R`, `G`, `B` (`channels` 3), values unchanged, each pixel asked of
/// `pixel(y, x)` once (the first `channels` values count). Holds one block of lines.
pub fn write_exr<W: Write + Seek>(
    out: W,
    w: usize,
    h: usize,
    channels: usize,
    pixel: impl Fn(usize, usize) -> [f32; 3] + Sync,
) -> Result<(), ExportError> {
    use exr::prelude::*;
    check_plane(w * h, w, h)?;
    let mut out = out;
    // One layer of `chans`, ZIP-compressed scan lines, blocks written in order.
    macro_rules! write_layer {
        ($chans:expr) => {{
            let layer = Layer::new(
                (w, h),
                LayerAttributes::default(),
                Encoding::SMALL_LOSSLESS,
                $chans,
            );
            Image::from_layer(layer)
                .write()
                .non_parallel()
                .to_buffered(&mut out)?;
        }};
    }
    match channels {
        1 => write_layer!(
            SpecificChannels::build()
                .with_channel::<f32>("Y")
                .with_pixel_fn(|p: Vec2<usize>| (pixel(p.y(), p.x())[0],))
        ),
        3 => write_layer!(SpecificChannels::rgb(|p: Vec2<usize>| {
            let v = pixel(p.y(), p.x());
            (v[0], v[1], v[2])
        })),
        c => return Err(ExportError::Shape(format!("{c} channels, expected 1 or 3"))),
    }
    Ok(())
}

fn exr_bytes(
    w: usize,
    h: usize,
    channels: usize,
    pixel: impl Fn(usize, usize) -> [f32; 3] + Sync,
) -> Result<Vec<u8>, ExportError> {
    let mut out = Cursor::new(Vec::new());
    write_exr(&mut out, w, h, channels, pixel)?;
    Ok(out.into_inner())
}

/// A 32-bit float single-channel (`Y`) EXR of a row-major `w × h` plane, values unchanged.
pub fn exr_gray32(plane: &[f32], w: usize, h: usize) -> Result<Vec<u8>, ExportError> {
    check_plane(plane.len(), w, h)?;
    exr_bytes(w, h, 1, |y, x| [plane[y * w + x]; 3])
}

/// A 32-bit float RGB EXR of a `3 × h × w` tensor, values unchanged (linear).
pub fn exr_rgb32(t: &Tensor<f32>) -> Result<Vec<u8>, ExportError> {
    let n = check_rgb(t)?;
    let w = t.w;
    exr_bytes(w, t.h, 3, |y, x| {
        let i = y * w + x;
        [t.data[i], t.data[n + i], t.data[2 * n + i]]
    })
}

/// Places images left to right with `gap` black columns between them, as one RGB image.
///
/// Meant for equal heights; a shorter image is centred vertically on black. One- and
/// two-channel images are shown as gray (channel 0), images with three or more channels
/// as their first three. Values are copied unchanged.
pub fn side_by_side(images: &[Tensor<f32>], gap: usize) -> Tensor<f32> {
    let h = images.iter().map(|t| t.h).max().unwrap_or(0);
    let gaps = gap.saturating_mul(images.len().saturating_sub(1));
    let w = images.iter().fold(gaps, |acc, t| acc.saturating_add(t.w));
    let mut out = Tensor::zeros(3, h, w);
    let mut x0 = 0;
    for t in images {
        let y0 = (h - t.h) / 2;
        if t.c > 0 {
            for c in 0..3 {
                let src = if t.c >= 3 { c } else { 0 };
                for y in 0..t.h {
                    let row = (c * h + y0 + y) * w + x0;
                    for x in 0..t.w {
                        // `get` keeps a tensor with too little data from panicking.
                        let v = t
                            .data
                            .get((src * t.h + y) * t.w + x)
                            .copied()
                            .unwrap_or(0.0);
                        out.data[row + x] = v;
                    }
                }
            }
        }
        x0 += t.w + gap;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    /// Random values, with a few outside [0, 1] to exercise clamping.
    fn random_tensor(c: usize, h: usize, w: usize, seed: u64) -> Tensor<f32> {
        let mut rng = StdRng::seed_from_u64(seed);
        let data = (0..c * h * w)
            .map(|_| rng.random_range(-0.2f32..1.2))
            .collect();
        Tensor::from_vec(c, h, w, data)
    }

    fn decode(bytes: &[u8]) -> image::DynamicImage {
        image::load_from_memory_with_format(bytes, image::ImageFormat::Png).unwrap()
    }

    #[test]
    fn srgb_curve_matches_known_points() {
        assert_eq!(srgb_encode(0.0), 0.0);
        assert!((srgb_encode(1.0) - 1.0).abs() < 1e-6);
        assert!(
            (srgb_encode(0.5) - 0.735_357).abs() < 1e-5,
            "{}",
            srgb_encode(0.5)
        );
        assert!((srgb_encode(0.18) - 0.461_356).abs() < 1e-5);
        // The two pieces meet at the knee.
        let k = 0.003_130_8f32;
        let below = 12.92 * k;
        let above = 1.055 * k.powf(1.0 / 2.4) - 0.055;
        assert!((below - above).abs() < 1e-6, "{below} vs {above}");
        assert!((srgb_encode(k + 1e-7) - srgb_encode(k)).abs() < 1e-5);
        assert!(
            (srgb_encode(0.001) - 0.012_92).abs() < 1e-8,
            "linear segment"
        );
    }

    #[test]
    fn srgb_decode_inverts_encode() {
        for i in 0..=1000 {
            let v = i as f32 / 1000.0;
            assert!((srgb_decode(srgb_encode(v)) - v).abs() < 2e-6, "{v}");
            assert!((srgb_encode(srgb_decode(v)) - v).abs() < 2e-6, "{v}");
        }
        assert!((srgb_decode(0.735_357) - 0.5).abs() < 1e-5);
    }

    #[test]
    fn png_rgb8_decodes_to_the_rounded_clamped_values() {
        let mut t = random_tensor(3, 5, 7, 1);
        t.data[0] = f32::NAN;
        let img = decode(&png_rgb8(&t).unwrap()).to_rgb8();
        assert_eq!((img.width(), img.height()), (7, 5));
        for y in 0..5 {
            for x in 0..7 {
                for c in 0..3 {
                    let v = t.at(c, y, x);
                    let want = if v.is_nan() {
                        0
                    } else {
                        (v.clamp(0.0, 1.0) * 255.0).round() as u8
                    };
                    assert_eq!(img.get_pixel(x as u32, y as u32).0[c], want);
                }
            }
        }
    }

    #[test]
    fn png_rgb16_is_exact_to_one_65535th() {
        let t = random_tensor(3, 6, 4, 2);
        let img = decode(&png_rgb16(&t).unwrap());
        assert!(matches!(img, image::DynamicImage::ImageRgb16(_)));
        let img = img.to_rgb16();
        for y in 0..6 {
            for x in 0..4 {
                for c in 0..3 {
                    let v = t.at(c, y, x).clamp(0.0, 1.0);
                    let got = img.get_pixel(x as u32, y as u32).0[c] as f32 / 65535.0;
                    assert!((got - v).abs() <= 0.5 / 65535.0 + 1e-7, "{got} vs {v}");
                }
            }
        }
    }

    #[test]
    fn gray_pngs_round_trip_at_8_and_16_bits() {
        let t = random_tensor(1, 9, 11, 3);
        let g8 = decode(&png_gray8(&t.data, 11, 9).unwrap()).to_luma8();
        let g16 = decode(&png_gray16(&t.data, 11, 9).unwrap());
        assert!(matches!(g16, image::DynamicImage::ImageLuma16(_)));
        let g16 = g16.to_luma16();
        for (i, &v) in t.data.iter().enumerate() {
            let (x, y) = ((i % 11) as u32, (i / 11) as u32);
            let v = v.clamp(0.0, 1.0);
            assert_eq!(g8.get_pixel(x, y).0[0], (v * 255.0).round() as u8);
            let got = g16.get_pixel(x, y).0[0] as f32 / 65535.0;
            assert!((got - v).abs() <= 0.5 / 65535.0 + 1e-7);
        }
    }

    /// Every channel of the first layer of an EXR, by name.
    fn read_exr(bytes: &[u8]) -> (usize, usize, Vec<(String, Vec<f32>)>) {
        use exr::prelude::*;
        let img = read()
            .no_deep_data()
            .largest_resolution_level()
            .all_channels()
            .all_layers()
            .all_attributes()
            .non_parallel()
            .from_buffered(Cursor::new(bytes))
            .unwrap();
        let layer = &img.layer_data[0];
        let channels = layer
            .channel_data
            .list
            .iter()
            .map(|ch| match &ch.sample_data {
                FlatSamples::F32(v) => (ch.name.to_string(), v.clone()),
                other => panic!("channel {} is not f32: {other:?}", ch.name),
            })
            .collect();
        (layer.size.0, layer.size.1, channels)
    }

    #[test]
    fn exr_rgb32_round_trips_bit_exactly_without_clamping() {
        let mut t = random_tensor(3, 5, 8, 4);
        t.data[1] = -3.5;
        t.data[2] = 1e6;
        let (w, h, chans) = read_exr(&exr_rgb32(&t).unwrap());
        assert_eq!((w, h), (8, 5));
        for (name, values) in chans {
            let c = ["R", "G", "B"].iter().position(|n| *n == name).unwrap();
            assert_eq!(values, t.plane(c), "channel {name}");
        }
    }

    #[test]
    fn exr_gray32_round_trips_bit_exactly() {
        let t = random_tensor(1, 7, 3, 5);
        let (w, h, chans) = read_exr(&exr_gray32(&t.data, 3, 7).unwrap());
        assert_eq!((w, h), (3, 7));
        assert_eq!(chans, vec![("Y".to_string(), t.data.clone())]);
    }

    #[test]
    fn bad_shapes_are_errors_not_panics() {
        let t = random_tensor(1, 4, 4, 6);
        assert!(matches!(png_rgb8(&t), Err(ExportError::Shape(_))));
        assert!(matches!(exr_rgb32(&t), Err(ExportError::Shape(_))));
        let lying = Tensor {
            c: 3,
            h: 4,
            w: 4,
            data: vec![0.0; 47],
        };
        assert!(matches!(png_rgb16(&lying), Err(ExportError::Shape(_))));
        assert!(matches!(
            png_gray8(&[0.0; 5], 2, 2),
            Err(ExportError::Shape(_))
        ));
        assert!(matches!(png_gray16(&[], 0, 3), Err(ExportError::Empty)));
        assert!(matches!(
            exr_gray32(&[0.0; 4], usize::MAX, 2),
            Err(ExportError::TooLarge { .. })
        ));
        assert!(matches!(
            png_gray8(&[0.0; 4], usize::MAX / 2, 2),
            Err(ExportError::TooLarge { .. })
        ));
    }

    #[test]
    fn side_by_side_places_images_with_gaps_and_expands_gray() {
        let a = random_tensor(3, 2, 3, 7);
        let g = random_tensor(1, 2, 2, 8);
        let s = side_by_side(&[a.clone(), g.clone()], 1);
        assert_eq!((s.c, s.h, s.w), (3, 2, 6));
        for y in 0..2 {
            for c in 0..3 {
                for x in 0..3 {
                    assert_eq!(s.at(c, y, x), a.at(c, y, x));
                }
                assert_eq!(s.at(c, y, 3), 0.0, "gap");
                for x in 0..2 {
                    assert_eq!(s.at(c, y, 4 + x), g.at(0, y, x));
                }
            }
        }
    }

    #[test]
    fn side_by_side_centres_a_shorter_image_and_handles_no_images() {
        let tall = Tensor::from_vec(1, 4, 1, vec![1.0; 4]);
        let short = Tensor::from_vec(1, 2, 1, vec![0.5; 2]);
        let s = side_by_side(&[tall, short], 0);
        let col: Vec<f32> = (0..4).map(|y| s.at(0, y, 1)).collect();
        assert_eq!(col, [0.0, 0.5, 0.5, 0.0]);
        let empty = side_by_side(&[], 3);
        assert_eq!((empty.c, empty.h, empty.w), (3, 0, 0));
    }
}
