//! Browser access from other origins: the origins allowed (none by default), preflights
//! answered, and the response headers a page may read (`Location`, `ETag`, `Retry-After`, the
//! idempotency and request-id headers).

use axum::http::{HeaderName, HeaderValue, Method, header};
use tower_http::cors::{AllowOrigin, CorsLayer};

use crate::middleware::REQUEST_ID;
use crate::routes::captures::post::REPLAYED_HEADER;

/// How long a browser may cache a preflight answer.
const PREFLIGHT_MAX_AGE: std::time::Duration = std::time::Duration::from_secs(600);

/// An allowed origin that is not `*` or `scheme://host[:port]`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("CORS origin {0:?} must be `*` or scheme://host[:port] with no path")]
pub struct BadOrigin(pub String);

/// Checks the configured origins: `*` (any origin), or exact `http(s)://host[:port]` values.
pub fn parse_origins(list: &[String]) -> Result<Vec<String>, BadOrigin> {
    let mut out = Vec::new();
    for raw in list.iter().flat_map(|s| s.split(',')) {
        let o = raw.trim().trim_end_matches('/');
        if o.is_empty() {
            continue;
        }
        let ok = o == "*"
            || o.split_once("://").is_some_and(|(scheme, rest)| {
                matches!(scheme, "http" | "https")
                    && !rest.is_empty()
                    && !rest.contains(['/', '?', '#', ' ', '@'])
            });
        if !ok || HeaderValue::from_str(o).is_err() {
            return Err(BadOrigin(o.chars().take(64).collect()));
        }
        out.push(o.to_owned());
    }
    Ok(out)
}

/// The CORS layer for `origins` (already checked by [`parse_origins`]); `None` when empty.
pub fn layer(origins: &[String]) -> Option<CorsLayer> {
    if origins.is_empty() {
        return None;
    }
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(origins.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
    };
    let idempotency = HeaderName::from_static("idempotency-key");
    Some(
        CorsLayer::new()
            .allow_origin(allow)
            .allow_methods([Method::GET, Method::POST, Method::DELETE, Method::HEAD])
            .allow_headers([
                header::AUTHORIZATION,
                header::CONTENT_TYPE,
                header::IF_NONE_MATCH,
                idempotency.clone(),
                HeaderName::from_static(REQUEST_ID),
            ])
            .expose_headers([
                header::LOCATION,
                header::ETAG,
                header::RETRY_AFTER,
                idempotency,
                HeaderName::from_static(REPLAYED_HEADER),
                HeaderName::from_static(REQUEST_ID),
            ])
            .max_age(PREFLIGHT_MAX_AGE),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn origins_are_exact_and_comma_lists_split() {
        assert_eq!(
            parse_origins(&strings(&[
                "https://app.example.com/, http://localhost:5173"
            ])),
            Ok(strings(&[
                "https://app.example.com",
                "http://localhost:5173"
            ]))
        );
        assert_eq!(parse_origins(&strings(&["*"])), Ok(strings(&["*"])));
        assert_eq!(parse_origins(&[]), Ok(Vec::new()));
        for bad in [
            "example.com",
            "ftp://x",
            "https://x/path",
            "https://",
            "https://a b",
        ] {
            assert!(parse_origins(&strings(&[bad])).is_err(), "{bad}");
        }
        assert!(layer(&[]).is_none());
    }
}
