//! The bounds on what the queue accepts, and the checks that hold input to them.

use std::time::Duration;

use crate::StoreError;

/// Largest serialised job payload (photos and pattern images go to object storage).
pub const MAX_PAYLOAD_BYTES: usize = 256 * 1024;
/// Longest stored error text; longer reasons are truncated.
pub const MAX_ERROR_LEN: usize = 4096;
/// Longest worker id.
pub const MAX_WORKER_ID_LEN: usize = 128;
/// Longest object key (checkpoint or result).
pub const MAX_KEY_LEN: usize = 1024;
/// Longest de-duplication key.
pub const MAX_DEDUPE_KEY_LEN: usize = 256;
/// Most attempts a job may be given.
pub const MAX_ATTEMPTS_LIMIT: u32 = 100;
/// Longest lease a worker may take.
pub const MAX_LEASE: Duration = Duration::from_secs(24 * 3600);

/// `reason` cut to [`MAX_ERROR_LEN`] bytes at a character boundary.
pub(super) fn truncate_reason(reason: &str) -> String {
    if reason.len() <= MAX_ERROR_LEN {
        return reason.to_owned();
    }
    let mut end = MAX_ERROR_LEN;
    while !reason.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}…", &reason[..end])
}

/// Checks a worker id: 1..=[`MAX_WORKER_ID_LEN`] bytes without control characters.
pub(super) fn validate_worker(worker: &str) -> Result<(), StoreError> {
    if worker.is_empty() || worker.len() > MAX_WORKER_ID_LEN || worker.chars().any(char::is_control)
    {
        return Err(StoreError::Invalid(format!(
            "worker id must be 1..={MAX_WORKER_ID_LEN} bytes without control characters"
        )));
    }
    Ok(())
}

/// Checks a key (`what` names it in the error): 1..=`max` bytes without control characters.
pub(crate) fn validate_key(key: &str, what: &str, max: usize) -> Result<(), StoreError> {
    if key.is_empty() || key.len() > max || key.chars().any(char::is_control) {
        return Err(StoreError::Invalid(format!(
            "{what} must be 1..={max} bytes without control characters"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_reasons_are_truncated_at_a_character_boundary() {
        let r = "é".repeat(MAX_ERROR_LEN);
        let t = truncate_reason(&r);
        assert!(t.len() <= MAX_ERROR_LEN + '…'.len_utf8());
        assert!(t.ends_with('…'));
        assert_eq!(truncate_reason("short"), "short");
    }

    #[test]
    fn worker_ids_are_bounded() {
        assert!(validate_worker("gpu-1:1234").is_ok());
        assert!(validate_worker("").is_err());
        assert!(validate_worker("a\nb").is_err());
        assert!(validate_worker(&"w".repeat(MAX_WORKER_ID_LEN + 1)).is_err());
    }
}
