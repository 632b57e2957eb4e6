//! Signed URLs: short-lived links that authenticate a GET without an `Authorization` header, for
//! the places a browser cannot send one (`<img src>`, texture loaders, `EventSource`, download
//! links).
//!
//! A signed URL is the resource's path plus `expires` (Unix seconds), `tenant` and `signature`:
//! the lower-case hex HMAC-SHA256, under the server's signing key, of
//! `swatch-url-v1\n{path}\n{expires}\n{tenant}`. The signature covers the path, so it grants
//! reading that one resource as that tenant until it expires; other query parameters (`size`,
//! `format`, `preset`...) are the caller's to choose, as they are with a key. Every server of a
//! deployment must share the key (`--signing-key`); without one, each process makes its own.

use std::time::Duration;

use chrono::{DateTime, Utc};
use hmac::{Hmac, KeyInit, Mac};
use serde::Serialize;
use sha2_011::Sha256;
use swatch_store::TenantId;

/// The query parameter holding the expiry (Unix seconds).
pub const EXPIRES: &str = "expires";
/// The query parameter holding the tenant id.
pub const TENANT: &str = "tenant";
/// The query parameter holding the signature.
pub const SIGNATURE: &str = "signature";

/// Shortest signing key accepted, in bytes.
pub const MIN_KEY_BYTES: usize = 32;
/// The default lifetime of a signed URL.
pub const DEFAULT_TTL: Duration = Duration::from_secs(15 * 60);
/// The longest lifetime a deployment may configure.
pub const MAX_TTL: Duration = Duration::from_secs(24 * 60 * 60);

/// What the MAC covers, versioned so that a later scheme cannot be confused with this one.
const DOMAIN: &str = "swatch-url-v1";

type HmacSha256 = Hmac<Sha256>;

/// Signs and checks URLs with one key.
#[derive(Clone)]
pub struct Signer {
    key: Vec<u8>,
    ttl: Duration,
}

impl std::fmt::Debug for Signer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Never print the key.
        f.debug_struct("Signer").field("ttl", &self.ttl).finish()
    }
}

/// A signing key that cannot be used.
#[derive(Debug, thiserror::Error)]
#[error("the signing key must be at least {MIN_KEY_BYTES} bytes (got {0})")]
pub struct WeakKey(pub usize);

/// Why a signed URL was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SignatureError {
    /// `expires`, `tenant` or `signature` is missing or malformed.
    #[error("malformed signed URL: {0}")]
    Malformed(&'static str),
    /// The expiry has passed.
    #[error("the signed URL expired")]
    Expired,
    /// The signature does not match the path, expiry and tenant.
    #[error("the URL's signature is not valid")]
    Invalid,
    /// Signed URLs only read.
    #[error("signed URLs are only valid for GET and HEAD")]
    Method,
}

/// The signature parameters of a query string, when it carries any.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Presented {
    expires: Option<String>,
    tenant: Option<String>,
    signature: String,
}

impl Presented {
    /// The signature parameters of `query` (a raw query string), or `None` when it has no
    /// `signature` (the request is then not a signed one).
    pub fn from_query(query: Option<&str>) -> Option<Self> {
        let pairs: Vec<(String, String)> = serde_urlencoded::from_str(query?).ok()?;
        let get = |name: &str| {
            pairs
                .iter()
                .find(|(k, _)| k == name)
                .map(|(_, v)| v.clone())
        };
        Some(Self {
            signature: get(SIGNATURE)?,
            expires: get(EXPIRES),
            tenant: get(TENANT),
        })
    }
}

impl Signer {
    /// A signer with `key` (at least [`MIN_KEY_BYTES`]) whose URLs live `ttl` (capped at
    /// [`MAX_TTL`], at least a second).
    pub fn new(key: &[u8], ttl: Duration) -> Result<Self, WeakKey> {
        if key.len() < MIN_KEY_BYTES {
            return Err(WeakKey(key.len()));
        }
        Ok(Self {
            key: key.to_vec(),
            ttl: ttl.clamp(Duration::from_secs(1), MAX_TTL),
        })
    }

    /// A signer with a fresh random key: its URLs are valid on this process only.
    pub fn ephemeral(ttl: Duration) -> Self {
        let key: [u8; 32] = rand::random();
        Self {
            key: key.to_vec(),
            ttl: ttl.clamp(Duration::from_secs(1), MAX_TTL),
        }
    }

    /// How long its URLs live.
    pub fn ttl(&self) -> Duration {
        self.ttl
    }

    /// The expiry of URLs signed at `now`.
    pub fn expiry(&self, now: DateTime<Utc>) -> DateTime<Utc> {
        let ttl = chrono::Duration::from_std(self.ttl).unwrap_or(chrono::Duration::minutes(15));
        // Whole seconds, as the URL carries them.
        DateTime::from_timestamp(now.timestamp() + ttl.num_seconds(), 0).unwrap_or(now)
    }

    fn mac(&self, path: &str, expires: i64, tenant: &str) -> HmacSha256 {
        let mut mac = HmacSha256::new_from_slice(&self.key).expect("HMAC takes any key length");
        mac.update(format!("{DOMAIN}\n{path}\n{expires}\n{tenant}").as_bytes());
        mac
    }

    /// `path` signed for `tenant` until `expires`.
    pub fn sign(&self, path: &str, tenant: TenantId, expires: DateTime<Utc>) -> String {
        let (exp, tenant) = (expires.timestamp(), tenant.to_string());
        let sig = hex::encode(self.mac(path, exp, &tenant).finalize().into_bytes());
        format!("{path}?{EXPIRES}={exp}&{TENANT}={tenant}&{SIGNATURE}={sig}")
    }

    /// The tenant a signed request for `path` acts as, if its signature holds at `now`.
    pub fn verify(
        &self,
        path: &str,
        presented: &Presented,
        now: DateTime<Utc>,
    ) -> Result<TenantId, SignatureError> {
        let expires = presented
            .expires
            .as_deref()
            .ok_or(SignatureError::Malformed("no `expires`"))?;
        let exp: i64 = expires
            .parse()
            .map_err(|_| SignatureError::Malformed("`expires` is not a Unix time"))?;
        let tenant_text = presented
            .tenant
            .as_deref()
            .ok_or(SignatureError::Malformed("no `tenant`"))?;
        let sig = hex::decode(&presented.signature)
            .map_err(|_| SignatureError::Malformed("`signature` is not hex"))?;
        // The MAC first, so that a forged URL learns nothing from the other checks.
        self.mac(path, exp, tenant_text)
            .verify_slice(&sig)
            .map_err(|_| SignatureError::Invalid)?;
        if now.timestamp() >= exp {
            return Err(SignatureError::Expired);
        }
        tenant_text
            .parse::<TenantId>()
            .map_err(|_| SignatureError::Malformed("`tenant` is not an id"))
    }
}

/// A view's signed links, all with one expiry.
#[derive(Debug, Clone, Serialize)]
pub struct Expiring<T> {
    /// When the URLs stop working.
    pub expires_at: DateTime<Utc>,
    /// The URLs.
    #[serde(flatten)]
    pub links: T,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signer() -> Signer {
        Signer::new(&[7u8; 32], Duration::from_secs(60)).unwrap()
    }

    fn presented(url: &str) -> Presented {
        Presented::from_query(url.split_once('?').map(|(_, q)| q)).unwrap()
    }

    #[test]
    fn a_signed_url_verifies_until_it_expires() {
        let s = signer();
        let tenant = TenantId::new();
        let now = Utc::now();
        let url = s.sign("/v1/materials/x", tenant, s.expiry(now));
        let p = presented(&url);
        assert_eq!(s.verify("/v1/materials/x", &p, now), Ok(tenant));
        let later = now + chrono::Duration::seconds(61);
        assert_eq!(
            s.verify("/v1/materials/x", &p, later),
            Err(SignatureError::Expired)
        );
    }

    #[test]
    fn another_path_tenant_expiry_or_key_breaks_the_signature() {
        let s = signer();
        let (tenant, other) = (TenantId::new(), TenantId::new());
        let now = Utc::now();
        let url = s.sign("/v1/materials/x", tenant, s.expiry(now));
        let p = presented(&url);
        assert_eq!(
            s.verify("/v1/materials/y", &p, now),
            Err(SignatureError::Invalid)
        );
        let swapped = url.replace(&tenant.to_string(), &other.to_string());
        assert_eq!(
            s.verify("/v1/materials/x", &presented(&swapped), now),
            Err(SignatureError::Invalid)
        );
        let exp = s.expiry(now).timestamp();
        let extended = url.replace(&exp.to_string(), &(exp + 3600).to_string());
        assert_eq!(
            s.verify("/v1/materials/x", &presented(&extended), now),
            Err(SignatureError::Invalid)
        );
        let foreign = Signer::new(&[8u8; 32], Duration::from_secs(60)).unwrap();
        assert_eq!(
            foreign.verify("/v1/materials/x", &p, now),
            Err(SignatureError::Invalid)
        );
    }

    #[test]
    fn malformed_parameters_are_named() {
        let s = signer();
        let now = Utc::now();
        for (query, want) in [
            ("signature=00", SignatureError::Malformed("no `expires`")),
            (
                "signature=00&expires=soon",
                SignatureError::Malformed("`expires` is not a Unix time"),
            ),
            (
                "signature=00&expires=1",
                SignatureError::Malformed("no `tenant`"),
            ),
            (
                "signature=zz&expires=1&tenant=t",
                SignatureError::Malformed("`signature` is not hex"),
            ),
        ] {
            let p = Presented::from_query(Some(query)).unwrap();
            assert_eq!(s.verify("/p", &p, now), Err(want), "{query}");
        }
        assert_eq!(Presented::from_query(Some("size=64")), None);
        assert_eq!(Presented::from_query(None), None);
    }

    #[test]
    fn short_keys_are_refused_and_the_ttl_is_capped() {
        assert!(Signer::new(b"short", DEFAULT_TTL).is_err());
        let s = Signer::new(&[1u8; 40], Duration::from_secs(10 * 86400)).unwrap();
        assert_eq!(s.ttl(), MAX_TTL);
        assert!(!format!("{s:?}").contains('1'), "the key is never printed");
    }
}
