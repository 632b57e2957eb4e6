//! End-to-end tests of the worker against a real SQLite queue and local object storage, with a
//! narrow random VGG so that captures take well under a second.

use std::time::Duration;

use swatch_core::limits::MAX_ITERATIONS;
use swatch_core::maps::strong_etag;
use swatch_core::patterns::{self, PatternSpec};
use swatch_core::{Architecture, Tensor, blob, export};
use swatch_optim::capture;
use swatch_optim::engine::initial_state;
use swatch_store::{
    CaptureJob, JobId, JobKind, JobOutput, JobState, MaterialId, MaterialInput, NewJob,
    ObjectStorage, PatternImageRef, RenderJob, Store, StoreConfig, TenantId,
};
use swatch_worker::{
    Checkpoint, Device, ExecutionOutcome, VggSource, Worker, WorkerConfig, WorkerError,
    checkpoint_key,
};
use tempfile::TempDir;

struct Env {
    _dir: TempDir,
    db_url: String,
    storage_url: String,
    store: Store,
    storage: ObjectStorage,
    tenant: TenantId,
}

async fn env() -> Env {
    let dir = tempfile::tempdir().unwrap();
    let db_url = format!("sqlite://{}", dir.path().join("queue.db").display());
    let objects = dir.path().join("objects");
    let storage_url = objects.display().to_string();
    let store = Store::open_with(
        &db_url,
        StoreConfig {
            retry_base: Duration::from_millis(50),
            retry_cap: Duration::from_millis(200),
            ..StoreConfig::default()
        },
    )
    .await
    .unwrap();
    let storage = ObjectStorage::open(&storage_url).unwrap();
    let tenant = store.ensure_tenant("acme").await.unwrap();
    Env {
        _dir: dir,
        db_url,
        storage_url,
        store,
        storage,
        tenant,
    }
}

fn config(env: &Env) -> WorkerConfig {
    let mut c = WorkerConfig::new(
        env.db_url.clone(),
        env.storage_url.clone(),
        VggSource::Random {
            seed: 7,
            widths: [4, 8, 8, 8, 8],
        },
    );
    c.lease = Duration::from_secs(1);
    c.heartbeat = Duration::from_millis(200);
    c.checkpoint_every = 10;
    c.poll_interval = Duration::from_millis(50);
    c.threads = Some(2);
    // The CPU engine records every iteration's loss, which these tests count.
    c.device = Device::Cpu;
    c
}

async fn worker(env: &Env) -> Worker {
    Worker::with_store(config(env), env.store.clone(), env.storage.clone())
        .await
        .unwrap()
}

/// A textured 96×96 PNG photo (stripes and a blotch, so the Gram loss has something to fit).
fn photo_png() -> Vec<u8> {
    let r = 96;
    let mut t = Tensor::zeros(3, r, r);
    for i in 0..r {
        for j in 0..r {
            let (x, y) = (j as f32 / r as f32, i as f32 / r as f32);
            let stripes = 0.5 + 0.4 * (x * 40.0 + (y * 9.0).sin() * 2.0).sin();
            let blotch = (-((x - 0.4).powi(2) + (y - 0.6).powi(2)) * 20.0).exp();
            t.data[i * r + j] = 0.5 * stripes + 0.3 * blotch;
            t.data[r * r + i * r + j] = 0.35 * stripes + 0.1;
            t.data[2 * r * r + i * r + j] = 0.2 * stripes + 0.05 * blotch;
        }
    }
    export::png_rgb8(&t).unwrap()
}

fn capture_job(photo_key: &str, iterations: u32) -> CaptureJob {
    CaptureJob {
        photo_key: photo_key.into(),
        class: "wood".into(),
        patterns: None,
        pattern_images: Vec::new(),
        resolution: 64,
        iterations,
        seed: 3,
    }
}

async fn enqueue(env: &Env, kind: JobKind, payload: impl serde::Serialize) -> JobId {
    env.store
        .enqueue(&NewJob::new(
            env.tenant,
            kind,
            serde_json::to_value(payload).unwrap(),
        ))
        .await
        .unwrap()
}

async fn put_photo(env: &Env, key: &str) {
    env.storage.put(key, photo_png()).await.unwrap();
}

/// Polls the job until `done` holds (30 s at most).
async fn wait_for(env: &Env, job: JobId, done: impl Fn(&swatch_store::Job) -> bool) {
    let deadline = tokio::time::Instant::now() + Duration::from_secs(30);
    loop {
        let j = env.store.get(job, env.tenant).await.unwrap();
        if done(&j) {
            return;
        }
        assert!(
            tokio::time::Instant::now() < deadline,
            "timed out waiting on job {job}: {j:?}"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

fn material_of(outcome: &ExecutionOutcome) -> MaterialId {
    match outcome {
        ExecutionOutcome::Succeeded {
            output: JobOutput::Material(id),
            ..
        } => *id,
        other => panic!("expected a stored material, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_small_capture_runs_end_to_end_and_stores_a_decodable_material() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = enqueue(&env, JobKind::Capture, capture_job("uploads/photo.png", 20)).await;
    let w = worker(&env).await;

    let outcome = w.try_execute_one().await.unwrap();
    let id = material_of(&outcome);
    assert_eq!(w.try_execute_one().await.unwrap(), ExecutionOutcome::Idle);

    let stored = env.store.get(job, env.tenant).await.unwrap();
    assert_eq!(stored.state, JobState::Succeeded);
    assert_eq!(stored.output, Some(JobOutput::Material(id)));
    let record = env.store.get_material(id, env.tenant).await.unwrap();
    assert_eq!(record.source_job, Some(job));
    let material = blob::decode(&record.blob).unwrap();
    assert_eq!(material.r0, 64);
    assert!(material.weights.iter().all(|w| w.is_finite()));

    let m = &record.metadata;
    assert_eq!(m["class"], "wood");
    assert_eq!(m["resolution"], 64);
    assert_eq!(m["iterations"], 20);
    assert_eq!(m["seed"], 3);
    assert_eq!(m["engine"], "cpu");
    assert!(m["seconds"].as_f64().unwrap() > 0.0);
    let listed = patterns::parse_list(m["patterns"].as_str().unwrap()).unwrap();
    assert_eq!(listed, material.patterns);
    let history = m["history"].as_array().unwrap();
    assert_eq!(history.len(), 20);
    assert_eq!(history[19]["iteration"], 20);
    let final_loss = m["loss"]["total"].as_f64().unwrap();
    assert!(final_loss.is_finite() && final_loss > 0.0);
    assert_eq!(record.loss, Some(final_loss));
    // The optimiser made progress: the last loss is below the first.
    assert!(final_loss < history[0]["total"].as_f64().unwrap());
    // The checkpoint taken at iteration 10 is gone once the result is stored.
    assert!(!env.storage.exists(&checkpoint_key(job)).await.unwrap());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_capture_resumed_from_a_checkpoint_ends_bit_identical_to_an_uninterrupted_run() {
    resumes_bit_identical(None, 10).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_capture_that_chose_among_starts_resumes_bit_identical_too() {
    // Three starts of 5 iterations: the winner goes on from iteration 5, so the first
    // checkpoint (every 10) falls at 15.
    let starts = capture::Starts {
        count: 3,
        warmup: 5,
        min_total: 30,
    };
    resumes_bit_identical(Some(starts), 15).await;
}

/// Runs one 40-iteration capture uninterrupted and one that dies after its first checkpoint
/// and is resumed by another worker; both must store the same blob.
async fn resumes_bit_identical(starts: Option<capture::Starts>, first_checkpoint: u64) {
    let env = env().await;
    let config = |env: &Env| {
        let mut c = config(env);
        if let Some(s) = starts {
            c.starts = s;
        }
        c
    };
    let worker = |env: &Env| {
        let c = config(env);
        let (store, storage) = (env.store.clone(), env.storage.clone());
        async move { Worker::with_store(c, store, storage).await.unwrap() }
    };
    put_photo(&env, "uploads/photo.png").await;
    let reference = enqueue(&env, JobKind::Capture, capture_job("uploads/photo.png", 40)).await;
    let crashed = enqueue(&env, JobKind::Capture, capture_job("uploads/photo.png", 40)).await;

    // The uninterrupted run (the older job is claimed first).
    let w0 = worker(&env).await;
    let first = w0.try_execute_one().await.unwrap();
    assert!(matches!(first, ExecutionOutcome::Succeeded { job, .. } if job == reference));
    let uninterrupted = material_of(&first);
    drop(w0);

    // A worker that "dies" right after its first checkpoint (iteration 10).
    let w1 = Worker::new(config(&env)).await.unwrap();
    w1.simulate_crash_after_checkpoints(1);
    assert_eq!(
        w1.try_execute_one().await.unwrap(),
        ExecutionOutcome::Abandoned { job: crashed }
    );
    drop(w1);
    let j = env.store.get(crashed, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Running);
    assert_eq!(
        j.checkpoint_key.as_deref(),
        Some(checkpoint_key(crashed).as_str())
    );
    let saved = env.storage.get(&checkpoint_key(crashed)).await.unwrap();
    assert_eq!(
        Checkpoint::decode(&saved, crashed)
            .unwrap()
            .state
            .iteration(),
        first_checkpoint
    );

    // A second worker takes it over once the lease has expired, and resumes.
    let w2 = worker(&env).await;
    let deadline = tokio::time::Instant::now() + Duration::from_secs(30);
    let outcome = loop {
        match w2.try_execute_one().await.unwrap() {
            ExecutionOutcome::Idle => {
                assert!(tokio::time::Instant::now() < deadline, "never reclaimed");
                tokio::time::sleep(Duration::from_millis(100)).await;
            }
            other => break other,
        }
    };
    let resumed = material_of(&outcome);
    let a = env
        .store
        .get_material(uninterrupted, env.tenant)
        .await
        .unwrap();
    let b = env.store.get_material(resumed, env.tenant).await.unwrap();
    assert_eq!(b.metadata["resumed_from"], first_checkpoint);
    assert_eq!(b.metadata["attempt"], 2);
    assert_eq!(b.metadata["history"].as_array().unwrap().len(), 40);
    assert_eq!(a.metadata["resumed_from"], serde_json::Value::Null);
    assert_eq!(
        a.blob, b.blob,
        "resumed blob differs from the uninterrupted one"
    );
    assert_eq!(a.loss, b.loss);
    assert!(!env.storage.exists(&checkpoint_key(crashed)).await.unwrap());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cancelling_a_running_capture_stops_it_and_stores_nothing() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = enqueue(
        &env,
        JobKind::Capture,
        capture_job("uploads/photo.png", MAX_ITERATIONS),
    )
    .await;
    let w = worker(&env).await;
    let running = tokio::spawn({
        let w = w.clone();
        async move { w.try_execute_one().await }
    });
    wait_for(&env, job, |j| j.progress.is_some_and(|p| p.iteration >= 10)).await;
    let p = env
        .store
        .get(job, env.tenant)
        .await
        .unwrap()
        .progress
        .unwrap();
    assert_eq!(p.total, MAX_ITERATIONS);
    assert!(p.loss.is_some_and(f64::is_finite));
    env.store.cancel(job, env.tenant).await.unwrap();

    let outcome = tokio::time::timeout(Duration::from_secs(20), running)
        .await
        .expect("the capture did not stop after cancellation")
        .unwrap()
        .unwrap();
    assert_eq!(outcome, ExecutionOutcome::Cancelled { job });
    let j = env.store.get(job, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Cancelled);
    assert_eq!(j.output, None);
    assert!(!env.storage.exists(&checkpoint_key(job)).await.unwrap());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_photos_and_parameters_fail_permanently_with_a_reason() {
    let env = env().await;
    env.storage
        .put("uploads/junk.jpg", b"this is not an image".to_vec())
        .await
        .unwrap();
    let mut truncated = photo_png();
    truncated.truncate(truncated.len() / 2);
    env.storage.put("uploads/cut.png", truncated).await.unwrap();
    put_photo(&env, "uploads/photo.png").await;
    let mut bad_res = capture_job("uploads/photo.png", 20);
    bad_res.resolution = 100;
    let mut bad_class = capture_job("uploads/photo.png", 20);
    bad_class.class = "plasma".into();
    let mut bad_patterns = capture_job("uploads/photo.png", 20);
    bad_patterns.patterns = Some("fbm:octaves=99".into());
    let mut missing_image = capture_job("uploads/photo.png", 20);
    missing_image.patterns = Some(format!("fbm;image:sha256={}", "ab".repeat(32)));

    let cases = [
        (
            enqueue(&env, JobKind::Capture, capture_job("uploads/junk.jpg", 20)).await,
            "not an image",
        ),
        (
            enqueue(&env, JobKind::Capture, capture_job("uploads/cut.png", 20)).await,
            "photo",
        ),
        (
            enqueue(&env, JobKind::Capture, capture_job("uploads/none.png", 20)).await,
            "not found",
        ),
        (enqueue(&env, JobKind::Capture, bad_res).await, "resolution"),
        (
            enqueue(&env, JobKind::Capture, bad_class).await,
            "unknown class",
        ),
        (
            enqueue(&env, JobKind::Capture, bad_patterns).await,
            "octaves",
        ),
        (
            enqueue(&env, JobKind::Capture, missing_image).await,
            "was not uploaded",
        ),
        (
            enqueue(&env, JobKind::Capture, serde_json::json!({"photo_key": 5})).await,
            "invalid capture job",
        ),
    ];
    let w = worker(&env).await;
    for (job, needle) in cases {
        match w.try_execute_one().await.unwrap() {
            ExecutionOutcome::Failed {
                job: j,
                reason,
                retrying,
            } => {
                assert_eq!(j, job);
                assert!(!retrying, "{reason}");
                assert!(
                    reason.contains(needle),
                    "{reason:?} should mention {needle:?}"
                );
            }
            other => panic!("expected a failure for {needle:?}, got {other:?}"),
        }
        let stored = env.store.get(job, env.tenant).await.unwrap();
        assert_eq!(stored.state, JobState::Failed);
        assert_eq!(stored.attempts, 1, "permanent failures are not retried");
        assert!(stored.error.unwrap().contains(needle));
    }
}

/// A material with a user image among its patterns, stored with the image's reference.
async fn material_with_image(env: &Env) -> MaterialId {
    let gray = export::png_gray8(
        &(0..32 * 32)
            .map(|i| ((i * 37) % 101) as f32 / 100.0)
            .collect::<Vec<_>>(),
        32,
        32,
    )
    .unwrap();
    let sha = patterns::sha256(&gray);
    env.storage.put("images/grain.png", gray).await.unwrap();
    let mut specs = patterns::parse_list("fbm;worley;bricks;clouds").unwrap();
    specs.push(PatternSpec::Image { sha256: sha });
    let arch = Architecture {
        inputs: specs.len() as u16,
        ..Architecture::default()
    };
    let material = capture::material(arch, 64, &initial_state(&arch, 5), specs);
    let refs = vec![PatternImageRef {
        sha256: patterns::hex(&sha),
        object_key: "images/grain.png".into(),
    }];
    env.store
        .insert_material(
            env.tenant,
            &MaterialInput {
                blob: blob::encode(&material).unwrap(),
                metadata: serde_json::json!({ "pattern_images": refs }),
                loss: None,
                parent: None,
            },
        )
        .await
        .unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_render_job_writes_a_decodable_map_of_the_asked_size_and_indexes_it() {
    let env = env().await;
    let material = material_with_image(&env).await;
    let w = worker(&env).await;
    for (map, size, format, depth16) in [
        ("normal", 80, "png", false),
        ("albedo", 48, "png16", true),
        ("render", 40, "png", false),
    ] {
        let variant = format!("{map}-{size}-{format}-gl");
        let key = format!("renders/{material}/{variant}");
        let job = enqueue(
            &env,
            JobKind::Render,
            RenderJob {
                material,
                map: map.into(),
                size,
                format: format.into(),
                normal: "gl".into(),
                variant: variant.clone(),
                object_key: key.clone(),
            },
        )
        .await;
        assert_eq!(
            w.try_execute_one().await.unwrap(),
            ExecutionOutcome::Succeeded {
                job,
                output: JobOutput::Object(key.clone())
            }
        );
        let bytes = env.storage.get(&key).await.unwrap();
        let img = image::load_from_memory(&bytes).unwrap();
        assert_eq!((img.width(), img.height()), (size, size));
        assert_eq!(matches!(img, image::DynamicImage::ImageRgb16(_)), depth16);
        let entry = env
            .store
            .get_render(env.tenant, material, &variant)
            .await
            .unwrap()
            .expect("render indexed");
        assert_eq!(entry.render.object_key, key);
        assert_eq!(entry.render.etag, strong_etag(&bytes));
        assert_eq!(entry.render.content_type, "image/png");
        assert_eq!(entry.render.bytes, bytes.len() as u64);
    }

    // A render of a material that does not exist fails permanently.
    let job = enqueue(
        &env,
        JobKind::Render,
        RenderJob {
            material: MaterialId::new(),
            map: "albedo".into(),
            size: 16,
            format: "png".into(),
            normal: "gl".into(),
            variant: "albedo-16-png-gl".into(),
            object_key: "renders/x/albedo".into(),
        },
    )
    .await;
    assert!(matches!(
        w.try_execute_one().await.unwrap(),
        ExecutionOutcome::Failed { job: j, retrying: false, reason } if j == job && reason.contains("not found")
    ));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn graceful_shutdown_checkpoints_and_hands_the_running_job_back() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = enqueue(
        &env,
        JobKind::Capture,
        capture_job("uploads/photo.png", MAX_ITERATIONS),
    )
    .await;
    let w = worker(&env).await;
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let run = tokio::spawn(w.run(async move {
        let _ = stopped.await;
    }));
    wait_for(&env, job, |j| j.progress.is_some_and(|p| p.iteration >= 20)).await;
    stop.send(()).unwrap();
    tokio::time::timeout(Duration::from_secs(20), run)
        .await
        .expect("the worker did not stop")
        .unwrap()
        .unwrap();

    let j = env.store.get(job, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Queued, "{j:?}");
    assert_eq!(j.attempts, 0, "a released job keeps its attempts");
    assert_eq!(j.lease_owner, None);
    assert_eq!(
        j.checkpoint_key.as_deref(),
        Some(checkpoint_key(job).as_str())
    );
    let saved = env.storage.get(&checkpoint_key(job)).await.unwrap();
    let c = Checkpoint::decode(&saved, job).unwrap();
    assert!(
        c.state.iteration() >= 20,
        "checkpoint at {}",
        c.state.iteration()
    );
    assert_eq!(c.history.len() as u64, c.state.iteration());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_gpu_worker_refuses_to_start_on_a_machine_without_a_real_gpu() {
    if swatch_gpu::engines::device_available(Device::Gpu) {
        return;
    }
    let env = env().await;
    let mut c = config(&env);
    c.device = Device::Gpu;
    let err = Worker::with_store(c, env.store.clone(), env.storage.clone())
        .await
        .unwrap_err();
    assert!(matches!(err, WorkerError::GpuUnavailable));
    assert_eq!(
        err.to_string(),
        "GPU engine not available: no real GPU adapter"
    );
}
