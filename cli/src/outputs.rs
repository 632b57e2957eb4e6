//! Writing a capture's or a render's files.

use std::path::Path;

use anyhow::{Context, Result};
use swatch_core::maps::{MapPlanes, MapSet, MapView, synthesize};
use swatch_core::render::NormalConvention;
use swatch_core::{Material, Tensor, export};
use swatch_optim::engine::LossRecord;

fn write(dir: &Path, name: &str, bytes: &[u8]) -> Result<()> {
    let path = dir.join(name);
    std::fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// Writes the full set of maps ([`swatch_core::maps::MAP_FILES`]: albedo, 16-bit height,
/// height EXR, roughness, normal, re-render) into `dir`.
pub fn write_maps(dir: &Path, view: &MapView, normals: NormalConvention) -> Result<()> {
    view.write_files(dir, normals)?;
    Ok(())
}

/// Writes everything `swatch capture` promises besides the blob.
pub fn write_capture(
    dir: &Path,
    material: &Material,
    inputs: &Tensor<f32>,
    photo: &Tensor<f32>,
    history: &[LossRecord],
    normals: NormalConvention,
) -> Result<()> {
    let maps = synthesize(material, inputs);
    let planes = MapPlanes::from_tensor(&maps);
    write_maps(dir, &MapView::new(material, &planes), normals)?;
    let image = material.render(&maps);
    let preview = MapSet::new(material, &maps).preview(photo, &image, normals);
    write(dir, "preview.png", &export::png_rgb8(&preview)?)?;
    let json = serde_json::to_vec_pretty(history).context("serialising the loss history")?;
    write(dir, "loss.json", &json)
}

/// Parses a `--normal` value (already restricted to `gl` or `dx` by clap).
pub fn normal_convention(s: &str) -> NormalConvention {
    if s == "dx" {
        NormalConvention::DirectX
    } else {
        NormalConvention::OpenGl
    }
}
