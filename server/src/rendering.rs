//! In-request rendering through the worker crate's renderer, so that a map drawn here and one
//! drawn by a render job are the same bytes with the same ETag, and user images are found the
//! same way (the `pattern_images` references in the material's metadata).

use serde_json::Value;
use swatch_core::Material;
use swatch_core::patterns::{ImageInputs, PatternSpec};
use swatch_store::{ObjectStorage, PatternImageRef};
use swatch_worker::{
    Device, EncodedMap, MapChoice, PatternImageError, RenderError, fetch_pattern_images,
    pattern_image_refs, render_map,
};

use crate::domain::{MapRequest, Target};

/// The worker's form of a request.
fn worker_request(req: &MapRequest) -> swatch_worker::MapRequest {
    swatch_worker::MapRequest {
        map: match req.target {
            Target::Map(kind) => MapChoice::Map(kind),
            Target::Render => MapChoice::Render,
        },
        size: req.size,
        format: req.format,
        normal: req.normal,
    }
}

/// Synthesises and encodes `req` on the CPU (in-request sizes; run it on a blocking thread).
pub fn draw(
    material: &Material,
    images: &ImageInputs,
    req: &MapRequest,
) -> Result<EncodedMap, RenderError> {
    render_map(material, images, &worker_request(req), Device::Cpu)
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

/// Reads and decodes the user images `material` uses, found through `metadata`.
pub async fn load_images(
    objects: &ObjectStorage,
    metadata: &Value,
    material: &Material,
) -> Result<ImageInputs, PatternImageError> {
    let refs: Vec<PatternImageRef> = pattern_image_refs(metadata);
    fetch_pattern_images(objects, &material.patterns, &refs).await
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;
    use swatch_core::Architecture;
    use swatch_core::patterns::{MaterialClass, class_defaults};

    /// A valid material with the prior's own seeded initial weights.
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
        let size = HashMap::from([("size".to_owned(), "48".to_owned())]);
        for name in ["albedo", "height", "roughness", "normal"] {
            let req = MapRequest::parse(Target::map(name).unwrap(), &size).unwrap();
            let png = draw(&m, &ImageInputs::new(), &req).unwrap();
            let img = image::load_from_memory(&png.bytes).unwrap();
            assert_eq!((img.width(), img.height()), (48, 48), "{name}");
        }
        let req = MapRequest::parse(Target::Render, &size).unwrap();
        let img = image::load_from_memory(&draw(&m, &ImageInputs::new(), &req).unwrap().bytes);
        assert_eq!(img.unwrap().width(), 48);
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
