//! Every bound on what a user may ask of a capture or a map, defined once: the server, the
//! worker, the CLI and the blob decoder all check against these.

use crate::image_io::PhotoLimits;

/// Smallest optimisation resolution R0 (SPEC.md).
pub const MIN_RESOLUTION: u32 = 64;
/// Largest optimisation resolution R0 (SPEC.md).
pub const MAX_RESOLUTION: u32 = 1024;
/// R0 must be a multiple of this (the VGG's four poolings and the 32² L1 thumbnail).
pub const RESOLUTION_STEP: u32 = 32;
/// Largest Adam iteration count of one capture: five times the paper's budget, about half an
/// hour at 256² on a two-core CPU.
pub const MAX_ITERATIONS: u32 = 10_000;
/// Largest number of input patterns of a material.
pub const MAX_PATTERNS: usize = 16;
/// Largest side of a synthesised map.
pub const MAX_MAP_SIZE: u32 = 8192;
/// Largest side of an exported material package (glTF, GLB, MaterialX, zip): it holds
/// several maps, 16-bit ones among them, and is built in one request.
pub const MAX_EXPORT_SIZE: u32 = 2048;
/// Largest photo or pattern-image file, in bytes.
pub const MAX_PHOTO_BYTES: usize = 20 * 1024 * 1024;
/// Largest width or height of a decoded photo.
pub const MAX_PHOTO_SIDE: u32 = 8192;
/// Largest decoded pixel buffer of a photo, in bytes (an 8192² 16-bit RGBA image).
pub const MAX_DECODED_PHOTO_BYTES: u64 = 512 * 1024 * 1024;

/// Optimisation resolution of a capture that names none (every entry point's default).
pub const DEFAULT_RESOLUTION: u32 = 256;
/// Side of an exported material package that names none.
pub const DEFAULT_EXPORT_SIZE: u32 = 1024;
/// Iterations of a capture that names none: the paper's budget (SPEC.md).
pub const DEFAULT_ITERATIONS: u32 = 2000;

/// Iterations of an edit's fine-tune that names none (SPEC.md: 50 from a captured material).
pub const DEFAULT_EDIT_ITERATIONS: u32 = 50;

/// A request outside the bounds above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum LimitError {
    /// R0 is not a multiple of [`RESOLUTION_STEP`] in [`MIN_RESOLUTION`]..=[`MAX_RESOLUTION`].
    #[error(
        "resolution must be a multiple of {RESOLUTION_STEP} between {MIN_RESOLUTION} and {MAX_RESOLUTION} (got {0})"
    )]
    Resolution(u32),
    /// The iteration count is 0 or above [`MAX_ITERATIONS`].
    #[error("iterations must be between 1 and {MAX_ITERATIONS} (got {0})")]
    Iterations(u32),
    /// No patterns, or more than [`MAX_PATTERNS`].
    #[error("a material needs 1 to {MAX_PATTERNS} patterns (got {0})")]
    Patterns(usize),
    /// A map side of 0 or above [`MAX_MAP_SIZE`].
    #[error("map size must be between 1 and {MAX_MAP_SIZE} (got {0})")]
    MapSize(u32),
    /// An export side of 0 or above [`MAX_EXPORT_SIZE`].
    #[error("export size must be between 1 and {MAX_EXPORT_SIZE} (got {0})")]
    ExportSize(u32),
}

/// Checks R0 against SPEC.md's rule: a multiple of 32 from 64 to 1024.
pub fn check_resolution(res: u32) -> Result<(), LimitError> {
    if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&res) || !res.is_multiple_of(RESOLUTION_STEP) {
        return Err(LimitError::Resolution(res));
    }
    Ok(())
}

/// Checks an iteration count: 1 to [`MAX_ITERATIONS`].
pub fn check_iterations(iterations: u32) -> Result<(), LimitError> {
    if !(1..=MAX_ITERATIONS).contains(&iterations) {
        return Err(LimitError::Iterations(iterations));
    }
    Ok(())
}

/// Checks a pattern count: 1 to [`MAX_PATTERNS`].
pub fn check_pattern_count(count: usize) -> Result<(), LimitError> {
    if !(1..=MAX_PATTERNS).contains(&count) {
        return Err(LimitError::Patterns(count));
    }
    Ok(())
}

/// Checks a map side: 1 to [`MAX_MAP_SIZE`].
pub fn check_map_size(size: u32) -> Result<(), LimitError> {
    if !(1..=MAX_MAP_SIZE).contains(&size) {
        return Err(LimitError::MapSize(size));
    }
    Ok(())
}

/// Checks the side of an exported package: 1 to [`MAX_EXPORT_SIZE`].
pub fn check_export_size(size: u32) -> Result<(), LimitError> {
    if !(1..=MAX_EXPORT_SIZE).contains(&size) {
        return Err(LimitError::ExportSize(size));
    }
    Ok(())
}

/// The photo bounds above, as [`crate::image_io::load_photo`] takes them.
pub const fn photo_limits() -> PhotoLimits {
    PhotoLimits {
        max_bytes: MAX_PHOTO_BYTES,
        max_side: MAX_PHOTO_SIDE,
        max_decoded_bytes: MAX_DECODED_PHOTO_BYTES,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolutions_follow_the_multiple_of_32_rule() {
        for ok in [64, 96, 256, 1024] {
            assert_eq!(check_resolution(ok), Ok(()));
        }
        for bad in [0, 32, 65, 100, 1056, 2048] {
            assert_eq!(check_resolution(bad), Err(LimitError::Resolution(bad)));
        }
    }

    #[test]
    fn iteration_pattern_and_size_bounds_include_their_ends() {
        assert!(check_iterations(1).is_ok());
        assert!(check_iterations(MAX_ITERATIONS).is_ok());
        assert!(check_iterations(0).is_err());
        assert!(check_iterations(MAX_ITERATIONS + 1).is_err());
        assert!(check_pattern_count(1).is_ok());
        assert!(check_pattern_count(MAX_PATTERNS).is_ok());
        assert!(check_pattern_count(0).is_err());
        assert!(check_pattern_count(MAX_PATTERNS + 1).is_err());
        assert!(check_map_size(MAX_MAP_SIZE).is_ok());
        assert!(check_map_size(0).is_err());
        assert!(check_map_size(MAX_MAP_SIZE + 1).is_err());
        assert!(check_export_size(1).is_ok());
        assert!(check_export_size(DEFAULT_EXPORT_SIZE).is_ok());
        assert!(check_export_size(MAX_EXPORT_SIZE).is_ok());
        assert!(check_export_size(0).is_err());
        assert!(check_export_size(MAX_EXPORT_SIZE + 1).is_err());
        // An export is a map set: it can never be larger than one map may be.
        const { assert!(MAX_EXPORT_SIZE <= MAX_MAP_SIZE) };
    }

    #[test]
    fn the_error_text_names_the_bound() {
        let e = check_iterations(10_001).unwrap_err().to_string();
        assert!(e.contains("10000") && e.contains("10001"), "{e}");
    }
}
