//! A material blob from disk with the grayscale images its patterns name: what `swatch render`
//! and `swatch export` both start from.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use swatch_core::patterns::{self, ImageInputs};
use swatch_core::{Material, blob};

/// Reads and decodes the blob at `path`, and the pattern images (matched by content hash).
pub fn load(path: &Path, pattern_images: &[PathBuf]) -> Result<(Material, ImageInputs)> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let material = blob::decode(&bytes).with_context(|| format!("decoding {}", path.display()))?;
    let mut images = ImageInputs::new();
    for p in pattern_images {
        let b = std::fs::read(p).with_context(|| format!("reading {}", p.display()))?;
        let img = patterns::decode_gray(&b).with_context(|| format!("decoding {}", p.display()))?;
        images.insert(patterns::sha256(&b), img);
    }
    Ok((material, images))
}
