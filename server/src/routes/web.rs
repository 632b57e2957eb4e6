//! The web client at `/`, the API reference at `/docs`, and the contract at `/openapi.yaml`:
//! static files compiled into the binary (`web/dist`, committed prebuilt by
//! `scripts/build_web.sh`), so a server needs neither Node nor a CDN. They are not API
//! routes (no key, not in `openapi.yaml`); each is served with a strong ETag and `no-cache`, so
//! browsers revalidate the fixed file names after an upgrade.

use std::collections::HashMap;
use std::sync::OnceLock;

use axum::Router;
use axum::extract::Path;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use include_dir::{Dir, include_dir};
use swatch_core::maps::strong_etag;

use crate::http_cache::cached_bytes;
use crate::problem::Problem;

/// The built web client.
static DIST: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/../web/dist");

/// The API contract, as committed.
pub const OPENAPI_YAML: &str = include_str!("../../../openapi.yaml");

/// Revalidate every time: the names are fixed, the ETag tells a new build.
const REVALIDATE: &str = "no-cache";

/// The paths this module serves besides `/assets/...`.
pub const PAGES: [&str; 3] = ["/", "/docs", "/openapi.yaml"];

/// The router of the static pages.
pub fn router<S: Clone + Send + Sync + 'static>() -> Router<S> {
    Router::new()
        .route(
            "/",
            get(|h: HeaderMap| async move { file("index.html", &h) }),
        )
        .route(
            "/docs",
            get(|h: HeaderMap| async move { file("docs.html", &h) }),
        )
        .route(
            "/openapi.yaml",
            get(|h: HeaderMap| async move {
                serve(
                    OPENAPI_YAML.as_bytes(),
                    "application/yaml",
                    etag("openapi.yaml"),
                    &h,
                )
            }),
        )
        .route(
            "/assets/{*path}",
            get(|Path(path): Path<String>, h: HeaderMap| async move {
                file(&format!("assets/{path}"), &h)
            }),
        )
}

/// One file of the bundle, or 404.
fn file(path: &str, headers: &HeaderMap) -> Response {
    match DIST.get_file(path) {
        Some(f) => serve(f.contents(), content_type(path), etag(path), headers),
        None => Problem::not_found(format!(
            "no file {}",
            path.chars().take(128).collect::<String>()
        ))
        .into_response(),
    }
}

fn serve(bytes: &'static [u8], content_type: &str, etag: &str, headers: &HeaderMap) -> Response {
    let mut r = cached_bytes(headers, bytes.to_vec(), content_type, etag, REVALIDATE);
    // The pages hold scripts: no sniffing, and no framing by other sites.
    let h = r.headers_mut();
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    h.insert(header::X_FRAME_OPTIONS, HeaderValue::from_static("DENY"));
    r
}

/// The strong ETag of a file, computed once.
fn etag(path: &str) -> &'static str {
    static TAGS: OnceLock<HashMap<String, String>> = OnceLock::new();
    let tags = TAGS.get_or_init(|| {
        let mut m: HashMap<String, String> = HashMap::new();
        fn walk(d: &Dir<'static>, m: &mut HashMap<String, String>) {
            for f in d.files() {
                m.insert(
                    f.path().to_string_lossy().into_owned(),
                    strong_etag(f.contents()),
                );
            }
            for sub in d.dirs() {
                walk(sub, m);
            }
        }
        walk(&DIST, &mut m);
        m.insert("openapi.yaml".into(), strong_etag(OPENAPI_YAML.as_bytes()));
        m
    });
    tags.get(path).map(String::as_str).unwrap_or("\"0\"")
}

/// The content type of a bundled file, by extension.
fn content_type(path: &str) -> &'static str {
    match path.rsplit_once('.').map(|(_, e)| e) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("json" | "map") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("woff2") => "font/woff2",
        Some("txt") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundle_holds_the_app_and_the_docs_page() {
        for f in ["index.html", "docs.html"] {
            assert!(DIST.get_file(f).is_some(), "{f} in web/dist");
        }
        assert!(
            DIST.get_file("assets/app.js").is_some(),
            "the app's script in web/dist/assets"
        );
        assert!(OPENAPI_YAML.starts_with("openapi: 3.1"));
        assert_eq!(
            content_type("assets/app.js"),
            "text/javascript; charset=utf-8"
        );
        assert_ne!(etag("index.html"), etag("docs.html"));
    }
}
