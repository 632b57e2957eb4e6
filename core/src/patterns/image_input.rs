//! User-supplied grayscale input maps: decoding (8- and 16-bit PNG, JPEG) and resampling to the
//! prior's resolution.
//!
//! 16-bit files keep their precision (values are `v / 65535`); colour files become Rec. 709
//! luma of the stored (encoded) values; alpha is ignored. Decoding runs under
//! [`image::Limits`]: at most [`MAX_IMAGE_SIDE`] pixels a side and [`MAX_DECODE_ALLOC`] bytes.

use std::collections::HashMap;
use std::io::Cursor;

use sha2::{Digest, Sha256};

use super::error::PatternError;

/// Largest accepted width or height of a user image.
pub const MAX_IMAGE_SIDE: u32 = 8192;
/// Largest allocation the decoder may make: an 8192² RGBA 16-bit image.
pub const MAX_DECODE_ALLOC: u64 = 8192 * 8192 * 8;

/// A grayscale image with values in [0, 1], row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct GrayImage {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// `width × height` values in [0, 1].
    pub data: Vec<f32>,
}

/// User images by the SHA-256 of their file bytes.
pub type ImageInputs = HashMap<[u8; 32], GrayImage>;

/// SHA-256 of `bytes`.
pub fn sha256(bytes: &[u8]) -> [u8; 32] {
    Sha256::digest(bytes).into()
}

/// Lower-case hex of a digest.
pub fn hex(digest: &[u8; 32]) -> String {
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// The digests of the user images `specs` refer to, in order, each once.
pub fn image_digests(specs: &[super::PatternSpec]) -> Vec<[u8; 32]> {
    let mut out: Vec<[u8; 32]> = Vec::new();
    for spec in specs {
        if let super::PatternSpec::Image { sha256 } = spec
            && !out.contains(sha256)
        {
            out.push(*sha256);
        }
    }
    out
}

/// Parses 64 hex digits into a digest.
pub fn parse_hex(s: &str) -> Option<[u8; 32]> {
    let s = s.as_bytes();
    if s.len() != 64 {
        return None;
    }
    let mut out = [0u8; 32];
    for (o, pair) in out.iter_mut().zip(s.chunks_exact(2)) {
        let hi = (pair[0] as char).to_digit(16)?;
        let lo = (pair[1] as char).to_digit(16)?;
        *o = (hi * 16 + lo) as u8;
    }
    Some(out)
}

/// Rec. 709 luma of encoded RGB.
#[inline]
fn luma(r: f32, g: f32, b: f32) -> f32 {
    (0.2126 * r + 0.7152 * g + 0.0722 * b).clamp(0.0, 1.0)
}

/// Decodes a PNG (8 or 16 bit, gray or colour) or JPEG into a grayscale image.
pub fn decode_gray(bytes: &[u8]) -> Result<GrayImage, PatternError> {
    use image::DynamicImage as D;
    let mut reader = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| PatternError::Decode(e.to_string()))?;
    match reader.format() {
        Some(image::ImageFormat::Png | image::ImageFormat::Jpeg) => {}
        _ => return Err(PatternError::Decode("not a PNG or JPEG file".into())),
    }
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    limits.max_alloc = Some(MAX_DECODE_ALLOC);
    reader.limits(limits);
    let img = reader
        .decode()
        .map_err(|e| PatternError::Decode(e.to_string()))?;
    let (width, height) = (img.width(), img.height());
    let data: Vec<f32> = match &img {
        D::ImageLuma8(b) => b.as_raw().iter().map(|&v| v as f32 / 255.0).collect(),
        D::ImageLumaA8(b) => b
            .as_raw()
            .chunks_exact(2)
            .map(|p| p[0] as f32 / 255.0)
            .collect(),
        D::ImageLuma16(b) => b.as_raw().iter().map(|&v| v as f32 / 65535.0).collect(),
        D::ImageLumaA16(b) => b
            .as_raw()
            .chunks_exact(2)
            .map(|p| p[0] as f32 / 65535.0)
            .collect(),
        D::ImageRgb8(b) => b
            .as_raw()
            .chunks_exact(3)
            .map(|p| {
                luma(
                    p[0] as f32 / 255.0,
                    p[1] as f32 / 255.0,
                    p[2] as f32 / 255.0,
                )
            })
            .collect(),
        // Everything else (16-bit and float colour, RGBA) via f32 RGB, which keeps precision.
        other => other
            .to_rgb32f()
            .as_raw()
            .chunks_exact(3)
            .map(|p| luma(p[0], p[1], p[2]))
            .collect(),
    };
    let out = GrayImage {
        width,
        height,
        data,
    };
    check_image(&out)?;
    Ok(out)
}

/// Checks that an image is non-empty, within the size limit, and holds one value in [0, 1]
/// per pixel.
pub(crate) fn check_image(img: &GrayImage) -> Result<(), PatternError> {
    if img.width == 0 || img.height == 0 {
        return Err(PatternError::InvalidImage("image has no pixels".into()));
    }
    if img.width > MAX_IMAGE_SIDE || img.height > MAX_IMAGE_SIDE {
        return Err(PatternError::InvalidImage(format!(
            "{}×{} exceeds {MAX_IMAGE_SIDE} a side",
            img.width, img.height
        )));
    }
    if img.data.len() != img.width as usize * img.height as usize {
        return Err(PatternError::InvalidImage(
            "data length does not match the size".into(),
        ));
    }
    Ok(())
}

/// For each output sample along one axis, the source samples and weights that make it: a box
/// (area) average when shrinking, bilinear interpolation with wrap-around when enlarging (the
/// inputs are meant to tile). Weights of each output sum to 1.
fn axis_weights(src: usize, dst: usize) -> Vec<Vec<(usize, f32)>> {
    let ratio = src as f64 / dst as f64;
    (0..dst)
        .map(|j| {
            if src >= dst {
                // Output pixel j covers source interval [j·ratio, (j+1)·ratio).
                let (a, b) = (j as f64 * ratio, (j + 1) as f64 * ratio);
                let mut w = Vec::new();
                let mut k = a.floor() as usize;
                while (k as f64) < b && k < src {
                    let cover = (b.min(k as f64 + 1.0) - a.max(k as f64)).max(0.0);
                    if cover > 0.0 {
                        w.push((k, (cover / ratio) as f32));
                    }
                    k += 1;
                }
                w
            } else {
                let s = (j as f64 + 0.5) * ratio - 0.5;
                let k = s.floor();
                let t = s - k;
                let k0 = (k as i64).rem_euclid(src as i64) as usize;
                let k1 = (k0 + 1) % src;
                vec![(k0, (1.0 - t) as f32), (k1, t as f32)]
            }
        })
        .collect()
}

/// Centre-crops `img` to a square and resamples it to `res × res`.
pub(crate) fn resample(img: &GrayImage, res: usize) -> Result<Vec<f32>, PatternError> {
    check_image(img)?;
    let mut out = vec![0.0f32; res * res];
    resample_rows(img, res, &(0..res).collect::<Vec<_>>(), &mut out);
    Ok(out)
}

/// Rows `rows` of [`resample`]`(img, res)` into `out` (`rows.len() × res`), touching only the
/// source rows they need; `img` must have passed [`check_image`].
pub(crate) fn resample_rows(img: &GrayImage, res: usize, rows: &[usize], out: &mut [f32]) {
    use rayon::prelude::*;
    let (w, h) = (img.width as usize, img.height as usize);
    let s = w.min(h);
    let (x0, y0) = ((w - s) / 2, (h - s) / 2);
    let wx = axis_weights(s, res);
    // The horizontal pass of each cropped source row these output rows read (s × res).
    let mut needed: Vec<usize> = rows
        .iter()
        .flat_map(|&i| wx[i].iter().map(|&(k, _)| k))
        .collect();
    needed.sort_unstable();
    needed.dedup();
    let mut mid = vec![0.0f32; needed.len() * res];
    mid.par_chunks_mut(res.max(1))
        .zip(&needed)
        .for_each(|(out, &r)| {
            let row = &img.data[(y0 + r) * w + x0..(y0 + r) * w + x0 + s];
            for (o, ws) in out.iter_mut().zip(&wx) {
                *o = ws.iter().map(|&(k, wt)| row[k] * wt).sum();
            }
        });
    let at = |k: usize| needed.binary_search(&k).unwrap_or(0);
    out.par_chunks_mut(res.max(1))
        .zip(rows)
        .for_each(|(row, &i)| {
            row.fill(0.0);
            for &(k, wt) in &wx[i] {
                let src = &mid[at(k) * res..(at(k) + 1) * res];
                for (o, &v) in row.iter_mut().zip(src) {
                    *o += v * wt;
                }
            }
            for o in row.iter_mut() {
                *o = o.clamp(0.0, 1.0);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::ImageEncoder;

    #[test]
    fn image_digests_are_listed_once_each_in_order() {
        use crate::patterns::{PatternKind, PatternSpec};
        let img = |b| PatternSpec::Image { sha256: [b; 32] };
        let noise = PatternSpec::with_defaults(PatternKind::Value, 0);
        let specs = [img(2), noise, img(1), img(2)];
        assert_eq!(image_digests(&specs), vec![[2; 32], [1; 32]]);
        assert!(image_digests(&specs[1..2]).is_empty());
    }

    fn png16(w: u32, h: u32, values: &[u16]) -> Vec<u8> {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let mut out = Vec::new();
        image::codecs::png::PngEncoder::new(&mut out)
            .write_image(&bytes, w, h, image::ExtendedColorType::L16)
            .unwrap();
        // The file really is 16-bit: IHDR's bit depth byte sits at offset 24.
        assert_eq!(out[24], 16);
        out
    }

    #[test]
    fn sixteen_bit_png_keeps_its_mid_gray_values_and_precision() {
        // Mid gray, with steps of one 16-bit code: all would collapse to 8-bit 128 (or, read
        // as 8-bit bytes, alternate between the high and low byte).
        let values: Vec<u16> = (0..64).map(|i| 32_768 + i as u16).collect();
        let img = decode_gray(&png16(8, 8, &values)).unwrap();
        assert_eq!((img.width, img.height), (8, 8));
        for (got, &v) in img.data.iter().zip(&values) {
            assert!((got - v as f32 / 65535.0).abs() < 1e-7, "{got} vs {v}");
        }
        let mean = img.data.iter().sum::<f32>() / 64.0;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
        let mut distinct: Vec<u32> = img.data.iter().map(|v| v.to_bits()).collect();
        distinct.dedup();
        assert_eq!(distinct.len(), 64, "16-bit steps must stay distinct");
    }

    #[test]
    fn sixteen_bit_colour_png_keeps_its_precision() {
        let px: Vec<u16> = (0..16).flat_map(|i| [30_000 + i as u16; 3]).collect();
        let bytes: Vec<u8> = px.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let mut png = Vec::new();
        image::codecs::png::PngEncoder::new(&mut png)
            .write_image(&bytes, 4, 4, image::ExtendedColorType::Rgb16)
            .unwrap();
        let img = decode_gray(&png).unwrap();
        for (i, v) in img.data.iter().enumerate() {
            let want = (30_000 + i) as f32 / 65535.0;
            assert!((v - want).abs() < 2e-6, "{i}: {v} vs {want}");
        }
    }

    #[test]
    fn jpeg_colour_decodes_to_luminance() {
        let (w, h) = (32u32, 16u32);
        let rgb: Vec<u8> = (0..w * h).flat_map(|_| [200u8, 100, 50]).collect();
        let mut jpg = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpg, 95)
            .write_image(&rgb, w, h, image::ExtendedColorType::Rgb8)
            .unwrap();
        let img = decode_gray(&jpg).unwrap();
        assert_eq!((img.width, img.height), (w, h));
        let want = luma(200.0 / 255.0, 100.0 / 255.0, 50.0 / 255.0);
        let mean = img.data.iter().sum::<f32>() / img.data.len() as f32;
        assert!((mean - want).abs() < 0.02, "mean {mean} want {want}");
    }

    #[test]
    fn garbage_and_oversized_images_are_rejected() {
        assert!(matches!(
            decode_gray(b"not an image"),
            Err(PatternError::Decode(_))
        ));
        assert!(matches!(decode_gray(&[]), Err(PatternError::Decode(_))));
        let big = png16(MAX_IMAGE_SIDE + 1, 1, &vec![0; MAX_IMAGE_SIDE as usize + 1]);
        assert!(matches!(decode_gray(&big), Err(PatternError::Decode(_))));
        let mut truncated = png16(16, 16, &[1000; 256]);
        truncated.truncate(truncated.len() / 2);
        assert!(decode_gray(&truncated).is_err());
    }

    #[test]
    fn hex_round_trips_and_rejects_bad_digits() {
        let d = sha256(b"swatch");
        assert_eq!(parse_hex(&hex(&d)), Some(d));
        assert_eq!(parse_hex(&hex(&d).to_uppercase()), Some(d));
        assert_eq!(parse_hex("zz"), None);
        assert_eq!(parse_hex(&"g".repeat(64)), None);
        assert_eq!(hex(&sha256(b"")).len(), 64);
        assert!(hex(&sha256(b"")).starts_with("e3b0c442"));
    }

    fn ramp(w: u32, h: u32) -> GrayImage {
        let data = (0..h)
            .flat_map(|y| (0..w).map(move |x| ((x + 3 * y) % 17) as f32 / 16.0))
            .collect();
        GrayImage {
            width: w,
            height: h,
            data,
        }
    }

    #[test]
    fn resampling_preserves_the_mean_when_shrinking_and_enlarging() {
        let img = ramp(90, 60); // crops to the central 60 × 60
        let s = 60usize;
        let crop_mean: f32 = (0..s)
            .flat_map(|y| (0..s).map(move |x| (x, y)))
            .map(|(x, y)| img.data[y * 90 + x + 15])
            .sum::<f32>()
            / (s * s) as f32;
        for res in [7, 25, 60, 120, 133] {
            let out = resample(&img, res).unwrap();
            assert_eq!(out.len(), res * res);
            let m = out.iter().sum::<f32>() / out.len() as f32;
            assert!(
                (m - crop_mean).abs() < 0.01,
                "res {res}: {m} vs {crop_mean}"
            );
            assert!(out.iter().all(|v| (0.0..=1.0).contains(v)));
        }
    }

    #[test]
    fn resampling_to_the_same_size_is_the_identity_of_the_crop() {
        let img = ramp(20, 30);
        let out = resample(&img, 20).unwrap();
        for y in 0..20 {
            for x in 0..20 {
                assert!((out[y * 20 + x] - img.data[(y + 5) * 20 + x]).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn enlarging_a_constant_image_stays_constant() {
        let img = GrayImage {
            width: 3,
            height: 3,
            data: vec![0.25; 9],
        };
        assert!(
            resample(&img, 10)
                .unwrap()
                .iter()
                .all(|v| (v - 0.25).abs() < 1e-6)
        );
    }

    #[test]
    fn malformed_images_are_rejected_before_resampling() {
        let img = GrayImage {
            width: 4,
            height: 4,
            data: vec![0.0; 3],
        };
        assert!(matches!(
            resample(&img, 8),
            Err(PatternError::InvalidImage(_))
        ));
        let img = GrayImage {
            width: 0,
            height: 4,
            data: vec![],
        };
        assert!(matches!(
            resample(&img, 8),
            Err(PatternError::InvalidImage(_))
        ));
    }
}
