//! The device, its queue and everything built once per device: the pipeline cache, buffer
//! helpers, the dispatch helper and the one readback path.
//!
//! Adapter choice ([`choose_adapter`], after the caller's [`Device`]) is kept apart from the work
//! ([`GpuContext::from_adapter`]), so tests and tools can hand in an adapter of their own.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use swatch_optim::engine::Device;
use wgpu::util::DeviceExt;

use crate::error::GpuError;
use crate::shaders::Kernel;

/// Threads per workgroup of every one-dimensional kernel (WebGPU's guaranteed minimum of
/// `maxComputeInvocationsPerWorkgroup`). Reductions rely on it: their tree has this width.
pub(crate) const WORKGROUP: u32 = 256;

/// How to pick an adapter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AdapterOptions {
    /// What the caller asked for.
    pub preference: Device,
    /// Accept a software adapter (llvmpipe, lavapipe, WARP) when no real GPU exists. Only
    /// tests should: such an adapter runs slower than the CPU engine.
    pub allow_software: bool,
}

/// Rank of an adapter kind, higher is better; `None` for kinds never chosen.
fn rank(kind: wgpu::DeviceType, allow_software: bool) -> Option<u8> {
    match kind {
        wgpu::DeviceType::DiscreteGpu => Some(4),
        wgpu::DeviceType::IntegratedGpu => Some(3),
        wgpu::DeviceType::VirtualGpu => Some(2),
        wgpu::DeviceType::Cpu if allow_software => Some(1),
        wgpu::DeviceType::Cpu | wgpu::DeviceType::Other => None,
    }
}

/// The index of the adapter to use among adapters of the given kinds, or `None`: the best
/// real GPU (discrete, then integrated, then virtual; the first listed among equals), and a
/// software adapter only when `allow_software` is set.
pub fn choose_adapter(kinds: &[wgpu::DeviceType], allow_software: bool) -> Option<usize> {
    kinds
        .iter()
        .enumerate()
        .filter_map(|(i, &k)| rank(k, allow_software).map(|r| (r, i)))
        // Highest rank wins; among equals the lowest index (max_by_key keeps the last max).
        .max_by_key(|&(r, i)| (r, std::cmp::Reverse(i)))
        .map(|(_, i)| i)
}

/// `groups` workgroups (at least one) as `[x, y, 1]` with `x, y ≤ max` and `x·y ≥ groups`,
/// or `None` when even `max²` is too few.
fn fold_groups(groups: usize, max: u32) -> Option<[u32; 3]> {
    let max = (max as usize).max(1);
    let groups = groups.max(1);
    let x = groups.min(max);
    let y = groups.div_ceil(x);
    (y <= max).then_some([x as u32, y as u32, 1])
}

/// An `f32` array in a device storage buffer. Cloning shares the buffer, it copies nothing.
#[derive(Debug, Clone)]
pub struct GpuArray {
    buffer: wgpu::Buffer,
    len: usize,
}

impl GpuArray {
    /// Number of `f32` values.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when the array holds no value (never for arrays this crate makes).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The underlying buffer, for copies the caller records itself.
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// Size in bytes.
    pub fn byte_len(&self) -> u64 {
        self.len as u64 * 4
    }
}

/// Device, queue, and the state built once per device. Every GPU function takes one.
pub struct GpuContext {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    limits: wgpu::Limits,
    features: wgpu::Features,
    modules: Mutex<HashMap<&'static str, wgpu::ShaderModule>>,
    pipelines: Mutex<HashMap<(&'static str, &'static str), wgpu::ComputePipeline>>,
    /// The first uncaptured device error since it was last taken.
    error: Arc<Mutex<Option<String>>>,
    /// Bytes of storage arrays created so far (for memory reports).
    storage_bytes: std::sync::atomic::AtomicU64,
    /// Read-backs still to fail on purpose (tests of the callers' error paths).
    #[cfg(feature = "fault-injection")]
    failing_reads: std::sync::atomic::AtomicU32,
}

impl std::fmt::Debug for GpuContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuContext")
            .field("adapter", &self.info.name)
            .field("backend", &self.info.backend)
            .finish_non_exhaustive()
    }
}

impl GpuContext {
    /// A context on a real GPU as `preference` asks: `Ok(None)` for [`Device::Cpu`]
    /// and for [`Device::Auto`] without a GPU, [`GpuError::NoAdapter`] for
    /// [`Device::Gpu`] without one. Software adapters are never used.
    pub fn new(preference: Device) -> Result<Option<Self>, GpuError> {
        Self::with_options(AdapterOptions {
            preference,
            allow_software: false,
        })
    }

    /// A context for tests: a real GPU, else a software adapter, else `Ok(None)`.
    pub fn new_for_tests() -> Result<Option<Self>, GpuError> {
        Self::with_options(AdapterOptions {
            preference: Device::Auto,
            allow_software: true,
        })
    }

    /// A context for benchmarks: a real GPU, or with `SWATCH_ALLOW_SOFTWARE=1` a software
    /// adapter (for a dry run of a benchmark meant for a GPU machine); an error without either.
    pub fn for_benchmarks() -> Result<Self, GpuError> {
        let options = AdapterOptions {
            preference: Device::Gpu,
            allow_software: std::env::var("SWATCH_ALLOW_SOFTWARE").as_deref() == Ok("1"),
        };
        // With `Device::Gpu`, no adapter is an error, not `None`.
        Self::with_options(options)?.ok_or(GpuError::NoAdapter {
            seen: String::new(),
        })
    }

    /// A context chosen by `options`; backends follow `WGPU_BACKEND` when it is set.
    pub fn with_options(options: AdapterOptions) -> Result<Option<Self>, GpuError> {
        if options.preference == Device::Cpu {
            return Ok(None);
        }
        let desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        let backends = desc.backends;
        let instance = wgpu::Instance::new(desc);
        let adapters = pollster::block_on(instance.enumerate_adapters(backends));
        let kinds: Vec<_> = adapters.iter().map(|a| a.get_info().device_type).collect();
        match choose_adapter(&kinds, options.allow_software) {
            Some(i) => Self::from_adapter(&adapters[i]).map(Some),
            None if options.preference == Device::Gpu => Err(GpuError::NoAdapter {
                seen: adapters
                    .iter()
                    .map(|a| {
                        let i = a.get_info();
                        format!("{} ({:?})", i.name, i.device_type)
                    })
                    .collect::<Vec<_>>()
                    .join(", "),
            }),
            None => Ok(None),
        }
    }

    /// Opens a device on `adapter` with the adapter's own limits (large storage bindings).
    pub fn from_adapter(adapter: &wgpu::Adapter) -> Result<Self, GpuError> {
        let info = adapter.get_info();
        let limits = adapter.limits();
        // f16 shader arithmetic is optional (the f16 convolution variant); take it if offered.
        let features = adapter.features() & wgpu::Features::SHADER_F16;
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
                label: Some("swatch"),
                required_features: features,
                required_limits: limits.clone(),
                ..Default::default()
            }))?;
        let error = Arc::new(Mutex::new(None::<String>));
        let sink = Arc::clone(&error);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            let mut slot = sink.lock().unwrap_or_else(PoisonError::into_inner);
            slot.get_or_insert_with(|| e.to_string());
        }));
        Ok(Self {
            device,
            queue,
            info,
            limits,
            features,
            modules: Mutex::new(HashMap::new()),
            pipelines: Mutex::new(HashMap::new()),
            error,
            storage_bytes: std::sync::atomic::AtomicU64::new(0),
            #[cfg(feature = "fault-injection")]
            failing_reads: std::sync::atomic::AtomicU32::new(0),
        })
    }

    /// What the adapter says about itself.
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.info
    }

    /// True for a software adapter (only ever chosen when allowed).
    pub fn is_software(&self) -> bool {
        self.info.device_type == wgpu::DeviceType::Cpu
    }

    /// The device.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The queue.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// The device limits in force.
    pub fn limits(&self) -> &wgpu::Limits {
        &self.limits
    }

    /// True when the device runs WGSL `f16` arithmetic (`enable f16;`).
    pub fn has_f16(&self) -> bool {
        self.features.contains(wgpu::Features::SHADER_F16)
    }

    /// The largest buffer one storage binding may hold, in bytes (the adapter's binding
    /// limit, and never more than its largest buffer).
    pub fn max_binding_bytes(&self) -> u64 {
        self.limits
            .max_storage_buffer_binding_size
            .min(self.limits.max_buffer_size)
    }

    /// The first device error recorded since the last call, as an error.
    fn take_error(&self) -> Result<(), GpuError> {
        let mut slot = self.error.lock().unwrap_or_else(PoisonError::into_inner);
        match slot.take() {
            Some(e) => Err(GpuError::Device(e)),
            None => Ok(()),
        }
    }

    fn check_size(&self, len: usize) -> Result<u64, GpuError> {
        let bytes = (len.max(1) as u64).saturating_mul(4);
        let limit = self.max_binding_bytes();
        if bytes > limit {
            return Err(GpuError::TooLarge { bytes, limit });
        }
        self.storage_bytes
            .fetch_add(bytes, std::sync::atomic::Ordering::Relaxed);
        Ok(bytes)
    }

    /// Bytes of storage arrays ([`GpuContext::zeros`], [`GpuContext::upload`]) created
    /// through this context so far, never decreased: an upper bound of the live arrays
    /// (uniforms and readback staging excluded).
    pub fn storage_bytes_allocated(&self) -> u64 {
        self.storage_bytes
            .load(std::sync::atomic::Ordering::Relaxed)
    }

    fn storage_usage() -> wgpu::BufferUsages {
        wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST
    }

    /// A device array of `len` zeros (at least one value: WebGPU binds no empty buffer).
    pub fn zeros(&self, len: usize) -> Result<GpuArray, GpuError> {
        let size = self.check_size(len)?;
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size,
            usage: Self::storage_usage(),
            mapped_at_creation: false,
        });
        Ok(GpuArray { buffer, len })
    }

    /// A device array holding `data`.
    pub fn upload(&self, data: &[f32]) -> Result<GpuArray, GpuError> {
        if data.is_empty() {
            return self.zeros(0);
        }
        self.check_size(data.len())?;
        let buffer = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: bytemuck::cast_slice(data),
                usage: Self::storage_usage(),
            });
        Ok(GpuArray {
            buffer,
            len: data.len(),
        })
    }

    /// Overwrites `array` from offset 0 with `data` (queued before the next submission).
    pub fn write(&self, array: &GpuArray, data: &[f32]) -> Result<(), GpuError> {
        if data.len() > array.len {
            return Err(GpuError::Shape(format!(
                "writing {} values into an array of {}",
                data.len(),
                array.len
            )));
        }
        self.queue
            .write_buffer(&array.buffer, 0, bytemuck::cast_slice(data));
        Ok(())
    }

    /// A fresh command encoder; ops record into it and [`GpuContext::submit`] runs it.
    pub fn encoder(&self) -> wgpu::CommandEncoder {
        self.device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None })
    }

    /// Submits the recorded work (without waiting) and reports any device error so far.
    pub fn submit(&self, encoder: wgpu::CommandEncoder) -> Result<(), GpuError> {
        self.queue.submit([encoder.finish()]);
        self.take_error()
    }

    /// Reads `array` back to the host, waiting for all submitted work: the one readback path.
    pub fn read(&self, array: &GpuArray) -> Result<Vec<f32>, GpuError> {
        #[cfg(feature = "fault-injection")]
        {
            use std::sync::atomic::Ordering;
            let failing = &self.failing_reads;
            if failing
                .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| n.checked_sub(1))
                .is_ok()
            {
                return Err(GpuError::Readback("injected read-back failure".into()));
            }
        }
        let bytes = array.byte_len().max(4);
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut enc = self.encoder();
        enc.copy_buffer_to_buffer(&array.buffer, 0, &staging, 0, bytes);
        self.submit(enc)?;
        let (tx, rx) = std::sync::mpsc::channel();
        let slice = staging.slice(..);
        slice.map_async(wgpu::MapMode::Read, move |r| {
            // The receiver outlives the poll below; a failed send only means it gave up.
            let _ = tx.send(r);
        });
        self.device.poll(wgpu::PollType::wait_indefinitely())?;
        rx.recv()
            .map_err(|_| GpuError::Readback("the map callback never ran".into()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let out = {
            let view = slice
                .get_mapped_range()
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            bytemuck::pod_collect_to_vec::<u8, f32>(&view)
        };
        staging.unmap();
        self.take_error()?;
        Ok(out.into_iter().take(array.len).collect())
    }

    /// Makes the next `n` read-backs fail with [`GpuError::Readback`], as a lost device
    /// would (tests of the callers' error paths; only with the `fault-injection` feature).
    #[cfg(feature = "fault-injection")]
    pub fn fail_next_reads(&self, n: u32) {
        self.failing_reads
            .store(n, std::sync::atomic::Ordering::SeqCst);
    }

    /// Waits until all submitted work is done.
    pub fn wait(&self) -> Result<(), GpuError> {
        self.device.poll(wgpu::PollType::wait_indefinitely())?;
        self.take_error()
    }

    /// The compute pipeline of `kernel`, compiled on first use and cached by shader and entry.
    pub(crate) fn pipeline(&self, kernel: &Kernel) -> Result<wgpu::ComputePipeline, GpuError> {
        let key = (kernel.shader.name, kernel.entry);
        let mut pipelines = self
            .pipelines
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        if let Some(p) = pipelines.get(&key) {
            return Ok(p.clone());
        }
        let shader_error = |message: String| GpuError::Shader {
            shader: kernel.shader.name,
            entry: kernel.entry,
            message,
        };
        let module = {
            let mut modules = self.modules.lock().unwrap_or_else(PoisonError::into_inner);
            match modules.get(kernel.shader.name) {
                Some(m) => m.clone(),
                None => {
                    let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
                    let m = self
                        .device
                        .create_shader_module(wgpu::ShaderModuleDescriptor {
                            label: Some(kernel.shader.name),
                            source: wgpu::ShaderSource::Wgsl(kernel.shader.source.into()),
                        });
                    if let Some(e) = pollster::block_on(scope.pop()) {
                        return Err(shader_error(e.to_string()));
                    }
                    modules.insert(kernel.shader.name, m.clone());
                    m
                }
            }
        };
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = self
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(kernel.entry),
                layout: None,
                module: &module,
                entry_point: Some(kernel.entry),
                compilation_options: Default::default(),
                cache: None,
            });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(shader_error(e.to_string()));
        }
        pipelines.insert(key, pipeline.clone());
        Ok(pipeline)
    }

    /// Workgroup counts for `threads` one-per-element threads in groups of [`WORKGROUP`],
    /// folded into two dimensions when one would exceed the device limit. Kernels rebuild
    /// the linear index as `gid.x + gid.y · num_workgroups.x · WORKGROUP`.
    pub(crate) fn grid(&self, threads: usize) -> Result<[u32; 3], GpuError> {
        self.groups_2d(threads.div_ceil(WORKGROUP as usize))
    }

    /// `groups` workgroups folded into two dimensions.
    pub(crate) fn groups_2d(&self, groups: usize) -> Result<[u32; 3], GpuError> {
        fold_groups(groups, self.limits.max_compute_workgroups_per_dimension)
            .ok_or(GpuError::TooManyWorkgroups { groups })
    }

    /// Checks a dispatch of explicit workgroup counts against the device limit.
    pub(crate) fn check_groups(&self, groups: [u32; 3]) -> Result<(), GpuError> {
        let max = self.limits.max_compute_workgroups_per_dimension;
        if groups.iter().any(|&g| g > max) {
            return Err(GpuError::TooManyWorkgroups {
                groups: groups.iter().map(|&g| g as usize).product(),
            });
        }
        Ok(())
    }

    /// Records one dispatch of `kernel`: `uniform` at binding 0 of group 0, each array at
    /// its binding. The bindings must be exactly those the entry point uses.
    pub(crate) fn dispatch<U: bytemuck::Pod>(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        kernel: &Kernel,
        uniform: &U,
        bindings: &[(u32, &GpuArray)],
        groups: [u32; 3],
    ) -> Result<(), GpuError> {
        let d = self.prepare(kernel, uniform, bindings, groups)?;
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some(kernel.entry),
            timestamp_writes: None,
        });
        d.record(&mut pass);
        Ok(())
    }

    /// One dispatch made ready to record any number of times: its pipeline, its uniform
    /// buffer and its bind group are built here, once.
    pub(crate) fn prepare<U: bytemuck::Pod>(
        &self,
        kernel: &Kernel,
        uniform: &U,
        bindings: &[(u32, &GpuArray)],
        groups: [u32; 3],
    ) -> Result<Dispatch, GpuError> {
        self.check_groups(groups)?;
        let pipeline = self.pipeline(kernel)?;
        let params = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("params"),
                contents: bytemuck::bytes_of(uniform),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let mut entries = Vec::with_capacity(bindings.len() + 1);
        entries.push(wgpu::BindGroupEntry {
            binding: 0,
            resource: params.as_entire_binding(),
        });
        for (binding, array) in bindings {
            entries.push(wgpu::BindGroupEntry {
                binding: *binding,
                resource: array.buffer.as_entire_binding(),
            });
        }
        let bind_group = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(kernel.entry),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        Ok(Dispatch {
            pipeline,
            bind_group,
            groups,
        })
    }

    /// Records every dispatch of `plan`, in order, into one compute pass of `encoder`.
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, plan: &Plan) {
        if plan.steps.is_empty() {
            return;
        }
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("plan"),
            timestamp_writes: None,
        });
        for d in &plan.steps {
            d.record(&mut pass);
        }
    }

    /// Records `plan` into a fresh encoder and submits it (without waiting).
    pub fn run(&self, plan: &Plan) -> Result<(), GpuError> {
        let mut enc = self.encoder();
        self.record(&mut enc, plan);
        self.submit(enc)
    }
}

/// A dispatch with its pipeline and bind group built ([`GpuContext`] makes them).
#[derive(Debug, Clone)]
pub struct Dispatch {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    groups: [u32; 3],
}

impl Dispatch {
    pub(crate) fn record(&self, pass: &mut wgpu::ComputePass<'_>) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.dispatch_workgroups(self.groups[0], self.groups[1], self.groups[2]);
    }
}

/// A list of prepared dispatches, built once and recorded as often as needed: every buffer,
/// uniform and bind group is fixed, so replaying it costs no allocation. Successive
/// dispatches see each other's writes (wgpu orders storage accesses between dispatches).
#[derive(Debug, Clone, Default)]
pub struct Plan {
    steps: Vec<Dispatch>,
}

impl Plan {
    /// An empty plan.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of dispatches.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// True when the plan holds no dispatch.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Appends every dispatch of `other`.
    pub fn extend(&mut self, other: &Plan) {
        self.steps.extend(other.steps.iter().cloned());
    }

    pub(crate) fn push(&mut self, d: Dispatch) {
        self.steps.push(d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wgpu::DeviceType::*;

    #[test]
    fn auto_choice_prefers_a_discrete_gpu_over_an_integrated_one() {
        assert_eq!(
            choose_adapter(&[IntegratedGpu, DiscreteGpu, Cpu], false),
            Some(1)
        );
    }

    #[test]
    fn a_software_adapter_is_never_chosen_unless_allowed() {
        assert_eq!(choose_adapter(&[Cpu, Other], false), None);
        assert_eq!(choose_adapter(&[Other, Cpu], true), Some(1));
    }

    #[test]
    fn a_real_gpu_beats_a_software_adapter_even_when_software_is_allowed() {
        assert_eq!(choose_adapter(&[Cpu, VirtualGpu], true), Some(1));
    }

    #[test]
    fn the_first_of_equal_adapters_is_chosen() {
        assert_eq!(
            choose_adapter(&[IntegratedGpu, IntegratedGpu], false),
            Some(0)
        );
        assert_eq!(choose_adapter(&[], true), None);
    }

    #[test]
    fn workgroups_fold_into_two_dimensions_only_past_the_limit() {
        assert_eq!(fold_groups(0, 8), Some([1, 1, 1]));
        assert_eq!(fold_groups(8, 8), Some([8, 1, 1]));
        assert_eq!(fold_groups(9, 8), Some([8, 2, 1]));
        assert_eq!(fold_groups(64, 8), Some([8, 8, 1]));
        assert_eq!(fold_groups(65, 8), None);
    }

    #[test]
    fn the_cpu_preference_opens_no_device() {
        assert!(matches!(GpuContext::new(Device::Cpu), Ok(None)));
    }
}
