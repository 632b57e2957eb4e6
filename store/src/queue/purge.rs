//! Purging finished jobs once they are old enough.

use std::time::Duration;

use super::sql::PURGE;
use crate::db::{ms, on_pool};
use crate::{Store, StoreError};

impl Store {
    /// Deletes jobs that ended more than `older_than` ago (their materials stay); returns how
    /// many.
    pub async fn purge_finished(&self, older_than: Duration) -> Result<u64, StoreError> {
        on_pool!(self, p, b => {
            let done = sqlx::query(PURGE.get(b)).bind(ms(older_than)).execute(p).await?;
            Ok(done.rows_affected())
        })
    }
}
