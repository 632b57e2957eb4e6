//! The route table: one list of (method, path, handler) that both the router and the OpenAPI
//! agreement test read, so the two cannot drift apart. One module per resource.

pub mod captures;
pub mod health;
pub mod materials;
pub mod metrics;
pub mod patterns;
pub mod web;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::handler::Handler;
use axum::http::StatusCode;
use axum::routing::{MethodFilter, MethodRouter, on};
use tower_http::timeout::TimeoutLayer;

use crate::problem::Problem;
use crate::state::AppState;

/// The HTTP methods the API uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Verb {
    /// GET (HEAD is answered by the same handler).
    Get,
    /// POST.
    Post,
    /// DELETE.
    Delete,
}

impl Verb {
    /// The lower-case name OpenAPI uses for the operation.
    pub fn openapi_name(self) -> &'static str {
        match self {
            Verb::Get => "get",
            Verb::Post => "post",
            Verb::Delete => "delete",
        }
    }

    fn filter(self) -> MethodFilter {
        match self {
            Verb::Get => MethodFilter::GET,
            Verb::Post => MethodFilter::POST,
            Verb::Delete => MethodFilter::DELETE,
        }
    }
}

/// One endpoint.
pub struct Route {
    /// Its method.
    pub verb: Verb,
    /// Its path in axum (and OpenAPI) syntax: `/v1/captures/{id}`.
    pub path: &'static str,
    /// Long-lived (server-sent events): exempt from the request timeout.
    pub streaming: bool,
    /// The request body bound.
    pub body: BodyLimit,
    handler: MethodRouter<AppState>,
}

/// Which bound applies to a request body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyLimit {
    /// No body expected: axum's default bound.
    Default,
    /// A capture upload: [`crate::config::Limits::max_upload_bytes`].
    Upload,
    /// A material blob: [`crate::config::Limits::max_blob_bytes`].
    Blob,
}

fn route<H, T>(verb: Verb, path: &'static str, handler: H) -> Route
where
    H: Handler<T, AppState>,
    T: 'static,
{
    Route {
        verb,
        path,
        streaming: false,
        body: BodyLimit::Default,
        handler: on(verb.filter(), handler),
    }
}

fn streaming(mut r: Route) -> Route {
    r.streaming = true;
    r
}

fn body(mut r: Route, limit: BodyLimit) -> Route {
    r.body = limit;
    r
}

/// Every endpoint of the API.
pub fn table() -> Vec<Route> {
    use Verb::{Delete, Get, Post};
    vec![
        body(
            route(Post, "/v1/captures", captures::post::submit),
            BodyLimit::Upload,
        ),
        route(Get, "/v1/captures/{id}", captures::get::show),
        route(Delete, "/v1/captures/{id}", captures::delete::cancel),
        streaming(route(
            Get,
            "/v1/captures/{id}/events",
            captures::events::stream,
        )),
        body(
            route(Post, "/v1/materials", materials::post::import),
            BodyLimit::Blob,
        ),
        route(Get, "/v1/materials/{id}", materials::get::show),
        route(Get, "/v1/materials/{id}/blob", materials::blob::download),
        route(Get, "/v1/materials/{id}/history", materials::history::show),
        route(
            Get,
            "/v1/materials/{id}/children",
            materials::children::list,
        ),
        body(
            route(Post, "/v1/materials/{id}/edits", materials::edits::submit),
            BodyLimit::Upload,
        ),
        route(Get, "/v1/materials/{id}/export", materials::export::export),
        route(Get, "/v1/materials/{id}/maps/{map}", materials::maps::map),
        route(Get, "/v1/materials/{id}/render", materials::maps::render),
        route(Get, "/v1/patterns", patterns::list::catalogue),
        route(
            Get,
            "/v1/patterns/{kind}/preview",
            patterns::preview::preview,
        ),
        route(Get, "/healthz", health::healthz),
        route(Get, "/readyz", health::readyz),
        route(Get, "/metrics", metrics::metrics),
    ]
}

/// (method, path) of every endpoint, for the OpenAPI agreement test.
pub fn endpoints() -> Vec<(Verb, &'static str)> {
    table().iter().map(|r| (r.verb, r.path)).collect()
}

/// The router of every endpoint, each but the streaming ones under the request timeout
/// (answered 503 when it runs out), the static pages ([`web`]), and a problem+json 404 for
/// unknown paths.
pub fn router(state: AppState) -> Router {
    let timeout = state.limits.request_timeout;
    let mut router = Router::new();
    for r in table() {
        let handler = match r.body {
            BodyLimit::Default => r.handler,
            BodyLimit::Upload => r
                .handler
                .layer(DefaultBodyLimit::max(state.limits.upload_body_bytes())),
            BodyLimit::Blob => r
                .handler
                .layer(DefaultBodyLimit::max(state.limits.blob_body_bytes())),
        };
        let handler = if r.streaming {
            handler
        } else {
            handler.layer(TimeoutLayer::with_status_code(
                StatusCode::SERVICE_UNAVAILABLE,
                timeout,
            ))
        };
        router = router.route(r.path, handler);
    }
    router
        .merge(web::router())
        .fallback(not_found)
        .with_state(state)
}

async fn not_found() -> Problem {
    Problem::not_found("no such endpoint")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_endpoint_is_listed_once() {
        let all = endpoints();
        let unique: HashSet<_> = all.iter().collect();
        assert_eq!(unique.len(), all.len());
    }

    #[test]
    fn only_the_event_stream_escapes_the_timeout() {
        let streaming: Vec<_> = table()
            .into_iter()
            .filter(|r| r.streaming)
            .map(|r| r.path)
            .collect();
        assert_eq!(streaming, vec!["/v1/captures/{id}/events"]);
    }
}
