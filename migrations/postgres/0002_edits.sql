-- Material edits (issue 10): jobs of kind 'edit', and the material an edit started from.

ALTER TABLE jobs DROP CONSTRAINT jobs_kind_check;
ALTER TABLE jobs ADD CONSTRAINT jobs_kind_check CHECK (kind IN ('capture', 'render', 'edit'));

-- The material an edit started from (NULL for captures and imports, and once the parent is
-- deleted). The parent is the same tenant's; the store checks that on insert.
ALTER TABLE materials ADD COLUMN parent_id TEXT REFERENCES materials (id) ON DELETE SET NULL;
CREATE INDEX materials_parent ON materials (parent_id, created_at);
