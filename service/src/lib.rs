//! # swatch-service
//!
//! What every long-running Swatch process does the same way: [`init_logging`] (tracing to
//! stderr, filtered by `RUST_LOG`) and [`shutdown_signal`] (SIGTERM or ctrl-c). Both the API
//! server and the worker use it, so neither depends on the other for it.
#![deny(missing_docs)]

use std::io::IsTerminal;

use tracing_subscriber::EnvFilter;

/// Installs the subscriber: `tracing` to stderr (stdout is kept for what scripts read),
/// filtered by `RUST_LOG` (default `info`), coloured only on a terminal. A second call (tests)
/// is a no-op.
pub fn init_logging() {
    let filter = EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new("info"));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .try_init();
}

/// Completes on SIGTERM or ctrl-c.
pub async fn shutdown_signal() {
    let ctrl_c = async {
        if let Err(e) = tokio::signal::ctrl_c().await {
            tracing::error!(error = %e, "cannot listen for ctrl-c");
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(e) => {
                tracing::error!(error = %e, "cannot listen for SIGTERM");
                std::future::pending::<()>().await;
            }
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {}
        _ = term => {}
    }
}
