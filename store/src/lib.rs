//! Persistence for the Swatch service: one [`Store`] over SQLite (default, one embedded file)
//! or PostgreSQL with embedded migrations; tenants and hashed API keys; the durable job queue
//! (leases, heartbeats, reclaim, backoff, cancellation, checkpoints, exactly one result);
//! materials; idempotency keys; the render cache index; and [`ObjectStorage`] for photos,
//! checkpoints and renders (local folder or S3), and loading a material's user pattern images
//! back from it.
#![deny(missing_docs)]

mod db;
mod error;
mod idempotency;
mod ids;
mod keys;
mod materials;
mod objects;
mod pattern_images;
mod payloads;
mod queue;
mod renders;
mod tenants;

pub use db::{Backend, Store, StoreConfig};
pub use error::{ObjectError, QueueScope, StoreError};
pub use idempotency::{Enqueued, MAX_IDEMPOTENCY_KEY_LEN, request_hash};
pub use ids::{JobId, KeyId, MaterialId, TenantId};
pub use keys::{guide_key, pattern_image_key, photo_key, render_key};
pub use materials::{
    MAX_LIST_LIMIT, MAX_MATERIAL_BLOB_BYTES, MAX_METADATA_BYTES, MaterialInput, MaterialRecord,
};
pub use objects::{MAX_OBJECT_KEY_LEN, ObjectStorage, S3Config, validate_object_key};
pub use pattern_images::{
    MAX_PATTERN_IMAGE_BYTES, PatternImageError, fetch_pattern_images, load_material_images,
    pattern_image_refs,
};
pub use payloads::{CaptureJob, EditJob, GuideRef, PatternImageRef, RenderJob};
pub use queue::{
    CancelOutcome, ClaimedJob, CompleteOutcome, FailOutcome, HeartbeatOutcome, Job, JobKind,
    JobOutput, JobResult, JobState, LeaseOutcome, MAX_ATTEMPTS_LIMIT, MAX_DEDUPE_KEY_LEN,
    MAX_ERROR_LEN, MAX_KEY_LEN, MAX_LEASE, MAX_PAYLOAD_BYTES, MAX_PREVIEWS_PER_JOB,
    MAX_WORKER_ID_LEN, NewJob, NewPreview, Preview, Progress, QueueDepth, backoff,
};
pub use renders::{MAX_VARIANT_LEN, NewRender, RenderEntry};
pub use tenants::{
    KEY_PREFIX, KEY_RANDOM_LEN, KeyInfo, MAX_TENANT_NAME_LEN, NewKey, hash_key, is_well_formed_key,
};
