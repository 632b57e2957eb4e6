-- Swatch store, PostgreSQL dialect. Timestamps are milliseconds since the Unix epoch (BIGINT);
-- ids are UUID text; JSON is stored as TEXT and parsed by the application.

CREATE TABLE tenants (
    id          TEXT PRIMARY KEY,
    name        TEXT NOT NULL UNIQUE,
    created_at  BIGINT NOT NULL
);

CREATE TABLE api_keys (
    id          TEXT PRIMARY KEY,
    tenant_id   TEXT NOT NULL REFERENCES tenants (id) ON DELETE CASCADE,
    -- SHA-256 of the plain key, lower-case hex. The plain key is never stored.
    key_hash    TEXT NOT NULL UNIQUE,
    -- The first characters of the key, to tell keys apart in listings.
    prefix      TEXT NOT NULL,
    created_at  BIGINT NOT NULL,
    revoked_at  BIGINT
);

CREATE TABLE materials (
    id          TEXT PRIMARY KEY,
    tenant_id   TEXT NOT NULL REFERENCES tenants (id) ON DELETE CASCADE,
    blob        BYTEA NOT NULL CHECK (octet_length(blob) <= 65536),
    metadata    TEXT NOT NULL,
    loss        DOUBLE PRECISION,
    -- The capture job that produced it: at most one material per job.
    source_job  TEXT UNIQUE,
    created_at  BIGINT NOT NULL
);
CREATE INDEX materials_tenant ON materials (tenant_id, created_at);

CREATE TABLE jobs (
    id               TEXT PRIMARY KEY,
    tenant_id        TEXT NOT NULL REFERENCES tenants (id) ON DELETE CASCADE,
    kind             TEXT NOT NULL CHECK (kind IN ('capture', 'render')),
    state            TEXT NOT NULL
                     CHECK (state IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    payload          TEXT NOT NULL,
    dedupe_key       TEXT,
    attempts         BIGINT NOT NULL DEFAULT 0,
    max_attempts     BIGINT NOT NULL CHECK (max_attempts >= 1),
    run_after        BIGINT NOT NULL,
    lease_owner      TEXT,
    lease_ms         BIGINT,
    lease_expires_at BIGINT,
    heartbeat_at     BIGINT,
    progress         TEXT,
    checkpoint_key   TEXT,
    result_material  TEXT REFERENCES materials (id) ON DELETE SET NULL,
    result_object    TEXT,
    error            TEXT,
    created_at       BIGINT NOT NULL,
    updated_at       BIGINT NOT NULL,
    finished_at      BIGINT
);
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
    created_at    BIGINT NOT NULL,
    PRIMARY KEY (tenant_id, key)
);

CREATE TABLE renders (
    material_id   TEXT NOT NULL REFERENCES materials (id) ON DELETE CASCADE,
    variant       TEXT NOT NULL,
    object_key    TEXT NOT NULL,
    etag          TEXT NOT NULL,
    content_type  TEXT NOT NULL,
    bytes         BIGINT NOT NULL,
    created_at    BIGINT NOT NULL,
    PRIMARY KEY (material_id, variant)
);
