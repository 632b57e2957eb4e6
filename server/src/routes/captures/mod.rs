//! `/v1/captures`: submit a photo (`post`), follow it (`get`, `events`), cancel it (`delete`).
//! Edits of a material (`POST /v1/materials/{id}/edits`) are followed and cancelled here too:
//! they are jobs of the same queue, shown with `kind: edit`.

pub mod delete;
pub mod events;
pub mod get;
pub mod post;

use chrono::{DateTime, Utc};
use serde::Serialize;
use swatch_store::{Job, JobId, JobKind, JobOutput, JobState, Store, StoreError, TenantId};

use crate::signing::{Expiring, Signer};

/// The URL of a capture.
pub fn capture_url(id: JobId) -> String {
    format!("/v1/captures/{id}")
}

/// The material a finished capture produced.
#[derive(Debug, Clone, Serialize)]
pub struct CaptureResult {
    /// The material's id.
    pub material: String,
    /// Its URL.
    pub url: String,
}

/// The latest preview material of a running capture.
#[derive(Debug, Clone, Serialize)]
pub struct PreviewView {
    /// The preview material's id.
    pub material: String,
    /// Its URL (maps, renders and exports hang off it like any material's).
    pub url: String,
    /// The schedule level it comes from (0 is the coarsest).
    pub level: u32,
    /// That level's optimisation resolution.
    pub resolution: u32,
    /// The capture's iteration it was taken at.
    pub iteration: u32,
}

/// A capture as the API shows it.
#[derive(Debug, Clone, Serialize)]
pub struct CaptureView {
    /// Its id.
    pub id: String,
    /// Its URL.
    pub url: String,
    /// `capture` (from a photo) or `edit` (a fine-tune of a stored material).
    pub kind: JobKind,
    /// `queued`, `running`, `succeeded`, `failed` or `cancelled`.
    pub state: JobState,
    /// Iterations done (0 until the worker reports).
    pub iteration: u32,
    /// Iterations planned.
    pub total: u32,
    /// The latest loss the worker reported.
    pub loss: Option<f64>,
    /// Estimated seconds to completion.
    pub eta_seconds: Option<f64>,
    /// Attempts started so far.
    pub attempts: u32,
    /// The material, once succeeded.
    pub result: Option<CaptureResult>,
    /// The latest preview material while it runs (`null` before the first and once it
    /// ended).
    pub preview: Option<PreviewView>,
    /// Why it failed (or why the last attempt failed, while it is retried).
    pub error: Option<String>,
    /// When it was submitted.
    pub created_at: DateTime<Utc>,
    /// Its last change.
    pub updated_at: DateTime<Utc>,
    /// When it ended.
    pub finished_at: Option<DateTime<Utc>>,
    /// Its URL and its event stream's, signed, for clients that cannot send a key
    /// (`EventSource`).
    pub signed: Expiring<SignedCaptureLinks>,
}

/// The signed links of a capture.
#[derive(Debug, Clone, Serialize)]
pub struct SignedCaptureLinks {
    /// The capture.
    #[serde(rename = "self")]
    pub this: String,
    /// Its server-sent events.
    pub events: String,
}

impl SignedCaptureLinks {
    /// The links of capture `id` of `tenant`, signed now.
    pub fn of(signer: &Signer, id: JobId, tenant: TenantId) -> Expiring<Self> {
        let expires_at = signer.expiry(Utc::now());
        let url = capture_url(id);
        Expiring {
            expires_at,
            links: Self {
                this: signer.sign(&url, tenant, expires_at),
                events: signer.sign(&format!("{url}/events"), tenant, expires_at),
            },
        }
    }
}

impl CaptureView {
    /// The view of a capture job, its links signed by `signer`.
    pub fn of(job: &Job, signer: &Signer) -> Self {
        let planned = job
            .payload
            .get("iterations")
            .and_then(|v| v.as_u64())
            .and_then(|v| u32::try_from(v).ok())
            .unwrap_or(0);
        let progress = job.progress;
        let result = match &job.output {
            Some(JobOutput::Material(m)) => Some(CaptureResult {
                material: m.to_string(),
                url: crate::routes::materials::material_url(*m),
            }),
            _ => None,
        };
        let done = job.state == JobState::Succeeded;
        Self {
            id: job.id.to_string(),
            url: capture_url(job.id),
            kind: job.kind,
            state: job.state,
            iteration: match (done, progress) {
                (true, _) => planned,
                (false, Some(p)) => p.iteration,
                (false, None) => 0,
            },
            total: match (done, progress) {
                (false, Some(p)) => p.total,
                _ => planned,
            },
            loss: progress.and_then(|p| p.loss),
            eta_seconds: match (job.state.is_terminal(), progress) {
                (true, _) => None,
                (false, p) => p.and_then(|p| p.eta_seconds),
            },
            attempts: job.attempts,
            result,
            preview: match (job.state.is_terminal(), progress.and_then(|p| p.preview)) {
                (false, Some(p)) => Some(PreviewView {
                    material: p.material.to_string(),
                    url: crate::routes::materials::material_url(p.material),
                    level: p.level,
                    resolution: p.resolution,
                    iteration: p.iteration,
                }),
                _ => None,
            },
            error: job.error.clone(),
            created_at: job.created_at,
            updated_at: job.updated_at,
            finished_at: job.finished_at,
            signed: SignedCaptureLinks::of(signer, job.id, job.tenant),
        }
    }
}

/// The tenant's capture or edit `id`: malformed ids, other tenants' jobs and render jobs are
/// all [`StoreError::NotFound`].
pub async fn find(store: &Store, tenant: TenantId, id: &str) -> Result<Job, StoreError> {
    let id: JobId = id.parse().map_err(|_| StoreError::NotFound)?;
    let job = store.get(id, tenant).await?;
    // Captures and edits (the optimiser's jobs); render jobs are the server's own business.
    if !job.kind.optimises() {
        return Err(StoreError::NotFound);
    }
    Ok(job)
}
