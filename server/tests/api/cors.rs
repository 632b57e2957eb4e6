//! Browser access: preflights and actual requests from allowed and other origins.

use reqwest::StatusCode;
use swatch_server::Limits;

use crate::helpers::{spawn_app, spawn_app_with};

const PAGE: &str = "http://app.test:5173";

fn with_cors() -> Limits {
    Limits {
        cors_origins: vec![PAGE.to_owned()],
        ..Limits::default()
    }
}

fn header(r: &reqwest::Response, name: &str) -> Option<String> {
    r.headers()
        .get(name)
        .and_then(|v| v.to_str().ok())
        .map(str::to_ascii_lowercase)
}

#[tokio::test]
async fn a_preflight_from_an_allowed_origin_is_answered_with_what_it_asked_for() {
    let app = spawn_app_with(Default::default(), with_cors()).await;
    let r = app
        .client
        .request(
            reqwest::Method::OPTIONS,
            format!("{}/v1/captures", app.base),
        )
        .header("origin", PAGE)
        .header("access-control-request-method", "POST")
        .header(
            "access-control-request-headers",
            "authorization, idempotency-key, content-type",
        )
        .send()
        .await
        .unwrap();
    assert!(r.status().is_success(), "{}", r.status());
    assert_eq!(
        header(&r, "access-control-allow-origin").as_deref(),
        Some(PAGE)
    );
    let methods = header(&r, "access-control-allow-methods").unwrap_or_default();
    assert!(
        methods.contains("post") && methods.contains("delete"),
        "{methods}"
    );
    let headers = header(&r, "access-control-allow-headers").unwrap_or_default();
    for h in [
        "authorization",
        "idempotency-key",
        "content-type",
        "if-none-match",
    ] {
        assert!(headers.contains(h), "{h} not in {headers}");
    }
}

#[tokio::test]
async fn an_actual_request_exposes_the_headers_a_page_needs_and_other_origins_get_none() {
    let app = spawn_app_with(Default::default(), with_cors()).await;
    let r = app
        .get("/v1/patterns")
        .header("origin", PAGE)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert_eq!(
        header(&r, "access-control-allow-origin").as_deref(),
        Some(PAGE)
    );
    let exposed = header(&r, "access-control-expose-headers").unwrap_or_default();
    for h in [
        "location",
        "etag",
        "retry-after",
        "idempotency-key",
        "idempotent-replayed",
        "x-request-id",
    ] {
        assert!(exposed.contains(h), "{h} not in {exposed}");
    }
    // Errors carry it too, so a page can read the problem.
    let r = app
        .get_anonymous("/v1/patterns")
        .header("origin", PAGE)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::UNAUTHORIZED);
    assert_eq!(
        header(&r, "access-control-allow-origin").as_deref(),
        Some(PAGE)
    );
    // Another origin is not allowed.
    let r = app
        .get("/v1/patterns")
        .header("origin", "https://evil.test")
        .send()
        .await
        .unwrap();
    assert!(header(&r, "access-control-allow-origin").is_none());
}

#[tokio::test]
async fn without_configured_origins_there_are_no_cors_headers() {
    let app = spawn_app().await;
    let r = app
        .get("/v1/patterns")
        .header("origin", PAGE)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert!(header(&r, "access-control-allow-origin").is_none());
}
