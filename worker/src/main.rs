//! `swatch-worker`: a queue worker process. Any number may run, on any machine that reaches
//! the database and the object storage.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::Parser;
use swatch_store::JobKind;
use swatch_worker::{Device, VggSource, Worker, WorkerConfig, default_worker_id};

/// Runs Swatch capture and render jobs from the queue.
#[derive(Parser)]
#[command(name = "swatch-worker", version)]
struct Args {
    /// Database: `sqlite://PATH`, a file path, or `postgres://...`.
    #[arg(long, env = "SWATCH_DATABASE_URL")]
    database_url: String,
    /// Object storage: a folder, `file:///PATH`, or `s3://bucket[/prefix]`.
    #[arg(long, env = "SWATCH_STORAGE")]
    storage: String,
    /// Where captures run: auto, cpu or gpu.
    #[arg(long, default_value = "auto", env = "SWATCH_DEVICE")]
    device: Device,
    /// GPU convolution arithmetic: f32, f16 or f16-forward (needs f16 shaders; the CPU
    /// engine is always f32).
    #[arg(long, default_value = "f32", env = "SWATCH_GPU_PRECISION",
          value_parser = swatch_gpu::ops::conv3x3::Precision::NAMES)]
    gpu_precision: String,
    /// VGG weights (safetensors); default: the data directory's `weights/vgg16-hed.safetensors`.
    #[arg(long, env = "SWATCH_WEIGHTS")]
    weights: Option<PathBuf>,
    /// Lease-owner id (default: hostname-pid-random).
    #[arg(long, env = "SWATCH_WORKER_ID")]
    worker_id: Option<String>,
    /// Job kinds to take: capture, edit, render (comma-separated).
    #[arg(long, default_value = "capture,edit,render", value_delimiter = ',')]
    kinds: Vec<String>,
    /// Lease length in seconds.
    #[arg(long, default_value_t = 30.0)]
    lease: f64,
    /// Seconds between heartbeats (shorter than the lease).
    #[arg(long, default_value_t = 5.0)]
    heartbeat: f64,
    /// Iterations between checkpoints.
    #[arg(long, default_value_t = 100)]
    checkpoint_every: u32,
    /// Iterations between a capture's preview snapshots (0: only the first report's and
    /// each finished level's).
    #[arg(long, default_value_t = swatch_worker::DEFAULT_PREVIEW_EVERY)]
    preview_every: u32,
    /// Seconds between polls of an empty queue.
    #[arg(long, default_value_t = 1.0)]
    poll_interval: f64,
    /// Compute threads (default: one per core).
    #[arg(long, env = "SWATCH_THREADS")]
    threads: Option<usize>,
}

fn seconds(name: &str, v: f64) -> Result<Duration> {
    Duration::try_from_secs_f64(v)
        .with_context(|| format!("--{name} must be a positive number of seconds"))
}

fn kind(name: &str) -> Result<JobKind> {
    match name.trim() {
        "capture" => Ok(JobKind::Capture),
        "render" => Ok(JobKind::Render),
        "edit" => Ok(JobKind::Edit),
        other => bail!("unknown job kind {other:?}: expected capture, edit or render"),
    }
}

fn config(args: Args) -> Result<WorkerConfig> {
    let weights = args
        .weights
        .unwrap_or_else(swatch_core::paths::default_weights);
    if !weights.exists() {
        bail!(
            "VGG weights not found at {} (run `swatch weights import` or pass --weights)",
            weights.display()
        );
    }
    let mut c = WorkerConfig::new(args.database_url, args.storage, VggSource::File(weights));
    c.worker_id = args.worker_id.unwrap_or_else(default_worker_id);
    c.device = args.device;
    c.gpu_precision = args.gpu_precision.parse()?;
    c.kinds = args.kinds.iter().map(|k| kind(k)).collect::<Result<_>>()?;
    c.kinds.dedup();
    c.lease = seconds("lease", args.lease)?;
    c.heartbeat = seconds("heartbeat", args.heartbeat)?;
    c.checkpoint_every = args.checkpoint_every;
    c.preview_every = args.preview_every;
    c.poll_interval = seconds("poll-interval", args.poll_interval)?;
    c.threads = args.threads;
    c.validate()?;
    Ok(c)
}

#[tokio::main]
async fn main() -> Result<()> {
    swatch_service::init_logging();
    let config = config(Args::parse())?;
    let worker = Worker::new(config).await.context("starting the worker")?;
    worker.run(swatch_service::shutdown_signal()).await?;
    Ok(())
}
