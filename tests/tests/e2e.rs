//! End-to-end tests of the real `swatch-server` and `swatch-worker` processes on loopback
//! (see the `swatch_e2e` harness). Each test is bounded in time; the ones that need a worker
//! skip, with a printed reason, without `SWATCH_VGG_WEIGHTS`, and the PostgreSQL ones skip
//! when 127.0.0.1:5432 is unreachable; under `CI=true` or `SWATCH_REQUIRE` (`swatch_testkit`)
//! they fail instead.

#[path = "e2e/bad_input.rs"]
mod bad_input;
#[path = "e2e/browser.rs"]
mod browser;
#[path = "e2e/crash.rs"]
mod crash;
#[path = "e2e/docker.rs"]
mod docker;
#[path = "e2e/load.rs"]
mod load;
#[path = "e2e/pipeline.rs"]
mod pipeline;
#[path = "e2e/previews.rs"]
mod previews;
