//! What a worker is told at start-up: where the queue and the objects are, who it is, which
//! jobs it takes, on which device, and how often it renews, checkpoints and polls.

use std::path::PathBuf;
use std::time::Duration;

use swatch_optim::engine::Device;
use swatch_store::{JobKind, MAX_LEASE, MAX_WORKER_ID_LEN};

use crate::WorkerError;

/// Where the VGG of the texture loss comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum VggSource {
    /// A safetensors file (what production workers use).
    File(PathBuf),
    /// Random filters of the given block widths: for tests only (fast, no weights file).
    Random {
        /// Seed of the filters.
        seed: u64,
        /// Channels of the five blocks.
        widths: [usize; 5],
    },
}

/// A worker's configuration; [`WorkerConfig::new`] fills in the defaults.
#[derive(Debug, Clone)]
pub struct WorkerConfig {
    /// `sqlite:...`, a file path or `postgres://...` (see `swatch_store::Store::open`).
    pub database_url: String,
    /// `file:///...`, a folder, `s3://bucket[/prefix]` or `memory://`.
    pub storage_url: String,
    /// This worker's lease-owner name; unique per process (default [`default_worker_id`]).
    pub worker_id: String,
    /// Which engine runs captures.
    pub device: Device,
    /// The job kinds it claims (default both).
    pub kinds: Vec<JobKind>,
    /// Lease taken at each claim and renewed by each heartbeat (default 30 s).
    pub lease: Duration,
    /// Time between heartbeats (default 5 s); must be shorter than `lease`.
    pub heartbeat: Duration,
    /// Iterations between checkpoints (default 100).
    pub checkpoint_every: u32,
    /// Iterations between a capture's preview snapshots (default 200; 0: only the first
    /// report's and each finished level's are published).
    pub preview_every: u32,
    /// Pause between polls while the queue is empty (default 1 s).
    pub poll_interval: Duration,
    /// The VGG weights.
    pub vgg: VggSource,
    /// Threads of this worker's compute pool; `None` shares rayon's global pool. Results are
    /// bit-identical only between runs with the same thread count.
    pub threads: Option<usize>,
    /// How fresh captures choose their initialisation (several starts, the best goes on).
    pub starts: swatch_optim::capture::Starts,
    /// Arithmetic of the GPU engine's VGG convolutions (f32 by default).
    pub gpu_precision: swatch_gpu::ops::conv3x3::Precision,
}

/// Default lease.
pub const DEFAULT_LEASE: Duration = Duration::from_secs(30);
/// Default heartbeat interval.
pub const DEFAULT_HEARTBEAT: Duration = Duration::from_secs(5);
/// Default checkpoint interval in iterations.
pub const DEFAULT_CHECKPOINT_EVERY: u32 = 100;
/// Default preview snapshot interval in iterations.
pub const DEFAULT_PREVIEW_EVERY: u32 = 200;
/// Default idle poll interval.
pub const DEFAULT_POLL_INTERVAL: Duration = Duration::from_secs(1);
/// Most compute threads a worker may ask for.
pub const MAX_THREADS: usize = 1024;

impl WorkerConfig {
    /// A configuration with every default: a fresh worker id, `auto` device, both job kinds.
    pub fn new(
        database_url: impl Into<String>,
        storage_url: impl Into<String>,
        vgg: VggSource,
    ) -> Self {
        Self {
            database_url: database_url.into(),
            storage_url: storage_url.into(),
            worker_id: default_worker_id(),
            device: Device::Auto,
            kinds: vec![JobKind::Capture, JobKind::Edit, JobKind::Render],
            lease: DEFAULT_LEASE,
            heartbeat: DEFAULT_HEARTBEAT,
            checkpoint_every: DEFAULT_CHECKPOINT_EVERY,
            preview_every: DEFAULT_PREVIEW_EVERY,
            poll_interval: DEFAULT_POLL_INTERVAL,
            vgg,
            threads: None,
            starts: swatch_optim::capture::Starts::default(),
            gpu_precision: swatch_gpu::ops::conv3x3::Precision::F32,
        }
    }

    /// Refuses settings that would make the worker misbehave (a heartbeat slower than the
    /// lease loses every job, for instance).
    pub fn validate(&self) -> Result<(), WorkerError> {
        let bad = |m: &str| Err(WorkerError::Config(m.to_owned()));
        if self.worker_id.is_empty()
            || self.worker_id.len() > MAX_WORKER_ID_LEN
            || self.worker_id.chars().any(char::is_control)
        {
            return bad("worker id must be 1..=128 bytes without control characters");
        }
        if self.kinds.is_empty() {
            return bad("a worker needs at least one job kind");
        }
        if self.lease < Duration::from_millis(100) || self.lease > MAX_LEASE {
            return bad("lease must be between 100 ms and 24 h");
        }
        if self.heartbeat.is_zero() || self.heartbeat >= self.lease {
            return bad("heartbeat must be positive and shorter than the lease");
        }
        if self.checkpoint_every == 0 {
            return bad("checkpoint interval must be at least 1 iteration");
        }
        if self.poll_interval.is_zero() || self.poll_interval > Duration::from_secs(3600) {
            return bad("poll interval must be between 1 ns and 1 h");
        }
        if self.threads.is_some_and(|t| t == 0 || t > MAX_THREADS) {
            return bad("threads must be between 1 and 1024");
        }
        if let VggSource::Random { widths, .. } = &self.vgg
            && widths.iter().any(|&w| w == 0 || w > 1024)
        {
            return bad("random VGG widths must be between 1 and 1024");
        }
        Ok(())
    }
}

/// `hostname-pid-random`: unique per process even when several run on one machine.
pub fn default_worker_id() -> String {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .map(|h| {
            h.trim()
                .chars()
                .filter(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '.' | '_'))
                .take(64)
                .collect::<String>()
        })
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "worker".to_owned());
    format!(
        "{host}-{}-{:08x}",
        std::process::id(),
        rand::random::<u32>()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> WorkerConfig {
        WorkerConfig::new(
            "sqlite::memory:",
            "memory://",
            VggSource::Random {
                seed: 1,
                widths: [4; 5],
            },
        )
    }

    #[test]
    fn defaults_are_valid_and_take_every_job_kind() {
        let c = config();
        assert!(c.validate().is_ok());
        assert_eq!(
            c.kinds,
            vec![JobKind::Capture, JobKind::Edit, JobKind::Render]
        );
        assert_eq!(c.lease, Duration::from_secs(30));
        assert_eq!(c.heartbeat, Duration::from_secs(5));
        assert_eq!(c.checkpoint_every, 100);
        assert_eq!(c.device, Device::Auto);
    }

    #[test]
    fn a_heartbeat_not_shorter_than_the_lease_is_refused() {
        let mut c = config();
        c.heartbeat = c.lease;
        assert!(c.validate().is_err());
    }

    #[test]
    fn zero_checkpoint_intervals_threads_and_kinds_are_refused() {
        for f in [
            (|c: &mut WorkerConfig| c.checkpoint_every = 0) as fn(&mut WorkerConfig),
            |c| c.threads = Some(0),
            |c| c.kinds.clear(),
            |c| c.worker_id = "a\nb".into(),
            |c| c.lease = Duration::from_millis(10),
        ] {
            let mut c = config();
            f(&mut c);
            assert!(c.validate().is_err());
        }
    }

    #[test]
    fn worker_ids_differ_between_calls_and_fit_the_store() {
        let (a, b) = (default_worker_id(), default_worker_id());
        assert_ne!(a, b);
        assert!(a.len() <= MAX_WORKER_ID_LEN);
        assert!(a.contains(&std::process::id().to_string()));
    }
}
