//! `swatch render BLOB --size N --out DIR`: maps from a blob at any resolution.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swatch_core::maps::MapView;

use crate::outputs::write_maps;

/// Arguments of `swatch render`.
#[derive(clap::Args)]
pub struct Args {
    /// The material blob (`material.swatch`).
    blob: PathBuf,
    /// Side of the maps in pixels (1 to 8192, `swatch_core::limits::MAX_MAP_SIZE`).
    #[arg(long, default_value_t = 2048)]
    size: usize,
    /// Normal map convention: gl (OpenGL, green up) or dx (DirectX).
    #[arg(long, default_value = "gl", value_parser = ["gl", "dx"])]
    normal: String,
    /// Grayscale images the material uses as inputs (matched by content hash).
    #[arg(long = "pattern-image")]
    pattern_images: Vec<PathBuf>,
    /// A pattern edit `N=KIND[:key=value,...]` drawn with the material's weights as they are:
    /// the instant preview of what `swatch edit` would fine-tune. Repeatable.
    #[arg(long = "pattern")]
    patterns: Vec<String>,
    /// Where to synthesise: auto (a real GPU if there is one), cpu or gpu.
    #[arg(long, default_value = "auto", value_parser = ["auto", "cpu", "gpu"])]
    device: String,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

/// Runs `swatch render`.
pub fn run(args: Args) -> Result<()> {
    let (mut material, images) = crate::material_file::load(&args.blob, &args.pattern_images)?;
    if !args.patterns.is_empty() {
        let edits = args
            .patterns
            .iter()
            .map(|e| {
                e.parse::<swatch_core::patterns::PatternEdit>()
                    .with_context(|| format!("--pattern {e}"))
            })
            .collect::<Result<Vec<_>>>()?;
        material.patterns = swatch_core::patterns::apply_edits(&material.patterns, &edits)
            .context("applying --pattern")?;
    }
    let started = Instant::now();
    let device: swatch_gpu::Device = args.device.parse()?;
    let planes = swatch_gpu::engines::planes_at(device, &material, args.size, &images)
        .context("synthesising maps")?;
    let synth = started.elapsed();
    let conv = crate::outputs::normal_convention(&args.normal);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    write_maps(&args.out, &MapView::new(&material, &planes), conv)?;
    println!(
        "{}x{} maps (optimised at {}) synthesised in {:.2} s, written in {:.2} s to {}",
        args.size,
        args.size,
        material.r0,
        synth.as_secs_f64(),
        (started.elapsed() - synth).as_secs_f64(),
        args.out.display()
    );
    Ok(())
}
