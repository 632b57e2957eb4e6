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
        let n = truth.len();
        truth[..n - 2].iter_mut().for_each(|w| *w *= 2.5);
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
