//! `swatch`: capture a tileable PBR material from one flash photo, render its maps, and
//! export it for other tools.

mod commands;
mod data_dir;
mod material_file;
mod outputs;

use anyhow::Result;
use clap::{Parser, Subcommand};

/// Tileable PBR materials from one flash photo.
#[derive(Parser)]
#[command(name = "swatch", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Fit a material to a flash photo and write its blob, maps and previews.
    Capture(commands::capture::Args),
    /// Edit a captured material (pattern edits, guide maps) and fine-tune it from its weights.
    Edit(commands::edit::Args),
    /// Render a material blob's maps at any resolution.
    Render(commands::render::Args),
    /// Package a material blob for other tools: glTF, GLB, MaterialX or a zip of every map.
    Export(commands::export::Args),
    /// List pattern kinds and their parameters, or write a preview PNG.
    Patterns(commands::patterns::Args),
    /// Manage the VGG weights the loss uses.
    Weights(commands::weights::Args),
}

fn main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Capture(a) => commands::capture::run(a),
        Command::Edit(a) => commands::edit::run(a),
        Command::Render(a) => commands::render::run(a),
        Command::Export(a) => commands::export::run(a),
        Command::Patterns(a) => commands::patterns::run(a),
        Command::Weights(a) => commands::weights::run(a),
    }
}
