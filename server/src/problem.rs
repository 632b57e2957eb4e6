//! RFC 9457 problem details: every error the API answers is `application/problem+json` with
//! `type`, `title`, `status` and `detail`. Handlers keep their own error enums and turn them
//! into a [`Problem`]; [`problem_response!`] gives each enum its `IntoResponse`.

use std::borrow::Cow;
use std::fmt::Display;

use axum::Json;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use swatch_store::{QueueScope, StoreError};

/// The media type of every error body.
pub const PROBLEM_CONTENT_TYPE: &str = "application/problem+json";

/// Where the problem types of this API are named (`urn:swatch:problem:<slug>`).
pub const TYPE_PREFIX: &str = "urn:swatch:problem:";

/// Seconds a client is asked to wait when the queue is full or the database is busy.
pub const BUSY_RETRY_AFTER_SECS: u64 = 10;

/// The JSON body of a problem, as sent and as clients (and tests) read it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProblemBody {
    /// A URI naming the kind of problem (`about:blank` for plain HTTP statuses).
    #[serde(rename = "type")]
    pub kind: String,
    /// A short summary of the kind, the same for every occurrence.
    pub title: String,
    /// The HTTP status code.
    pub status: u16,
    /// What went wrong this time, for a human.
    pub detail: String,
}

/// An error response under construction.
#[derive(Debug, Clone)]
pub struct Problem {
    status: StatusCode,
    kind: Cow<'static, str>,
    title: Cow<'static, str>,
    detail: String,
    retry_after: Option<u64>,
    www_authenticate: Option<&'static str>,
}

impl Problem {
    /// A problem of this API's own kind `slug` (`urn:swatch:problem:<slug>`).
    pub fn new(
        status: StatusCode,
        slug: &'static str,
        title: &'static str,
        detail: impl Into<String>,
    ) -> Self {
        Self {
            status,
            kind: Cow::Owned(format!("{TYPE_PREFIX}{slug}")),
            title: Cow::Borrowed(title),
            detail: detail.into(),
            retry_after: None,
            www_authenticate: None,
        }
    }

    /// 404 `not-found`.
    pub fn not_found(detail: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_FOUND, "not-found", "Not found", detail)
    }

    /// 400 `malformed-request`: a body, header or query that cannot be parsed.
    pub fn malformed(detail: impl Into<String>) -> Self {
        Self::new(
            StatusCode::BAD_REQUEST,
            "malformed-request",
            "Malformed request",
            detail,
        )
    }

    /// 422 `invalid-parameters`: well-formed values outside what the API accepts.
    pub fn invalid_parameters(detail: impl Into<String>) -> Self {
        Self::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-parameters",
            "Invalid parameters",
            detail,
        )
    }

    /// A problem that means no more than its status (`type: about:blank`).
    pub fn plain(status: StatusCode, detail: impl Into<String>) -> Self {
        Self {
            status,
            kind: Cow::Borrowed("about:blank"),
            title: Cow::Borrowed(status.canonical_reason().unwrap_or("Error")),
            detail: detail.into(),
            retry_after: None,
            www_authenticate: None,
        }
    }

    /// An unexpected failure: logged in full, answered without internals.
    pub fn internal(err: &dyn Display) -> Self {
        tracing::error!(error = %err, "internal error");
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "Internal server error",
            "the server failed to handle the request; it has been logged",
        )
    }

    /// The database could not be reached or was too busy.
    pub fn unavailable(err: &dyn Display) -> Self {
        tracing::warn!(error = %err, "store unavailable");
        Self::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "unavailable",
            "Service unavailable",
            "the database is unavailable or busy; retry later",
        )
        .retry_after(BUSY_RETRY_AFTER_SECS)
    }

    /// The answer to a failed store call that the handler has no more specific answer for.
    pub fn store(err: &StoreError) -> Self {
        match err {
            StoreError::NotFound => Self::not_found("no such resource"),
            StoreError::QueueFull { scope, limit } => Self::queue_full(*scope, *limit),
            StoreError::Invalid(why) => Self::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid",
                "Invalid request",
                why.clone(),
            ),
            StoreError::BlobTooLarge { len, max } => Self::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "too-large",
                "Request too large",
                format!("material blob of {len} bytes exceeds {max} bytes"),
            ),
            e if e.is_unavailable() => Self::unavailable(e),
            e => Self::internal(e),
        }
    }

    /// 429 when the tenant's limit is hit (that tenant should slow down), 503 when the whole
    /// queue is full (the service is saturated); both with `Retry-After`.
    pub fn queue_full(scope: QueueScope, limit: u64) -> Self {
        match scope {
            QueueScope::Tenant => Self::new(
                StatusCode::TOO_MANY_REQUESTS,
                "queue-full",
                "Too many queued jobs",
                format!("this tenant already has {limit} queued or running jobs; retry later"),
            ),
            QueueScope::Global => Self::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "queue-full",
                "Queue full",
                format!("the queue holds its maximum of {limit} live jobs; retry later"),
            ),
        }
        .retry_after(BUSY_RETRY_AFTER_SECS)
    }

    /// Adds `Retry-After: secs`.
    pub fn retry_after(mut self, secs: u64) -> Self {
        self.retry_after = Some(secs);
        self
    }

    /// Adds a `WWW-Authenticate` challenge (401 answers).
    pub fn challenge(mut self, value: &'static str) -> Self {
        self.www_authenticate = Some(value);
        self
    }

    /// The status it will be sent with.
    pub fn status(&self) -> StatusCode {
        self.status
    }

    /// The body it will be sent with.
    pub fn body(&self) -> ProblemBody {
        ProblemBody {
            kind: self.kind.clone().into_owned(),
            title: self.title.clone().into_owned(),
            status: self.status.as_u16(),
            detail: self.detail.clone(),
        }
    }
}

impl IntoResponse for Problem {
    fn into_response(self) -> Response {
        let mut response = (self.status, Json(self.body())).into_response();
        let headers = response.headers_mut();
        headers.insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static(PROBLEM_CONTENT_TYPE),
        );
        if let Some(secs) = self.retry_after {
            headers.insert(header::RETRY_AFTER, HeaderValue::from(secs));
        }
        if let Some(challenge) = self.www_authenticate {
            headers.insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static(challenge),
            );
        }
        response
    }
}

/// Implements `IntoResponse` for handler error enums that have `fn problem(&self) -> Problem`.
#[macro_export]
macro_rules! problem_response {
    ($($t:ty),+ $(,)?) => {$(
        impl axum::response::IntoResponse for $t {
            fn into_response(self) -> axum::response::Response {
                self.problem().into_response()
            }
        }
    )+};
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tenant_limit_is_429_and_a_global_limit_is_503_both_with_retry_after() {
        let t = Problem::queue_full(QueueScope::Tenant, 5).into_response();
        assert_eq!(t.status(), StatusCode::TOO_MANY_REQUESTS);
        assert!(t.headers().contains_key(header::RETRY_AFTER));
        let g = Problem::queue_full(QueueScope::Global, 5).into_response();
        assert_eq!(g.status(), StatusCode::SERVICE_UNAVAILABLE);
        assert!(g.headers().contains_key(header::RETRY_AFTER));
    }

    #[test]
    fn problems_are_sent_as_problem_json_with_their_type() {
        let p = Problem::new(StatusCode::UNPROCESSABLE_ENTITY, "x", "X", "why");
        assert_eq!(p.body().kind, "urn:swatch:problem:x");
        assert_eq!(p.body().status, 422);
        let r = p.into_response();
        assert_eq!(r.headers()[header::CONTENT_TYPE], PROBLEM_CONTENT_TYPE);
    }

    #[test]
    fn plain_problems_use_about_blank_and_the_status_phrase() {
        let b = Problem::plain(StatusCode::METHOD_NOT_ALLOWED, "no").body();
        assert_eq!(b.kind, "about:blank");
        assert_eq!(b.title, "Method Not Allowed");
    }

    #[test]
    fn missing_rows_become_404() {
        assert_eq!(
            Problem::store(&StoreError::NotFound).status(),
            StatusCode::NOT_FOUND
        );
    }
}
