//! Drawing a material's maps and flash render from its blob, and loading the user images it
//! refers to. Pure CPU work: callers run [`draw`] on a blocking thread under the CPU gate.

use swatch_core::maps::{self, MapSet, MapsError};
use swatch_core::patterns::{self, ImageInputs, PatternSpec};
use swatch_core::render::render;
use swatch_core::{Material, export};
use swatch_store::{ObjectError, ObjectStorage, TenantId, pattern_image_key};

use crate::domain::{MapRequest, Target};

/// Largest stored pattern image read back (uploads are bounded by the same limit).
pub const MAX_PATTERN_IMAGE_BYTES: u64 = 20 * 1024 * 1024;

/// Why a map could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum DrawError {
    /// Synthesis failed (bad size, or a pattern could not be generated).
    #[error(transparent)]
    Maps(#[from] MapsError),
    /// Encoding failed.
    #[error(transparent)]
    Export(#[from] export::ExportError),
}

/// Why the user images of a material could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ImagesError {
    /// The material refers to an image that is not in storage.
    #[error("the material uses pattern image {0}, which is not in storage")]
    Missing(String),
    /// A stored image does not decode.
    #[error("stored pattern image {sha256} does not decode: {reason}")]
    Corrupt {
        /// Its digest.
        sha256: String,
        /// Why.
        reason: String,
    },
    /// Storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
}

/// Encodes `req`'s map (or render) of `material` at `req.size`.
pub fn draw(
    material: &Material,
    images: &ImageInputs,
    req: &MapRequest,
) -> Result<Vec<u8>, DrawError> {
    let maps = maps::maps_at(material, req.size as usize, images)?;
    Ok(match req.target {
        Target::Map(kind) => MapSet::new(material, &maps).encode(kind, req.format, req.normal)?,
        Target::Render => export::png_rgb8(&render(
            &maps,
            material.height_scale,
            material.light_scale,
        ))?,
    })
}

/// The digests of the user images `material` refers to.
pub fn image_digests(material: &Material) -> Vec<[u8; 32]> {
    material
        .patterns
        .iter()
        .filter_map(|p| match p {
            PatternSpec::Image { sha256 } => Some(*sha256),
            PatternSpec::Procedural { .. } => None,
        })
        .collect()
}

/// Reads and decodes the tenant's images that `material` uses.
pub async fn load_images(
    objects: &ObjectStorage,
    tenant: TenantId,
    material: &Material,
) -> Result<ImageInputs, ImagesError> {
    let mut images = ImageInputs::new();
    for digest in image_digests(material) {
        if images.contains_key(&digest) {
            continue;
        }
        let hex = patterns::hex(&digest);
        let bytes = match objects
            .get_bounded(&pattern_image_key(tenant, &hex), MAX_PATTERN_IMAGE_BYTES)
            .await
        {
            Ok(b) => b,
            Err(ObjectError::NotFound(_)) => return Err(ImagesError::Missing(hex)),
            Err(e) => return Err(e.into()),
        };
        let decoded = tokio::task::spawn_blocking(move || patterns::decode_gray(&bytes))
            .await
            .map_err(|e| ImagesError::Corrupt {
                sha256: hex.clone(),
                reason: e.to_string(),
            })?
            .map_err(|e| ImagesError::Corrupt {
                sha256: hex.clone(),
                reason: e.to_string(),
            })?;
        images.insert(digest, decoded);
    }
    Ok(images)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;
    use swatch_core::Architecture;
    use swatch_core::patterns::{MaterialClass, class_defaults};

    /// A valid material with small deterministic weights (the prior's own initialisation).
    fn material() -> Material {
        let arch = Architecture::default();
        Material {
            arch,
            r0: 64,
            weights: swatch_core::prior::init_weights(&arch, 1),
            height_scale: 10.0,
            light_scale: 1.0,
            patterns: class_defaults(MaterialClass::Stone, 0),
        }
    }

    #[test]
    fn every_target_draws_a_decodable_png_at_the_asked_size() {
        let m = material();
        for name in ["albedo", "height", "roughness", "normal"] {
            let req = MapRequest::parse(
                Target::map(name).unwrap(),
                &HashMap::from([("size".to_owned(), "48".to_owned())]),
            )
            .unwrap();
            let png = draw(&m, &ImageInputs::new(), &req).unwrap();
            let img = image::load_from_memory(&png).unwrap();
            assert_eq!((img.width(), img.height()), (48, 48), "{name}");
        }
        let req = MapRequest::parse(Target::Render, &HashMap::new()).unwrap();
        let req = MapRequest { size: 80, ..req };
        let img = image::load_from_memory(&draw(&m, &ImageInputs::new(), &req).unwrap()).unwrap();
        assert_eq!(img.width(), 80);
    }

    #[test]
    fn a_material_with_an_image_pattern_needs_that_image() {
        let mut m = material();
        m.patterns[0] = PatternSpec::Image { sha256: [3; 32] };
        assert_eq!(image_digests(&m), vec![[3; 32]]);
        let req = MapRequest::parse(Target::Render, &HashMap::new()).unwrap();
        assert!(draw(&m, &ImageInputs::new(), &MapRequest { size: 16, ..req }).is_err());
    }
}
