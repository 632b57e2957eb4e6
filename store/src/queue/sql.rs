//! The queue's SQL statements, with the text per backend where the dialects differ.

use crate::db::Sql;

/// The columns [`super::decode::decode_job`] reads.
macro_rules! job_columns {
    () => {
        "id, tenant_id, kind, state, payload, attempts, max_attempts, run_after, lease_owner, \
         lease_expires_at, heartbeat_at, progress, checkpoint_key, result_material, \
         result_object, error, created_at, updated_at, finished_at"
    };
}

/// The columns [`super::decode::decode_claimed`] reads.
macro_rules! claimed_columns {
    () => {
        "id, tenant_id, kind, payload, attempts, max_attempts, checkpoint_key, progress, \
         lease_expires_at"
    };
}

pub(crate) static LIVE_BY_DEDUPE: Sql = Sql::both(
    "SELECT id FROM jobs WHERE tenant_id = $1 AND dedupe_key = $2 \
     AND state IN ('queued', 'running')",
);
pub(crate) static LIVE_COUNTS: Sql = Sql::both(
    "SELECT CAST(COUNT(*) AS BIGINT) AS total, \
     CAST(COALESCE(SUM(CASE WHEN tenant_id = $1 THEN 1 ELSE 0 END), 0) AS BIGINT) AS tenant \
     FROM jobs WHERE state IN ('queued', 'running')",
);
pub(crate) static INSERT_JOB: Sql = Sql::both(
    "INSERT INTO jobs (id, tenant_id, kind, state, payload, dedupe_key, attempts, max_attempts, \
     run_after, created_at, updated_at) \
     VALUES ($1, $2, $3, 'queued', $4, $5, 0, $6, NOW_MS, NOW_MS, NOW_MS)",
);

/// [`REAP`] with `$lock` closing its sub-select.
macro_rules! reap_sql {
    ($lock:literal) => {
        concat!(
            "UPDATE jobs SET state = 'failed', \
             error = 'lease expired on attempt ' || attempts || ' of ' || max_attempts \
             || ' (worker lost)', lease_expires_at = NULL, finished_at = NOW_MS, \
             updated_at = NOW_MS \
             WHERE id IN (SELECT id FROM jobs WHERE state = 'running' \
             AND lease_expires_at <= NOW_MS AND attempts >= max_attempts",
            $lock,
            ")"
        )
    };
}

/// Running jobs whose lease expired on their last attempt cannot be reclaimed: they fail (a job
/// that keeps killing its workers must not loop forever). `SKIP LOCKED` avoids deadlocks
/// between workers reaping at once.
pub(super) static REAP: Sql = Sql::split(reap_sql!(""), reap_sql!(" FOR UPDATE SKIP LOCKED"));

/// [`CLAIM`] with `$kinds` the rows of the JSON array of kind names `$3`, and `$lock` closing
/// the sub-select that picks the job.
macro_rules! claim_sql {
    ($kinds:literal, $lock:literal) => {
        concat!(
            "UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = $1, \
             lease_ms = $2, lease_expires_at = NOW_MS + $2, heartbeat_at = NOW_MS, \
             updated_at = NOW_MS \
             WHERE id = (SELECT id FROM jobs \
             WHERE kind IN (",
            $kinds,
            ") \
             AND ((state = 'queued' AND run_after <= NOW_MS) \
             OR (state = 'running' AND lease_expires_at <= NOW_MS AND attempts < max_attempts)) \
             ORDER BY created_at, id LIMIT 1",
            $lock,
            ") RETURNING ",
            claimed_columns!()
        )
    };
}

/// One atomic statement: pick the oldest claimable job (queued and due, or running with an
/// expired lease and attempts left) and take it. SQLite serialises writers, so the sub-select
/// and the update cannot interleave with another claim; PostgreSQL locks the picked row and
/// skips rows other claimers hold.
pub(super) static CLAIM: Sql = Sql::split(
    claim_sql!("SELECT value FROM json_each($3)", ""),
    claim_sql!(
        "SELECT jsonb_array_elements_text(CAST($3 AS jsonb))",
        " FOR UPDATE SKIP LOCKED"
    ),
);

pub(super) static HEARTBEAT: Sql = Sql::both(
    "UPDATE jobs SET lease_expires_at = NOW_MS + lease_ms, heartbeat_at = NOW_MS, \
     updated_at = NOW_MS, progress = COALESCE($3, progress) \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running' RETURNING lease_expires_at",
);
pub(super) static STATE_OF: Sql = Sql::both("SELECT state FROM jobs WHERE id = $1");
pub(super) static LOCK_FOR_FINISH: Sql = Sql::both(
    "SELECT tenant_id, state, lease_owner, attempts, max_attempts, result_material, \
     result_object, progress FROM jobs WHERE id = $1 FOR_UPDATE",
);
pub(super) static SUCCEED: Sql = Sql::both(
    "UPDATE jobs SET state = 'succeeded', result_material = $2, result_object = $3, \
     progress = COALESCE($4, progress), error = NULL, lease_expires_at = NULL, \
     finished_at = NOW_MS, updated_at = NOW_MS WHERE id = $1",
);
pub(super) static RETRY: Sql = Sql::both(
    "UPDATE jobs SET state = 'queued', run_after = NOW_MS + $2, error = $3, \
     lease_owner = NULL, lease_ms = NULL, lease_expires_at = NULL, updated_at = NOW_MS \
     WHERE id = $1",
);
pub(super) static GIVE_UP: Sql = Sql::both(
    "UPDATE jobs SET state = 'failed', error = $2, lease_expires_at = NULL, \
     finished_at = NOW_MS, updated_at = NOW_MS WHERE id = $1",
);
pub(super) static RELEASE: Sql = Sql::both(
    "UPDATE jobs SET state = 'queued', \
     attempts = CASE WHEN attempts > 0 THEN attempts - 1 ELSE 0 END, run_after = NOW_MS, \
     lease_owner = NULL, lease_ms = NULL, lease_expires_at = NULL, updated_at = NOW_MS \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running'",
);
pub(super) static SAVE_CHECKPOINT: Sql = Sql::both(
    "UPDATE jobs SET checkpoint_key = $3, updated_at = NOW_MS \
     WHERE id = $1 AND lease_owner = $2 AND state = 'running'",
);
/// A preview of job `$5` (tenant from the job), only while worker `$6` holds it.
pub(super) static INSERT_PREVIEW: Sql = Sql::both(
    "INSERT INTO materials (id, tenant_id, blob, metadata, loss, source_job, parent_id, \
     preview_of, created_at) \
     SELECT $1, tenant_id, $2, $3, $4, NULL, NULL, id, NOW_MS FROM jobs \
     WHERE id = $5 AND lease_owner = $6 AND state = 'running'",
);
/// Job `$1`'s progress (its lease checked by the caller's statement before).
pub(super) static SET_PROGRESS: Sql =
    Sql::both("UPDATE jobs SET progress = $2, updated_at = NOW_MS WHERE id = $1");
/// Deletes job `$1`'s previews but the newest `$2`.
pub(super) static TRIM_PREVIEWS: Sql = Sql::both(
    "DELETE FROM materials WHERE preview_of = $1 AND id NOT IN \
     (SELECT id FROM materials WHERE preview_of = $1 ORDER BY created_at DESC, id DESC LIMIT $2)",
);
pub(super) static CANCEL: Sql = Sql::both(
    "UPDATE jobs SET state = 'cancelled', lease_expires_at = NULL, finished_at = NOW_MS, \
     updated_at = NOW_MS WHERE id = $1 AND tenant_id = $2 AND state IN ('queued', 'running')",
);
pub(super) static TENANT_STATE_OF: Sql =
    Sql::both("SELECT state FROM jobs WHERE id = $1 AND tenant_id = $2");
pub(super) static GET_JOB: Sql = Sql::both(concat!(
    "SELECT ",
    job_columns!(),
    " FROM jobs WHERE id = $1 AND tenant_id = $2"
));
pub(super) static GET_JOB_UNSCOPED: Sql = Sql::both(concat!(
    "SELECT ",
    job_columns!(),
    " FROM jobs WHERE id = $1"
));
pub(super) static DEPTH: Sql = Sql::both(
    "SELECT state, CAST(COUNT(*) AS BIGINT) AS n FROM jobs \
     WHERE state IN ('queued', 'running') GROUP BY state",
);
pub(super) static PURGE: Sql = Sql::both(
    "DELETE FROM jobs WHERE state IN ('succeeded', 'failed', 'cancelled') \
     AND finished_at < NOW_MS - $1",
);
