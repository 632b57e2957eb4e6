//! The user images a material's patterns refer to: where its metadata says they are stored,
//! and fetching them back, each checked against the SHA-256 the blob names it by. The server
//! (maps drawn in the request) and the worker (captures and render jobs) both load them here.

use std::collections::HashSet;

use serde_json::Value;
use swatch_core::limits::MAX_PHOTO_BYTES;
use swatch_core::patterns::{self, ImageInputs, PatternError, PatternSpec};

use crate::{ObjectError, ObjectStorage, PatternImageRef};

/// Largest user image file read back from storage (the upload limit).
pub const MAX_PATTERN_IMAGE_BYTES: u64 = MAX_PHOTO_BYTES as u64;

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

/// Reads and decodes the user images a stored material uses, found through its `metadata`.
pub async fn load_material_images(
    storage: &ObjectStorage,
    metadata: &Value,
    specs: &[PatternSpec],
) -> Result<ImageInputs, PatternImageError> {
    fetch_pattern_images(storage, specs, &pattern_image_refs(metadata)).await
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let png = swatch_core::export::png_gray8(&[0.0, 0.5, 1.0, 0.25], 2, 2).unwrap();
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
        let meta = serde_json::json!({"pattern_images": good});
        let again = load_material_images(&storage, &meta, &specs).await.unwrap();
        assert_eq!(again, images);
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
