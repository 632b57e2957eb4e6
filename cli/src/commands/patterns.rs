//! `swatch patterns`: the catalogue of pattern kinds, class defaults, and previews.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use swatch_core::patterns::{self, MaterialClass};

/// Arguments of `swatch patterns`.
#[derive(clap::Args)]
pub struct Args {
    /// Print the catalogue as JSON.
    #[arg(long)]
    json: bool,
    /// Write a preview PNG of this pattern spec (e.g. `bricks:rows=8,cols=4,seed=1`).
    #[arg(long)]
    preview: Option<String>,
    /// Preview side in pixels.
    #[arg(long, default_value_t = 512)]
    size: usize,
    /// Where to write the preview.
    #[arg(long, default_value = "pattern.png")]
    out: PathBuf,
}

/// Runs `swatch patterns`.
pub fn run(args: Args) -> Result<()> {
    if let Some(spec) = args.preview {
        let specs = patterns::parse_list(&spec).context("parsing the pattern spec")?;
        let [spec] = specs.as_slice() else {
            bail!("--preview takes exactly one pattern")
        };
        let png = patterns::preview_png(spec, args.size).context("rendering the preview")?;
        std::fs::write(&args.out, png)
            .with_context(|| format!("writing {}", args.out.display()))?;
        println!("wrote {} ({}x{})", args.out.display(), args.size, args.size);
        return Ok(());
    }
    let catalogue = patterns::catalogue();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&catalogue)?);
        return Ok(());
    }
    for kind in patterns::PatternKind::ALL {
        println!("{:<10} {}", kind.name(), kind.description());
        for p in kind.params() {
            let range = if p.integer {
                format!("{}..{} (integer)", p.min, p.max)
            } else {
                format!("{}..{}", p.min, p.max)
            };
            println!(
                "    {:<12} default {:<8} {:<22} {}",
                p.name, p.default, range, p.doc
            );
        }
    }
    println!("\nClass defaults (--class NAME, seed 0):");
    for class in MaterialClass::ALL {
        let specs: Vec<String> = patterns::class_defaults(class, 0)
            .iter()
            .map(patterns::format_spec)
            .collect();
        println!("    {:<8} {}", class.name(), specs.join(";"));
    }
    println!(
        "\nSyntax: KIND[:key=value,...][;KIND...], e.g. fbm:octaves=5,seed=3;bricks:rows=8,cols=4,seed=1"
    );
    Ok(())
}
