//! Writing a capture's or a render's files.

use std::path::Path;

use anyhow::{Context, Result};
use swatch_core::maps::{MapFormat, MapKind, MapSet, synthesize};
use swatch_core::render::NormalConvention;
use swatch_core::{Material, Tensor, export};
use swatch_optim::engine::LossRecord;

fn write(dir: &Path, name: &str, bytes: &[u8]) -> Result<()> {
    let path = dir.join(name);
    std::fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// Writes albedo.png, height.png (16-bit), height.exr, roughness.png and normal.png.
pub fn write_maps(dir: &Path, set: &MapSet, normals: NormalConvention) -> Result<()> {
    let files = [
        ("albedo.png", MapKind::Albedo, MapFormat::Png),
        ("height.png", MapKind::Height, MapFormat::Png16),
        ("height.exr", MapKind::Height, MapFormat::Exr),
        ("roughness.png", MapKind::Roughness, MapFormat::Png),
        ("normal.png", MapKind::Normal, MapFormat::Png),
    ];
    for (name, kind, format) in files {
        let bytes = set
            .encode(kind, format, normals)
            .with_context(|| format!("encoding {name}"))?;
        write(dir, name, &bytes)?;
    }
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
    let set = MapSet::new(material, &maps);
    write_maps(dir, &set, normals)?;
    let image = material.render(&maps);
    write(dir, "render.png", &export::png_rgb8(&image)?)?;
    let preview = set.preview(photo, &image, normals);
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
