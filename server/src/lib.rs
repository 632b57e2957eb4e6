//! # swatch-server
//!
//! The Swatch HTTP API (axum): capture submissions into the durable queue, progress and
//! server-sent events, materials (show, blob, import), maps and flash renders of a material at
//! any size with strong ETags and a render cache, the pattern catalogue and previews, health,
//! readiness and Prometheus metrics. Errors are RFC 9457 `application/problem+json`.
//!
//! The main type is [`Application`]: [`Application::build`] binds the listener first (port 0
//! in tests), [`Application::run_until_stopped`] serves until its shutdown token fires. The
//! route table in [`routes::table`] feeds both the router and the OpenAPI agreement test.
//!
//! The server links no optimiser and no GPU code: maps drawn in the request use
//! [`swatch_core::maps`], large ones are queued as render jobs. Only the `embedded-worker`
//! feature (on by default, for `scripts/serve.sh`) adds an in-process worker ([`embedded`]).
//!
//! ```no_run
//! # async fn run() -> Result<(), Box<dyn std::error::Error>> {
//! use clap::Parser;
//! let settings = swatch_server::config::Cli::parse().serve.settings();
//! let app = swatch_server::Application::build(settings).await?;
//! println!("listening on {}", app.addr());
//! app.run_until_stopped().await?;
//! # Ok(()) }
//! ```
#![deny(missing_docs)]

pub mod auth;
pub mod config;
pub mod cors;
pub mod domain;
#[cfg(feature = "embedded-worker")]
pub mod embedded;
pub mod http_cache;
pub mod metrics;
pub mod middleware;
pub mod problem;
pub mod routes;
pub mod signing;
pub mod startup;
pub mod state;

pub use config::{Limits, Settings};
pub use problem::{Problem, ProblemBody};
pub use startup::{Application, StartupError};
pub use state::AppState;
