//! `swatch capture PHOTO --out DIR`: fit a material to a flash photo.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use swatch_core::image_io::{PhotoLimits, load_photo_file};
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternSpec};
use swatch_core::{Architecture, blob};
use swatch_gpu::DevicePreference;
use swatch_optim::capture::{self, Control};
use swatch_optim::engine::initial_state;

use super::weights::load_vgg;
use crate::outputs;

/// Largest iteration count accepted.
const MAX_ITERS: u32 = capture::MAX_ITERATIONS;

/// Arguments of `swatch capture`.
#[derive(clap::Args)]
pub struct Args {
    /// The flash photo (JPEG or PNG).
    photo: PathBuf,
    /// Material class, which picks the default patterns: wood, leather, stone, metal, tiles, fabric.
    #[arg(long, default_value = "wood")]
    class: String,
    /// Input patterns instead of the class defaults, e.g. `fbm:octaves=5,seed=3;bricks:rows=8`.
    /// An item `file:PATH` uses a grayscale image (8- or 16-bit PNG, or JPEG) as an input.
    #[arg(long)]
    patterns: Option<String>,
    /// Optimisation resolution R0: a multiple of 32 from 64 to 1024.
    #[arg(long, default_value_t = 256)]
    res: u32,
    /// Adam iterations.
    #[arg(long, default_value_t = 2000)]
    iters: u32,
    /// Seeds the prior's initialisation and the default noises.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// VGG weights (safetensors); imported on first use when absent.
    #[arg(long)]
    weights: Option<PathBuf>,
    /// Normal map convention: gl (OpenGL, green up) or dx (DirectX).
    #[arg(long, default_value = "gl", value_parser = ["gl", "dx"])]
    normal: String,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Engine: auto (a real GPU if there is one, else the CPU), cpu, or gpu.
    #[arg(long, default_value = "auto", value_parser = ["auto", "cpu", "gpu"])]
    device: String,
    /// GPU convolution arithmetic: f32, f16, or f16-forward (f16 forward pass, f32
    /// gradients); needs an adapter with f16 shaders. The CPU engine is always f32.
    #[arg(long, default_value = "f32", value_parser = swatch_gpu::ops::conv3x3::Precision::NAMES)]
    gpu_precision: String,
}

/// Builds the input pattern list: explicit `--patterns`, or the class defaults.
pub fn resolve_patterns(
    list: Option<&str>,
    class: &str,
    seed: u64,
) -> Result<(Vec<PatternSpec>, ImageInputs)> {
    let mut images = ImageInputs::new();
    let Some(list) = list else {
        let class = MaterialClass::from_name(class).with_context(|| {
            let names: Vec<_> = MaterialClass::ALL.iter().map(|c| c.name()).collect();
            format!(
                "unknown class `{class}`: expected one of {}",
                names.join(", ")
            )
        })?;
        return Ok((patterns::class_defaults(class, seed), images));
    };
    // `file:PATH` items become `image:sha256=…` items whose pixels we load here.
    let mut items = Vec::new();
    for item in list.split(';') {
        let item = item.trim();
        if let Some(path) = item.strip_prefix("file:") {
            let bytes =
                std::fs::read(path).with_context(|| format!("reading pattern image {path}"))?;
            let img = patterns::decode_gray(&bytes)
                .with_context(|| format!("decoding pattern image {path}"))?;
            let hash = patterns::sha256(&bytes);
            let hex: String = hash.iter().map(|b| format!("{b:02x}")).collect();
            images.insert(hash, img);
            items.push(format!("image:sha256={hex}"));
        } else {
            items.push(item.to_string());
        }
    }
    let specs = patterns::parse_list(&items.join(";")).context("parsing --patterns")?;
    Ok((specs, images))
}

/// Checks R0 against SPEC.md's rule.
pub fn check_res(res: u32) -> Result<()> {
    if capture::check_resolution(res).is_err() {
        bail!("--res must be a multiple of 32 between 64 and 1024 (got {res})");
    }
    Ok(())
}

/// Runs `swatch capture`.
pub fn run(args: Args) -> Result<()> {
    check_res(args.res)?;
    if args.iters == 0 || args.iters > MAX_ITERS {
        bail!(
            "--iters must be between 1 and {MAX_ITERS} (got {})",
            args.iters
        );
    }
    let photo = load_photo_file(&args.photo, args.res, &PhotoLimits::default())
        .with_context(|| format!("loading photo {}", args.photo.display()))?;
    let (mut specs, images) = resolve_patterns(args.patterns.as_deref(), &args.class, args.seed)?;
    if args.patterns.is_none() {
        let (_, changes) = patterns::adapt_to_photo(&mut specs, &photo);
        if !changes.is_empty() {
            println!("class defaults fitted to the photo: {}", changes.join(", "));
        }
    }
    let r = args.res as usize;
    let inputs =
        patterns::generate_inputs(&specs, r, &images).context("generating input patterns")?;
    let arch = Architecture {
        inputs: specs.len() as u16,
        ..Architecture::default()
    };
    let vgg = load_vgg(args.weights.as_deref())?;
    let device: DevicePreference = args.device.parse()?;
    let precision: swatch_gpu::ops::conv3x3::Precision = args.gpu_precision.parse()?;
    let mut engine = swatch_gpu::engines::make_engine_with(
        device,
        precision,
        arch,
        inputs.clone(),
        &photo,
        std::sync::Arc::new(vgg),
        initial_state(&arch, args.seed),
    )
    .context("preparing the engine")?;

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let bar = ProgressBar::new(args.iters as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} it  loss {msg}  {elapsed} elapsed, ETA {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let started = Instant::now();
    let mut history = Vec::new();
    let starts = capture::Starts::default();
    bar.set_message(format!(
        "trying {} starts for {} iterations each",
        starts.count, starts.warmup
    ));
    let chosen = capture::choose_start(
        engine.as_mut(),
        &arch,
        args.seed,
        args.iters as u64,
        starts,
        &mut history,
        |k, loss| {
            bar.set_message(format!(
                "start {} of {} reached {loss:.5} after {} iterations",
                k + 1,
                starts.count,
                starts.warmup
            ));
            Control::Continue
        },
    )?;
    capture::optimise_into(
        engine.as_mut(),
        args.iters as u64,
        10,
        &mut history,
        |p, _, _| {
            bar.set_position(p.iteration);
            bar.set_message(format!(
                "{:.5} (TD {:.5}, L1 {:.4})",
                p.loss.total, p.loss.td, p.loss.l1
            ));
            Control::Continue
        },
    )?;
    if let Some(k) = chosen {
        bar.println(format!(
            "start {k} of {} chosen after {} iterations each",
            starts.count, starts.warmup
        ));
    }
    bar.finish();
    let seconds = started.elapsed().as_secs_f64();

    let state = engine.state();
    let material = capture::material(arch, args.res, &state, specs);
    let bytes = blob::encode(&material).context("encoding the material blob")?;
    write(&args.out.join("material.swatch"), &bytes)?;
    let conv = outputs::normal_convention(&args.normal);
    outputs::write_capture(&args.out, &material, &inputs, &photo, &history, conv)?;
    let last = history.last().map(|h| h.terms.total).unwrap_or(f64::NAN);
    println!(
        "{} iterations in {seconds:.1} s ({:.3} s/it), final loss {last:.5}; blob {} bytes; wrote {}",
        args.iters,
        seconds / args.iters as f64,
        bytes.len(),
        args.out.display()
    );
    Ok(())
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}
