//! `swatch edit material.swatch --photo PHOTO [--pattern N=SPEC]... [--guide-albedo IMG]...
//! --out DIR`: change a captured material's inputs and/or guide its maps, then fine-tune it
//! from its own weights against the photo it was captured from (the paper's §3.4).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use swatch_core::guide::GuideMap;
use swatch_core::limits;
use swatch_core::patterns::{self, PatternEdit};
use swatch_optim::capture::PhotoSource;
use swatch_optim::edit::{self, EditSpec, GuideFile};

use super::capture::{EngineArgs, fit_and_write};

/// Arguments of `swatch edit`.
#[derive(clap::Args)]
pub struct Args {
    /// The material blob to edit (`material.swatch`); it is not changed.
    material: PathBuf,
    /// The flash photo the material was captured from (the fine-tune's target).
    #[arg(long)]
    photo: PathBuf,
    /// A pattern edit `N=KIND[:key=value,...]` (N from 1): `2=bricks:rows=8` changes input 2's
    /// rows and keeps its other parameters, `2=wood` swaps it for wood rings, `2=file:PATH` for
    /// a grayscale image. Repeatable.
    #[arg(long = "pattern")]
    patterns: Vec<String>,
    /// An albedo guide (sRGB image): the fine-tune pulls the albedo's texture toward it.
    #[arg(long)]
    guide_albedo: Option<PathBuf>,
    /// A roughness guide (grayscale image).
    #[arg(long)]
    guide_roughness: Option<PathBuf>,
    /// A height guide (grayscale image).
    #[arg(long)]
    guide_height: Option<PathBuf>,
    /// Fine-tune iterations.
    #[arg(long, default_value_t = limits::DEFAULT_EDIT_ITERATIONS)]
    iters: u32,
    /// Grayscale images the material already uses as inputs (matched by content hash).
    #[arg(long = "pattern-image")]
    pattern_images: Vec<PathBuf>,
    /// VGG weights (safetensors); imported on first use when absent.
    #[arg(long)]
    weights: Option<PathBuf>,
    /// Normal map convention: gl (OpenGL, green up) or dx (DirectX).
    #[arg(long, default_value = "gl", value_parser = ["gl", "dx"])]
    normal: String,
    /// Output folder (the same files as `swatch capture`, plus edit.json).
    #[arg(long)]
    out: PathBuf,
    /// Engine: auto (a real GPU if there is one, else the CPU), cpu, or gpu.
    #[arg(long, default_value = "auto", value_parser = ["auto", "cpu", "gpu"])]
    device: String,
    /// GPU convolution arithmetic: f32, f16, or f16-forward.
    #[arg(long, default_value = "f32", value_parser = swatch_gpu::ops::conv3x3::Precision::NAMES)]
    gpu_precision: String,
}

/// Runs `swatch edit`.
pub fn run(args: Args) -> Result<()> {
    let (parent, mut images) = crate::material_file::load(&args.material, &args.pattern_images)?;
    let mut edits = Vec::with_capacity(args.patterns.len());
    for text in &args.patterns {
        // `N=file:PATH` becomes `N=image:sha256=…` with the image loaded here.
        let text = match text.split_once("=file:") {
            Some((n, path)) => {
                let bytes =
                    std::fs::read(path).with_context(|| format!("reading pattern image {path}"))?;
                let img = patterns::decode_gray(&bytes)
                    .with_context(|| format!("decoding pattern image {path}"))?;
                let sha = patterns::sha256(&bytes);
                images.insert(sha, img);
                format!("{n}=image:sha256={}", patterns::hex(&sha))
            }
            None => text.clone(),
        };
        edits.push(
            text.parse::<PatternEdit>()
                .with_context(|| format!("--pattern {text}"))?,
        );
    }
    let mut guide_bytes = Vec::new();
    for (map, path) in [
        (GuideMap::Albedo, &args.guide_albedo),
        (GuideMap::Roughness, &args.guide_roughness),
        (GuideMap::Height, &args.guide_height),
    ] {
        if let Some(p) = path {
            let b = std::fs::read(p).with_context(|| format!("reading {}", p.display()))?;
            guide_bytes.push((map, b));
        }
    }
    if edits.is_empty() && guide_bytes.is_empty() {
        bail!("nothing to edit: give at least one --pattern or --guide-*");
    }
    let guides: Vec<GuideFile<'_>> = guide_bytes
        .iter()
        .map(|(map, bytes)| GuideFile { map: *map, bytes })
        .collect();
    let spec = EditSpec {
        edits: edits.clone(),
        iterations: args.iters,
    };
    let mut prepared = edit::prepare(
        &parent,
        PhotoSource::File(&args.photo),
        &spec,
        &guides,
        &images,
    )
    .with_context(|| format!("preparing the edit of {}", args.material.display()))?;
    let engine = EngineArgs {
        weights: args.weights,
        device: args.device,
        gpu_precision: args.gpu_precision,
        normal: args.normal,
        out: args.out,
    };
    let (_, run) = fit_and_write(&mut prepared, &engine)?;
    let last = run.loss;
    let lineage = serde_json::json!({
        "parent": args.material.display().to_string(),
        "photo": args.photo.display().to_string(),
        "patterns": edits.iter().map(ToString::to_string).collect::<Vec<_>>(),
        "guides": guides.iter().map(|g| g.map.name()).collect::<Vec<_>>(),
        "iterations": args.iters,
        "edited_patterns": patterns::format_list(&prepared.patterns),
        "loss": last,
    });
    let path = engine.out.join("edit.json");
    std::fs::write(&path, serde_json::to_vec_pretty(&lineage)?)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
