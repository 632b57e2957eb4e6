//! The material blob: a small, versioned, little-endian binary that holds one [`Material`].
//!
//! Layout (version 1), every integer and float little-endian:
//!
//! | field | type |
//! |---|---|
//! | magic | `b"SWCH"` |
//! | format version | u16 (= 1) |
//! | flags | u16: bit 0 set when a detail law follows the patterns, bit 1 when a specular level follows the scales; other bits 0 |
//! | inputs, channels, kernel | 3 × u16 |
//! | R0 | u32 |
//! | weight count, weights | u32, f32 × count |
//! | height scale, light scale | f32, f32 |
//! | specular level F0 (flag bit 1 only; otherwise SPEC.md's 0.04) | f32 |
//! | pattern count | u8 |
//! | per pattern: tag 1 (procedural) | u8 kind code, u64 seed, u8 param count, f32 × count |
//! | per pattern: tag 2 (image) | 32-byte SHA-256 |
//! | detail law (flag bit 0 only) | u16 reference radius, u8 band count, f32 × count |
//! | CRC-32 of every preceding byte | u32 |
//!
//! Blobs arrive from users, so [`decode`] checks every length against the bytes that are
//! actually there before it allocates, validates every field, and never panics.
//! [`encode`] refuses the same invalid materials, so every blob it writes decodes.

use crate::maps::{DetailLaw, MAX_BANDS};
use crate::patterns::{PatternKind, PatternSpec};
use crate::render::{DEFAULT_SPECULAR, SPECULAR_RANGE};
use crate::{Architecture, Material};
use thiserror::Error;

/// The four bytes every blob starts with.
pub const MAGIC: [u8; 4] = *b"SWCH";
/// The format version this build writes and reads.
pub const FORMAT_VERSION: u16 = 1;
/// Largest blob accepted or produced, in bytes.
pub const MAX_BLOB_BYTES: usize = 64 * 1024;
/// Most parameters one procedural pattern may carry (the count is stored as a u8).
pub const MAX_PATTERN_PARAMS: usize = 32;

/// Flag bit: a [`DetailLaw`] follows the patterns. Blobs without it are read as before, so
/// every blob written before the law existed still decodes.
const FLAG_DETAIL: u16 = 1;
/// Flag bit: the specular level F0 follows the light scale. Written only where F0 is not
/// [`DEFAULT_SPECULAR`], so materials at SPEC.md's level keep their bytes, and blobs written
/// before F0 was fitted read as SPEC.md's renderer drew them.
const FLAG_SPECULAR: u16 = 2;
const TAG_PROCEDURAL: u8 = 1;
const TAG_IMAGE: u8 = 2;
/// Magic, version, flags, three arch fields, R0, weight count.
const HEADER_BYTES: usize = 4 + 2 + 2 + 3 * 2 + 4 + 4;
const CRC_BYTES: usize = 4;

/// Why a blob could not be read or written.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum BlobError {
    /// The bytes end before the blob does.
    #[error("material blob is truncated")]
    Truncated,
    /// The bytes do not start with `SWCH`.
    #[error("not a material blob (bad magic)")]
    BadMagic,
    /// A format version this build cannot read.
    #[error("unsupported material blob version {0} (this build reads version {FORMAT_VERSION})")]
    UnsupportedVersion(u16),
    /// The stored CRC-32 does not match the contents.
    #[error("material blob checksum mismatch (corrupted)")]
    ChecksumMismatch,
    /// More than [`MAX_BLOB_BYTES`].
    #[error("material blob exceeds {MAX_BLOB_BYTES} bytes")]
    TooLarge,
    /// Bytes left over between the last pattern and the checksum.
    #[error("material blob has trailing bytes")]
    TrailingBytes,
    /// Well-formed bytes describing an invalid material.
    #[error("invalid material: {0}")]
    Invalid(String),
}

fn invalid(msg: impl Into<String>) -> BlobError {
    BlobError::Invalid(msg.into())
}

/// Checks the architecture's shape: as many inputs as a capture may have patterns, and the
/// prior's width and kernel within what the format describes.
fn check_arch(arch: &Architecture) -> Result<(), BlobError> {
    crate::limits::check_pattern_count(arch.inputs as usize)
        .map_err(|e| invalid(format!("inputs: {e}")))?;
    if !(1..=64).contains(&arch.channels) {
        return Err(invalid(format!(
            "channels {} outside 1..=64",
            arch.channels
        )));
    }
    if !(1..=15).contains(&arch.kernel) || arch.kernel.is_multiple_of(2) {
        return Err(invalid(format!(
            "kernel {} is not odd in 1..=15",
            arch.kernel
        )));
    }
    Ok(())
}

fn check_r0(r0: u32) -> Result<(), BlobError> {
    crate::limits::check_resolution(r0).map_err(|e| invalid(format!("R0: {e}")))
}

fn check_finite(what: &str, v: f32) -> Result<(), BlobError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(format!("{what} is not finite")))
    }
}

fn check_params(kind: PatternKind, params: &[f32]) -> Result<(), BlobError> {
    // Count, finiteness, range and integrality, exactly as the `--patterns` parser demands.
    crate::patterns::validate(kind, params).map_err(|e| invalid(e.to_string()))
}

/// Checks everything a blob requires of a material.
fn validate(m: &Material) -> Result<(), BlobError> {
    check_arch(&m.arch)?;
    check_r0(m.r0)?;
    let want = m.arch.param_count();
    if m.weights.len() != want {
        return Err(invalid(format!(
            "{} weights, architecture needs {want}",
            m.weights.len()
        )));
    }
    if m.weights.iter().any(|w| !w.is_finite()) {
        return Err(invalid("a weight is not finite"));
    }
    check_finite("height scale", m.height_scale)?;
    check_finite("light scale", m.light_scale)?;
    let (lo, hi) = SPECULAR_RANGE;
    if !(lo..=hi).contains(&m.specular) {
        return Err(invalid(format!(
            "specular level {} outside {lo}..={hi}",
            m.specular
        )));
    }
    if m.patterns.len() != m.arch.inputs as usize {
        return Err(invalid(format!(
            "{} patterns for {} inputs",
            m.patterns.len(),
            m.arch.inputs
        )));
    }
    for p in &m.patterns {
        if let PatternSpec::Procedural { kind, params, .. } = p {
            check_params(*kind, params)?;
        }
    }
    if let Some(law) = &m.detail
        && !law.is_valid()
    {
        return Err(invalid(format!("detail law {law:?} out of range")));
    }
    Ok(())
}

/// Exact size of the blob of a valid material.
fn encoded_len(m: &Material) -> usize {
    let patterns: usize = m
        .patterns
        .iter()
        .map(|p| match p {
            PatternSpec::Procedural { params, .. } => 1 + 1 + 8 + 1 + 4 * params.len(),
            PatternSpec::Image { .. } => 1 + 32,
        })
        .sum();
    let detail = m.detail.as_ref().map_or(0, |l| 2 + 1 + 4 * l.levels.len());
    let specular = if writes_specular(m) { 4 } else { 0 };
    HEADER_BYTES + 4 * m.weights.len() + 8 + specular + 1 + patterns + detail + CRC_BYTES
}

/// Whether the blob of `m` stores its specular level (see [`FLAG_SPECULAR`]).
fn writes_specular(m: &Material) -> bool {
    m.specular != DEFAULT_SPECULAR
}

/// Serialises a material; fails on the same materials [`decode`] would reject.
pub fn encode(m: &Material) -> Result<Vec<u8>, BlobError> {
    validate(m)?;
    let len = encoded_len(m);
    if len > MAX_BLOB_BYTES {
        return Err(BlobError::TooLarge);
    }
    let mut out = Vec::with_capacity(len);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    let mut flags = 0;
    if m.detail.is_some() {
        flags |= FLAG_DETAIL;
    }
    if writes_specular(m) {
        flags |= FLAG_SPECULAR;
    }
    out.extend_from_slice(&flags.to_le_bytes());
    for v in [m.arch.inputs, m.arch.channels, m.arch.kernel] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&m.r0.to_le_bytes());
    // Validated above: the count equals param_count(), which is far below u32::MAX.
    out.extend_from_slice(&(m.weights.len() as u32).to_le_bytes());
    for w in &m.weights {
        out.extend_from_slice(&w.to_le_bytes());
    }
    out.extend_from_slice(&m.height_scale.to_le_bytes());
    out.extend_from_slice(&m.light_scale.to_le_bytes());
    if writes_specular(m) {
        out.extend_from_slice(&m.specular.to_le_bytes());
    }
    out.push(m.patterns.len() as u8);
    for p in &m.patterns {
        match p {
            PatternSpec::Procedural { kind, params, seed } => {
                out.push(TAG_PROCEDURAL);
                out.push(kind.code());
                out.extend_from_slice(&seed.to_le_bytes());
                out.push(params.len() as u8);
                for v in params {
                    out.extend_from_slice(&v.to_le_bytes());
                }
            }
            PatternSpec::Image { sha256 } => {
                out.push(TAG_IMAGE);
                out.extend_from_slice(sha256);
            }
        }
    }
    if let Some(law) = &m.detail {
        out.extend_from_slice(&law.at.to_le_bytes());
        // Validated above: at most MAX_BANDS levels.
        out.push(law.levels.len() as u8);
        for v in &law.levels {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    debug_assert_eq!(out.len(), len);
    Ok(out)
}

/// A bounds-checked little-endian reader over the blob body.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], BlobError> {
        let end = self.pos.checked_add(n).ok_or(BlobError::Truncated)?;
        let s = self.bytes.get(self.pos..end).ok_or(BlobError::Truncated)?;
        self.pos = end;
        Ok(s)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], BlobError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    fn u8(&mut self) -> Result<u8, BlobError> {
        Ok(self.array::<1>()?[0])
    }

    fn u16(&mut self) -> Result<u16, BlobError> {
        Ok(u16::from_le_bytes(self.array()?))
    }

    fn u32(&mut self) -> Result<u32, BlobError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    fn u64(&mut self) -> Result<u64, BlobError> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    fn f32(&mut self) -> Result<f32, BlobError> {
        Ok(f32::from_le_bytes(self.array()?))
    }

    /// `count` f32s, allocated only once the bytes are known to be there.
    fn f32s(&mut self, count: usize) -> Result<Vec<f32>, BlobError> {
        let raw = self.take(count.checked_mul(4).ok_or(BlobError::Truncated)?)?;
        Ok(raw
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect())
    }

    fn remaining(&self) -> usize {
        self.bytes.len().saturating_sub(self.pos)
    }
}

/// Parses and validates a blob.
pub fn decode(bytes: &[u8]) -> Result<Material, BlobError> {
    if bytes.len() > MAX_BLOB_BYTES {
        return Err(BlobError::TooLarge);
    }
    // Identify the format before anything else, so wrong files get the clearest error.
    let mut head = Reader { bytes, pos: 0 };
    if head.take(MAGIC.len()).map_err(|_| BlobError::BadMagic)? != MAGIC {
        return Err(BlobError::BadMagic);
    }
    let version = head.u16()?;
    if version != FORMAT_VERSION {
        return Err(BlobError::UnsupportedVersion(version));
    }
    if bytes.len() < HEADER_BYTES + CRC_BYTES {
        return Err(BlobError::Truncated);
    }
    let (body, crc) = bytes.split_at(bytes.len() - CRC_BYTES);
    let mut r = Reader {
        bytes: body,
        pos: head.pos,
    };
    let m = parse_body(&mut r)?;
    if r.remaining() != 0 {
        return Err(BlobError::TrailingBytes);
    }
    let stored = u32::from_le_bytes([crc[0], crc[1], crc[2], crc[3]]);
    if crc32fast::hash(body) != stored {
        return Err(BlobError::ChecksumMismatch);
    }
    validate(&m)?;
    Ok(m)
}

/// Reads every field after the version; structural checks only, validation comes later.
fn parse_body(r: &mut Reader<'_>) -> Result<Material, BlobError> {
    let flags = r.u16()?;
    if flags & !(FLAG_DETAIL | FLAG_SPECULAR) != 0 {
        return Err(invalid(format!("unknown flags {flags:#06x}")));
    }
    let arch = Architecture {
        inputs: r.u16()?,
        channels: r.u16()?,
        kernel: r.u16()?,
    };
    // Check the shape before trusting the counts that depend on it.
    check_arch(&arch)?;
    let r0 = r.u32()?;
    let count = r.u32()? as usize;
    if count != arch.param_count() {
        return Err(invalid(format!(
            "{count} weights, architecture needs {}",
            arch.param_count()
        )));
    }
    let weights = r.f32s(count)?;
    let height_scale = r.f32()?;
    let light_scale = r.f32()?;
    let specular = if flags & FLAG_SPECULAR != 0 {
        let v = r.f32()?;
        // One material, one blob: encode leaves the default out.
        if v == DEFAULT_SPECULAR {
            return Err(invalid("specular level stored at its default"));
        }
        v
    } else {
        DEFAULT_SPECULAR
    };
    let n = r.u8()? as usize;
    if n != arch.inputs as usize {
        return Err(invalid(format!("{n} patterns for {} inputs", arch.inputs)));
    }
    let mut patterns = Vec::with_capacity(n);
    for _ in 0..n {
        patterns.push(match r.u8()? {
            TAG_PROCEDURAL => {
                let code = r.u8()?;
                let kind = PatternKind::from_code(code)
                    .ok_or_else(|| invalid(format!("unknown pattern kind code {code}")))?;
                let seed = r.u64()?;
                let pc = r.u8()? as usize;
                let params = r.f32s(pc)?;
                PatternSpec::Procedural { kind, params, seed }
            }
            TAG_IMAGE => PatternSpec::Image { sha256: r.array()? },
            tag => return Err(invalid(format!("unknown pattern tag {tag}"))),
        });
    }
    let detail = if flags & FLAG_DETAIL != 0 {
        let at = r.u16()?;
        let count = r.u8()? as usize;
        if count > MAX_BANDS {
            return Err(invalid(format!("detail law of {count} bands")));
        }
        Some(DetailLaw {
            at,
            levels: r.f32s(count)?,
        })
    } else {
        None
    };
    Ok(Material {
        arch,
        r0,
        weights,
        height_scale,
        light_scale,
        specular,
        patterns,
        detail,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    type MaterialEdit = Box<dyn Fn(&mut Material)>;
    type BytesEdit = Box<dyn Fn(&mut Vec<u8>)>;

    /// A procedural spec of the kind with `code`, its parameters set between their bounds.
    fn procedural(code: u8, seed: u64) -> PatternSpec {
        let kind = PatternKind::from_code(code).unwrap_or(PatternKind::Value);
        let params = kind
            .params()
            .iter()
            .map(|p| {
                if p.integer {
                    p.max.min(p.min + 1.0)
                } else {
                    0.5 * (p.min + p.max)
                }
            })
            .collect();
        PatternSpec::Procedural { kind, params, seed }
    }

    /// The default 5-input material with pseudo-random weights.
    fn default_material() -> Material {
        let arch = Architecture::default();
        let mut rng = StdRng::seed_from_u64(7);
        Material {
            arch,
            r0: 256,
            weights: (0..arch.param_count())
                .map(|_| rng.random_range(-1.0..1.0))
                .collect(),
            height_scale: 0.37,
            light_scale: 1.9,
            specular: DEFAULT_SPECULAR,
            patterns: (1..=5).map(|c| procedural(c, 1000 + c as u64)).collect(),
            detail: None,
        }
    }

    /// The default material with a photo's detail law, as a capture writes it.
    fn with_detail_law() -> Material {
        Material {
            detail: Some(DetailLaw {
                at: 128,
                levels: vec![3.5e-6, 2.0e-6, 1.1e-6],
            }),
            ..default_material()
        }
    }

    /// The default material with a fitted specular level, as a capture writes it.
    fn with_specular() -> Material {
        Material {
            specular: 0.173,
            ..with_detail_law()
        }
    }

    fn with_image_input() -> Material {
        let mut m = default_material();
        m.patterns[2] = PatternSpec::Image {
            sha256: std::array::from_fn(|i| i as u8 * 7),
        };
        m
    }

    fn fix_crc(bytes: &mut [u8]) {
        let n = bytes.len() - CRC_BYTES;
        let crc = crc32fast::hash(&bytes[..n]);
        bytes[n..].copy_from_slice(&crc.to_le_bytes());
    }

    #[test]
    fn a_material_survives_a_round_trip() {
        for m in [
            default_material(),
            with_image_input(),
            with_detail_law(),
            with_specular(),
        ] {
            let bytes = encode(&m).unwrap();
            assert_eq!(decode(&bytes).unwrap(), m);
        }
    }

    #[test]
    fn a_detail_law_costs_a_few_bytes_and_a_blob_without_one_keeps_its_old_layout() {
        let (plain, law) = (default_material(), with_detail_law());
        let (a, b) = (encode(&plain).unwrap(), encode(&law).unwrap());
        assert_eq!(b.len(), a.len() + 2 + 1 + 3 * 4);
        assert!(b.len() < 6 * 1024);
        // The flags field (bytes 6..8) is all that tells them apart before the patterns.
        assert_eq!(&a[6..8], &[0, 0]);
        assert_eq!(&b[6..8], &[1, 0]);
        assert_eq!(a[8..a.len() - 4], b[8..a.len() - 4]);
        // Every truncation of the longer blob is still an error.
        for n in a.len() - 4..b.len() {
            assert!(decode(&b[..n]).is_err(), "prefix of {n} bytes decoded");
        }
    }

    #[test]
    fn a_fitted_specular_level_costs_four_bytes_and_the_default_keeps_the_old_layout() {
        let (plain, fitted) = (with_detail_law(), with_specular());
        let (a, b) = (encode(&plain).unwrap(), encode(&fitted).unwrap());
        assert_eq!(b.len(), a.len() + 4);
        assert_eq!(&a[6..8], &[1, 0]);
        assert_eq!(&b[6..8], &[3, 0]);
        // The level sits right after the two scales; everything else is where it was.
        let at = HEADER_BYTES + 4 * plain.weights.len() + 8;
        assert_eq!(a[8..at], b[8..at]);
        assert_eq!(b[at..at + 4], 0.173f32.to_le_bytes());
        assert_eq!(a[at..a.len() - 4], b[at + 4..b.len() - 4]);
        // A blob written before the level was fitted reads as SPEC.md's renderer drew it.
        assert_eq!(decode(&a).unwrap().specular, DEFAULT_SPECULAR);
        for n in a.len() - 4..b.len() {
            assert!(decode(&b[..n]).is_err(), "prefix of {n} bytes decoded");
        }
        // Out of range, not a number, or the default stored anyway: refused.
        for bad in [0.0f32, 0.9, -0.1, f32::NAN, DEFAULT_SPECULAR] {
            let mut c = b.clone();
            c[at..at + 4].copy_from_slice(&bad.to_le_bytes());
            fix_crc(&mut c);
            assert!(
                matches!(decode(&c), Err(BlobError::Invalid(_))),
                "{bad}: {:?}",
                decode(&c).err()
            );
        }
    }

    #[test]
    fn the_default_material_blob_is_under_6_kb() {
        let m = default_material();
        assert_eq!(m.weights.len(), 1285);
        let bytes = encode(&m).unwrap();
        println!("default 5-input material blob: {} bytes", bytes.len());
        assert_eq!(bytes.len(), encoded_len(&m));
        assert!(bytes.len() < 6 * 1024);
    }

    #[test]
    fn every_truncation_of_a_valid_blob_is_an_error() {
        let bytes = encode(&with_image_input()).unwrap();
        for n in 0..bytes.len() {
            assert!(decode(&bytes[..n]).is_err(), "prefix of {n} bytes decoded");
        }
    }

    #[test]
    fn a_truncated_body_reports_truncation() {
        let bytes = encode(&default_material()).unwrap();
        assert_eq!(decode(&bytes[..1000]), Err(BlobError::Truncated));
    }

    #[test]
    fn every_single_byte_flip_is_caught() {
        let bytes = encode(&with_image_input()).unwrap();
        let mut b = bytes.clone();
        for i in 0..b.len() {
            for mask in [0x01u8, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80, 0xff] {
                b[i] ^= mask;
                assert!(
                    decode(&b).is_err(),
                    "flip {mask:#04x} at byte {i} went unnoticed"
                );
                b[i] ^= mask;
            }
        }
        assert_eq!(b, bytes);
    }

    #[test]
    fn a_wrong_version_is_named() {
        let mut bytes = encode(&default_material()).unwrap();
        bytes[4..6].copy_from_slice(&2u16.to_le_bytes());
        fix_crc(&mut bytes);
        assert_eq!(decode(&bytes), Err(BlobError::UnsupportedVersion(2)));
    }

    #[test]
    fn bad_magic_and_checksum_are_named() {
        let mut bytes = encode(&default_material()).unwrap();
        let mut other = bytes.clone();
        other[0] = b'X';
        assert_eq!(decode(&other), Err(BlobError::BadMagic));
        assert_eq!(decode(b"SW"), Err(BlobError::BadMagic));
        let n = bytes.len();
        bytes[n - 1] ^= 1;
        assert_eq!(decode(&bytes), Err(BlobError::ChecksumMismatch));
    }

    #[test]
    fn trailing_bytes_before_the_checksum_are_rejected() {
        let mut bytes = encode(&default_material()).unwrap();
        let n = bytes.len() - CRC_BYTES;
        bytes.insert(n, 0);
        fix_crc(&mut bytes);
        assert_eq!(decode(&bytes), Err(BlobError::TrailingBytes));
    }

    #[test]
    fn oversized_input_is_rejected_before_parsing() {
        let mut bytes = encode(&default_material()).unwrap();
        bytes.resize(MAX_BLOB_BYTES + 1, 0);
        assert_eq!(decode(&bytes), Err(BlobError::TooLarge));
    }

    #[test]
    fn a_valid_architecture_too_big_for_a_blob_is_refused_by_encode() {
        let arch = Architecture {
            inputs: 16,
            channels: 64,
            kernel: 15,
        };
        let m = Material {
            arch,
            r0: 512,
            weights: vec![0.0; arch.param_count()],
            height_scale: 1.0,
            light_scale: 1.0,
            specular: DEFAULT_SPECULAR,
            patterns: (0..16).map(|i| procedural(1 + i % 11, i as u64)).collect(),
            detail: None,
        };
        assert_eq!(encode(&m), Err(BlobError::TooLarge));
    }

    #[test]
    fn encode_rejects_invalid_materials() {
        let cases: Vec<(&str, MaterialEdit)> = vec![
            ("weight count", Box::new(|m| m.weights.truncate(10))),
            ("nan weight", Box::new(|m| m.weights[3] = f32::NAN)),
            ("inf height", Box::new(|m| m.height_scale = f32::INFINITY)),
            ("nan light", Box::new(|m| m.light_scale = f32::NAN)),
            ("nan specular", Box::new(|m| m.specular = f32::NAN)),
            ("low specular", Box::new(|m| m.specular = 0.001)),
            ("high specular", Box::new(|m| m.specular = 1.0)),
            ("r0 not /32", Box::new(|m| m.r0 = 100)),
            ("r0 small", Box::new(|m| m.r0 = 32)),
            ("r0 large", Box::new(|m| m.r0 = 1056)),
            ("even kernel", Box::new(|m| m.arch.kernel = 4)),
            ("big kernel", Box::new(|m| m.arch.kernel = 17)),
            ("no channels", Box::new(|m| m.arch.channels = 0)),
            ("many inputs", Box::new(|m| m.arch.inputs = 17)),
            ("pattern count", Box::new(|m| drop(m.patterns.pop()))),
            ("nan param", Box::new(|m| m.patterns[0] = nan_param())),
            (
                "too many params",
                Box::new(|m| m.patterns[1] = too_many_params()),
            ),
            (
                "law level",
                Box::new(|m| {
                    if let Some(l) = &mut m.detail {
                        l.levels[1] = 2.0
                    }
                }),
            ),
            (
                "law nan",
                Box::new(|m| {
                    if let Some(l) = &mut m.detail {
                        l.levels[0] = f32::NAN
                    }
                }),
            ),
            (
                "law bands",
                Box::new(|m| {
                    if let Some(l) = &mut m.detail {
                        l.levels = vec![1e-6; MAX_BANDS + 1]
                    }
                }),
            ),
        ];
        for (what, edit) in cases {
            let mut m = with_detail_law();
            edit(&mut m);
            assert!(
                matches!(encode(&m), Err(BlobError::Invalid(_))),
                "{what} was accepted"
            );
        }
    }

    fn too_many_params() -> PatternSpec {
        PatternSpec::Procedural {
            kind: PatternKind::Fbm,
            params: vec![1.0; 40],
            seed: 1,
        }
    }

    fn nan_param() -> PatternSpec {
        PatternSpec::Procedural {
            kind: PatternKind::Fbm,
            params: vec![1.0, f32::NAN],
            seed: 1,
        }
    }

    /// Offset of the first procedural pattern's kind code in `default_material()`'s blob.
    fn first_kind_offset(m: &Material) -> usize {
        HEADER_BYTES + 4 * m.weights.len() + 8 + 1 + 1
    }

    #[test]
    fn decode_rejects_well_formed_but_invalid_fields() {
        let m = default_material();
        let good = encode(&m).unwrap();
        let edits: Vec<(&str, BytesEdit)> = vec![
            ("flags", Box::new(|b| b[6] = 4)),
            (
                "inputs 0",
                Box::new(|b| b[8..10].copy_from_slice(&0u16.to_le_bytes())),
            ),
            (
                "kernel even",
                Box::new(|b| b[12..14].copy_from_slice(&6u16.to_le_bytes())),
            ),
            (
                "r0",
                Box::new(|b| b[14..18].copy_from_slice(&100u32.to_le_bytes())),
            ),
            (
                "weights",
                Box::new(|b| b[18..22].copy_from_slice(&9u32.to_le_bytes())),
            ),
            (
                "nan weight",
                Box::new(|b| b[22..26].copy_from_slice(&f32::NAN.to_le_bytes())),
            ),
            (
                "kind",
                Box::new(|b| b[first_kind_offset(&default_material())] = 200),
            ),
            (
                "tag",
                Box::new(|b| b[first_kind_offset(&default_material()) - 1] = 9),
            ),
            (
                "pattern count",
                Box::new(|b| b[first_kind_offset(&default_material()) - 2] = 4),
            ),
        ];
        for (what, edit) in edits {
            let mut b = good.clone();
            edit(&mut b);
            fix_crc(&mut b);
            assert!(
                matches!(decode(&b), Err(BlobError::Invalid(_))),
                "{what}: {:?}",
                decode(&b).err()
            );
        }
    }

    #[test]
    fn decode_rejects_an_out_of_range_detail_law() {
        let good = encode(&with_detail_law()).unwrap();
        let last = good.len() - CRC_BYTES - 4;
        for (at, value) in [
            (last, 2.0f32),
            (last, -1.0),
            (last - 4, 0.0),
            (last - 8, f32::NAN),
        ] {
            let mut b = good.clone();
            b[at..at + 4].copy_from_slice(&value.to_le_bytes());
            fix_crc(&mut b);
            assert!(
                matches!(decode(&b), Err(BlobError::Invalid(_))),
                "{value} at {at}: {:?}",
                decode(&b).err()
            );
        }
        // A band count over the limit is refused before its levels are read.
        let mut b = good.clone();
        b[last - 9] = (MAX_BANDS + 1) as u8;
        fix_crc(&mut b);
        assert!(matches!(decode(&b), Err(BlobError::Invalid(_))));
    }

    #[test]
    fn random_bytes_never_panic() {
        let mut rng = StdRng::seed_from_u64(42);
        let good = encode(&with_image_input()).unwrap();
        for i in 0..4000 {
            let bytes: Vec<u8> = match i % 3 {
                // Pure noise, mostly stopped at the magic.
                0 => (0..rng.random_range(0..200))
                    .map(|_| rng.random())
                    .collect(),
                // A valid header followed by noise, to reach the field parser.
                1 => {
                    let mut b = good[..HEADER_BYTES].to_vec();
                    b.extend((0..rng.random_range(0..6000)).map(|_| rng.random::<u8>()));
                    b
                }
                // A valid blob with a few random bytes changed and the checksum repaired,
                // to reach validation.
                _ => {
                    let mut b = good.clone();
                    for _ in 0..rng.random_range(1..4) {
                        let at = rng.random_range(4..b.len() - CRC_BYTES);
                        b[at] = rng.random();
                    }
                    fix_crc(&mut b);
                    b
                }
            };
            // Whatever decodes must be a valid material that re-encodes to the same bytes.
            if let Ok(m) = decode(&bytes) {
                assert_eq!(encode(&m).unwrap(), bytes);
            }
        }
    }
}
