-- Preview materials (issue 12): a running capture publishes the material it has reached (each
-- finished level of a coarse-to-fine schedule, then snapshots) before its result, so that every
-- material route can serve it at once. A preview belongs to its job and goes with it.
ALTER TABLE materials ADD COLUMN preview_of TEXT REFERENCES jobs (id) ON DELETE CASCADE;
CREATE INDEX materials_preview ON materials (preview_of, created_at);
