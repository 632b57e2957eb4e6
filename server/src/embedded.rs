//! The in-process worker of the embedded default configuration.

use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;

use crate::config::Settings;
use crate::state::AppState;

/// Starts the in-process worker when `settings.worker` is on; it stops when `shutdown` fires.
pub fn start(
    settings: &Settings,
    _state: &AppState,
    _shutdown: CancellationToken,
) -> Option<JoinHandle<()>> {
    if settings.worker {
        tracing::warn!("this build has no in-process worker yet; run swatch-worker processes");
    }
    None
}
