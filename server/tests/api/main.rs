//! API tests: each starts a server on port 0 with a fresh SQLite file and storage folder, the
//! in-process worker off; work is drained by a test worker's `try_execute_one` (built in
//! `helpers.rs`, feeding the server's metrics as the in-process worker does) or by writing to
//! the store directly.

mod helpers;

mod auth;
mod captures;
mod cors;
mod edits;
mod events;
mod exports;
mod idempotency;
mod maps;
mod materials;
mod openapi;
mod operations;
mod patterns;
mod queue;
mod shutdown;
mod signed;
mod web;
