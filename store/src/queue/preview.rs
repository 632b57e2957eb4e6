//! Preview materials: a running capture publishes the material it has reached (each finished
//! level of a coarse-to-fine schedule, then snapshots) so that every material route serves it
//! while the job still runs. A preview belongs to its job (`materials.preview_of`), is stored
//! only while the worker holds the job, and goes with the job when it is purged.

use super::sql::{INSERT_PREVIEW, SET_PROGRESS, TRIM_PREVIEWS};
use super::types::{Preview, Progress};
use crate::db::{BEGIN_WRITE, on_pool};
use crate::materials::MaterialInput;
use crate::{JobId, MaterialId, Store, StoreError};

/// Previews kept per job: the newest ones (a capture publishes a handful).
pub const MAX_PREVIEWS_PER_JOB: u32 = 16;

/// A preview to publish: the material and where in the capture it was taken.
#[derive(Debug, Clone, PartialEq)]
pub struct NewPreview {
    /// The material (no parent).
    pub material: MaterialInput,
    /// The schedule level it comes from.
    pub level: u32,
    /// That level's optimisation resolution.
    pub resolution: u32,
    /// The capture's iteration.
    pub iteration: u32,
}

impl Store {
    /// Stores `preview` as a material of `job` if `worker` holds it (running, its lease), and
    /// makes it the job's progress at once (`progress` with the preview set), so readers see
    /// it without waiting for a heartbeat: `Some(preview)`; `None` when the job is no longer
    /// the worker's (nothing stored). Beyond [`MAX_PREVIEWS_PER_JOB`] the oldest previews of
    /// the job are deleted.
    pub async fn publish_preview(
        &self,
        job: JobId,
        worker: &str,
        preview: &NewPreview,
        progress: Progress,
    ) -> Result<Option<Preview>, StoreError> {
        let material = &preview.material;
        let metadata = material.validate()?;
        if material.parent.is_some() {
            return Err(StoreError::Invalid("a preview has no parent".into()));
        }
        let id = MaterialId::new();
        let published = Preview {
            material: id,
            level: preview.level,
            resolution: preview.resolution,
            iteration: preview.iteration,
        };
        let progress = Progress {
            preview: Some(published),
            ..progress
        }
        .to_json()?;
        on_pool!(self, p, b => {
            let mut tx = p.begin_with(BEGIN_WRITE.get(b)).await?;
            let done = sqlx::query(INSERT_PREVIEW.get(b))
                .bind(id.to_string())
                .bind(material.blob.as_slice())
                .bind(metadata.as_str())
                .bind(material.loss)
                .bind(job.to_string())
                .bind(worker)
                .execute(&mut *tx)
                .await?;
            if done.rows_affected() == 0 {
                tx.rollback().await?;
                return Ok(None);
            }
            sqlx::query(SET_PROGRESS.get(b))
                .bind(job.to_string())
                .bind(progress.as_str())
                .execute(&mut *tx)
                .await?;
            sqlx::query(TRIM_PREVIEWS.get(b))
                .bind(job.to_string())
                .bind(i64::from(MAX_PREVIEWS_PER_JOB))
                .execute(&mut *tx)
                .await?;
            tx.commit().await?;
            Ok(Some(published))
        })
    }
}
