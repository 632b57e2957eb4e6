-- Material edits (issue 10): jobs of kind 'edit', and the material an edit started from.
--
-- SQLite cannot alter a CHECK constraint, so `jobs` is rebuilt. sqlx runs a migration inside a
-- transaction, where `PRAGMA foreign_keys` cannot be switched off, and dropping `jobs` would
-- then cascade-delete every `idempotency_keys` row (`job_id ... ON DELETE CASCADE`): that table
-- is copied aside, dropped before `jobs`, and recreated with its rows afterwards.

CREATE TABLE idempotency_keys_0002 AS SELECT * FROM idempotency_keys;
DROP TABLE idempotency_keys;

CREATE TABLE jobs_0002 (
    id               TEXT PRIMARY KEY,
    tenant_id        TEXT NOT NULL REFERENCES tenants (id) ON DELETE CASCADE,
    kind             TEXT NOT NULL CHECK (kind IN ('capture', 'render', 'edit')),
    state            TEXT NOT NULL
                     CHECK (state IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    payload          TEXT NOT NULL,
    dedupe_key       TEXT,
    attempts         INTEGER NOT NULL DEFAULT 0,
    max_attempts     INTEGER NOT NULL CHECK (max_attempts >= 1),
    run_after        INTEGER NOT NULL,
    lease_owner      TEXT,
    lease_ms         INTEGER,
    lease_expires_at INTEGER,
    heartbeat_at     INTEGER,
    progress         TEXT,
    checkpoint_key   TEXT,
    result_material  TEXT REFERENCES materials (id) ON DELETE SET NULL,
    result_object    TEXT,
    error            TEXT,
    created_at       INTEGER NOT NULL,
    updated_at       INTEGER NOT NULL,
    finished_at      INTEGER
);
INSERT INTO jobs_0002 (
    id, tenant_id, kind, state, payload, dedupe_key, attempts, max_attempts, run_after,
    lease_owner, lease_ms, lease_expires_at, heartbeat_at, progress, checkpoint_key,
    result_material, result_object, error, created_at, updated_at, finished_at
)
SELECT
    id, tenant_id, kind, state, payload, dedupe_key, attempts, max_attempts, run_after,
    lease_owner, lease_ms, lease_expires_at, heartbeat_at, progress, checkpoint_key,
    result_material, result_object, error, created_at, updated_at, finished_at
FROM jobs;
DROP TABLE jobs;
ALTER TABLE jobs_0002 RENAME TO jobs;
CREATE INDEX jobs_claimable ON jobs (state, run_after, created_at);
CREATE INDEX jobs_leases ON jobs (state, lease_expires_at);
CREATE INDEX jobs_tenant ON jobs (tenant_id, state);
-- One live (queued or running) job per tenant and de-duplication key.
CREATE UNIQUE INDEX jobs_live_dedupe ON jobs (tenant_id, dedupe_key)
    WHERE dedupe_key IS NOT NULL AND state IN ('queued', 'running');

CREATE TABLE idempotency_keys (
    tenant_id     TEXT NOT NULL REFERENCES tenants (id) ON DELETE CASCADE,
    key           TEXT NOT NULL,
    request_hash  TEXT NOT NULL,
    job_id        TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    created_at    INTEGER NOT NULL,
    PRIMARY KEY (tenant_id, key)
);
INSERT INTO idempotency_keys (tenant_id, key, request_hash, job_id, created_at)
SELECT tenant_id, key, request_hash, job_id, created_at FROM idempotency_keys_0002;
DROP TABLE idempotency_keys_0002;

-- The material an edit started from (NULL for captures and imports, and once the parent is
-- deleted). The parent is the same tenant's; the store checks that on insert.
ALTER TABLE materials ADD COLUMN parent_id TEXT REFERENCES materials (id) ON DELETE SET NULL;
CREATE INDEX materials_parent ON materials (parent_id, created_at);
