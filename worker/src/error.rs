//! Errors of the worker itself, and how a job's failure is classified.

use swatch_store::{ObjectError, StoreError};

/// Errors that stop the worker or one step of its loop (not a job's own failure, which is
/// recorded on the job).
#[derive(Debug, thiserror::Error)]
pub enum WorkerError {
    /// The configuration is invalid.
    #[error("invalid worker configuration: {0}")]
    Config(String),
    /// The database failed.
    #[error(transparent)]
    Store(#[from] StoreError),
    /// Object storage failed.
    #[error(transparent)]
    Storage(#[from] ObjectError),
    /// The VGG weights could not be loaded.
    #[error("cannot load the VGG weights from {path}: {source}")]
    Weights {
        /// The file.
        path: String,
        /// Why.
        source: swatch_optim::WeightsError,
    },
    /// `--device gpu` on a machine without a real GPU adapter.
    #[error("GPU engine not available: no real GPU adapter")]
    GpuUnavailable,
    /// The compute thread pool could not be built.
    #[error("cannot start the compute thread pool: {0}")]
    ThreadPool(String),
    /// A compute task died (panicked) or could not be joined.
    #[error("compute task failed: {0}")]
    Task(String),
}

/// Why a job failed, which decides between a retry and a permanent failure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum JobError {
    /// The job itself is bad (photo, parameters, material): retrying cannot help.
    Permanent(String),
    /// The environment failed (database, storage, a crash): retry with backoff.
    Transient(String),
}

impl JobError {
    /// A permanent failure with `reason`.
    pub(crate) fn permanent(reason: impl Into<String>) -> Self {
        JobError::Permanent(reason.into())
    }

    /// A transient failure with `reason`.
    pub(crate) fn transient(reason: impl Into<String>) -> Self {
        JobError::Transient(reason.into())
    }

    /// A storage error while reading `what`: a missing, refused or oversized object is the
    /// job's fault (it can never appear by retrying); a backend failure is transient.
    pub(crate) fn from_object(what: &str, e: ObjectError) -> Self {
        match e {
            ObjectError::NotFound(_)
            | ObjectError::InvalidKey { .. }
            | ObjectError::TooLarge { .. } => JobError::Permanent(format!("{what}: {e}")),
            _ => JobError::Transient(format!("{what}: {e}")),
        }
    }

    /// A user-image error, classified by [`swatch_store::PatternImageError::is_permanent`].
    pub(crate) fn from_images(e: swatch_store::PatternImageError) -> Self {
        if e.is_permanent() {
            JobError::Permanent(e.to_string())
        } else {
            JobError::Transient(e.to_string())
        }
    }

    /// A store error: refused input is permanent, anything else transient.
    pub(crate) fn from_store(what: &str, e: StoreError) -> Self {
        match e {
            StoreError::Invalid(_) | StoreError::BlobTooLarge { .. } | StoreError::NotFound => {
                JobError::Permanent(format!("{what}: {e}"))
            }
            _ => JobError::Transient(format!("{what}: {e}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_objects_fail_permanently_and_backend_errors_retry() {
        assert!(matches!(
            JobError::from_object("photo", ObjectError::NotFound("k".into())),
            JobError::Permanent(m) if m.starts_with("photo: ")
        ));
        assert!(matches!(
            JobError::from_object("photo", ObjectError::S3Disabled),
            JobError::Transient(_)
        ));
    }

    #[test]
    fn refused_store_input_is_permanent_and_database_trouble_is_not() {
        assert!(matches!(
            JobError::from_store("x", StoreError::Invalid("bad".into())),
            JobError::Permanent(_)
        ));
        assert!(matches!(
            JobError::from_store("x", StoreError::Corrupt("row".into())),
            JobError::Transient(_)
        ));
    }
}
