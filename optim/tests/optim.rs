//! End-to-end checks of the optimiser (one integration-test binary for the crate).

mod round_trip {
    use swatch_core::patterns::{ImageInputs, MaterialClass, class_defaults, generate_inputs};
    use swatch_core::{Architecture, Tensor};
    use swatch_optim::capture::{Control, optimise};
    use swatch_optim::engine::{CpuEngine, Engine, initial_state};
    use swatch_optim::metrics::spectrum_distance;
    use swatch_optim::pipeline::render_image;
    use swatch_optim::{GramLoss, Vgg, VggArch};

    /// Renders a target from a known random prior and known patterns, fits a fresh prior to
    /// it, and checks that the Gram loss falls at least tenfold and the re-render matches.
    #[test]
    fn fitting_a_fresh_prior_to_a_known_material_recovers_its_look() {
        let arch = Architecture::default();
        let r = 64;
        let specs = class_defaults(MaterialClass::Stone, 11);
        let inputs: Tensor<f32> =
            generate_inputs(&specs, r, &ImageInputs::new()).expect("patterns");
        let mut truth = initial_state(&arch, 1234).params;
        // A livelier known material than the initialisation: larger weights.
        let n = truth.len() - swatch_optim::pipeline::SCALAR_COUNT;
        truth[..n].iter_mut().for_each(|w| *w *= 2.5);
        let target = render_image(&arch, &truth, &inputs);

        let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 7, [8, 16, 16, 16, 16]);
        let mut loss = GramLoss::new(vgg, &target).expect("loss");
        let start = initial_state(&arch, 99);
        let start_image = render_image(&arch, &start.params, &inputs);
        let (_, td0, _) = loss.value_only(&start_image).expect("loss");
        let mut engine = CpuEngine::new(arch, inputs.clone(), loss, start);
        let history = optimise(&mut engine, 600, 50, |_, _| Control::Continue).expect("optimise");
        assert_eq!(history.len(), 600);

        let fitted = render_image(&arch, &engine.state().expect("state").params, &inputs);
        let vgg: Vgg<f32> = Vgg::random(VggArch::Vgg16, 7, [8, 16, 16, 16, 16]);
        let (_, td1, l1) = GramLoss::new(vgg, &target)
            .expect("loss")
            .value_only(&fitted)
            .expect("loss");
        let spec = spectrum_distance(&fitted, &target);
        let spec0 = spectrum_distance(&start_image, &target);
        println!("TD {td0:.3e} -> {td1:.3e}; L1_32 {l1:.4}; spectrum {spec0:.3} -> {spec:.3}");
        assert!(td1 * 10.0 <= td0, "TD fell only from {td0} to {td1}");
        assert!(
            l1 < 0.03,
            "re-render differs from the target by L1_32 = {l1}"
        );
        assert!(spec < 0.5 * spec0, "spectrum distance {spec0} -> {spec}");
    }
}

/// Edits of a captured material (issue 10): the fine-tune from the parent, guide maps, and
/// pattern edits, each measured on the maps it produces. They run with the pretrained VGG
/// (`SWATCH_VGG_WEIGHTS`; skipped without it unless demanded, see `swatch_testkit`): a random
/// network's Grams say too little about colour for the guide to be measured fairly.
mod edits {
    use std::sync::{Arc, OnceLock};

    use swatch_core::guide::{GuideMap, map_image};
    use swatch_core::maps::synthesize;
    use swatch_core::patterns::{self, ImageInputs, MaterialClass, PatternEdit, generate_inputs};
    use swatch_core::{Architecture, Material, Tensor, export};
    use swatch_optim::Vgg;
    use swatch_optim::capture::{
        self, CaptureSpec, Captured, Control, PhotoSource, Prepared, Progress, ScheduleKind,
        Starts, Watch,
    };
    use swatch_optim::edit::{self, EditSpec, GuideFile};
    use swatch_optim::engine::{CpuMaker, initial_state};
    use swatch_optim::metrics::spectrum_distance;
    use swatch_optim::pipeline::render_image;

    const R: usize = 64;

    /// The pretrained network, loaded once; `None` (the test skips) when it is not there.
    fn vgg() -> Option<Arc<Vgg<f32>>> {
        static VGG: OnceLock<Result<Arc<Vgg<f32>>, String>> = OnceLock::new();
        let got = VGG.get_or_init(|| {
            let p = std::env::var("SWATCH_VGG_WEIGHTS")
                .map_err(|_| "SWATCH_VGG_WEIGHTS is unset (run scripts/test.sh)".to_string())?;
            Vgg::load_safetensors(&p)
                .map(Arc::new)
                .map_err(|e| format!("loading {p}: {e}"))
        });
        match got {
            Ok(v) => Some(v.clone()),
            Err(why) => {
                swatch_testkit::unavailable(swatch_testkit::Need::Weights, why);
                None
            }
        }
    }

    /// A photo rendered from a known lively material on `list`'s patterns.
    fn photo(list: &str) -> Vec<u8> {
        let specs = patterns::parse_list(list).expect("patterns");
        let arch = Architecture {
            inputs: specs.len() as u16,
            ..Architecture::default()
        };
        let inputs = generate_inputs(&specs, R, &ImageInputs::new()).expect("inputs");
        let mut truth = initial_state(&arch, 1234).params;
        let n = truth.len() - swatch_optim::pipeline::SCALAR_COUNT;
        truth[..n].iter_mut().for_each(|w| *w *= 2.5);
        export::png_rgb16(&render_image(&arch, &truth, &inputs)).expect("png")
    }

    fn run(p: &Prepared, vgg: &Arc<Vgg<f32>>) -> Captured {
        capture::run(
            &mut p.clone(),
            vgg.clone(),
            &CpuMaker,
            None,
            50,
            &mut Watch(|_: &Progress| Control::Continue),
        )
        .expect("run")
    }

    fn final_loss(c: &Captured) -> f64 {
        c.history.last().expect("history").terms.total
    }

    /// The parent: `list`'s patterns fitted to `photo` for 500 iterations.
    fn parent(photo: &[u8], list: &str, vgg: &Arc<Vgg<f32>>) -> (Material, f64) {
        let spec = CaptureSpec {
            patterns: patterns::PatternChoice::Explicit(
                patterns::parse_list(list).expect("patterns"),
            ),
            resolution: R as u32,
            iterations: 500,
            seed: 3,
            starts: Starts {
                count: 1,
                ..Starts::default()
            },
            // Every one of the 500 iterations: the edits are judged against this loss.
            schedule: ScheduleKind::Paper,
            ..CaptureSpec::new(MaterialClass::Stone)
        };
        let p = capture::prepare(PhotoSource::Bytes(photo), spec, &ImageInputs::new()).unwrap();
        let c = run(&p, vgg);
        (p.material(&c.state), final_loss(&c))
    }

    fn edit_spec(edits: &[&str], iterations: u32) -> EditSpec {
        EditSpec {
            edits: edits
                .iter()
                .map(|e| e.parse::<PatternEdit>().unwrap())
                .collect(),
            iterations,
        }
    }

    fn maps_of(m: &Material) -> Tensor<f32> {
        let inputs = generate_inputs(&m.patterns, R, &ImageInputs::new()).expect("inputs");
        synthesize(m, &inputs)
    }

    fn params_of(m: &Material) -> Vec<f32> {
        let mut p = m.weights.clone();
        p.extend([
            m.height_scale,
            m.light_scale,
            swatch_optim::pipeline::specular_param(m.specular),
        ]);
        p
    }

    const STONE: &str = "fbm:seed=1;fbm:octaves=3,seed=2;worley:seed=3";

    /// The stone photo and its parent material, captured once for the tests that share them.
    fn stone(vgg: &Arc<Vgg<f32>>) -> &'static (Vec<u8>, Material, f64) {
        static STONE_PARENT: OnceLock<(Vec<u8>, Material, f64)> = OnceLock::new();
        STONE_PARENT.get_or_init(|| {
            let photo = photo(STONE);
            let (parent, loss) = parent(&photo, STONE, vgg);
            (photo, parent, loss)
        })
    }

    #[test]
    fn an_edit_keeps_its_parents_specular_level() {
        let Some(vgg) = vgg() else { return };
        let (photo, parent, _) = stone(&vgg);
        // A parent whose level was fitted (a short capture's), off SPEC.md's 0.04.
        let parent = Material {
            specular: 0.1,
            ..parent.clone()
        };
        let p = edit::prepare(
            &parent,
            PhotoSource::Bytes(photo),
            &edit_spec(&["3=worley:seed=73"], 5),
            &[],
            &ImageInputs::new(),
        )
        .expect("edit");
        assert!(!p.specular.is_fitted());
        let child = p.material(&run(&p, &vgg).state);
        assert_ne!(child.weights, parent.weights, "the edit fine-tuned nothing");
        assert_eq!(child.specular, parent.specular);
    }

    #[test]
    fn a_fine_tune_starts_from_the_parent_and_ends_near_its_loss_where_scratch_does_not() {
        let Some(vgg) = vgg() else { return };
        let (photo, parent, parent_loss) = stone(&vgg);
        let (photo, parent_loss) = (photo.as_slice(), *parent_loss);
        // Re-seed the cells: another layout of the same stone.
        let spec = edit_spec(&["3=worley:seed=73"], 50);
        let p = edit::prepare(
            parent,
            PhotoSource::Bytes(photo),
            &spec,
            &[],
            &ImageInputs::new(),
        )
        .expect("edit");
        // The start is the parent's parameters with fresh Adam moments, not a seeded one.
        let start = p.fresh_state();
        assert_eq!(start.params, params_of(parent));
        assert_eq!(start.iteration(), 0);
        assert!(start.adam.m.iter().all(|&m| m == 0.0));
        let tuned = run(&p, &vgg);
        assert_eq!(tuned.state.iteration(), 50);
        assert_eq!(tuned.chosen_start, None, "no choice of starts for an edit");
        let edit_loss = final_loss(&tuned);
        // The same 50 iterations on the same edited inputs from a fresh initialisation.
        let scratch = Prepared {
            start: None,
            ..p.clone()
        };
        let scratch_loss = final_loss(&run(&scratch, &vgg));
        println!(
            "parent {parent_loss:.4e}; edit after 50: {edit_loss:.4e} (first {:.4e}); \
             scratch after 50: {scratch_loss:.4e}",
            tuned.history[0].terms.total
        );
        assert!(
            edit_loss <= 1.5 * parent_loss,
            "the edit ended at {edit_loss}, the parent at {parent_loss}"
        );
        assert!(
            scratch_loss >= 2.0 * edit_loss,
            "50 iterations from scratch ended at {scratch_loss}, the fine-tune at {edit_loss}"
        );
    }

    /// A uniformly coloured sRGB PNG of the linear albedo `rgb`.
    fn uniform_png(rgb: [f32; 3]) -> Vec<u8> {
        let mut t = Tensor::zeros(3, R, R);
        for (c, v) in rgb.into_iter().enumerate() {
            t.plane_mut(c).fill(export::srgb_encode(v));
        }
        export::png_rgb16(&t).expect("png")
    }

    fn mean_rgb(maps: &Tensor<f32>) -> [f64; 3] {
        let a = map_image(maps, GuideMap::Albedo);
        [0, 1, 2].map(|c| a.plane(c).iter().map(|&v| v as f64).sum::<f64>() / (R * R) as f64)
    }

    #[test]
    fn an_albedo_guide_moves_the_colour_most_of_the_way_and_keeps_the_height() {
        let Some(vgg) = vgg() else { return };
        let (photo, parent, _) = stone(&vgg);
        let before = maps_of(parent);
        let m0 = mean_rgb(&before);
        // Redder: more red, less green and blue.
        let want = [
            (m0[0] + 0.25).min(0.95),
            (m0[1] * 0.6).max(0.01),
            (m0[2] * 0.6).max(0.01),
        ];
        let png = uniform_png(want.map(|v| v as f32));
        let guides = [GuideFile {
            map: GuideMap::Albedo,
            bytes: &png,
        }];
        let p = edit::prepare(
            parent,
            PhotoSource::Bytes(photo),
            &edit_spec(&[], 50),
            &guides,
            &ImageInputs::new(),
        )
        .expect("edit");
        let tuned = run(&p, &vgg);
        let child = p.material(&tuned.state);
        let after = maps_of(&child);
        let m1 = mean_rgb(&after);
        let dist = |a: [f64; 3], b: [f64; 3]| {
            a.iter()
                .zip(&b)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let moved = 1.0 - dist(m1, want) / dist(m0, want);
        let height = |m: &Tensor<f32>| map_image(m, GuideMap::Height);
        let kept = spectrum_distance(&height(&after), &height(&before));
        // For scale: the height spectrum of the same inputs under a fresh prior.
        let fresh = Material {
            weights: initial_state(&parent.arch, 5).params[..parent.weights.len()].to_vec(),
            ..parent.clone()
        };
        let other = spectrum_distance(&height(&maps_of(&fresh)), &height(&before));
        println!(
            "albedo mean {m0:.3?} -> {m1:.3?} (guide {want:.3?}): {:.0}% of the way; \
             height spectrum distance {kept:.3} (fresh prior: {other:.3})",
            moved * 100.0
        );
        assert!(
            moved >= 0.6,
            "the albedo moved only {:.0}% of the way",
            moved * 100.0
        );
        assert!(
            kept <= 0.5 * other,
            "the height spectrum moved by {kept}, a fresh prior's is {other} away"
        );
    }

    /// The period, in pixels, of the row-mean profile of `plane` (`R × R`): `R / k0` with
    /// `k0` the greatest common divisor of the strong frequencies (power at least a quarter
    /// of the largest). Mortar lines make a comb whose harmonics can outweigh its
    /// fundamental, so the strongest frequency alone would not do.
    fn row_period(plane: &[f32]) -> f64 {
        let profile: Vec<f64> = (0..R)
            .map(|y| {
                plane[y * R..(y + 1) * R]
                    .iter()
                    .map(|&v| v as f64)
                    .sum::<f64>()
                    / R as f64
            })
            .collect();
        let mean = profile.iter().sum::<f64>() / R as f64;
        let power: Vec<f64> = (1..=R / 2)
            .map(|k| {
                let (mut re, mut im) = (0.0, 0.0);
                for (y, v) in profile.iter().enumerate() {
                    let a = std::f64::consts::TAU * (k * y) as f64 / R as f64;
                    re += (v - mean) * a.cos();
                    im += (v - mean) * a.sin();
                }
                re * re + im * im
            })
            .collect();
        let max = power.iter().cloned().fold(0.0, f64::max);
        let gcd = |a: usize, b: usize| -> usize {
            let (mut a, mut b) = (a, b);
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a
        };
        let k0 = (1..=R / 2)
            .filter(|k| power[k - 1] >= 0.25 * max)
            .fold(0, gcd);
        R as f64 / k0.max(1) as f64
    }

    #[test]
    fn doubling_brick_rows_halves_the_row_period_of_albedo_and_height() {
        let Some(vgg) = vgg() else { return };
        let list = "bricks:rows=4,seed=1;fbm:seed=2";
        let photo = photo(list);
        let (parent, _) = parent(&photo, list, &vgg);
        let p = edit::prepare(
            &parent,
            PhotoSource::Bytes(&photo),
            &edit_spec(&["1=bricks:rows=8"], 50),
            &[],
            &ImageInputs::new(),
        )
        .expect("edit");
        let child = p.material(&run(&p, &vgg).state);
        let (before, after) = (maps_of(&parent), maps_of(&child));
        for (name, plane) in [("albedo", 2), ("height", 0)] {
            let (p0, p1) = (
                row_period(before.plane(plane)),
                row_period(after.plane(plane)),
            );
            println!("{name}: row period {p0} px -> {p1} px");
            assert_eq!(p0, 16.0, "{name}: the parent's rows");
            assert_eq!(p1, 8.0, "{name}: the edit's rows");
        }
    }
}
