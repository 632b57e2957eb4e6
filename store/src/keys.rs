//! Object-key conventions shared by the API and the workers, so that either side finds what the
//! other wrote: uploads are content-addressed per tenant, renders live under their material.

use crate::{MaterialId, TenantId};

/// Where an uploaded capture photo is kept: by tenant and the hex SHA-256 of its bytes.
pub fn photo_key(tenant: TenantId, sha256_hex: &str) -> String {
    format!("photos/{tenant}/{sha256_hex}")
}

/// Where an edit's uploaded guide image is kept: by tenant and the hex SHA-256 of its bytes.
pub fn guide_key(tenant: TenantId, sha256_hex: &str) -> String {
    format!("guides/{tenant}/{sha256_hex}")
}

/// Where a user pattern image is kept: by tenant and the hex SHA-256 the material blob records.
pub fn pattern_image_key(tenant: TenantId, sha256_hex: &str) -> String {
    format!("pattern-images/{tenant}/{sha256_hex}")
}

/// Where a cached render (one map variant) of a material is kept.
pub fn render_key(material: MaterialId, variant: &str) -> String {
    format!("renders/{material}/{variant}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate_object_key;

    #[test]
    fn conventional_keys_are_valid_object_keys_and_distinct_per_tenant() {
        let (a, b) = (TenantId::new(), TenantId::new());
        let sha = "ab".repeat(32);
        for key in [
            photo_key(a, &sha),
            guide_key(a, &sha),
            pattern_image_key(a, &sha),
            render_key(MaterialId::new(), "albedo-512-png"),
        ] {
            assert!(validate_object_key(&key).is_ok(), "{key}");
        }
        assert_ne!(pattern_image_key(a, &sha), pattern_image_key(b, &sha));
        assert_ne!(photo_key(a, &sha), pattern_image_key(a, &sha));
        assert_ne!(guide_key(a, &sha), photo_key(a, &sha));
        assert_ne!(guide_key(a, &sha), guide_key(b, &sha));
    }
}
