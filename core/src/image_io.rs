//! Photos in: decode a JPEG or PNG from untrusted bytes into the square `3 × R × R` RGB target
//! the optimiser compares against.
//!
//! Values are returned as stored (8-bit values / 255, 16-bit values / 65535, no
//! linearisation), because the renderer's output is compared in that space (see SPEC).
//! The EXIF orientation is honoured, an embedded ICC profile (Display P3 from phones) is
//! converted to sRGB ([`crate::icc`]), the image is centre-cropped to a square and resampled.
//! HEIC/HEIF files are recognised and refused by name: no maintained pure-Rust decoder exists,
//! and phones can send JPEG instead.
//!
//! Resampling uses a Catmull-Rom cubic whose support is widened by the shrink factor when
//! shrinking. At a factor of 1 it is exactly the identity, it keeps edges sharper than area
//! averaging, its one small negative lobe rings far less than Lanczos3 (the result is clamped
//! to [0, 1] anyway), and its 2-pixel radius costs less than Lanczos3's 3 at large shrink
//! factors. Widening the kernel by the factor makes it a proper anti-aliasing prefilter, as area
//! averaging would be, so fine periodic detail (fabric, fine noise) does not alias into false
//! low-frequency patterns that a Gram-matrix loss would then try to reproduce.
//!
//! Orientation and crop are applied as an index map while sampling, so the decoded image is
//! never copied (a rotated copy of a 8192² 16-bit photo would be another 512 MiB).

use crate::Tensor;
use image::metadata::Orientation;
use image::{DynamicImage, ImageDecoder, ImageError, ImageFormat, ImageReader, Limits};
use rayon::prelude::*;
use std::io::{Cursor, Read};
use std::path::Path;
use thiserror::Error;

/// Smallest output resolution accepted.
pub const MIN_RES: u32 = 16;
/// Largest output resolution accepted.
pub const MAX_RES: u32 = 8192;

/// Bounds on what [`load_photo`] accepts, so that a hostile file cannot exhaust memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PhotoLimits {
    /// Largest accepted file, in bytes (default 20 MiB).
    pub max_bytes: usize,
    /// Largest accepted width or height of the decoded image (default 8192).
    pub max_side: u32,
    /// Largest decoded pixel buffer, in bytes (default 512 MiB: an 8192² 16-bit RGBA image).
    pub max_decoded_bytes: u64,
}

impl Default for PhotoLimits {
    /// The product's bounds ([`crate::limits`]).
    fn default() -> Self {
        crate::limits::photo_limits()
    }
}

/// Why a photo could not be loaded.
#[derive(Debug, Error)]
pub enum ImageIoError {
    /// The bytes are not a recognisable image.
    #[error("not an image (expected a JPEG or PNG file)")]
    NotAnImage,
    /// An image, but of a format or flavour this build does not read.
    #[error("unsupported image: {0}")]
    Unsupported(String),
    /// The image declares zero width or height.
    #[error("the image has no pixels")]
    ZeroPixels,
    /// The file is larger than [`PhotoLimits::max_bytes`].
    #[error("the image file is {len} bytes, over the limit of {max} bytes")]
    FileTooLarge {
        /// Size of the file.
        len: u64,
        /// The limit.
        max: usize,
    },
    /// The decoded image would exceed [`PhotoLimits::max_side`] or
    /// [`PhotoLimits::max_decoded_bytes`].
    #[error("the image is too large: {0}")]
    TooLarge(String),
    /// The file ends before the image does.
    #[error("the image file is truncated")]
    Truncated,
    /// The file is damaged in some other way.
    #[error("corrupt image: {0}")]
    Corrupt(String),
    /// The requested output resolution is outside [`MIN_RES`]..=[`MAX_RES`].
    #[error("resolution {0} is outside {MIN_RES}..={MAX_RES}")]
    BadResolution(u32),
    /// The file could not be read.
    #[error("cannot read the image file: {0}")]
    Io(#[from] std::io::Error),
}

/// Decodes a JPEG or PNG and returns it as a `3 × res × res` RGB tensor with values in [0, 1]:
/// EXIF orientation applied, centre-cropped to a square, resampled to `res`.
///
/// Gray images are replicated to three channels; alpha is ignored.
pub fn load_photo(
    bytes: &[u8],
    res: u32,
    limits: &PhotoLimits,
) -> Result<Tensor<f32>, ImageIoError> {
    check_res(res)?;
    DecodedPhoto::decode(bytes, limits)?.square(res)
}

/// A decoded photo, to be sampled as its centred square at any size: a capture takes it at R0
/// to optimise against and at its own resolution to measure its fine detail.
pub struct DecodedPhoto {
    img: DynamicImage,
    orientation: Orientation,
}

impl DecodedPhoto {
    /// Decodes a JPEG or PNG within `limits` (every check of [`load_photo`]).
    pub fn decode(bytes: &[u8], limits: &PhotoLimits) -> Result<Self, ImageIoError> {
        if bytes.len() > limits.max_bytes {
            return Err(ImageIoError::FileTooLarge {
                len: bytes.len() as u64,
                max: limits.max_bytes,
            });
        }
        if is_heif(bytes) {
            return Err(ImageIoError::Unsupported(
                "HEIC/HEIF photos are not accepted: send a JPEG or PNG (an iPhone shoots JPEG with \
                 Settings > Camera > Formats > Most Compatible)"
                    .into(),
            ));
        }
        let format = match image::guess_format(bytes) {
            Ok(f @ (ImageFormat::Png | ImageFormat::Jpeg)) => f,
            Ok(other) => {
                return Err(ImageIoError::Unsupported(format!(
                    "{other:?} files are not accepted"
                )));
            }
            Err(_) => return Err(ImageIoError::NotAnImage),
        };
        match format {
            ImageFormat::Png => precheck_png(bytes)?,
            _ => precheck_jpeg(bytes)?,
        }

        // Third-party decoders see hostile bytes here; should one of them panic, report a
        // corrupt file instead of taking the caller (a server thread) down.
        let decoded = std::panic::catch_unwind(|| decode(bytes, format, limits))
            .unwrap_or_else(|_| Err(ImageIoError::Corrupt("the decoder failed".into())));
        let (img, orientation) = decoded?;
        Ok(Self { img, orientation })
    }

    /// [`DecodedPhoto::decode`] on a file, read no further than [`PhotoLimits::max_bytes`].
    pub fn read_file(path: impl AsRef<Path>, limits: &PhotoLimits) -> Result<Self, ImageIoError> {
        let file = std::fs::File::open(path)?;
        let len = file.metadata()?.len();
        if len > limits.max_bytes as u64 {
            return Err(ImageIoError::FileTooLarge {
                len,
                max: limits.max_bytes,
            });
        }
        let mut bytes = Vec::with_capacity(len as usize);
        // The file may grow after the size check: never read more than one byte past the limit.
        file.take(limits.max_bytes as u64 + 1)
            .read_to_end(&mut bytes)?;
        Self::decode(&bytes, limits)
    }

    /// Side of the photo's centred square in its own pixels.
    pub fn side(&self) -> u32 {
        self.img.width().min(self.img.height())
    }

    /// The centred square as a `3 × res × res` RGB tensor in [0, 1], orientation applied.
    pub fn square(&self, res: u32) -> Result<Tensor<f32>, ImageIoError> {
        check_res(res)?;
        Ok(square_rgb(&self.img, self.orientation, res as usize))
    }
}

/// Decodes within `limits` and returns the stored image and its EXIF orientation.
fn decode(
    bytes: &[u8],
    format: ImageFormat,
    limits: &PhotoLimits,
) -> Result<(DynamicImage, Orientation), ImageIoError> {
    let mut decode_limits = Limits::default();
    decode_limits.max_image_width = Some(limits.max_side);
    decode_limits.max_image_height = Some(limits.max_side);
    decode_limits.max_alloc = Some(limits.max_decoded_bytes);
    let mut reader = ImageReader::with_format(Cursor::new(bytes), format);
    reader.limits(decode_limits);
    // Every size check happens on the header, before the pixel buffer is allocated.
    let mut decoder = reader.into_decoder().map_err(from_image_error)?;
    let (w, h) = decoder.dimensions();
    if w == 0 || h == 0 {
        return Err(ImageIoError::ZeroPixels);
    }
    let need = decoder.total_bytes();
    if need > limits.max_decoded_bytes {
        return Err(ImageIoError::TooLarge(format!(
            "{w}×{h} needs {need} bytes decoded, over the limit of {}",
            limits.max_decoded_bytes
        )));
    }
    let orientation = decoder.orientation().map_err(from_image_error)?;
    // A profile that cannot be read is treated as absent (the pixels are still good).
    let profile = decoder.icc_profile().ok().flatten();
    let img = DynamicImage::from_decoder(decoder).map_err(from_image_error)?;
    let img = match profile {
        Some(icc) => crate::icc::to_srgb(img, &icc).0,
        None => img,
    };
    Ok((img, orientation))
}

/// [`load_photo`] on a file, read no further than [`PhotoLimits::max_bytes`].
pub fn load_photo_file(
    path: impl AsRef<Path>,
    res: u32,
    limits: &PhotoLimits,
) -> Result<Tensor<f32>, ImageIoError> {
    check_res(res)?;
    DecodedPhoto::read_file(path, limits)?.square(res)
}

/// Whether `bytes` start as an ISO-BMFF file of the HEIF family (HEIC, HEIF, HEIF sequences):
/// an `ftyp` box whose major or compatible brands name one.
fn is_heif(bytes: &[u8]) -> bool {
    const BRANDS: [&[u8; 4]; 8] = [
        b"heic", b"heix", b"heim", b"heis", b"hevc", b"hevx", b"mif1", b"msf1",
    ];
    let Some(size) = bytes.get(0..4) else {
        return false;
    };
    if bytes.get(4..8) != Some(b"ftyp") {
        return false;
    }
    let size = (u32::from_be_bytes([size[0], size[1], size[2], size[3]]) as usize)
        .clamp(16, 256)
        .min(bytes.len());
    // Major brand at 8..12, minor version at 12..16, compatible brands after.
    let major = bytes.get(8..12);
    let compatible = bytes.get(16..size).unwrap_or(&[]).chunks_exact(4);
    // AVIF shares `mif1`; it is not HEIF for our purpose and `image` names it itself.
    let avif = major == Some(b"avif");
    !avif
        && std::iter::once(major.unwrap_or(&[]))
            .chain(compatible)
            .any(|b| BRANDS.iter().any(|h| b == &h[..]))
}

fn check_res(res: u32) -> Result<(), ImageIoError> {
    if (MIN_RES..=MAX_RES).contains(&res) {
        Ok(())
    } else {
        Err(ImageIoError::BadResolution(res))
    }
}

/// The PNG decoder reports a zero-sized IHDR as a generic format error; name it.
fn precheck_png(bytes: &[u8]) -> Result<(), ImageIoError> {
    // Signature (8), chunk length (4), "IHDR" (4), width (4), height (4).
    let Some(ihdr) = bytes.get(8..24) else {
        return Err(ImageIoError::Truncated);
    };
    if &ihdr[4..8] == b"IHDR" {
        let w = u32::from_be_bytes([ihdr[8], ihdr[9], ihdr[10], ihdr[11]]);
        let h = u32::from_be_bytes([ihdr[12], ihdr[13], ihdr[14], ihdr[15]]);
        if w == 0 || h == 0 {
            return Err(ImageIoError::ZeroPixels);
        }
    }
    Ok(())
}

/// The JPEG decoder fills missing data with gray instead of failing, so a cut-off upload would
/// silently become a half-gray target. Walk the header segments to the first scan and require
/// an end-of-image marker after it (trailing data after it, as in motion photos, is fine).
fn precheck_jpeg(bytes: &[u8]) -> Result<(), ImageIoError> {
    let mut pos = 2; // after SOI
    loop {
        // Markers may be preceded by any number of 0xFF fill bytes.
        if *bytes.get(pos).ok_or(ImageIoError::Truncated)? != 0xFF {
            // Not a marker: let the decoder describe the damage.
            return Ok(());
        }
        while bytes.get(pos) == Some(&0xFF) {
            pos += 1;
        }
        let marker = *bytes.get(pos).ok_or(ImageIoError::Truncated)?;
        pos += 1;
        match marker {
            // Standalone markers carry no length.
            0x01 | 0xD0..=0xD7 => continue,
            0xD9 => return Ok(()),
            _ => {}
        }
        let len = bytes.get(pos..pos + 2).ok_or(ImageIoError::Truncated)?;
        let len = u16::from_be_bytes([len[0], len[1]]) as usize;
        pos += len;
        if pos > bytes.len() {
            return Err(ImageIoError::Truncated);
        }
        if marker == 0xDA {
            break;
        }
    }
    // Inside entropy-coded data 0xFF is always followed by 0x00 or a restart marker, so the
    // pair FF D9 only occurs as the end-of-image marker.
    if bytes[pos..].windows(2).any(|p| p == [0xFF, 0xD9]) {
        Ok(())
    } else {
        Err(ImageIoError::Truncated)
    }
}

fn from_image_error(e: ImageError) -> ImageIoError {
    if is_eof(&e) {
        return ImageIoError::Truncated;
    }
    match e {
        ImageError::Limits(l) => ImageIoError::TooLarge(l.to_string()),
        ImageError::Unsupported(u) => ImageIoError::Unsupported(u.to_string()),
        other => ImageIoError::Corrupt(other.to_string()),
    }
}

/// Whether an unexpected end of input lies anywhere in the error's cause chain.
fn is_eof(e: &ImageError) -> bool {
    // `ImageError::source` skips the wrapped io::Error itself, so look at it first.
    if let ImageError::IoError(io) = e {
        return io.kind() == std::io::ErrorKind::UnexpectedEof;
    }
    let mut cur: Option<&(dyn std::error::Error + 'static)> = Some(e);
    while let Some(err) = cur {
        if let Some(io) = err.downcast_ref::<std::io::Error>()
            && io.kind() == std::io::ErrorKind::UnexpectedEof
        {
            return true;
        }
        cur = err.source();
    }
    false
}

/// Maps oriented coordinates (y, x) to stored (row, col) = (r0 + ry·y + rx·x, c0 + cy·y + cx·x).
#[derive(Clone, Copy, Debug)]
struct OrientMap {
    r0: isize,
    ry: isize,
    rx: isize,
    c0: isize,
    cy: isize,
    cx: isize,
}

/// The index map of `o` for a stored `w × h` image, and the oriented width and height.
fn orient_map(o: Orientation, w: usize, h: usize) -> (OrientMap, usize, usize) {
    let (w1, h1) = (w as isize - 1, h as isize - 1);
    let m = |r0, ry, rx, c0, cy, cx| OrientMap {
        r0,
        ry,
        rx,
        c0,
        cy,
        cx,
    };
    // Derived from image's rotate90 (stored (x, y) goes to (h-1-y, x)), rotate270 and flips.
    match o {
        Orientation::NoTransforms => (m(0, 1, 0, 0, 0, 1), w, h),
        Orientation::Rotate90 => (m(h1, 0, -1, 0, 1, 0), h, w),
        Orientation::Rotate180 => (m(h1, -1, 0, w1, 0, -1), w, h),
        Orientation::Rotate270 => (m(0, 0, 1, w1, -1, 0), h, w),
        Orientation::FlipHorizontal => (m(0, 1, 0, w1, 0, -1), w, h),
        Orientation::FlipVertical => (m(h1, -1, 0, 0, 0, 1), w, h),
        Orientation::Rotate90FlipH => (m(0, 0, 1, 0, 1, 0), h, w),
        Orientation::Rotate270FlipH => (m(h1, 0, -1, w1, -1, 0), h, w),
    }
}

/// Clamps to [0, 1], mapping NaN (possible only from float sources) to 0.
fn unit_clamp(v: f32) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

/// Catmull-Rom cubic (B = 0, C = 1/2).
fn catmull_rom(x: f64) -> f64 {
    let x = x.abs();
    if x < 1.0 {
        (1.5 * x - 2.5) * x * x + 1.0
    } else if x < 2.0 {
        ((-0.5 * x + 2.5) * x - 4.0) * x + 2.0
    } else {
        0.0
    }
}

/// For each of `dst` output samples, the (source index, weight) taps over `src` samples.
fn filter_taps(src: usize, dst: usize) -> Vec<Vec<(usize, f32)>> {
    let ratio = src as f64 / dst as f64;
    let scale = ratio.max(1.0);
    let support = 2.0 * scale;
    let last = src as i64 - 1;
    (0..dst)
        .map(|i| {
            let centre = (i as f64 + 0.5) * ratio - 0.5;
            let (lo, hi) = (
                (centre - support).ceil() as i64,
                (centre + support).floor() as i64,
            );
            let mut taps: Vec<(usize, f64)> = (lo..=hi)
                .filter_map(|j| {
                    let wt = catmull_rom((j as f64 - centre) / scale);
                    // Edges replicate the border pixel.
                    (wt != 0.0).then(|| (j.clamp(0, last) as usize, wt))
                })
                .collect();
            let sum: f64 = taps.iter().map(|t| t.1).sum();
            for t in &mut taps {
                t.1 /= sum;
            }
            taps.into_iter().map(|(j, wt)| (j, wt as f32)).collect()
        })
        .collect()
}

/// Orients, centre-crops and resamples any decoded image to `3 × res × res` in [0, 1].
fn square_rgb(img: &DynamicImage, o: Orientation, res: usize) -> Tensor<f32> {
    let (w, h) = (img.width() as usize, img.height() as usize);
    const U8: f32 = 255.0;
    const U16: f32 = 65535.0;
    match img {
        DynamicImage::ImageLuma8(b) => resample(b.as_raw(), 1, w, h, U8, o, res),
        DynamicImage::ImageLumaA8(b) => resample(b.as_raw(), 2, w, h, U8, o, res),
        DynamicImage::ImageRgb8(b) => resample(b.as_raw(), 3, w, h, U8, o, res),
        DynamicImage::ImageRgba8(b) => resample(b.as_raw(), 4, w, h, U8, o, res),
        DynamicImage::ImageLuma16(b) => resample(b.as_raw(), 1, w, h, U16, o, res),
        DynamicImage::ImageLumaA16(b) => resample(b.as_raw(), 2, w, h, U16, o, res),
        DynamicImage::ImageRgb16(b) => resample(b.as_raw(), 3, w, h, U16, o, res),
        DynamicImage::ImageRgba16(b) => resample(b.as_raw(), 4, w, h, U16, o, res),
        DynamicImage::ImageRgb32F(b) => resample(b.as_raw(), 3, w, h, 1.0, o, res),
        DynamicImage::ImageRgba32F(b) => resample(b.as_raw(), 4, w, h, 1.0, o, res),
        other => resample(other.to_rgb32f().as_raw(), 3, w, h, 1.0, o, res),
    }
}

/// Separable resampling of the oriented, centred square of a `w × h` interleaved image.
/// Stored values divided by `unit` lie in [0, 1]; one or two channels are gray (+ alpha).
fn resample<P: Copy + Into<f32> + Sync>(
    raw: &[P],
    chans: usize,
    w: usize,
    h: usize,
    unit: f32,
    o: Orientation,
    res: usize,
) -> Tensor<f32> {
    let (map, ow, oh) = orient_map(o, w, h);
    let side = ow.min(oh);
    if side == 0 || raw.len() < w * h * chans {
        return Tensor::zeros(3, res, res);
    }
    let (y0, x0) = (((oh - side) / 2) as isize, ((ow - side) / 2) as isize);
    let (wi, ci) = (w as isize, chans as isize);
    // Along an oriented row the stored index moves by a constant step.
    let start = |y: usize| -> isize {
        let y = y0 + y as isize;
        let (row, col) = (
            map.r0 + map.ry * y + map.rx * x0,
            map.c0 + map.cy * y + map.cx * x0,
        );
        (row * wi + col) * ci
    };
    let step = (map.rx * wi + map.cx) * ci;
    let taps = filter_taps(side, res);

    // Pass 1: rows, side → res; `rows` holds res rows of side interleaved RGB samples.
    let mut rows = vec![0f32; res * side * 3];
    rows.par_chunks_mut(side * 3)
        .zip(taps.par_iter())
        .for_each(|(row, ty)| {
            for &(sy, wt) in ty {
                let mut i = start(sy);
                for px in row.chunks_exact_mut(3) {
                    let at = i as usize;
                    if chans < 3 {
                        let g = wt * raw[at].into();
                        px[0] += g;
                        px[1] += g;
                        px[2] += g;
                    } else {
                        px[0] += wt * raw[at].into();
                        px[1] += wt * raw[at + 1].into();
                        px[2] += wt * raw[at + 2].into();
                    }
                    i += step;
                }
            }
        });

    // Pass 2: columns, side → res, straight into the three output planes, clamping the
    // cubic's small overshoot.
    let n = res * res;
    let mut data = vec![0f32; 3 * n];
    let (p0, rest) = data.split_at_mut(n);
    let (p1, p2) = rest.split_at_mut(n);
    let planes = p0
        .par_chunks_mut(res)
        .zip(p1.par_chunks_mut(res))
        .zip(p2.par_chunks_mut(res));
    planes
        .zip(rows.par_chunks(side * 3))
        .for_each(|(((r, g), b), src)| {
            for (x, tx) in taps.iter().enumerate() {
                let mut acc = [0f32; 3];
                for &(sx, wt) in tx {
                    let px = &src[sx * 3..sx * 3 + 3];
                    acc[0] += wt * px[0];
                    acc[1] += wt * px[1];
                    acc[2] += wt * px[2];
                }
                r[x] = unit_clamp(acc[0] / unit);
                g[x] = unit_clamp(acc[1] / unit);
                b[x] = unit_clamp(acc[2] / unit);
            }
        });
    Tensor {
        c: 3,
        h: res,
        w: res,
        data,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::codecs::jpeg::JpegEncoder;
    use image::{ImageBuffer, Rgb, RgbImage};
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};
    use std::time::Instant;

    fn limits() -> PhotoLimits {
        PhotoLimits::default()
    }

    fn png_bytes(img: &DynamicImage) -> Vec<u8> {
        let mut out = Cursor::new(Vec::new());
        img.write_to(&mut out, ImageFormat::Png).unwrap();
        out.into_inner()
    }

    fn jpeg_bytes(img: &RgbImage) -> Vec<u8> {
        let mut out = Vec::new();
        JpegEncoder::new_with_quality(&mut out, 95)
            .encode_image(img)
            .unwrap();
        out
    }

    fn noise(w: u32, h: u32, seed: u64) -> RgbImage {
        let mut rng = StdRng::seed_from_u64(seed);
        ImageBuffer::from_fn(w, h, |_, _| Rgb([rng.random(), rng.random(), rng.random()]))
    }

    /// A raw PNG chunk with its CRC.
    fn chunk(kind: &[u8; 4], data: &[u8]) -> Vec<u8> {
        let mut c = (data.len() as u32).to_be_bytes().to_vec();
        c.extend_from_slice(kind);
        c.extend_from_slice(data);
        let crc = crc32fast::hash(&c[4..]);
        c.extend_from_slice(&crc.to_be_bytes());
        c
    }

    /// A PNG whose header claims `w × h` RGB8 pixels, followed by a tiny IDAT.
    fn png_with_header(w: u32, h: u32) -> Vec<u8> {
        let mut b = b"\x89PNG\r\n\x1a\n".to_vec();
        let mut ihdr = w.to_be_bytes().to_vec();
        ihdr.extend_from_slice(&h.to_be_bytes());
        ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
        b.extend(chunk(b"IHDR", &ihdr));
        b.extend(chunk(
            b"IDAT",
            &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
        ));
        b.extend(chunk(b"IEND", &[]));
        b
    }

    /// Inserts an EXIF APP1 segment holding only an Orientation tag right after SOI.
    fn with_exif_orientation(jpeg: &[u8], orientation: u16) -> Vec<u8> {
        let mut tiff = b"MM\x00\x2a".to_vec();
        tiff.extend_from_slice(&8u32.to_be_bytes()); // IFD0 offset
        tiff.extend_from_slice(&1u16.to_be_bytes()); // one entry
        tiff.extend_from_slice(&0x0112u16.to_be_bytes()); // Orientation
        tiff.extend_from_slice(&3u16.to_be_bytes()); // SHORT
        tiff.extend_from_slice(&1u32.to_be_bytes()); // count
        tiff.extend_from_slice(&orientation.to_be_bytes());
        tiff.extend_from_slice(&[0, 0]); // value padding
        tiff.extend_from_slice(&0u32.to_be_bytes()); // no next IFD
        let mut payload = b"Exif\x00\x00".to_vec();
        payload.extend(tiff);
        let mut out = jpeg[..2].to_vec();
        out.extend_from_slice(&[0xFF, 0xE1]);
        out.extend_from_slice(&((payload.len() + 2) as u16).to_be_bytes());
        out.extend(payload);
        out.extend_from_slice(&jpeg[2..]);
        out
    }

    /// Mean of channel 0 over rows `ys` and columns `xs`.
    fn mean(t: &Tensor<f32>, ys: std::ops::Range<usize>, xs: std::ops::Range<usize>) -> f32 {
        let mut s = 0.0;
        let n = ys.len() * xs.len();
        for y in ys {
            for x in xs.clone() {
                s += t.at(0, y, x);
            }
        }
        s / n as f32
    }

    /// 32 wide, 16 high: left half black, right half white.
    fn half_black_jpeg() -> Vec<u8> {
        jpeg_bytes(&ImageBuffer::from_fn(32, 16, |x, _| {
            Rgb([if x < 16 { 0 } else { 255 }; 3])
        }))
    }

    #[test]
    fn an_unrotated_jpeg_keeps_its_left_right_split() {
        let t = load_photo(&half_black_jpeg(), 16, &limits()).unwrap();
        assert!(mean(&t, 0..16, 0..6) < 0.1 && mean(&t, 0..16, 10..16) > 0.9);
    }

    #[test]
    fn exif_orientation_6_rotates_clockwise() {
        let bytes = with_exif_orientation(&half_black_jpeg(), 6);
        let t = load_photo(&bytes, 16, &limits()).unwrap();
        // Clockwise: the black left half ends up on top.
        assert!(mean(&t, 0..6, 0..16) < 0.1, "top {}", mean(&t, 0..6, 0..16));
        assert!(
            mean(&t, 10..16, 0..16) > 0.9,
            "bottom {}",
            mean(&t, 10..16, 0..16)
        );
    }

    #[test]
    fn exif_orientation_8_rotates_counter_clockwise() {
        let bytes = with_exif_orientation(&half_black_jpeg(), 8);
        let t = load_photo(&bytes, 16, &limits()).unwrap();
        assert!(mean(&t, 0..6, 0..16) > 0.9 && mean(&t, 10..16, 0..16) < 0.1);
    }

    #[test]
    fn every_orientation_matches_image_apply_orientation() {
        let img = DynamicImage::ImageRgb8(noise(7, 4, 3));
        for code in 1..=8 {
            let o = Orientation::from_exif(code).unwrap();
            let mut want = img.clone();
            want.apply_orientation(o);
            let (w, h) = (want.width(), want.height());
            let s = w.min(h);
            let want = want.crop_imm((w - s) / 2, (h - s) / 2, s, s).to_rgb8();
            let got = square_rgb(&img, o, s as usize);
            for y in 0..s {
                for x in 0..s {
                    for c in 0..3 {
                        let v = want.get_pixel(x, y).0[c] as f32 / 255.0;
                        let g = got.at(c, y as usize, x as usize);
                        assert_eq!(g, v, "orientation {code} at ({y}, {x}, {c})");
                    }
                }
            }
        }
    }

    #[test]
    fn the_crop_is_centred_for_wide_and_tall_images() {
        let (g, r, b) = (Rgb([0u8, 255, 0]), Rgb([255u8, 0, 0]), Rgb([0u8, 0, 255]));
        let wide = ImageBuffer::from_fn(60, 20, |x, _| {
            if x < 20 {
                g
            } else if x < 40 {
                r
            } else {
                b
            }
        });
        let tall = ImageBuffer::from_fn(20, 61, |_, y| {
            if y < 20 {
                g
            } else if y < 40 {
                r
            } else {
                b
            }
        });
        for img in [wide, tall] {
            let t = load_photo(&png_bytes(&DynamicImage::ImageRgb8(img)), 20, &limits()).unwrap();
            assert!(t.plane(0).iter().all(|&v| v == 1.0));
            assert!(t.plane(1).iter().chain(t.plane(2)).all(|&v| v == 0.0));
        }
    }

    #[test]
    fn shrinking_a_fine_checkerboard_averages_instead_of_aliasing() {
        let img = ImageBuffer::from_fn(512, 512, |x, y| {
            Rgb([if (x + y) % 2 == 0 { 255u8 } else { 0 }; 3])
        });
        let t = load_photo(&png_bytes(&DynamicImage::ImageRgb8(img)), 24, &limits()).unwrap();
        for v in &t.data {
            assert!((v - 0.5).abs() < 0.01, "{v}");
        }
    }

    #[test]
    fn enlarging_a_smooth_ramp_stays_monotone_and_in_range() {
        let img = ImageBuffer::from_fn(16, 16, |x, _| Rgb([(x * 17) as u8; 3]));
        let t = load_photo(&png_bytes(&DynamicImage::ImageRgb8(img)), 64, &limits()).unwrap();
        let row: Vec<f32> = (0..64).map(|x| t.at(0, 30, x)).collect();
        assert!(row.windows(2).all(|p| p[1] >= p[0] - 1e-6));
        assert!(row[0] == 0.0 && row[63] == 1.0);
    }

    #[test]
    fn sixteen_bit_pngs_keep_full_precision() {
        let img: ImageBuffer<Rgb<u16>, Vec<u16>> = ImageBuffer::from_fn(16, 16, |x, y| {
            Rgb([(y * 16 + x) as u16 + 1000, 1001, 65534])
        });
        let t = load_photo(&png_bytes(&DynamicImage::ImageRgb16(img)), 16, &limits()).unwrap();
        for y in 0..16 {
            for x in 0..16 {
                let want = [(y * 16 + x) as f32 + 1000.0, 1001.0, 65534.0];
                for (c, w) in want.into_iter().enumerate() {
                    assert!((t.at(c, y, x) - w / 65535.0).abs() < 1e-7);
                }
            }
        }
        // Neighbouring 16-bit levels stay distinct, which 8-bit would merge.
        assert!(t.at(0, 0, 1) > t.at(0, 0, 0));
    }

    #[test]
    fn gray_pngs_become_three_equal_channels() {
        let img = image::GrayImage::from_fn(20, 20, |x, _| image::Luma([(x * 10) as u8]));
        let t = load_photo(&png_bytes(&DynamicImage::ImageLuma8(img)), 20, &limits()).unwrap();
        assert_eq!(t.plane(0), t.plane(1));
        assert_eq!(t.plane(0), t.plane(2));
        assert_eq!(t.at(0, 3, 7), 70.0 / 255.0);
    }

    #[test]
    fn non_image_bytes_are_named() {
        for bytes in [&b""[..], b"definitely not an image", &[0u8; 64]] {
            assert!(matches!(
                load_photo(bytes, 64, &limits()),
                Err(ImageIoError::NotAnImage)
            ));
        }
        let gif = b"GIF89a\x01\x00\x01\x00\x00\x00\x00;";
        assert!(matches!(
            load_photo(gif, 64, &limits()),
            Err(ImageIoError::Unsupported(_))
        ));
    }

    #[test]
    fn truncated_jpegs_and_pngs_are_named() {
        let jpeg = jpeg_bytes(&noise(64, 64, 1));
        let png = png_bytes(&DynamicImage::ImageRgb8(noise(64, 64, 2)));
        assert!(load_photo(&jpeg, 64, &limits()).is_ok());
        for cut in [jpeg.len() / 2, jpeg.len() - 2, 300, 20, 3] {
            let r = load_photo(&jpeg[..cut], 64, &limits());
            assert!(
                matches!(r, Err(ImageIoError::Truncated)),
                "jpeg cut at {cut}: {r:?}"
            );
        }
        for cut in [png.len() / 2, png.len() - 20, 40, 20] {
            let r = load_photo(&png[..cut], 64, &limits());
            assert!(
                matches!(r, Err(ImageIoError::Truncated)),
                "png cut at {cut}: {r:?}"
            );
        }
    }

    #[test]
    fn random_damage_never_panics() {
        let jpeg = jpeg_bytes(&noise(40, 24, 5));
        let png = png_bytes(&DynamicImage::ImageRgb8(noise(24, 40, 6)));
        let mut rng = StdRng::seed_from_u64(9);
        for i in 0..600 {
            let mut b = if i % 2 == 0 {
                jpeg.clone()
            } else {
                png.clone()
            };
            for _ in 0..rng.random_range(1..6) {
                let at = rng.random_range(2..b.len());
                b[at] = rng.random();
            }
            let _ = load_photo(&b, 16, &limits());
        }
    }

    #[test]
    fn a_zero_sized_png_is_named() {
        for (w, h) in [(0, 0), (0, 5), (5, 0)] {
            let r = load_photo(&png_with_header(w, h), 64, &limits());
            assert!(matches!(r, Err(ImageIoError::ZeroPixels)), "{w}×{h}: {r:?}");
        }
    }

    #[test]
    fn a_huge_png_header_fails_fast_without_allocating() {
        let bytes = png_with_header(100_000, 100_000);
        let start = Instant::now();
        let r = load_photo(&bytes, 64, &limits());
        assert!(matches!(r, Err(ImageIoError::TooLarge(_))), "{r:?}");
        assert!(start.elapsed().as_millis() < 500);
    }

    #[test]
    fn a_decoded_size_over_the_budget_is_refused() {
        let small = PhotoLimits {
            max_decoded_bytes: 1 << 20,
            ..limits()
        };
        let r = load_photo(&png_with_header(4000, 4000), 64, &small);
        assert!(matches!(r, Err(ImageIoError::TooLarge(_))), "{r:?}");
    }

    #[test]
    fn files_over_the_byte_limit_are_refused() {
        let small = PhotoLimits {
            max_bytes: 100,
            ..limits()
        };
        let png = png_bytes(&DynamicImage::ImageRgb8(noise(32, 32, 4)));
        let r = load_photo(&png, 16, &small);
        assert!(
            matches!(r, Err(ImageIoError::FileTooLarge { max: 100, .. })),
            "{r:?}"
        );
    }

    #[test]
    fn resolutions_outside_16_to_8192_are_refused() {
        let png = png_bytes(&DynamicImage::ImageRgb8(noise(32, 32, 4)));
        for res in [0, 15, 8193] {
            let r = load_photo(&png, res, &limits());
            assert!(matches!(r, Err(ImageIoError::BadResolution(v)) if v == res));
        }
        assert_eq!(load_photo(&png, 16, &limits()).unwrap().w, 16);
    }

    #[test]
    fn photos_load_from_files_too() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.png");
        let png = png_bytes(&DynamicImage::ImageRgb8(noise(32, 32, 4)));
        std::fs::write(&path, &png).unwrap();
        let from_file = load_photo_file(&path, 32, &limits()).unwrap();
        assert_eq!(from_file, load_photo(&png, 32, &limits()).unwrap());
        let small = PhotoLimits {
            max_bytes: 10,
            ..limits()
        };
        assert!(matches!(
            load_photo_file(&path, 32, &small),
            Err(ImageIoError::FileTooLarge { .. })
        ));
        let missing = dir.path().join("missing.png");
        assert!(matches!(
            load_photo_file(missing, 32, &limits()),
            Err(ImageIoError::Io(_))
        ));
    }

    fn tagged(img: &RgbImage, icc: Vec<u8>, jpeg: bool) -> Vec<u8> {
        use image::ImageEncoder;
        let mut out = Vec::new();
        if jpeg {
            let mut e = JpegEncoder::new_with_quality(&mut out, 95);
            e.set_icc_profile(icc).unwrap();
            e.encode_image(img).unwrap();
        } else {
            let mut e = image::codecs::png::PngEncoder::new(&mut out);
            e.set_icc_profile(icc).unwrap();
            e.write_image(
                img.as_raw(),
                img.width(),
                img.height(),
                image::ExtendedColorType::Rgb8,
            )
            .unwrap();
        }
        out
    }

    #[test]
    fn display_p3_photos_are_converted_to_srgb_in_png_and_jpeg() {
        let p3 = moxcms::ColorProfile::new_display_p3().encode().unwrap();
        let orange = RgbImage::from_pixel(32, 32, Rgb([200, 120, 60]));
        for jpeg in [false, true] {
            let plain = if jpeg {
                jpeg_bytes(&orange)
            } else {
                png_bytes(&DynamicImage::ImageRgb8(orange.clone()))
            };
            let plain = load_photo(&plain, 16, &limits()).unwrap();
            let p3_photo = load_photo(&tagged(&orange, p3.clone(), jpeg), 16, &limits()).unwrap();
            let (r0, g0) = (plain.at(0, 8, 8), plain.at(1, 8, 8));
            let (r1, g1) = (p3_photo.at(0, 8, 8), p3_photo.at(1, 8, 8));
            // P3 values mean a more saturated colour than the same numbers in sRGB.
            assert!(
                r1 > r0 + 0.03 && g1 < g0 - 0.01,
                "jpeg={jpeg}: {r0},{g0} -> {r1},{g1}"
            );
        }
        let srgb = moxcms::ColorProfile::new_srgb().encode().unwrap();
        let same = load_photo(&tagged(&orange, srgb, false), 16, &limits()).unwrap();
        assert_eq!(
            same.at(0, 8, 8),
            200.0 / 255.0,
            "an sRGB profile changes nothing"
        );
    }

    #[test]
    fn heic_files_are_refused_by_name() {
        let mut heic = Vec::new();
        heic.extend_from_slice(&24u32.to_be_bytes());
        heic.extend_from_slice(b"ftypheic\0\0\0\0mif1heic");
        heic.extend_from_slice(&[0u8; 64]);
        let mut heif = heic.clone();
        heif[8..12].copy_from_slice(b"mif1");
        for bytes in [heic, heif] {
            match load_photo(&bytes, 64, &limits()) {
                Err(ImageIoError::Unsupported(why)) => {
                    assert!(why.contains("HEIC") && why.contains("JPEG"), "{why}");
                }
                other => panic!("expected Unsupported, got {other:?}"),
            }
        }
        assert!(!is_heif(b"\0\0\0\x1cftypavif\0\0\0\0avifmif1miaf"));
    }

    #[test]
    fn phone_sized_jpegs_of_12_and_50_megapixels_load_within_the_limits() {
        for (w, h) in [(4032u32, 3024u32), (8160, 6120)] {
            // A smooth gradient compresses like a real photo of a surface (well under 20 MiB).
            let img = RgbImage::from_fn(w, h, |x, y| {
                Rgb([
                    (x * 255 / w) as u8,
                    (y * 255 / h) as u8,
                    ((x + y) % 256) as u8,
                ])
            });
            let bytes = jpeg_bytes(&img);
            assert!(
                bytes.len() < limits().max_bytes,
                "{w}x{h}: {} bytes",
                bytes.len()
            );
            let t = load_photo(&bytes, 256, &limits()).unwrap();
            assert_eq!((t.c, t.h, t.w), (3, 256, 256));
            // The centre crop of a horizontal ramp: left dark, right bright.
            assert!(t.at(0, 128, 250) > t.at(0, 128, 5) + 0.3, "{w}x{h}");
        }
    }
}
