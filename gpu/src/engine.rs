//! The GPU engine: `swatch_optim::engine::Engine` with every array on the device.
//!
//! One iteration is prior forward → render → [`GpuLoss`] (value and image gradient) →
//! render backward → prior backward → Adam, recorded into one command encoder per iteration
//! and submitted without waiting. Nothing is read back inside [`Engine::run`] until its
//! last iteration is done: then the loss of that iteration (before its update) is read once.

use std::sync::Arc;

use swatch_core::prior::Layout;
use swatch_core::{Architecture, Tensor};
use swatch_optim::adam::{Adam, AdamConfig};
use swatch_optim::engine::{Engine, EngineError, LossRecord, OptimState};
use swatch_optim::loss::PhotoTerm;
use swatch_optim::pipeline::LossTerms;
use swatch_optim::vgg::Vgg;

use swatch_core::guide::Guide;

use crate::ops::adam::{self, AdamHyper};
use crate::ops::guide::GpuGuide;
use crate::ops::prior::GpuPrior;
use crate::ops::render::{GpuRenderer, ScalarsAt};
use crate::vgg::{GpuLoss, GpuVgg, VggOptions};
use crate::{GpuArray, GpuContext, GpuError};

/// Optimises one capture on the GPU.
pub struct GpuEngine {
    ctx: Arc<GpuContext>,
    r: usize,
    prior: GpuPrior,
    renderer: GpuRenderer,
    loss: GpuLoss,
    /// An edit's guide terms (none for a capture).
    guides: Vec<GpuGuide>,
    inputs: GpuArray,
    /// Prior weights, then H, S and u (as in [`OptimState::params`]).
    params: GpuArray,
    grad: GpuArray,
    m: GpuArray,
    v: GpuArray,
    image: GpuArray,
    d_image: GpuArray,
    d_maps: GpuArray,
    scalars: ScalarsAt,
    /// Whether the specular level moves (see [`swatch_optim::engine::Problem::fit_specular`]).
    fit_specular: bool,
    config: AdamConfig,
    step: u64,
}

impl std::fmt::Debug for GpuEngine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuEngine")
            .field("ctx", &self.ctx)
            .field("resolution", &self.r)
            .field("step", &self.step)
            .finish_non_exhaustive()
    }
}

fn hyper(c: &AdamConfig) -> AdamHyper {
    AdamHyper {
        lr: c.lr,
        beta1: c.beta1,
        beta2: c.beta2,
        eps: c.eps,
    }
}

fn device_error(e: GpuError) -> EngineError {
    EngineError::Device(e.to_string())
}

impl GpuEngine {
    /// An engine for `inputs` (`N × R × R`, N = `arch.inputs`) against `target`
    /// (`3 × h × w` in [0, 1]) under the frozen network `vgg`, starting from `state`.
    pub fn new(
        ctx: Arc<GpuContext>,
        arch: Architecture,
        inputs: &Tensor<f32>,
        target: &Tensor<f32>,
        vgg: &Vgg<f32>,
        state: OptimState,
    ) -> Result<Self, GpuError> {
        Self::with_options(
            ctx,
            arch,
            inputs,
            target,
            vgg,
            state,
            VggOptions::default(),
            PhotoTerm::PAPER,
            &[],
        )
    }

    /// [`GpuEngine::new`] with the texture loss's network run as `options` say (f16
    /// convolutions, for instance), and an edit's guide terms.
    #[allow(clippy::too_many_arguments)]
    pub fn with_options(
        ctx: Arc<GpuContext>,
        arch: Architecture,
        inputs: &Tensor<f32>,
        target: &Tensor<f32>,
        vgg: &Vgg<f32>,
        state: OptimState,
        options: VggOptions,
        photo_term: PhotoTerm,
        guides: &[Guide],
    ) -> Result<Self, GpuError> {
        let r = inputs.h;
        if inputs.c != arch.inputs as usize
            || inputs.w != r
            || inputs.data.len() != inputs.c * r * r
        {
            return Err(GpuError::Shape(format!(
                "inputs are {}×{}×{} ({} values), the prior needs {} square planes",
                inputs.c,
                inputs.h,
                inputs.w,
                inputs.data.len(),
                arch.inputs
            )));
        }
        let weights = Layout::new(&arch).len();
        let n = weights + swatch_optim::pipeline::SCALAR_COUNT;
        state
            .check_len(n)
            .map_err(|e| GpuError::Shape(e.to_string()))?;
        let prior = GpuPrior::new(&ctx, &arch, r, r)?;
        let renderer = GpuRenderer::new(&ctx, r)?;
        let gpu_vgg = GpuVgg::new(&ctx, vgg, options)?.with_tap_balance(photo_term.tap_balance);
        let loss = GpuLoss::with_target_spectrum(
            &ctx,
            gpu_vgg,
            target,
            photo_term.spectrum_weight as f32,
        )?;
        let pixels = r * r;
        let d_maps = ctx.zeros(Architecture::OUTPUTS * pixels)?;
        let guides = guides
            .iter()
            .map(|g| {
                if (g.image.h, g.image.w) != (r, r) {
                    return Err(GpuError::Shape(format!(
                        "the {} guide is {}×{}, the maps {r}×{r}",
                        g.map, g.image.h, g.image.w
                    )));
                }
                GpuGuide::new(&ctx, vgg, options, g, &d_maps)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let me = Self {
            inputs: ctx.upload(&inputs.data)?,
            params: ctx.upload(&state.params)?,
            grad: ctx.zeros(n)?,
            m: ctx.upload(&state.adam.m)?,
            v: ctx.upload(&state.adam.v)?,
            image: ctx.zeros(3 * pixels)?,
            d_image: ctx.zeros(3 * pixels)?,
            d_maps,
            guides,
            scalars: ScalarsAt::from(weights),
            fit_specular: true,
            config: state.adam.config,
            step: state.adam.step,
            ctx,
            r,
            prior,
            renderer,
            loss,
        };
        Ok(me)
    }

    /// The engine with the specular level fitted (the default) or held where the state has it.
    pub fn fitting_specular(mut self, fit: bool) -> Self {
        self.fit_specular = fit;
        self
    }

    /// The context the engine runs on.
    pub fn context(&self) -> &Arc<GpuContext> {
        &self.ctx
    }

    /// Records one iteration (step `t`, 1-based) into `enc`.
    fn record(&mut self, enc: &mut wgpu::CommandEncoder, t: u64) -> Result<(), GpuError> {
        let ctx = &*self.ctx;
        let rr = (self.r, self.r);
        self.prior.forward(ctx, enc, &self.params, &self.inputs)?;
        let maps = self.prior.maps();
        self.renderer
            .forward(ctx, enc, maps, &self.params, self.scalars, &self.image)?;
        self.loss
            .record(ctx, enc, &self.image, rr, Some(&self.d_image))?;
        let maps = self.prior.maps();
        self.renderer.backward(
            ctx,
            enc,
            maps,
            &self.params,
            self.scalars,
            &self.d_image,
            &self.d_maps,
            &self.grad,
            self.scalars,
            self.fit_specular,
        )?;
        for g in &mut self.guides {
            g.record(ctx, enc, self.prior.maps())?;
        }
        self.prior.backward(
            ctx,
            enc,
            &self.params,
            &self.inputs,
            &self.d_maps,
            &self.grad,
        )?;
        adam::step(
            ctx,
            enc,
            &hyper(&self.config),
            t,
            &self.params,
            &self.grad,
            &self.m,
            &self.v,
        )
    }

    fn download(&self) -> Result<OptimState, GpuError> {
        Ok(OptimState {
            params: self.ctx.read(&self.params)?,
            adam: Adam {
                config: self.config,
                m: self.ctx.read(&self.m)?,
                v: self.ctx.read(&self.v)?,
                step: self.step,
            },
        })
    }
}

impl Engine for GpuEngine {
    fn name(&self) -> &'static str {
        "gpu"
    }

    fn run(&mut self, n: u32, history: &mut Vec<LossRecord>) -> Result<LossTerms, EngineError> {
        let nan = LossTerms {
            total: f64::NAN,
            td: f64::NAN,
            l1: f64::NAN,
            spectrum: f64::NAN,
        };
        if n == 0 {
            return Ok(nan);
        }
        for _ in 0..n {
            let mut enc = self.ctx.encoder();
            let t = self.step + 1;
            self.record(&mut enc, t).map_err(device_error)?;
            self.ctx.submit(enc).map_err(device_error)?;
            self.step = t;
        }
        let values = self
            .loss
            .values()
            .ok_or_else(|| EngineError::Device("the loss recorded no values".into()))?;
        let v = self.ctx.read(values).map_err(device_error)?;
        let mut guided = 0.0;
        for g in &self.guides {
            let values = g
                .values()
                .ok_or_else(|| EngineError::Device("a guide recorded no values".into()))?;
            let gv = self.ctx.read(values).map_err(device_error)?;
            guided += gv.first().copied().unwrap_or(f32::NAN) as f64;
        }
        let terms = LossTerms {
            total: v.first().copied().unwrap_or(f32::NAN) as f64 + guided,
            td: v.get(1).copied().unwrap_or(f32::NAN) as f64,
            l1: v.get(2).copied().unwrap_or(f32::NAN) as f64,
            spectrum: v.get(3).copied().unwrap_or(f32::NAN) as f64,
        };
        if !terms.total.is_finite() {
            return Err(EngineError::NonFinite(self.step));
        }
        history.push(LossRecord {
            iteration: self.step,
            terms,
        });
        Ok(terms)
    }

    fn iteration(&self) -> u64 {
        self.step
    }

    fn state(&self) -> Result<OptimState, EngineError> {
        self.download().map_err(device_error)
    }

    fn params(&self) -> Result<Vec<f32>, EngineError> {
        self.ctx.read(&self.params).map_err(device_error)
    }

    fn set_state(&mut self, state: OptimState) -> Result<(), EngineError> {
        state.check_len(self.params.len())?;
        let ctx = &self.ctx;
        ctx.write(&self.params, &state.params)
            .map_err(device_error)?;
        ctx.write(&self.m, &state.adam.m).map_err(device_error)?;
        ctx.write(&self.v, &state.adam.v).map_err(device_error)?;
        self.config = state.adam.config;
        self.step = state.adam.step;
        Ok(())
    }
}
