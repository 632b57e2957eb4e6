//! Maps from a stored material at any size: the request as the API names it, the user images a
//! material refers to, and the encoded bytes with their content type and strong ETag. Used by
//! render jobs here and usable by the server for the sizes it renders in the request.

use std::collections::HashSet;

use serde_json::Value;
use sha2::{Digest, Sha256};
use swatch_core::maps::{self, MapFormat, MapKind, MapSet};
use swatch_core::patterns::{self, ImageInputs, PatternError, PatternSpec};
use swatch_core::render::{NormalConvention, render};
use swatch_core::{Material, export};
use swatch_gpu::engines::MapsChoiceError;
use swatch_store::{ObjectError, ObjectStorage, PatternImageRef, RenderJob};

/// Largest map side (the kernel-resampling rule's limit).
pub const MAX_MAP_SIZE: u32 = maps::MAX_SIZE as u32;
/// Largest user image file read back from storage (the upload limit).
pub const MAX_PATTERN_IMAGE_BYTES: u64 = 20 * 1024 * 1024;

/// Which image to produce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapChoice {
    /// One of the four exported maps.
    Map(MapKind),
    /// The material lit by the flash, as the optimiser saw it.
    Render,
}

/// One map of a material at one size, in one format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MapRequest {
    /// The map.
    pub map: MapChoice,
    /// Side in pixels, 1..=[`MAX_MAP_SIZE`].
    pub size: u32,
    /// The encoding.
    pub format: MapFormat,
    /// The normal map convention (ignored for other maps).
    pub normal: NormalConvention,
}

/// Why a map could not be produced.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// Not `albedo`, `height`, `roughness`, `normal` or `render`.
    #[error("unknown map {0:?}: expected albedo, height, roughness, normal or render")]
    UnknownMap(String),
    /// Not `png`, `png16` or `exr`.
    #[error("unknown format {0:?}: expected png, png16 or exr")]
    UnknownFormat(String),
    /// Not `gl` or `dx`.
    #[error("unknown normal convention {0:?}: expected gl or dx")]
    UnknownNormal(String),
    /// Size outside 1..=[`MAX_MAP_SIZE`].
    #[error("size {0} is outside 1..={MAX_MAP_SIZE}")]
    Size(u32),
    /// The maps could not be synthesised (a missing user image, for instance).
    #[error(transparent)]
    Maps(#[from] MapsChoiceError),
    /// The image could not be encoded.
    #[error(transparent)]
    Export(#[from] export::ExportError),
}

impl MapRequest {
    /// Parses the API's names: map `albedo|height|roughness|normal|render`, format
    /// `png|png16|exr`, normal `gl|dx`.
    pub fn parse(map: &str, size: u32, format: &str, normal: &str) -> Result<Self, RenderError> {
        let map = match map {
            "albedo" => MapChoice::Map(MapKind::Albedo),
            "height" => MapChoice::Map(MapKind::Height),
            "roughness" => MapChoice::Map(MapKind::Roughness),
            "normal" => MapChoice::Map(MapKind::Normal),
            "render" => MapChoice::Render,
            other => return Err(RenderError::UnknownMap(other.chars().take(32).collect())),
        };
        let format = match format {
            "png" => MapFormat::Png,
            "png16" => MapFormat::Png16,
            "exr" => MapFormat::Exr,
            other => return Err(RenderError::UnknownFormat(other.chars().take(32).collect())),
        };
        let normal = match normal {
            "gl" => NormalConvention::OpenGl,
            "dx" => NormalConvention::DirectX,
            other => return Err(RenderError::UnknownNormal(other.chars().take(32).collect())),
        };
        if size == 0 || size > MAX_MAP_SIZE {
            return Err(RenderError::Size(size));
        }
        Ok(Self {
            map,
            size,
            format,
            normal,
        })
    }

    /// The request a render job describes.
    pub fn from_job(job: &RenderJob) -> Result<Self, RenderError> {
        Self::parse(&job.map, job.size, &job.format, &job.normal)
    }
}

/// An encoded map.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EncodedMap {
    /// The file bytes.
    pub bytes: Vec<u8>,
    /// Its MIME type.
    pub content_type: &'static str,
    /// Strong ETag (without quotes): hex SHA-256 of the bytes.
    pub etag: String,
}

/// The MIME type of a format.
pub fn content_type(format: MapFormat) -> &'static str {
    match format {
        MapFormat::Png | MapFormat::Png16 => "image/png",
        MapFormat::Exr => "image/x-exr",
    }
}

/// A strong ETag for `bytes` (without quotes): the hex SHA-256.
pub fn strong_etag(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Synthesises and encodes one map on `device` (blocking: call it off the async runtime).
/// `images` must hold every user image the material refers to.
pub fn render_map(
    material: &Material,
    images: &ImageInputs,
    request: &MapRequest,
    device: crate::Device,
) -> Result<EncodedMap, RenderError> {
    if request.size == 0 || request.size > MAX_MAP_SIZE {
        return Err(RenderError::Size(request.size));
    }
    let synth = swatch_gpu::engines::maps_at(
        crate::engine::preference(device),
        material,
        request.size as usize,
        images,
    )?;
    let bytes = match request.map {
        MapChoice::Map(kind) => {
            MapSet::new(material, &synth).encode(kind, request.format, request.normal)?
        }
        MapChoice::Render => {
            let image = render(&synth, material.height_scale, material.light_scale);
            match request.format {
                MapFormat::Png => export::png_rgb8(&image)?,
                MapFormat::Png16 => export::png_rgb16(&image)?,
                MapFormat::Exr => export::exr_rgb32(&image)?,
            }
        }
    };
    Ok(EncodedMap {
        etag: strong_etag(&bytes),
        content_type: content_type(request.format),
        bytes,
    })
}

/// The user images a material's metadata lists (`"pattern_images": [{"sha256", "object_key"}]`,
/// as capture workers write it); malformed entries are skipped.
pub fn pattern_image_refs(metadata: &Value) -> Vec<PatternImageRef> {
    metadata
        .get("pattern_images")
        .and_then(Value::as_array)
        .map(|list| {
            list.iter()
                .filter_map(|v| serde_json::from_value::<PatternImageRef>(v.clone()).ok())
                .collect()
        })
        .unwrap_or_default()
}

/// Why the user images of a pattern list could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum PatternImageError {
    /// A spec refers to an image that no reference provides.
    #[error("pattern image sha256={0} was not uploaded")]
    Missing(String),
    /// The stored file's hash is not the one it is referred to by.
    #[error("pattern image {key} does not have sha256 {sha256}")]
    HashMismatch {
        /// The expected hash.
        sha256: String,
        /// The object read.
        key: String,
    },
    /// Object storage failed.
    #[error("pattern image {key}: {source}")]
    Storage {
        /// The object.
        key: String,
        /// Why.
        source: ObjectError,
    },
    /// The file is not a usable grayscale image.
    #[error("pattern image sha256={sha256}: {source}")]
    Decode {
        /// Its hash.
        sha256: String,
        /// Why.
        source: PatternError,
    },
}

impl PatternImageError {
    /// True when retrying cannot help (a missing, mismatched or undecodable image); false
    /// for a storage backend failure.
    pub fn is_permanent(&self) -> bool {
        match self {
            PatternImageError::Storage { source, .. } => matches!(
                source,
                ObjectError::NotFound(_)
                    | ObjectError::InvalidKey { .. }
                    | ObjectError::TooLarge { .. }
            ),
            _ => true,
        }
    }
}

/// Fetches and decodes the user images `specs` refer to, using `refs` to find their objects;
/// each file is checked against its SHA-256. Decoding runs on a blocking thread.
pub async fn fetch_pattern_images(
    storage: &ObjectStorage,
    specs: &[PatternSpec],
    refs: &[PatternImageRef],
) -> Result<ImageInputs, PatternImageError> {
    let mut images = ImageInputs::new();
    let mut seen = HashSet::new();
    for spec in specs {
        let PatternSpec::Image { sha256 } = spec else {
            continue;
        };
        if !seen.insert(*sha256) {
            continue;
        }
        let want = patterns::hex(sha256);
        let r = refs
            .iter()
            .find(|r| r.sha256.eq_ignore_ascii_case(&want))
            .ok_or_else(|| PatternImageError::Missing(want.clone()))?;
        let bytes = storage
            .get_bounded(&r.object_key, MAX_PATTERN_IMAGE_BYTES)
            .await
            .map_err(|source| PatternImageError::Storage {
                key: r.object_key.clone(),
                source,
            })?;
        if patterns::sha256(&bytes) != *sha256 {
            return Err(PatternImageError::HashMismatch {
                sha256: want,
                key: r.object_key.clone(),
            });
        }
        let decoded = tokio::task::spawn_blocking(move || patterns::decode_gray(&bytes))
            .await
            .map_err(|e| PatternImageError::Decode {
                sha256: want.clone(),
                source: PatternError::Decode(format!("decoder task failed: {e}")),
            })?
            .map_err(|source| PatternImageError::Decode {
                sha256: want.clone(),
                source,
            })?;
        images.insert(*sha256, decoded);
    }
    Ok(images)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Device;
    use swatch_core::Architecture;
    use swatch_core::patterns::{MaterialClass, class_defaults};

    fn material() -> Material {
        let arch = Architecture::default();
        Material {
            arch,
            r0: 64,
            weights: swatch_core::prior::init_weights(&arch, 3),
            height_scale: 10.0,
            light_scale: 1.0,
            patterns: class_defaults(MaterialClass::Stone, 3),
        }
    }

    #[test]
    fn api_names_parse_and_junk_is_refused() {
        let r = MapRequest::parse("normal", 512, "png16", "dx").unwrap();
        assert_eq!(r.map, MapChoice::Map(MapKind::Normal));
        assert_eq!(r.format, MapFormat::Png16);
        assert_eq!(r.normal, NormalConvention::DirectX);
        assert!(matches!(
            MapRequest::parse("specular", 8, "png", "gl"),
            Err(RenderError::UnknownMap(_))
        ));
        assert!(matches!(
            MapRequest::parse("albedo", 8, "jpg", "gl"),
            Err(RenderError::UnknownFormat(_))
        ));
        assert!(matches!(
            MapRequest::parse("albedo", 8, "png", "up"),
            Err(RenderError::UnknownNormal(_))
        ));
        for size in [0, MAX_MAP_SIZE + 1] {
            assert!(matches!(
                MapRequest::parse("albedo", size, "png", "gl"),
                Err(RenderError::Size(_))
            ));
        }
    }

    #[test]
    fn a_rendered_map_decodes_at_the_asked_size_with_its_hash_as_etag() {
        let m = material();
        for (map, format) in [("albedo", "png"), ("height", "png16"), ("render", "png")] {
            let req = MapRequest::parse(map, 40, format, "gl").unwrap();
            let out = render_map(&m, &ImageInputs::new(), &req, Device::Cpu).unwrap();
            assert_eq!(out.content_type, "image/png");
            assert_eq!(out.etag, strong_etag(&out.bytes));
            assert_eq!(out.etag.len(), 64);
            let img = image::load_from_memory(&out.bytes).unwrap();
            assert_eq!((img.width(), img.height()), (40, 40), "{map}");
        }
        let exr = render_map(
            &m,
            &ImageInputs::new(),
            &MapRequest::parse("normal", 16, "exr", "gl").unwrap(),
            Device::Cpu,
        )
        .unwrap();
        assert_eq!(exr.content_type, "image/x-exr");
        assert_eq!(&exr.bytes[..4], &[0x76, 0x2f, 0x31, 0x01]);
    }

    #[test]
    fn a_material_whose_image_is_missing_fails_with_an_error() {
        let mut m = material();
        m.patterns[0] = PatternSpec::Image { sha256: [7; 32] };
        let req = MapRequest::parse("albedo", 16, "png", "gl").unwrap();
        assert!(matches!(
            render_map(&m, &ImageInputs::new(), &req, Device::Cpu),
            Err(RenderError::Maps(_))
        ));
    }

    #[test]
    fn image_refs_are_read_from_metadata_and_malformed_ones_skipped() {
        let meta = serde_json::json!({"pattern_images": [
            {"sha256": "ab", "object_key": "k/1"},
            {"sha256": 5},
            "junk"
        ]});
        let refs = pattern_image_refs(&meta);
        assert_eq!(refs.len(), 1);
        assert_eq!(refs[0].object_key, "k/1");
        assert!(pattern_image_refs(&serde_json::json!({})).is_empty());
    }

    #[tokio::test]
    async fn pattern_images_are_fetched_by_hash_and_checked() {
        let storage = ObjectStorage::open("memory://").unwrap();
        let png = export::png_gray8(&[0.0, 0.5, 1.0, 0.25], 2, 2).unwrap();
        let sha = patterns::sha256(&png);
        storage.put("img/a.png", png.clone()).await.unwrap();
        storage
            .put("img/wrong.png", b"other".to_vec())
            .await
            .unwrap();
        let specs = vec![
            PatternSpec::Image { sha256: sha },
            PatternSpec::Image { sha256: sha },
        ];
        let good = [PatternImageRef {
            sha256: patterns::hex(&sha),
            object_key: "img/a.png".into(),
        }];
        let images = fetch_pattern_images(&storage, &specs, &good).await.unwrap();
        assert_eq!(images[&sha].width, 2);
        let wrong = [PatternImageRef {
            sha256: patterns::hex(&sha),
            object_key: "img/wrong.png".into(),
        }];
        assert!(matches!(
            fetch_pattern_images(&storage, &specs, &wrong).await,
            Err(PatternImageError::HashMismatch { .. })
        ));
        assert!(matches!(
            fetch_pattern_images(&storage, &specs, &[]).await,
            Err(PatternImageError::Missing(_))
        ));
    }
}
