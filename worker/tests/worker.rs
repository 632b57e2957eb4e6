//! End-to-end tests of the worker against a real SQLite queue and local object storage, with a
//! narrow random VGG so that captures take well under a second.

use std::time::Duration;

use swatch_core::limits::MAX_ITERATIONS;
use swatch_core::maps::strong_etag;
use swatch_core::patterns::{self, PatternSpec};
use swatch_core::schedule::ScheduleKind;
use swatch_core::{Architecture, Tensor, blob, export};
use swatch_optim::capture;
use swatch_optim::engine::initial_state;
use swatch_store::{
    CaptureJob, EditJob, GuideRef, JobId, JobKind, JobOutput, JobState, MaterialId, MaterialInput,
    MaterialRecord, NewJob, ObjectStorage, PatternImageRef, RenderJob, Store, StoreConfig,
    TenantId, guide_key,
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
        schedule: None,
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
    resumes_bit_identical(None, capture_job("uploads/photo.png", 40), 1, 10).await;
}

/// A coarse-to-fine capture at 128²: 64² first, then 128².
fn pyramid_job(iterations: u32) -> CaptureJob {
    CaptureJob {
        schedule: Some(ScheduleKind::Pyramid),
        resolution: 128,
        ..capture_job("uploads/photo.png", iterations)
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_pyramid_capture_publishes_its_finished_levels_and_snapshots_as_previews() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = enqueue(&env, JobKind::Capture, &pyramid_job(80)).await;
    let mut c = config(&env);
    c.preview_every = 20;
    let w = Worker::with_store(c, env.store.clone(), env.storage.clone())
        .await
        .unwrap();
    let result = material_of(&w.try_execute_one().await.unwrap());
    let mut previews = env.store.list_previews(job, env.tenant).await.unwrap();
    previews.sort_by_key(|p| p.metadata["iteration"].as_u64());
    // 20 iterations at 64², then 60 at 128², reported every 10: the first report, the first
    // level's end (20), then snapshots 20 or more apart; the last level's end (80) is the
    // result.
    let at: Vec<u64> = previews
        .iter()
        .map(|p| p.metadata["iteration"].as_u64().unwrap())
        .collect();
    assert_eq!(at, [10, 20, 40, 60]);
    for (i, p) in previews.iter().enumerate() {
        assert_eq!(
            (p.preview_of, p.source_job, p.parent),
            (Some(job), None, None)
        );
        let m = blob::decode(&p.blob).unwrap();
        assert_eq!(m.r0, if i < 2 { 64 } else { 128 }, "preview {i}");
        assert_eq!(p.metadata["level"], u64::from(i >= 2));
        assert!(p.loss.is_some_and(f64::is_finite));
    }
    let last = blob::decode(
        &env.store
            .get_material(result, env.tenant)
            .await
            .unwrap()
            .blob,
    );
    assert_ne!(
        last.unwrap().weights,
        blob::decode(&previews[3].blob).unwrap().weights
    );
    assert_eq!(
        env.store
            .get_material(result, env.tenant)
            .await
            .unwrap()
            .preview_of,
        None
    );
    // Another tenant sees none; a one-level capture of 20 publishes its first report's.
    let other = env.store.ensure_tenant("other").await.unwrap();
    assert!(
        env.store
            .list_previews(job, other)
            .await
            .unwrap()
            .is_empty()
    );
    let flat = enqueue(&env, JobKind::Capture, capture_job("uploads/photo.png", 20)).await;
    w.try_execute_one().await.unwrap();
    assert_eq!(
        env.store
            .list_previews(flat, env.tenant)
            .await
            .unwrap()
            .len(),
        1
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_start_choice_shows_its_first_start_before_the_choice_is_made() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = enqueue(
        &env,
        JobKind::Capture,
        &capture_job("uploads/photo.png", 30),
    )
    .await;
    let mut c = config(&env);
    // Two starts of 6 iterations, the first shown after 3; reports every 10.
    c.starts = capture::Starts {
        count: 2,
        warmup: 6,
        min_total: 20,
        look: 3,
    };
    c.preview_every = 100;
    let w = Worker::with_store(c, env.store.clone(), env.storage.clone())
        .await
        .unwrap();
    let result = material_of(&w.try_execute_one().await.unwrap());
    let mut previews = env.store.list_previews(job, env.tenant).await.unwrap();
    previews.sort_by_key(|p| p.metadata["iteration"].as_u64());
    // The look at the first start's third iteration, then the first report of the chosen
    // start's optimisation, 10 iterations after its warm-up's 6.
    let at: Vec<u64> = previews
        .iter()
        .map(|p| p.metadata["iteration"].as_u64().unwrap())
        .collect();
    assert_eq!(at, [3, 16]);
    let weights = |b: &[u8]| blob::decode(b).unwrap().weights;
    let last = weights(
        &env.store
            .get_material(result, env.tenant)
            .await
            .unwrap()
            .blob,
    );
    assert_ne!(weights(&previews[0].blob), weights(&previews[1].blob));
    assert_ne!(weights(&previews[1].blob), last);
    assert!(previews.iter().all(|p| p.loss.is_some_and(f64::is_finite)));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_pyramid_capture_resumes_bit_identical_from_either_level() {
    // 20 iterations at 64², then 60 at 128²; checkpoints at 10 (inside the first level), 20
    // (its end: the state the second starts from) and 30 (inside the second).
    for (crash_after, at) in [(1, 10), (2, 20), (3, 30)] {
        resumes_bit_identical(None, pyramid_job(80), crash_after, at).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_capture_that_chose_among_starts_resumes_bit_identical_too() {
    // Three starts of 5 iterations, the first shown after 2 (a preview): the winner goes on
    // from iteration 5, so the first checkpoint (every 10) falls at 15.
    let starts = capture::Starts {
        count: 3,
        warmup: 5,
        min_total: 30,
        look: 2,
    };
    resumes_bit_identical(Some(starts), capture_job("uploads/photo.png", 40), 1, 15).await;
}

/// Runs `job` uninterrupted and once more dying after its `crash_after`-th checkpoint (the
/// state at iteration `checkpoint`) and resumed by another worker; both must store the same
/// blob.
async fn resumes_bit_identical(
    starts: Option<capture::Starts>,
    job: CaptureJob,
    crash_after: u32,
    checkpoint: u64,
) {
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
    let reference = enqueue(&env, JobKind::Capture, &job).await;
    let crashed = enqueue(&env, JobKind::Capture, &job).await;

    // The uninterrupted run (the older job is claimed first).
    let w0 = worker(&env).await;
    let first = w0.try_execute_one().await.unwrap();
    assert!(matches!(first, ExecutionOutcome::Succeeded { job, .. } if job == reference));
    let uninterrupted = material_of(&first);
    drop(w0);

    // A worker that "dies" right after a checkpoint.
    let w1 = Worker::new(config(&env)).await.unwrap();
    w1.simulate_crash_after_checkpoints(crash_after);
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
        checkpoint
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
    assert_eq!(b.metadata["resumed_from"], checkpoint);
    assert_eq!(b.metadata["attempt"], 2);
    let planned = b.metadata["schedule"]["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["iterations"].as_u64().unwrap())
        .sum::<u64>();
    assert_eq!(
        b.metadata["history"].as_array().unwrap().len() as u64,
        planned
    );
    assert_eq!(b.metadata["schedule"], a.metadata["schedule"]);
    // The 96 px photo has detail above a 64² grid, none above 128²: its law is recorded (the
    // same on resume) where it has one.
    let bands = b.metadata["detail_law"]["band_levels"]
        .as_array()
        .map(Vec::len);
    assert_eq!(
        bands.is_some_and(|n| n > 0),
        job.resolution < 96,
        "{}",
        b.metadata["detail_law"]
    );
    assert_eq!(b.metadata["detail_law"], a.metadata["detail_law"]);
    assert_eq!(
        b.metadata["tap_balance"],
        swatch_optim::loss::CAPTURE_TAP_BALANCE
    );
    assert_eq!(
        b.metadata["spectrum_weight"],
        swatch_optim::loss::CAPTURE_SPECTRUM_WEIGHT
    );
    let levels = b.metadata["schedule"]["levels"].as_array().unwrap().len();
    assert_eq!(levels, if job.resolution == 128 { 2 } else { 1 });
    assert_eq!(a.metadata["resumed_from"], serde_json::Value::Null);
    assert_eq!(
        a.blob, b.blob,
        "resumed blob differs from the uninterrupted one"
    );
    assert_eq!(a.loss, b.loss);
    assert!(!env.storage.exists(&checkpoint_key(crashed)).await.unwrap());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_raced_capture_records_its_race_and_resumes_with_the_same_winner() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    let job = CaptureJob {
        patterns: Some("auto".into()),
        // The shortest capture on one level (an old payload's paper schedule) that races.
        ..capture_job(
            "uploads/photo.png",
            swatch_optim::capture::MIN_RACE_TOTAL_AT_R0 as u32,
        )
    };
    let reference = enqueue(&env, JobKind::Capture, &job).await;
    let crashed = enqueue(&env, JobKind::Capture, &job).await;
    let w0 = worker(&env).await;
    let first = w0.try_execute_one().await.unwrap();
    assert!(matches!(first, ExecutionOutcome::Succeeded { job, .. } if job == reference));
    let a = env
        .store
        .get_material(material_of(&first), env.tenant)
        .await
        .unwrap();
    drop(w0);
    assert_eq!(a.metadata["patterns_choice"], "auto");
    let race = &a.metadata["race"];
    let entries = race["entries"].as_array().expect("race entries");
    assert!(entries.len() >= 2, "{race}");
    assert_eq!(entries[0]["name"], "class");
    let winner = race["winner"].as_u64().unwrap() as usize;
    assert_eq!(a.metadata["patterns"], entries[winner]["patterns"]);
    // The stored material's inputs are the winner's.
    let material = swatch_core::blob::decode(&a.blob).unwrap();
    assert_eq!(
        swatch_core::patterns::format_list(&material.patterns),
        entries[winner]["patterns"].as_str().unwrap()
    );

    // Killed after its first checkpoint (past the race), resumed by another worker.
    let w1 = Worker::new(config(&env)).await.unwrap();
    w1.simulate_crash_after_checkpoints(1);
    assert_eq!(
        w1.try_execute_one().await.unwrap(),
        ExecutionOutcome::Abandoned { job: crashed }
    );
    drop(w1);
    let saved = env.storage.get(&checkpoint_key(crashed)).await.unwrap();
    let checkpoint = Checkpoint::decode(&saved, crashed).unwrap();
    assert_eq!(
        checkpoint.race.as_ref().map(|r| r.winner),
        Some(winner),
        "the checkpoint carries the race's outcome"
    );
    let w2 = worker(&env).await;
    let deadline = tokio::time::Instant::now() + Duration::from_secs(60);
    let outcome = loop {
        match w2.try_execute_one().await.unwrap() {
            ExecutionOutcome::Idle => {
                assert!(tokio::time::Instant::now() < deadline, "never reclaimed");
                tokio::time::sleep(Duration::from_millis(100)).await;
            }
            other => break other,
        }
    };
    let b = env
        .store
        .get_material(material_of(&outcome), env.tenant)
        .await
        .unwrap();
    assert_eq!(b.metadata["attempt"], 2);
    assert!(b.metadata["resumed_from"].as_u64().unwrap() > 0);
    assert_eq!(b.metadata["race"]["winner"], race["winner"]);
    assert_eq!(b.metadata["patterns"], a.metadata["patterns"]);
    assert_eq!(a.blob, b.blob, "the resumed race's blob differs");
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

// ---------------------------------------------------------------------------------------------
// Edit jobs (issue 10): a stored material fine-tuned from its own weights after pattern edits
// and/or toward guide maps; the result is a child material, the parent never changes.

/// The parent's inputs, explicit so that edits of them are known exactly.
const PARENT_PATTERNS: &str = "fbm:seed=1;worley:seed=2;clouds:seed=3";
/// Input 1 re-seeded: only the seed changes.
const RESEED: &str = "1=fbm:seed=9";

/// Captures the parent the edits start from (64², 20 iterations, explicit patterns) with `w`.
async fn captured_parent(env: &Env, w: &Worker) -> MaterialId {
    put_photo(env, "uploads/photo.png").await;
    let mut job = capture_job("uploads/photo.png", 20);
    job.patterns = Some(PARENT_PATTERNS.into());
    let job = enqueue(env, JobKind::Capture, job).await;
    let outcome = w.try_execute_one().await.unwrap();
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job: j, .. } if j == job));
    let id = material_of(&outcome);
    let record = env.store.get_material(id, env.tenant).await.unwrap();
    // Captures record their photo, which is what an edit fine-tunes against.
    assert_eq!(record.metadata["photo_key"], "uploads/photo.png");
    assert_eq!(record.parent, None);
    id
}

fn edit_job(parent: MaterialId, edits: &[&str], guides: Vec<GuideRef>, iterations: u32) -> EditJob {
    EditJob {
        parent,
        photo_key: "uploads/photo.png".into(),
        edits: edits.iter().map(|e| (*e).to_owned()).collect(),
        pattern_images: Vec::new(),
        guides,
        iterations,
    }
}

/// A reddish 96×96 PNG with a checker, unlike the photo, to steer the albedo toward.
fn guide_png() -> Vec<u8> {
    let r = 96;
    let mut t = Tensor::zeros(3, r, r);
    for i in 0..r {
        for j in 0..r {
            let check = if (i / 12 + j / 12) % 2 == 0 { 1.0 } else { 0.6 };
            t.data[i * r + j] = 0.85 * check;
            t.data[r * r + i * r + j] = 0.2 * check;
            t.data[2 * r * r + i * r + j] = 0.15 * check;
        }
    }
    export::png_rgb8(&t).unwrap()
}

/// Uploads `bytes` where the API keeps an edit's guides and returns its reference.
async fn put_guide(env: &Env, map: &str, bytes: Vec<u8>) -> GuideRef {
    let sha = patterns::hex(&patterns::sha256(&bytes));
    let key = guide_key(env.tenant, &sha);
    env.storage.put(&key, bytes).await.unwrap();
    GuideRef {
        map: map.into(),
        sha256: sha,
        object_key: key,
    }
}

/// Checks what every stored edit result shares: its lineage, the `edit` record of its
/// metadata, and the photo-only loss recorded as the material's loss.
fn check_child(
    child: &MaterialRecord,
    parent: &MaterialRecord,
    job: JobId,
    edits: &[&str],
    guides: &[&str],
    iterations: u32,
) {
    assert_eq!(child.parent, Some(parent.id));
    assert_eq!(child.source_job, Some(job));
    let m = &child.metadata;
    let e = &m["edit"];
    assert_eq!(e["parent"], parent.id.to_string());
    assert_eq!(e["patterns"], serde_json::json!(edits));
    assert_eq!(e["guides"], serde_json::json!(guides));
    assert_eq!(e["iterations"], iterations);
    let loss = e["loss"].as_f64().expect("edit.loss is a number");
    assert!(loss.is_finite() && loss > 0.0);
    assert_eq!(child.loss, Some(loss));
    assert_eq!(e["parent_loss"].as_f64(), parent.loss);
    assert!(parent.loss.is_some());
    // The rest of the metadata is a capture's, the parent's class, seed and photo carried.
    assert_eq!(m["iterations"], iterations);
    assert_eq!(m["resolution"], 64);
    assert_eq!(m["engine"], "cpu");
    assert_eq!(m["class"], parent.metadata["class"]);
    assert_eq!(m["seed"], parent.metadata["seed"]);
    assert_eq!(m["photo_key"], "uploads/photo.png");
    assert_eq!(
        m["history"].as_array().unwrap().len(),
        iterations as usize,
        "one loss record per fine-tune iteration"
    );
    let material = blob::decode(&child.blob).unwrap();
    assert_eq!(
        patterns::parse_list(m["patterns"].as_str().unwrap()).unwrap(),
        material.patterns
    );
    assert_eq!(m["blob_bytes"], child.blob.len());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_edit_fine_tunes_a_captured_material_into_a_child_and_leaves_the_parent_alone() {
    let env = env().await;
    let w = worker(&env).await;
    let parent_id = captured_parent(&env, &w).await;
    let parent = env.store.get_material(parent_id, env.tenant).await.unwrap();

    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent_id, &[RESEED], vec![], 20),
    )
    .await;
    let outcome = w.try_execute_one().await.unwrap();
    let child_id = material_of(&outcome);
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job: j, .. } if j == job));
    assert_ne!(child_id, parent_id);
    assert_eq!(w.try_execute_one().await.unwrap(), ExecutionOutcome::Idle);

    let stored = env.store.get(job, env.tenant).await.unwrap();
    assert_eq!(stored.kind, JobKind::Edit);
    assert_eq!(stored.state, JobState::Succeeded);
    assert_eq!(stored.output, Some(JobOutput::Material(child_id)));
    assert_eq!(stored.attempts, 1);
    let child = env.store.get_material(child_id, env.tenant).await.unwrap();
    let p = stored.progress.expect("progress recorded");
    assert_eq!((p.iteration, p.total), (20, 20));
    assert_eq!(p.loss, child.loss);

    check_child(&child, &parent, job, &[RESEED], &[], 20);
    let m = &child.metadata;
    assert_eq!(m["resumed_from"], serde_json::Value::Null);
    assert_eq!(m["attempt"], 1);
    // Without guides the photo loss is the loss the optimiser minimised (the engine sums it
    // in f32, the worker recombines its terms in f64).
    let total = m["loss"]["total"].as_f64().unwrap();
    let loss = child.loss.unwrap();
    assert!((total - loss).abs() <= 1e-6 * total, "{total} vs {loss}");

    // The child: input 1 re-seeded (kind and parameters kept), the rest as they were, the
    // parent's prior fine-tuned at the parent's R0.
    let before = blob::decode(&parent.blob).unwrap();
    let after = blob::decode(&child.blob).unwrap();
    assert_eq!(
        before.patterns,
        patterns::parse_list(PARENT_PATTERNS).unwrap()
    );
    assert_eq!(
        after.patterns,
        patterns::parse_list("fbm:seed=9;worley:seed=2;clouds:seed=3").unwrap()
    );
    match (&before.patterns[0], &after.patterns[0]) {
        (
            PatternSpec::Procedural {
                kind: k0,
                params: p0,
                seed: 1,
            },
            PatternSpec::Procedural {
                kind: k1,
                params: p1,
                seed: 9,
            },
        ) => assert_eq!((k0, p0), (k1, p1)),
        other => panic!("input 1 should only be re-seeded: {other:?}"),
    }
    assert_eq!(after.arch, before.arch);
    assert_eq!(after.r0, before.r0);
    assert!(after.weights.iter().all(|w| w.is_finite()));
    assert_ne!(
        after.weights, before.weights,
        "the fine-tune moved the weights"
    );

    // The parent is untouched, and lists its child.
    let parent_now = env.store.get_material(parent_id, env.tenant).await.unwrap();
    assert_eq!(parent_now, parent, "the parent changed");
    let children = env
        .store
        .list_children(parent_id, env.tenant, 10)
        .await
        .unwrap();
    assert_eq!(
        children.iter().map(|c| c.id).collect::<Vec<_>>(),
        [child_id]
    );
    assert!(
        env.store
            .list_children(child_id, env.tenant, 10)
            .await
            .unwrap()
            .is_empty()
    );
    assert!(!env.storage.exists(&checkpoint_key(job)).await.unwrap());

    // An edit of the edit: the child is a parent in turn, and its photo carries over.
    let grandchild_job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(child_id, &["2=worley:seed=5"], vec![], 10),
    )
    .await;
    let grandchild_id = material_of(&w.try_execute_one().await.unwrap());
    let grandchild = env
        .store
        .get_material(grandchild_id, env.tenant)
        .await
        .unwrap();
    check_child(
        &grandchild,
        &child,
        grandchild_job,
        &["2=worley:seed=5"],
        &[],
        10,
    );
    assert_eq!(
        blob::decode(&grandchild.blob).unwrap().patterns,
        patterns::parse_list("fbm:seed=9;worley:seed=5;clouds:seed=3").unwrap()
    );
    assert_eq!(
        env.store
            .list_children(parent_id, env.tenant, 10)
            .await
            .unwrap()
            .len(),
        1,
        "a grandchild is not a child"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_guided_edit_fits_toward_its_guide_and_records_it() {
    let env = env().await;
    let w = worker(&env).await;
    let parent_id = captured_parent(&env, &w).await;
    let parent = env.store.get_material(parent_id, env.tenant).await.unwrap();
    let guide = put_guide(&env, "albedo", guide_png()).await;

    // A guide alone is an edit: the inputs stay the parent's.
    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent_id, &[], vec![guide], 20),
    )
    .await;
    let outcome = w.try_execute_one().await.unwrap();
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job: j, .. } if j == job));
    let child = env
        .store
        .get_material(material_of(&outcome), env.tenant)
        .await
        .unwrap();
    check_child(&child, &parent, job, &[], &["albedo"], 20);
    assert_eq!(
        child.metadata["edit"]["guides"],
        serde_json::json!(["albedo"])
    );
    let after = blob::decode(&child.blob).unwrap();
    assert_eq!(after.patterns, blob::decode(&parent.blob).unwrap().patterns);
    // The optimised loss holds the guide's term; the recorded one is the photo's alone.
    let total = child.metadata["loss"]["total"].as_f64().unwrap();
    let photo_loss = child.loss.unwrap();
    assert!(
        total > photo_loss,
        "guided total {total} should exceed the photo loss {photo_loss}"
    );
    let p = env
        .store
        .get(job, env.tenant)
        .await
        .unwrap()
        .progress
        .unwrap();
    assert_eq!((p.iteration, p.total), (20, 20));
    assert_eq!(
        env.store.get_material(parent_id, env.tenant).await.unwrap(),
        parent
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_edit_resumed_from_a_checkpoint_ends_bit_identical_to_an_uninterrupted_run() {
    let env = env().await;
    let config = |env: &Env| {
        let mut c = config(env);
        c.checkpoint_every = 5;
        c
    };
    let w0 = Worker::with_store(config(&env), env.store.clone(), env.storage.clone())
        .await
        .unwrap();
    let parent_id = captured_parent(&env, &w0).await;
    let parent = env.store.get_material(parent_id, env.tenant).await.unwrap();
    let guide = put_guide(&env, "albedo", guide_png()).await;
    let payload = edit_job(parent_id, &[RESEED], vec![guide], 20);
    let reference = enqueue(&env, JobKind::Edit, payload.clone()).await;
    let crashed = enqueue(&env, JobKind::Edit, payload).await;

    // The uninterrupted run (the older job is claimed first).
    let first = w0.try_execute_one().await.unwrap();
    assert!(matches!(first, ExecutionOutcome::Succeeded { job, .. } if job == reference));
    let uninterrupted = material_of(&first);
    drop(w0);

    // A worker that "dies" right after its first checkpoint (iteration 5).
    let w1 = Worker::new(config(&env)).await.unwrap();
    w1.simulate_crash_after_checkpoints(1);
    assert_eq!(
        w1.try_execute_one().await.unwrap(),
        ExecutionOutcome::Abandoned { job: crashed }
    );
    drop(w1);
    let j = env.store.get(crashed, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Running);
    assert_eq!(j.output, None);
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
        5
    );
    assert_eq!(
        env.store
            .list_children(parent_id, env.tenant, 10)
            .await
            .unwrap()
            .len(),
        1,
        "the abandoned attempt stored nothing"
    );

    // A second worker takes it over once the lease has expired, and resumes.
    let w2 = Worker::with_store(config(&env), env.store.clone(), env.storage.clone())
        .await
        .unwrap();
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
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job, .. } if job == crashed));
    let resumed = material_of(&outcome);
    let a = env
        .store
        .get_material(uninterrupted, env.tenant)
        .await
        .unwrap();
    let b = env.store.get_material(resumed, env.tenant).await.unwrap();
    check_child(&a, &parent, reference, &[RESEED], &["albedo"], 20);
    check_child(&b, &parent, crashed, &[RESEED], &["albedo"], 20);
    assert_eq!(b.metadata["resumed_from"], 5);
    assert_eq!(b.metadata["attempt"], 2);
    assert_eq!(a.metadata["resumed_from"], serde_json::Value::Null);
    assert_eq!(a.metadata["attempt"], 1);
    assert_eq!(
        a.blob, b.blob,
        "resumed blob differs from the uninterrupted one"
    );
    assert_eq!(a.loss, b.loss);
    assert_eq!(a.metadata["loss"], b.metadata["loss"]);
    assert_eq!(a.metadata["history"], b.metadata["history"]);
    assert_eq!(a.metadata["edit"], b.metadata["edit"]);
    let j = env.store.get(crashed, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Succeeded);
    assert_eq!(j.attempts, 2);
    assert!(!env.storage.exists(&checkpoint_key(crashed)).await.unwrap());
    let mut children: Vec<_> = env
        .store
        .list_children(parent_id, env.tenant, 10)
        .await
        .unwrap()
        .into_iter()
        .map(|c| c.id)
        .collect();
    children.sort();
    let mut expected = vec![uninterrupted, resumed];
    expected.sort();
    assert_eq!(children, expected);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cancelling_a_running_edit_stops_it_and_stores_nothing() {
    let env = env().await;
    let w = worker(&env).await;
    let parent_id = captured_parent(&env, &w).await;
    let parent = env.store.get_material(parent_id, env.tenant).await.unwrap();
    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent_id, &[RESEED], vec![], MAX_ITERATIONS),
    )
    .await;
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
        .expect("the edit did not stop after cancellation")
        .unwrap()
        .unwrap();
    assert_eq!(outcome, ExecutionOutcome::Cancelled { job });
    let j = env.store.get(job, env.tenant).await.unwrap();
    assert_eq!(j.state, JobState::Cancelled);
    assert_eq!(j.output, None);
    assert!(!env.storage.exists(&checkpoint_key(job)).await.unwrap());
    assert!(
        env.store
            .list_children(parent_id, env.tenant, 10)
            .await
            .unwrap()
            .is_empty()
    );
    assert_eq!(
        env.store.get_material(parent_id, env.tenant).await.unwrap(),
        parent
    );
    assert_eq!(w.try_execute_one().await.unwrap(), ExecutionOutcome::Idle);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_edits_fail_permanently_with_a_reason() {
    let env = env().await;
    let w = worker(&env).await;
    let parent = captured_parent(&env, &w).await;

    // A material deleted before its edit ran.
    let specs = patterns::parse_list(PARENT_PATTERNS).unwrap();
    let arch = Architecture {
        inputs: specs.len() as u16,
        ..Architecture::default()
    };
    let gone = env
        .store
        .insert_material(
            env.tenant,
            &MaterialInput {
                blob: blob::encode(&capture::material(
                    arch,
                    64,
                    &initial_state(&arch, 5),
                    specs,
                ))
                .unwrap(),
                metadata: serde_json::json!({ "photo_key": "uploads/photo.png" }),
                loss: None,
                parent: None,
            },
        )
        .await
        .unwrap();
    env.store.delete_material(gone, env.tenant).await.unwrap();
    // Another tenant's material is not there for this tenant either.
    let other = env.store.ensure_tenant("globex").await.unwrap();
    let foreign = env
        .store
        .insert_material(
            other,
            &MaterialInput {
                blob: env
                    .store
                    .get_material(parent, env.tenant)
                    .await
                    .unwrap()
                    .blob,
                metadata: serde_json::json!({}),
                loss: None,
                parent: None,
            },
        )
        .await
        .unwrap();

    let albedo = put_guide(&env, "albedo", guide_png()).await;
    let junk_guide = put_guide(&env, "albedo", b"not a picture".to_vec()).await;
    let unknown_map = GuideRef {
        map: "normal".into(),
        ..albedo.clone()
    };
    let missing_guide = GuideRef {
        object_key: guide_key(env.tenant, &"cd".repeat(32)),
        ..albedo.clone()
    };
    let mut no_photo = edit_job(parent, &[RESEED], vec![], 20);
    no_photo.photo_key = "uploads/none.png".into();

    let cases: Vec<(serde_json::Value, &str)> = vec![
        (
            serde_json::to_value(edit_job(gone, &[RESEED], vec![], 20)).unwrap(),
            "no longer exists",
        ),
        (
            serde_json::to_value(edit_job(foreign, &[RESEED], vec![], 20)).unwrap(),
            "no longer exists",
        ),
        (
            serde_json::to_value(edit_job(parent, &["9=fbm"], vec![], 20)).unwrap(),
            "the material has 3 inputs",
        ),
        (
            serde_json::to_value(edit_job(parent, &["fbm"], vec![], 20)).unwrap(),
            "a pattern edit is",
        ),
        (
            serde_json::to_value(edit_job(parent, &["1=fbm:octaves=99"], vec![], 20)).unwrap(),
            "octaves",
        ),
        (
            serde_json::to_value(edit_job(parent, &["1=plasma"], vec![], 20)).unwrap(),
            "plasma",
        ),
        (
            serde_json::to_value(edit_job(parent, &[RESEED, "1=fbm:seed=4"], vec![], 20)).unwrap(),
            "edited twice",
        ),
        (
            serde_json::to_value(edit_job(parent, &[], vec![], 20)).unwrap(),
            "at least one pattern edit or guide map",
        ),
        (
            serde_json::to_value(edit_job(parent, &[RESEED], vec![], 0)).unwrap(),
            "iterations",
        ),
        (
            serde_json::to_value(edit_job(parent, &[RESEED], vec![], MAX_ITERATIONS + 1)).unwrap(),
            "iterations",
        ),
        (serde_json::to_value(no_photo).unwrap(), "not found"),
        (
            serde_json::to_value(edit_job(parent, &[], vec![unknown_map], 20)).unwrap(),
            "unknown guide map",
        ),
        (
            serde_json::to_value(edit_job(parent, &[], vec![missing_guide], 20)).unwrap(),
            "guide",
        ),
        (
            serde_json::to_value(edit_job(parent, &[], vec![junk_guide], 20)).unwrap(),
            "albedo guide",
        ),
        (
            serde_json::to_value(edit_job(parent, &[], vec![albedo.clone(), albedo], 20)).unwrap(),
            "guided twice",
        ),
        (
            serde_json::json!({ "parent": parent, "photo_key": 5 }),
            "invalid edit job",
        ),
    ];
    let mut jobs = Vec::new();
    for (payload, needle) in cases {
        jobs.push((enqueue(&env, JobKind::Edit, payload).await, needle));
    }
    for (job, needle) in jobs {
        match w.try_execute_one().await.unwrap() {
            ExecutionOutcome::Failed {
                job: j,
                reason,
                retrying,
            } => {
                assert_eq!(j, job, "{needle:?}");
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
        assert_eq!(stored.output, None);
    }
    assert_eq!(w.try_execute_one().await.unwrap(), ExecutionOutcome::Idle);
    assert!(
        env.store
            .list_children(parent, env.tenant, 10)
            .await
            .unwrap()
            .is_empty()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_edit_keeps_the_user_images_its_inputs_still_use_and_adds_new_ones() {
    let env = env().await;
    put_photo(&env, "uploads/photo.png").await;
    // Inputs fbm, worley, bricks, clouds and the image images/grain.png (input 5).
    let parent = material_with_image(&env).await;
    let old = pattern_image_refs(&env, parent).await;
    assert_eq!(old.len(), 1);
    let new_image = export::png_gray8(
        &(0..32 * 32)
            .map(|i| ((i * 13) % 29) as f32 / 28.0)
            .collect::<Vec<_>>(),
        32,
        32,
    )
    .unwrap();
    let new_sha = patterns::hex(&patterns::sha256(&new_image));
    env.storage
        .put("images/knots.png", new_image)
        .await
        .unwrap();
    let new_ref = PatternImageRef {
        sha256: new_sha.clone(),
        object_key: "images/knots.png".into(),
    };
    let w = worker(&env).await;

    // Input 1 becomes the new image: both images are the child's.
    let swap_in = format!("1=image:sha256={new_sha}");
    let mut job = edit_job(parent, &[&swap_in], vec![], 10);
    job.pattern_images = vec![new_ref.clone()];
    let job = enqueue(&env, JobKind::Edit, job).await;
    let outcome = w.try_execute_one().await.unwrap();
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job: j, .. } if j == job));
    let child = material_of(&outcome);
    let mut refs = pattern_image_refs(&env, child).await;
    refs.sort_by(|a, b| a.object_key.cmp(&b.object_key));
    assert_eq!(refs, [old[0].clone(), new_ref]);
    let record = env.store.get_material(child, env.tenant).await.unwrap();
    assert_eq!(record.parent, Some(parent));
    assert_eq!(
        record.metadata["edit"]["parent_loss"],
        serde_json::Value::Null
    );
    let m = blob::decode(&record.blob).unwrap();
    assert!(
        matches!(m.patterns[0], PatternSpec::Image { sha256 } if patterns::hex(&sha256) == new_sha)
    );
    assert!(matches!(m.patterns[4], PatternSpec::Image { .. }));

    // Input 5 (the image) becomes a noise: the child refers to no image any more.
    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent, &["5=fbm:seed=4"], vec![], 10),
    )
    .await;
    let outcome = w.try_execute_one().await.unwrap();
    assert!(matches!(outcome, ExecutionOutcome::Succeeded { job: j, .. } if j == job));
    let child = material_of(&outcome);
    assert!(pattern_image_refs(&env, child).await.is_empty());
    let m = blob::decode(
        &env.store
            .get_material(child, env.tenant)
            .await
            .unwrap()
            .blob,
    )
    .unwrap();
    assert_eq!(
        m.patterns,
        patterns::parse_list("fbm;worley;bricks;clouds;fbm:seed=4").unwrap()
    );

    // An edit naming an image it did not upload fails for good.
    let missing = format!("1=image:sha256={}", "ef".repeat(32));
    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent, &[&missing], vec![], 10),
    )
    .await;
    assert!(matches!(
        w.try_execute_one().await.unwrap(),
        ExecutionOutcome::Failed { job: j, retrying: false, reason }
            if j == job && reason.contains("was not uploaded")
    ));
}

/// The user-image references of a stored material's metadata.
async fn pattern_image_refs(env: &Env, id: MaterialId) -> Vec<PatternImageRef> {
    let record = env.store.get_material(id, env.tenant).await.unwrap();
    swatch_store::pattern_image_refs(&record.metadata)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_edit_whose_parent_is_deleted_while_it_runs_stores_an_orphan() {
    let env = env().await;
    let w = worker(&env).await;
    let parent = captured_parent(&env, &w).await;
    let job = enqueue(
        &env,
        JobKind::Edit,
        edit_job(parent, &[RESEED], vec![], 150),
    )
    .await;
    let running = tokio::spawn({
        let w = w.clone();
        async move { w.try_execute_one().await }
    });
    wait_for(&env, job, |j| j.progress.is_some_and(|p| p.iteration >= 10)).await;
    env.store.delete_material(parent, env.tenant).await.unwrap();
    let outcome = tokio::time::timeout(Duration::from_secs(60), running)
        .await
        .expect("the edit did not end")
        .unwrap()
        .unwrap();
    let child = env
        .store
        .get_material(material_of(&outcome), env.tenant)
        .await
        .unwrap();
    // The result stands, as if the parent had been deleted afterwards; its metadata still says
    // what it was edited from.
    assert_eq!(child.parent, None);
    assert_eq!(child.metadata["edit"]["parent"], parent.to_string());
    assert_eq!(
        blob::decode(&child.blob).unwrap().patterns,
        patterns::parse_list("fbm:seed=9;worley:seed=2;clouds:seed=3").unwrap()
    );
}
