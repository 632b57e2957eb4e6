//! Strong ETags (quoted hex SHA-256 of the bytes), `If-None-Match`, and the headers of
//! immutable responses: maps and renders of a material never change, so clients and caches may
//! keep them for a year.

use axum::body::Body;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
pub use swatch_core::maps::strong_etag;

/// `Cache-Control` of maps, renders and previews: the bytes at a URL never change.
pub const IMMUTABLE: &str = "public, max-age=31536000, immutable";
/// `Cache-Control` of a material's own blob: as immutable, but for the tenant only.
pub const PRIVATE_IMMUTABLE: &str = "private, max-age=31536000, immutable";

/// True when `If-None-Match` lists `etag` (or is `*`): the client has these bytes. The
/// comparison is the weak one RFC 9110 prescribes for this header.
pub fn not_modified(headers: &HeaderMap, etag: &str) -> bool {
    headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .map(str::trim)
        .any(|tag| {
            tag == "*" || {
                let tag = tag.strip_prefix("W/").unwrap_or(tag);
                tag.strip_prefix('"')
                    .and_then(|t| t.strip_suffix('"'))
                    .is_some_and(|t| t == etag)
            }
        })
}

/// The validator and caching headers shared by 200 and 304 answers.
fn cache_headers(etag: &str, cache_control: &'static str) -> HeaderMap {
    let mut h = HeaderMap::new();
    if let Ok(v) = HeaderValue::from_str(&format!("\"{etag}\"")) {
        h.insert(header::ETAG, v);
    }
    h.insert(
        header::CACHE_CONTROL,
        HeaderValue::from_static(cache_control),
    );
    h
}

/// 304 when the request's `If-None-Match` matches, else 200 with the bytes; both with
/// `ETag` and `Cache-Control`.
pub fn cached_bytes(
    request: &HeaderMap,
    bytes: Vec<u8>,
    content_type: &str,
    etag: &str,
    cache_control: &'static str,
) -> Response {
    let mut headers = cache_headers(etag, cache_control);
    if not_modified(request, etag) {
        return (StatusCode::NOT_MODIFIED, headers).into_response();
    }
    if let Ok(v) = HeaderValue::from_str(content_type) {
        headers.insert(header::CONTENT_TYPE, v);
    }
    (StatusCode::OK, headers, Body::from(bytes)).into_response()
}

/// A 304 without reading the bytes (the cache index knows the ETag).
pub fn not_modified_response(etag: &str, cache_control: &'static str) -> Response {
    (StatusCode::NOT_MODIFIED, cache_headers(etag, cache_control)).into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(value: &str) -> HeaderMap {
        let mut h = HeaderMap::new();
        h.insert(header::IF_NONE_MATCH, HeaderValue::from_str(value).unwrap());
        h
    }

    #[test]
    fn matching_lists_weak_tags_and_stars_are_not_modified() {
        assert!(not_modified(&with("\"abc\""), "abc"));
        assert!(not_modified(&with("\"x\", \"abc\""), "abc"));
        assert!(not_modified(&with("W/\"abc\""), "abc"));
        assert!(not_modified(&with("*"), "abc"));
        assert!(!not_modified(&with("\"abd\""), "abc"));
        assert!(
            !not_modified(&with("abc"), "abc"),
            "unquoted tags are malformed"
        );
        assert!(!not_modified(&HeaderMap::new(), "abc"));
    }

    #[test]
    fn a_match_answers_304_with_the_etag_and_no_body_type() {
        let r = cached_bytes(&with("\"e\""), vec![1, 2], "image/png", "e", IMMUTABLE);
        assert_eq!(r.status(), StatusCode::NOT_MODIFIED);
        assert_eq!(r.headers()[header::ETAG], "\"e\"");
        assert!(!r.headers().contains_key(header::CONTENT_TYPE));
        let ok = cached_bytes(&HeaderMap::new(), vec![1, 2], "image/png", "e", IMMUTABLE);
        assert_eq!(ok.status(), StatusCode::OK);
        assert_eq!(ok.headers()[header::CACHE_CONTROL], IMMUTABLE);
    }

    #[test]
    fn etags_are_hex_sha256() {
        assert_eq!(strong_etag(b"").len(), 64);
        assert_ne!(strong_etag(b"a"), strong_etag(b"b"));
    }
}
