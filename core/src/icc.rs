//! Embedded colour profiles: photos in Display P3 (what phones shoot) or any other RGB ICC
//! profile are converted to sRGB, the space the renderer's output is compared in, instead of
//! having their values read as if they were sRGB (P3 reds and greens would come out dull).
//!
//! Conversion uses `moxcms` (a pure-Rust CMS, already the `image` crate's), relative
//! colorimetric intent, at the image's own bit depth. Gray images keep their values, and a
//! profile that does not parse or does not describe RGB data is ignored, as browsers do.

use image::{DynamicImage, ImageBuffer};
use moxcms::{ColorProfile, DataColorSpace, Layout, TransformOptions};
use rayon::prelude::*;

/// Pixels per parallel chunk.
const CHUNK_PIXELS: usize = 1 << 16;

/// What [`to_srgb`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conversion {
    /// The pixels were converted from the embedded profile.
    Converted,
    /// The profile already is sRGB (or near enough): nothing to do.
    AlreadySrgb,
    /// The profile was not used (unparseable, not RGB, or a gray image).
    Ignored,
}

/// `img` converted from the colour space `icc` describes to sRGB.
pub fn to_srgb(img: DynamicImage, icc: &[u8]) -> (DynamicImage, Conversion) {
    let Ok(src) = ColorProfile::new_from_slice(icc) else {
        return (img, Conversion::Ignored);
    };
    if src.color_space != DataColorSpace::Rgb {
        return (img, Conversion::Ignored);
    }
    let srgb = ColorProfile::new_srgb();
    if is_srgb(&src, &srgb) {
        return (img, Conversion::AlreadySrgb);
    }
    let options = TransformOptions::default();
    match img {
        DynamicImage::ImageLuma8(_)
        | DynamicImage::ImageLumaA8(_)
        | DynamicImage::ImageLuma16(_)
        | DynamicImage::ImageLumaA16(_) => (img, Conversion::Ignored),
        DynamicImage::ImageRgb16(_)
        | DynamicImage::ImageRgba16(_)
        | DynamicImage::ImageRgb32F(_)
        | DynamicImage::ImageRgba32F(_) => {
            let Ok(t) = src.create_transform_16bit(Layout::Rgb, &srgb, Layout::Rgb, options) else {
                return (img, Conversion::Ignored);
            };
            let mut buf = img.into_rgb16();
            let ok = buf
                .as_mut()
                .par_chunks_mut(3 * CHUNK_PIXELS)
                .all(|c| apply(&*t, c));
            let out = DynamicImage::ImageRgb16(buf);
            (
                out,
                if ok {
                    Conversion::Converted
                } else {
                    Conversion::Ignored
                },
            )
        }
        other => {
            let Ok(t) = src.create_transform_8bit(Layout::Rgb, &srgb, Layout::Rgb, options) else {
                return (other, Conversion::Ignored);
            };
            let mut buf: ImageBuffer<image::Rgb<u8>, Vec<u8>> = other.into_rgb8();
            let ok = buf
                .as_mut()
                .par_chunks_mut(3 * CHUNK_PIXELS)
                .all(|c| apply(&*t, c));
            let out = DynamicImage::ImageRgb8(buf);
            (
                out,
                if ok {
                    Conversion::Converted
                } else {
                    Conversion::Ignored
                },
            )
        }
    }
}

/// Transforms one chunk in place (through a copy of the chunk, which the executor needs).
fn apply<V: Copy + Default>(
    t: &(dyn moxcms::TransformExecutor<V> + Send + Sync),
    chunk: &mut [V],
) -> bool {
    let src = chunk.to_vec();
    t.transform(&src, chunk).is_ok()
}

/// Whether `p` describes sRGB: matrix/TRC profiles whose primaries match sRGB's to 3 digits
/// and whose curves match at a few points.
fn is_srgb(p: &ColorProfile, srgb: &ColorProfile) -> bool {
    let close = |a: moxcms::Xyzd, b: moxcms::Xyzd| {
        (a.x - b.x).abs() < 2e-3 && (a.y - b.y).abs() < 2e-3 && (a.z - b.z).abs() < 2e-3
    };
    if !p.is_matrix_shaper()
        || !close(p.red_colorant, srgb.red_colorant)
        || !close(p.green_colorant, srgb.green_colorant)
        || !close(p.blue_colorant, srgb.blue_colorant)
    {
        return false;
    }
    // Same primaries: convert a few gray levels and see whether anything moves.
    let Ok(t) =
        p.create_transform_8bit(Layout::Rgb, srgb, Layout::Rgb, TransformOptions::default())
    else {
        return false;
    };
    let probe: Vec<u8> = [0u8, 32, 64, 128, 192, 255]
        .iter()
        .flat_map(|&v| [v, v, v])
        .collect();
    let mut out = vec![0u8; probe.len()];
    t.transform(&probe, &mut out).is_ok()
        && probe.iter().zip(&out).all(|(a, b)| a.abs_diff(*b) <= 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage};

    fn p3() -> Vec<u8> {
        ColorProfile::new_display_p3().encode().unwrap()
    }

    #[test]
    fn a_display_p3_red_becomes_a_more_saturated_srgb_red_than_read_as_is() {
        // P3's pure red lies outside sRGB: converted (and clipped), green and blue stay ~0
        // and red stays 255; a mid P3 orange gets a redder, less green sRGB value.
        let img = RgbImage::from_pixel(4, 4, Rgb([200, 120, 60]));
        let (out, how) = to_srgb(DynamicImage::ImageRgb8(img), &p3());
        assert_eq!(how, Conversion::Converted);
        let px = out.to_rgb8().get_pixel(1, 1).0;
        assert!(px[0] > 200, "red grows: {px:?}");
        assert!(px[1] < 120, "green falls: {px:?}");
    }

    #[test]
    fn neutral_grays_stay_neutral() {
        let img = RgbImage::from_pixel(2, 2, Rgb([128, 128, 128]));
        let (out, _) = to_srgb(DynamicImage::ImageRgb8(img), &p3());
        let px = out.to_rgb8().get_pixel(0, 0).0;
        assert!(px.iter().all(|v| v.abs_diff(128) <= 1), "{px:?}");
    }

    #[test]
    fn srgb_profiles_are_left_alone_and_garbage_is_ignored() {
        let img = DynamicImage::ImageRgb8(RgbImage::from_pixel(2, 2, Rgb([10, 200, 30])));
        let srgb = ColorProfile::new_srgb().encode().unwrap();
        let (same, how) = to_srgb(img.clone(), &srgb);
        assert_eq!(how, Conversion::AlreadySrgb);
        assert_eq!(same, img);
        let (same, how) = to_srgb(img.clone(), b"not a profile");
        assert_eq!(how, Conversion::Ignored);
        assert_eq!(same, img);
    }

    #[test]
    fn sixteen_bit_images_are_converted_at_sixteen_bits() {
        let img = image::ImageBuffer::<Rgb<u16>, _>::from_pixel(2, 2, Rgb([51400, 30840, 15420]));
        let (out, how) = to_srgb(DynamicImage::ImageRgb16(img), &p3());
        assert_eq!(how, Conversion::Converted);
        let DynamicImage::ImageRgb16(b) = out else {
            panic!("16-bit in, 16-bit out")
        };
        assert!(b.get_pixel(0, 0).0[0] > 51400);
    }
}
