//! `swatch capture PHOTO --out DIR`: fit a material to a flash photo.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use swatch_core::blob;
use swatch_core::limits;
use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternChoice};
use swatch_gpu::engines::EngineChoice;
use swatch_optim::capture::{
    self, CaptureSpec, Control, LevelMaterials, Observer, PhotoSource, Progress, RaceRecord,
    RaceStep,
};
use swatch_optim::engine::{Engine, EngineError, LossRecord};

use super::weights::load_vgg;
use crate::outputs;

/// Arguments of `swatch capture`.
#[derive(clap::Args)]
pub struct Args {
    /// The flash photo (JPEG or PNG).
    photo: PathBuf,
    /// Material class, which picks the default patterns: wood, leather, stone, metal, tiles, fabric.
    #[arg(long, default_value = "wood")]
    class: String,
    /// Input patterns: `auto` (candidate sets proposed from the photo, raced, the winner
    /// kept), `class` (the class defaults fitted to the photo), or a list such as
    /// `fbm:octaves=5,seed=3;bricks:rows=8`, where an item `file:PATH` uses a grayscale
    /// image (8- or 16-bit PNG, or JPEG) as an input.
    #[arg(long, default_value = patterns::AUTO)]
    patterns: String,
    /// Optimisation resolution R0: a multiple of 32 from 64 to 1024.
    #[arg(long, default_value_t = limits::DEFAULT_RESOLUTION)]
    res: u32,
    /// Adam iterations, 1 to 10000 (the start choice's warm-up included).
    #[arg(long, default_value_t = limits::DEFAULT_ITERATIONS)]
    iters: u32,
    /// Seeds the prior's initialisation and the default noises.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Iteration schedule: `pyramid` (the default) runs a quarter of the iterations at R0/4 (at
    /// most 300), a quarter at R0/2 (at most 400), then a fifth at R0 (at short budgets up to 200,
    /// from what the coarse levels left), stopping earlier on a plateau (never before 200 there); `paper` runs every iteration
    /// at R0; `plateau` stops once the smoothed loss has fallen by under 1% over 200 iterations
    /// (never before 400).
    #[arg(long, default_value = capture::ScheduleKind::default().name(),
          value_parser = ["paper", "plateau", "pyramid"])]
    schedule: String,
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

/// The `--patterns` choice, with the images the `file:PATH` items of a list name.
pub fn resolve_patterns(list: &str) -> Result<(PatternChoice, ImageInputs)> {
    let mut images = ImageInputs::new();
    if matches!(list.trim(), patterns::AUTO | patterns::CLASS) {
        return Ok((PatternChoice::parse(list)?, images));
    }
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
    Ok((PatternChoice::Explicit(specs), images))
}

/// Reports the capture's progress on a terminal bar.
struct Bar {
    bar: ProgressBar,
    /// When the run began (weights loading included): the first material's time is told from it.
    began: Instant,
}

/// Prints `line` above `bar`, or to stderr where no terminal shows the bar (a script, a
/// log), which would drop it.
fn say(bar: &ProgressBar, line: impl AsRef<str>) {
    if bar.is_hidden() {
        eprintln!("{}", line.as_ref());
    } else {
        bar.println(line);
    }
}

impl Observer for Bar {
    fn race_ran(&mut self, step: &RaceStep, name: &str) -> Control {
        self.bar
            .set_position(step.work.min(self.bar.length().unwrap_or(0)));
        self.bar.set_message(format!(
            "race round {} of {}: {name} reached {:.5}",
            step.round + 1,
            step.rounds,
            step.score
        ));
        Control::Continue
    }

    fn race_decided(&mut self, record: &RaceRecord) {
        say(&self.bar, race_summary(record));
    }

    fn level_finished(
        &mut self,
        index: usize,
        level: &capture::Level,
        _: &dyn Engine,
        iteration: u64,
    ) -> Result<(), EngineError> {
        say(
            &self.bar,
            format!(
                "level {index} ({r}²) done at iteration {iteration}",
                r = level.resolution
            ),
        );
        Ok(())
    }

    fn start_looked(
        &mut self,
        _: &dyn Engine,
        iteration: u64,
        loss: f64,
        _: &LevelMaterials,
    ) -> Control {
        say(
            &self.bar,
            format!(
                "first material at iteration {iteration} (loss {loss:.5}), {:.1} s in",
                self.began.elapsed().as_secs_f64()
            ),
        );
        Control::Continue
    }

    fn start_tried(&mut self, k: u32, count: u32, loss: f64) -> Control {
        self.bar
            .set_message(format!("start {} of {count} reached {loss:.5}", k + 1));
        Control::Continue
    }

    fn progress(
        &mut self,
        p: &Progress,
        _: &dyn Engine,
        _: &[LossRecord],
    ) -> Result<Control, EngineError> {
        self.bar.set_position(p.iteration);
        self.bar.set_message(format!(
            "{:.5} (TD {:.5}, L1 {:.4})",
            p.loss.total, p.loss.td, p.loss.l1
        ));
        Ok(Control::Continue)
    }
}

/// Runs `swatch capture`.
pub fn run(args: Args) -> Result<()> {
    let class: MaterialClass = args.class.parse()?;
    let (choice, images) = resolve_patterns(&args.patterns)?;
    let spec = CaptureSpec {
        class,
        patterns: choice,
        resolution: args.res,
        iterations: args.iters,
        seed: args.seed,
        starts: capture::Starts::default(),
        schedule: capture::ScheduleKind::parse(&args.schedule)
            .with_context(|| format!("unknown schedule {:?}", args.schedule))?,
    };
    spec.check()?;
    let mut prepared = capture::prepare(PhotoSource::File(&args.photo), spec, &images)
        .with_context(|| format!("preparing the capture of {}", args.photo.display()))?;
    if prepared.candidates.len() > 1 {
        let names: Vec<&str> = prepared
            .candidates
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        println!("racing {} input sets: {}", names.len(), names.join(", "));
    } else if !prepared.adapted.is_empty() {
        println!(
            "class defaults fitted to the photo: {}",
            prepared.adapted.join(", ")
        );
    }
    let engine = EngineArgs {
        weights: args.weights,
        device: args.device,
        gpu_precision: args.gpu_precision,
        normal: args.normal,
        out: args.out,
    };
    fit_and_write(&mut prepared, &engine)?;
    Ok(())
}

/// One line per candidate of a race: its scores, the winner marked.
fn race_summary(record: &RaceRecord) -> String {
    let mut lines = vec![format!(
        "race decided: {} ({} rounds of {:?} iterations)",
        record.winner_name(),
        record.plan.rounds.len(),
        record.plan.rounds
    )];
    for (i, e) in record.entries.iter().enumerate() {
        let scores: Vec<String> = e
            .scores
            .iter()
            .map(|s| s.map_or("-".into(), |v| format!("{v:.5}")))
            .collect();
        let mark = if i == record.winner { "*" } else { " " };
        lines.push(format!(
            " {mark} {:<24} {}  {}",
            e.name,
            scores.join(" "),
            e.patterns
        ));
    }
    lines.join("\n")
}

/// How an optimisation runs and where it writes: what `swatch capture` and `swatch edit`
/// share.
pub struct EngineArgs {
    /// VGG weights, imported on first use when absent.
    pub weights: Option<PathBuf>,
    /// `auto`, `cpu` or `gpu`.
    pub device: String,
    /// GPU convolution arithmetic.
    pub gpu_precision: String,
    /// `gl` or `dx`.
    pub normal: String,
    /// Output folder.
    pub out: PathBuf,
}

/// Runs `prepared` with a progress bar and writes the material's blob, maps, previews and
/// loss history into `engine.out`; returns the material and the run.
pub fn fit_and_write(
    prepared: &mut capture::Prepared,
    engine: &EngineArgs,
) -> Result<(swatch_core::Material, capture::Captured)> {
    let began = Instant::now();
    let iters = prepared.spec.iterations;
    let vgg = std::sync::Arc::new(load_vgg(engine.weights.as_deref())?);
    let maker = EngineChoice {
        device: engine.device.parse()?,
        precision: engine.gpu_precision.parse()?,
    };
    std::fs::create_dir_all(&engine.out)
        .with_context(|| format!("creating {}", engine.out.display()))?;
    let bar = ProgressBar::new(u64::from(iters));
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} it  loss {msg}  {elapsed} elapsed, ETA {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let starts = prepared.spec.starts;
    let choosing = prepared.start.is_none() && starts.count > 1 && prepared.candidates.is_empty();
    if choosing && u64::from(iters) >= starts.min_total {
        bar.set_message(format!(
            "trying {} starts for {} iterations each",
            starts.count, starts.warmup
        ));
    }
    let started = Instant::now();
    let mut observer = Bar { bar, began };
    let out = capture::run(
        prepared,
        vgg,
        &maker,
        None,
        capture::REPORT_EVERY,
        &mut observer,
    )
    .context("optimising")?;
    let bar = observer.bar;
    if let Some(k) = out.chosen_start {
        say(
            &bar,
            format!(
                "start {k} of {} chosen after {} iterations each",
                starts.count, starts.warmup
            ),
        );
    }
    bar.finish();
    let seconds = started.elapsed().as_secs_f64();

    let material = prepared.material(&out.state);
    let bytes = blob::encode(&material).context("encoding the material blob")?;
    write(&engine.out.join("material.swatch"), &bytes)?;
    let conv = outputs::normal_convention(&engine.normal);
    outputs::write_capture(
        &engine.out,
        &material,
        &prepared.inputs,
        &prepared.photo,
        &out.history,
        conv,
    )?;
    if let Some(race) = &out.race {
        let json = serde_json::to_vec_pretty(race).context("serialising the race")?;
        write(&engine.out.join("race.json"), &json)?;
    }
    let last = out.loss.map_or(f64::NAN, |l| l.total);
    if let Some(capture::StopReason::Plateau { iteration, gain }) = out.stop {
        println!(
            "stopped on a plateau at iteration {iteration} (smoothed loss fell {:.2}% over the last window)",
            100.0 * gain
        );
    }
    // In the capture's iterations (a race's included), fewer than asked after a plateau.
    let done = out.state.iteration() + prepared.race_offset();
    println!(
        "{done} iterations in {seconds:.1} s ({:.3} s/it, {} engine), final loss {last:.5}; specular level {:.3}; blob {} bytes; wrote {}",
        seconds / done.max(1) as f64,
        out.engine,
        material.specular,
        bytes.len(),
        engine.out.display()
    );
    Ok((material, out))
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}
