//! Object storage for uploaded photos, checkpoints and cached renders: a thin wrapper over
//! `object_store` opened from a URL — a local folder (the default), `s3://bucket[/prefix]`
//! (S3-compatible, configured like the AWS tools) or `memory://` (tests).

use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use object_store::local::LocalFileSystem;
use object_store::memory::InMemory;
use object_store::path::Path;
use object_store::{ObjectStore, ObjectStoreExt, PutPayload};

use crate::ObjectError;

/// Longest object key.
pub const MAX_OBJECT_KEY_LEN: usize = 1024;

/// S3 connection settings; [`S3Config::from_env`] reads the usual AWS variables.
#[derive(Clone, Default, PartialEq, Eq)]
pub struct S3Config {
    /// Custom endpoint (MinIO, moto, R2...), e.g. `http://127.0.0.1:9000`.
    pub endpoint: Option<String>,
    /// Access key id.
    pub access_key_id: Option<String>,
    /// Secret access key.
    pub secret_access_key: Option<String>,
    /// Session token for temporary credentials.
    pub session_token: Option<String>,
    /// Region; `us-east-1` when unset.
    pub region: Option<String>,
    /// Allow plain HTTP to a non-loopback endpoint (loopback endpoints always may).
    pub allow_http: bool,
}

impl fmt::Debug for S3Config {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Secrets stay out of logs.
        f.debug_struct("S3Config")
            .field("endpoint", &self.endpoint)
            .field("access_key_id", &self.access_key_id)
            .field(
                "secret_access_key",
                &self.secret_access_key.as_ref().map(|_| "***"),
            )
            .field("session_token", &self.session_token.as_ref().map(|_| "***"))
            .field("region", &self.region)
            .field("allow_http", &self.allow_http)
            .finish()
    }
}

impl S3Config {
    /// From `AWS_ENDPOINT_URL` (or `AWS_ENDPOINT`), `AWS_ACCESS_KEY_ID`,
    /// `AWS_SECRET_ACCESS_KEY`, `AWS_SESSION_TOKEN`, `AWS_REGION` (or `AWS_DEFAULT_REGION`)
    /// and `AWS_ALLOW_HTTP=true`.
    pub fn from_env() -> Self {
        let var = |names: &[&str]| {
            names
                .iter()
                .find_map(|n| std::env::var(n).ok().filter(|v| !v.is_empty()))
        };
        Self {
            endpoint: var(&["AWS_ENDPOINT_URL", "AWS_ENDPOINT"]),
            access_key_id: var(&["AWS_ACCESS_KEY_ID"]),
            secret_access_key: var(&["AWS_SECRET_ACCESS_KEY"]),
            session_token: var(&["AWS_SESSION_TOKEN"]),
            region: var(&["AWS_REGION", "AWS_DEFAULT_REGION"]),
            allow_http: var(&["AWS_ALLOW_HTTP"]).is_some_and(|v| v.eq_ignore_ascii_case("true")),
        }
    }

    /// True when plain HTTP may be used: an explicit opt-in or a loopback endpoint.
    pub fn http_allowed(&self) -> bool {
        self.allow_http
            || self.endpoint.as_deref().is_some_and(|e| {
                let host = e
                    .strip_prefix("http://")
                    .unwrap_or("")
                    .split(['/', '?'])
                    .next()
                    .unwrap_or("");
                let host = host.rsplit_once(':').map_or(host, |(h, port)| {
                    if port.bytes().all(|b| b.is_ascii_digit()) {
                        h
                    } else {
                        host
                    }
                });
                matches!(host, "localhost" | "[::1]") || host.starts_with("127.")
            })
    }
}

/// Object storage opened from a URL. Cheap to clone.
#[derive(Clone)]
pub struct ObjectStorage {
    inner: Arc<dyn ObjectStore>,
    description: String,
}

impl fmt::Debug for ObjectStorage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ObjectStorage")
            .field("at", &self.description)
            .finish()
    }
}

/// Checks a key before it reaches the backend: relative, `/`-separated, no empty, `.` or `..`
/// segments, no control characters or backslashes.
pub fn validate_object_key(key: &str) -> Result<Path, ObjectError> {
    let refuse = |reason| ObjectError::InvalidKey {
        key: key.chars().take(80).collect(),
        reason,
    };
    if key.is_empty() || key.len() > MAX_OBJECT_KEY_LEN {
        return Err(refuse("must be 1..=1024 bytes"));
    }
    if key.chars().any(|c| c.is_control() || c == '\\') {
        return Err(refuse("contains control characters or backslashes"));
    }
    if key
        .split('/')
        .any(|seg| seg.is_empty() || seg == "." || seg == "..")
    {
        return Err(refuse(
            "has an empty, '.' or '..' segment, or a leading '/'",
        ));
    }
    Path::parse(key).map_err(|_| refuse("is not a valid object path"))
}

impl ObjectStorage {
    /// Opens `url`, taking S3 settings from the environment ([`S3Config::from_env`]).
    pub fn open(url: &str) -> Result<Self, ObjectError> {
        Self::open_with(url, &S3Config::from_env())
    }

    /// Opens `file:///abs/path` or a plain path (a local folder, created if missing),
    /// `s3://bucket[/prefix]` with `s3`, or `memory://` (a process-local store for tests).
    pub fn open_with(url: &str, s3: &S3Config) -> Result<Self, ObjectError> {
        if let Some(rest) = url.strip_prefix("s3://") {
            return open_s3(rest, s3);
        }
        if url == "memory://" || url == "memory:" {
            return Ok(Self {
                inner: Arc::new(InMemory::new()),
                description: "memory://".into(),
            });
        }
        let path = if let Some(rest) = url.strip_prefix("file://") {
            if !rest.starts_with('/') {
                return Err(ObjectError::InvalidUrl(
                    "file:// URLs need an absolute path (file:///...)".into(),
                ));
            }
            PathBuf::from(rest)
        } else if url.contains("://") || url.is_empty() {
            return Err(ObjectError::InvalidUrl(
                "expected file:///path, a folder path, s3://bucket or memory://".into(),
            ));
        } else {
            PathBuf::from(url)
        };
        Self::local(path)
    }

    /// A local folder (created if missing). Writes are atomic (temporary file, then rename).
    pub fn local(path: impl Into<PathBuf>) -> Result<Self, ObjectError> {
        let path = path.into();
        std::fs::create_dir_all(&path).map_err(|source| ObjectError::Folder {
            path: path.display().to_string(),
            source,
        })?;
        let fs = LocalFileSystem::new_with_prefix(&path)?.with_automatic_cleanup(true);
        Ok(Self {
            inner: Arc::new(fs),
            description: format!("file://{}", path.display()),
        })
    }

    /// Where it stores (no secrets), for logs.
    pub fn describe(&self) -> &str {
        &self.description
    }

    /// Writes `bytes` under `key`, replacing any object there.
    pub async fn put(&self, key: &str, bytes: Vec<u8>) -> Result<(), ObjectError> {
        let path = validate_object_key(key)?;
        self.inner.put(&path, PutPayload::from(bytes)).await?;
        Ok(())
    }

    /// Reads the object under `key`.
    pub async fn get(&self, key: &str) -> Result<Vec<u8>, ObjectError> {
        self.get_bounded(key, u64::MAX).await
    }

    /// Reads the object under `key` if it has at most `max` bytes ([`ObjectError::TooLarge`]
    /// otherwise, without reading it).
    pub async fn get_bounded(&self, key: &str, max: u64) -> Result<Vec<u8>, ObjectError> {
        let path = validate_object_key(key)?;
        let result = self.inner.get(&path).await.map_err(|e| not_found(e, key))?;
        let len = result.meta.size;
        if len > max {
            return Err(ObjectError::TooLarge {
                key: key.to_owned(),
                len,
                max,
            });
        }
        let bytes = result.bytes().await.map_err(|e| not_found(e, key))?;
        Ok(bytes.to_vec())
    }

    /// The size of the object under `key`, `None` if absent.
    pub async fn size(&self, key: &str) -> Result<Option<u64>, ObjectError> {
        let path = validate_object_key(key)?;
        match self.inner.head(&path).await {
            Ok(meta) => Ok(Some(meta.size)),
            Err(object_store::Error::NotFound { .. }) => Ok(None),
            Err(e) => Err(e.into()),
        }
    }

    /// True when an object exists under `key`.
    pub async fn exists(&self, key: &str) -> Result<bool, ObjectError> {
        Ok(self.size(key).await?.is_some())
    }

    /// Deletes the object under `key`; deleting an absent object is not an error.
    pub async fn delete(&self, key: &str) -> Result<(), ObjectError> {
        let path = validate_object_key(key)?;
        match self.inner.delete(&path).await {
            Ok(()) | Err(object_store::Error::NotFound { .. }) => Ok(()),
            Err(e) => Err(e.into()),
        }
    }
}

fn not_found(e: object_store::Error, key: &str) -> ObjectError {
    match e {
        object_store::Error::NotFound { .. } => ObjectError::NotFound(key.to_owned()),
        other => other.into(),
    }
}

#[cfg(feature = "s3")]
fn open_s3(rest: &str, s3: &S3Config) -> Result<ObjectStorage, ObjectError> {
    use object_store::aws::AmazonS3Builder;
    use object_store::prefix::PrefixStore;

    let (bucket, prefix) = rest.split_once('/').unwrap_or((rest, ""));
    let prefix = prefix.trim_end_matches('/');
    if bucket.is_empty() {
        return Err(ObjectError::InvalidUrl("s3:// URL without a bucket".into()));
    }
    let mut builder = AmazonS3Builder::new()
        .with_bucket_name(bucket)
        .with_region(s3.region.as_deref().unwrap_or("us-east-1"))
        .with_allow_http(s3.http_allowed());
    if let Some(e) = &s3.endpoint {
        builder = builder.with_endpoint(e);
    }
    if let Some(v) = &s3.access_key_id {
        builder = builder.with_access_key_id(v);
    }
    if let Some(v) = &s3.secret_access_key {
        builder = builder.with_secret_access_key(v);
    }
    if let Some(v) = &s3.session_token {
        builder = builder.with_token(v);
    }
    let store = builder
        .build()
        .map_err(|e| ObjectError::InvalidUrl(e.to_string()))?;
    let description = match &s3.endpoint {
        Some(e) => format!("s3://{rest} at {e}"),
        None => format!("s3://{rest}"),
    };
    let inner: Arc<dyn ObjectStore> = if prefix.is_empty() {
        Arc::new(store)
    } else {
        let p = validate_object_key(prefix)
            .map_err(|_| ObjectError::InvalidUrl(format!("bad S3 prefix {prefix:?}")))?;
        Arc::new(PrefixStore::new(store, p))
    };
    Ok(ObjectStorage { inner, description })
}

#[cfg(not(feature = "s3"))]
fn open_s3(_rest: &str, _s3: &S3Config) -> Result<ObjectStorage, ObjectError> {
    Err(ObjectError::S3Disabled)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn safe_keys_are_accepted() {
        assert!(validate_object_key("uploads/0190/photo.jpg").is_ok());
        assert!(validate_object_key("checkpoints/job-1").is_ok());
    }

    #[test]
    fn escaping_or_malformed_keys_are_refused() {
        for key in [
            "",
            "/abs",
            "a//b",
            "../etc/passwd",
            "a/./b",
            "a/..",
            "a\\b",
            "a\nb",
            &"k".repeat(MAX_OBJECT_KEY_LEN + 1),
        ] {
            assert!(validate_object_key(key).is_err(), "{key:?}");
        }
    }

    #[test]
    fn http_is_allowed_only_for_loopback_or_on_request() {
        let with = |e: &str| S3Config {
            endpoint: Some(e.into()),
            ..S3Config::default()
        };
        assert!(with("http://127.0.0.1:5000").http_allowed());
        assert!(with("http://localhost:9000/").http_allowed());
        assert!(!with("http://minio.internal:9000").http_allowed());
        assert!(!with("https://s3.example.com").http_allowed());
        let opted = S3Config {
            allow_http: true,
            ..with("http://minio.internal:9000")
        };
        assert!(opted.http_allowed());
    }

    #[test]
    fn secrets_are_not_printed() {
        let c = S3Config {
            secret_access_key: Some("hunter2".into()),
            session_token: Some("tok".into()),
            ..S3Config::default()
        };
        let shown = format!("{c:?}");
        assert!(!shown.contains("hunter2") && !shown.contains("tok\""));
    }

    #[test]
    fn unknown_schemes_are_refused() {
        assert!(matches!(
            ObjectStorage::open_with("gs://bucket", &S3Config::default()),
            Err(ObjectError::InvalidUrl(_))
        ));
        assert!(ObjectStorage::open_with("file://relative", &S3Config::default()).is_err());
    }

    #[tokio::test]
    async fn memory_storage_round_trips_and_reports_absence() {
        let s = ObjectStorage::open_with("memory://", &S3Config::default()).unwrap();
        s.put("a/b", b"hello".to_vec()).await.unwrap();
        assert_eq!(s.get("a/b").await.unwrap(), b"hello");
        assert_eq!(s.size("a/b").await.unwrap(), Some(5));
        assert!(matches!(
            s.get_bounded("a/b", 4).await,
            Err(ObjectError::TooLarge { len: 5, .. })
        ));
        s.delete("a/b").await.unwrap();
        s.delete("a/b").await.unwrap();
        assert!(!s.exists("a/b").await.unwrap());
        assert!(matches!(s.get("a/b").await, Err(ObjectError::NotFound(_))));
    }
}
