//! `swatch export BLOB --format glb|gltf|mtlx|zip --out FILE`: a material packaged for other
//! tools (glTF, GLB, MaterialX, or a zip of every map with a manifest), through
//! `swatch_core::package` as the API serves it.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swatch_core::limits::DEFAULT_EXPORT_SIZE;
use swatch_core::maps::MapSet;
use swatch_core::package::{self, ExportRequest};

/// Arguments of `swatch export`.
#[derive(clap::Args)]
pub struct Args {
    /// The material blob (`material.swatch`).
    blob: PathBuf,
    /// What to write: gltf (self-contained .gltf), glb, mtlx (zip of a MaterialX document and
    /// its textures) or zip (every map, manifest.json, material.gltf and material.mtlx).
    #[arg(long, value_parser = ["gltf", "glb", "mtlx", "zip"])]
    format: String,
    /// Side of the maps in pixels, 1 to 2048 (`swatch_core::limits::MAX_EXPORT_SIZE`).
    #[arg(long, default_value_t = DEFAULT_EXPORT_SIZE)]
    size: u32,
    /// Who it is for: gltf (OpenGL normals), unreal (DirectX normals in the zip) or orm (glTF
    /// with a packed occlusion/roughness/metallic texture).
    #[arg(long, default_value = "gltf", value_parser = ["gltf", "unreal", "orm"])]
    preset: String,
    /// Grayscale images the material uses as inputs (matched by content hash).
    #[arg(long = "pattern-image")]
    pattern_images: Vec<PathBuf>,
    /// Where to synthesise: auto (a real GPU if there is one), cpu or gpu.
    #[arg(long, default_value = "auto", value_parser = ["auto", "cpu", "gpu"])]
    device: String,
    /// Output file.
    #[arg(long)]
    out: PathBuf,
}

/// Runs `swatch export`.
pub fn run(args: Args) -> Result<()> {
    let size = args.size.to_string();
    let req = ExportRequest::parse(&args.format, Some(&size), Some(&args.preset))?;
    let (material, images) = crate::material_file::load(&args.blob, &args.pattern_images)?;
    let started = Instant::now();
    let device: swatch_gpu::Device = args.device.parse()?;
    let maps = swatch_gpu::engines::maps_at(device, &material, req.size as usize, &images)
        .context("synthesising maps")?;
    let synth = started.elapsed();
    // The blob's file stem names the material inside the package (glTF and MaterialX names).
    let name = args
        .blob
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let pkg = package::build(&material, &MapSet::new(&material, &maps), &req, &name)
        .context("building the export")?;
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(&args.out, &pkg.bytes)
        .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "{}x{} maps synthesised in {:.2} s; {} export (preset {}: {}) of {} bytes built in \
         {:.2} s, written to {}",
        req.size,
        req.size,
        synth.as_secs_f64(),
        req.format,
        req.preset,
        req.preset.label(),
        pkg.bytes.len(),
        (started.elapsed() - synth).as_secs_f64(),
        args.out.display()
    );
    Ok(())
}
