//! Layers around every route: request ids (`x-request-id`, made if absent, echoed back) on the
//! request's tracing span, panics caught as 500s, request metrics by matched route, the
//! problem+json rewrite of bare error answers (axum's rejections, 405s, timeouts), and, outside
//! everything, CORS for the configured origins (so error answers carry it too).

use std::time::Instant;

use axum::Router;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use tower::ServiceBuilder;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::TraceLayer;

use crate::problem::{PROBLEM_CONTENT_TYPE, Problem};
use crate::state::AppState;

/// The request-id header.
pub const REQUEST_ID: &str = "x-request-id";

/// `Retry-After` of a request that ran out of time.
const TIMEOUT_RETRY_AFTER_SECS: u64 = 5;

/// Largest error body read back when rewriting it as a problem.
const MAX_REWRITTEN_BODY: usize = 4096;

/// Wraps `router` in the common layers.
pub fn wrap(router: Router, state: AppState) -> Router {
    let header_name = header::HeaderName::from_static(REQUEST_ID);
    let cors = crate::cors::layer(&state.limits.cors_origins);
    let router = router
        .layer(middleware::from_fn(problem_fallback))
        .layer(middleware::from_fn_with_state(state, track))
        .layer(
            ServiceBuilder::new()
                .layer(SetRequestIdLayer::new(header_name.clone(), MakeRequestUuid))
                .layer(TraceLayer::new_for_http().make_span_with(|req: &Request| {
                    let id = req
                        .headers()
                        .get(REQUEST_ID)
                        .and_then(|v| v.to_str().ok())
                        .unwrap_or("-");
                    tracing::info_span!(
                        "request",
                        method = %req.method(),
                        path = %req.uri().path(),
                        request_id = %id,
                    )
                }))
                .layer(PropagateRequestIdLayer::new(header_name))
                .layer(CatchPanicLayer::custom(|_| {
                    Problem::internal(&"a handler panicked").into_response()
                })),
        );
    match cors {
        Some(cors) => router.layer(cors),
        None => router,
    }
}

/// Counts the request under its route template (not the raw path, which would explode the
/// label set).
async fn track(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let method = req.method().as_str().to_owned();
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or_else(|| "unmatched".to_owned(), |p| p.as_str().to_owned());
    let started = Instant::now();
    let response = next.run(req).await;
    state.metrics.observe_request(
        &method,
        &route,
        response.status().as_u16(),
        started.elapsed().as_secs_f64(),
    );
    response
}

/// Rewrites error answers that are not problem+json (axum's text rejections, empty 405s and
/// timeouts) as problems, keeping their status and headers.
async fn problem_fallback(req: Request, next: Next) -> Response {
    let response = next.run(req).await;
    let status = response.status();
    let is_problem = response
        .headers()
        .get(header::CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes().starts_with(PROBLEM_CONTENT_TYPE.as_bytes()));
    if !(status.is_client_error() || status.is_server_error()) || is_problem {
        return response;
    }
    let (mut parts, body) = response.into_parts();
    let text = axum::body::to_bytes(body, MAX_REWRITTEN_BODY)
        .await
        .ok()
        .and_then(|b| String::from_utf8(b.to_vec()).ok())
        .map(|s| s.trim().to_owned())
        .filter(|s| !s.is_empty());
    let detail = text.unwrap_or_else(|| match status.as_u16() {
        503 => "the request took too long or the server is overloaded; retry later".into(),
        405 => "this method is not allowed on this resource".into(),
        _ => status.canonical_reason().unwrap_or("error").to_owned(),
    });
    let (_, body) = Problem::plain(status, detail).into_response().into_parts();
    parts.headers.remove(header::CONTENT_LENGTH);
    // A timed-out request's work goes on (renders are cached when done): say when to retry.
    if status == StatusCode::SERVICE_UNAVAILABLE && !parts.headers.contains_key(header::RETRY_AFTER)
    {
        parts.headers.insert(
            header::RETRY_AFTER,
            HeaderValue::from(TIMEOUT_RETRY_AFTER_SECS),
        );
    }
    parts.headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(PROBLEM_CONTENT_TYPE),
    );
    Response::from_parts(parts, body)
}
