//! `Authorization: Bearer swk_…`, or a signed URL (see [`crate::signing`]): the [`Tenant`]
//! extractor. Everything under `/v1` belongs to the key's (or signature's) tenant; other
//! tenants' ids answer 404 in the handlers.

use axum::extract::FromRequestParts;
use axum::http::header::AUTHORIZATION;
use axum::http::request::Parts;
use axum::http::{Method, StatusCode};
use chrono::Utc;
use swatch_store::{StoreError, TenantId};

use crate::problem::Problem;
use crate::signing::{Presented, SignatureError};
use crate::state::AppState;

/// The authenticated tenant of a request.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tenant(pub TenantId);

/// Why a request is not authenticated.
#[derive(Debug, thiserror::Error)]
pub enum AuthError {
    /// No `Authorization` header.
    #[error("missing Authorization header (expected `Bearer swk_…`)")]
    Missing,
    /// Not `Bearer <token>`.
    #[error("the Authorization header must be `Bearer <API key>`")]
    Malformed,
    /// Unknown, revoked or malformed key.
    #[error("invalid or revoked API key")]
    Invalid,
    /// A signed URL that does not hold.
    #[error(transparent)]
    Signature(#[from] SignatureError),
    /// The key could not be checked.
    #[error("cannot check the API key: {0}")]
    Store(#[from] StoreError),
}

impl AuthError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        let unauthorized = |challenge| {
            Problem::new(
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "Unauthorized",
                self.to_string(),
            )
            .challenge(challenge)
        };
        match self {
            AuthError::Missing => unauthorized("Bearer realm=\"swatch\""),
            AuthError::Malformed => {
                unauthorized("Bearer realm=\"swatch\", error=\"invalid_request\"")
            }
            AuthError::Invalid | AuthError::Signature(_) => {
                unauthorized("Bearer realm=\"swatch\", error=\"invalid_token\"")
            }
            AuthError::Store(e) => Problem::store(e),
        }
    }
}

crate::problem_response!(AuthError);

/// The token of `Bearer <token>` (scheme case-insensitive, as RFC 9110 says).
fn bearer(value: &str) -> Option<&str> {
    let (scheme, token) = value.trim().split_once(' ')?;
    let token = token.trim();
    (scheme.eq_ignore_ascii_case("bearer") && !token.is_empty()).then_some(token)
}

impl FromRequestParts<AppState> for Tenant {
    type Rejection = AuthError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, AuthError> {
        let Some(value) = parts.headers.get(AUTHORIZATION) else {
            // No key: a signed URL, or nothing.
            let presented = Presented::from_query(parts.uri.query()).ok_or(AuthError::Missing)?;
            if parts.method != Method::GET && parts.method != Method::HEAD {
                return Err(SignatureError::Method.into());
            }
            let tenant = state
                .signer
                .verify(parts.uri.path(), &presented, Utc::now())?;
            return Ok(Tenant(tenant));
        };
        let token = value
            .to_str()
            .ok()
            .and_then(bearer)
            .ok_or(AuthError::Malformed)?;
        match state.store.authenticate(token).await? {
            Some(tenant) => Ok(Tenant(tenant)),
            None => Err(AuthError::Invalid),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bearer_tokens_are_read_case_insensitively_and_others_refused() {
        assert_eq!(bearer("Bearer swk_abc"), Some("swk_abc"));
        assert_eq!(bearer("bearer  swk_abc "), Some("swk_abc"));
        assert_eq!(bearer("Basic dXNlcjpwYXNz"), None);
        assert_eq!(bearer("Bearer"), None);
        assert_eq!(bearer("Bearer "), None);
    }

    #[test]
    fn auth_failures_are_401_with_a_bearer_challenge() {
        for e in [AuthError::Missing, AuthError::Malformed, AuthError::Invalid] {
            let r = axum::response::IntoResponse::into_response(e);
            assert_eq!(r.status(), StatusCode::UNAUTHORIZED);
            let challenge = r.headers()[axum::http::header::WWW_AUTHENTICATE]
                .to_str()
                .unwrap();
            assert!(challenge.starts_with("Bearer"));
        }
    }
}
