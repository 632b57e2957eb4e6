//! Crash recovery: a worker killed with SIGKILL mid-capture, a server killed mid-queue.

use std::time::{Duration, Instant};

use sqlx::Connection;
use swatch_e2e::*;

/// A longer capture: 200 iterations at resolution 64, on the class defaults: a race's first
/// iterations are its candidates' (checkpoints start after it), and this test kills the worker
/// a dozen iterations in, past a checkpoint. The worker's own tests kill a raced capture.
const LONG: &str =
    r#"{"class":"wood","patterns":"class","resolution":64,"iterations":200,"seed":5}"#;

/// Checkpoints every 5 iterations and a short lease, so a dead worker's job comes back fast.
const CRASHY: &[&str] = &[
    "--checkpoint-every",
    "5",
    "--lease",
    "2",
    "--heartbeat",
    "0.5",
];

/// Result materials stored in the database, previews aside (read directly: the API has no
/// listing).
async fn material_count(env: &Env) -> i64 {
    let q = "SELECT COUNT(*) FROM materials WHERE preview_of IS NULL";
    if env.database_url.starts_with("postgres") {
        let mut c = sqlx::postgres::PgConnection::connect(&env.database_url)
            .await
            .unwrap();
        let n: (i64,) = sqlx::query_as(q).fetch_one(&mut c).await.unwrap();
        n.0
    } else {
        let mut c = sqlx::sqlite::SqliteConnection::connect(&env.database_url)
            .await
            .unwrap();
        let n: (i64,) = sqlx::query_as(q).fetch_one(&mut c).await.unwrap();
        n.0
    }
}

async fn worker_killed_mid_capture(kind: DbKind) {
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(kind).await else {
        return;
    };
    let t0 = Instant::now();
    let server = start_server(&env, "server", &[]);
    let key = server.dev_key.clone().unwrap();
    let c = client();
    let mut first = start_worker(&env, "worker-1", &weights, CRASHY);
    let (status, body) = submit(
        &c,
        &server.base,
        &key,
        capture_form(&flash_jpeg(128, 128), "image/jpeg", LONG),
    )
    .await
    .unwrap();
    assert_eq!(status, 202, "{body}");
    let id = body["id"].as_str().unwrap().to_owned();
    // Past the second checkpoint (iteration 10) but far from the end.
    let seen = wait_capture(&c, &server.base, &key, &id, Duration::from_secs(240), |v| {
        v["iteration"].as_u64().unwrap_or(0) >= 12
            || v["state"] != "queued" && v["state"] != "running"
    })
    .await
    .unwrap_or_else(|e| panic!("{e:#}\n{}", first.log_tail(3000)));
    assert_eq!(seen["state"], "running", "{seen}");
    let at_kill = seen["iteration"].as_u64().unwrap();
    assert!(
        at_kill < 190,
        "the capture ran too fast to interrupt: {seen}"
    );
    first.kill9();
    // The worker may have gone on between that read and the kill; the job's progress, read
    // now that it is dead, is never behind its last checkpoint (progress is sent first).
    let (_, after) = get_json(&c, &server.base, &key, &format!("/v1/captures/{id}"))
        .await
        .unwrap();
    let at_kill = after["iteration"].as_u64().unwrap_or(0).max(at_kill);
    println!(
        "{kind:?}: killed worker-1 at iteration {at_kill} after {:.1} s",
        t0.elapsed().as_secs_f64()
    );

    let second = start_worker(&env, "worker-2", &weights, CRASHY);
    let done = wait_capture(&c, &server.base, &key, &id, Duration::from_secs(400), |v| {
        v["state"] != "queued" && v["state"] != "running"
    })
    .await
    .unwrap_or_else(|e| panic!("{e:#}\n{}", second.log_tail(3000)));
    assert_eq!(
        done["state"],
        "succeeded",
        "{done}\n{}",
        second.log_tail(3000)
    );
    assert!(done["attempts"].as_u64().unwrap_or(0) >= 2, "{done}");
    let material = done["result"]["material"].as_str().unwrap();
    let (status, meta) = get_json(&c, &server.base, &key, &format!("/v1/materials/{material}"))
        .await
        .unwrap();
    assert_eq!(status, 200);
    let resumed = meta["metadata"]["resumed_from"].as_u64();
    assert!(
        resumed.is_some_and(|r| r > 0 && r <= at_kill),
        "resumed_from {resumed:?}, killed at {at_kill}: {meta}"
    );
    assert_eq!(meta["metadata"]["iterations"], 200, "{meta}");
    assert_eq!(material_count(&env).await, 1, "exactly one stored material");
    println!(
        "{kind:?}: resumed from {resumed:?}; done in {:.1} s",
        t0.elapsed().as_secs_f64()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_worker_s_capture_resumes_on_another_worker_on_sqlite() {
    bounded(
        Duration::from_secs(600),
        worker_killed_mid_capture(DbKind::Sqlite),
    )
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_worker_s_capture_resumes_on_another_worker_on_postgres() {
    bounded(
        Duration::from_secs(600),
        worker_killed_mid_capture(DbKind::Postgres),
    )
    .await;
}

async fn server_restarted_mid_queue(kind: DbKind) {
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(kind).await else {
        return;
    };
    let t0 = Instant::now();
    let mut server = start_server(&env, "server-1", &[]);
    let key = server.dev_key.clone().unwrap();
    let c = client();
    let mut ids = Vec::new();
    for seed in 0..4 {
        let opts = format!(r#"{{"class":"wood","resolution":64,"iterations":20,"seed":{seed}}}"#);
        let (status, body) = submit(
            &c,
            &server.base,
            &key,
            capture_form(&flash_jpeg(96, 96), "image/jpeg", &opts),
        )
        .await
        .unwrap();
        assert_eq!(status, 202, "{body}");
        ids.push(body["id"].as_str().unwrap().to_owned());
    }
    // A worker takes the first job while the server dies under it.
    let _worker = start_worker(&env, "worker", &weights, CRASHY);
    tokio::time::sleep(Duration::from_millis(500)).await;
    server.proc.kill9();
    tokio::time::sleep(Duration::from_secs(1)).await;
    let server = start_server(&env, "server-2", &[]);
    assert!(
        server.dev_key.is_none(),
        "a restart on the same database makes no new key"
    );
    for id in &ids {
        let done = wait_capture(&c, &server.base, &key, id, Duration::from_secs(400), |v| {
            v["state"] != "queued" && v["state"] != "running"
        })
        .await
        .unwrap_or_else(|e| panic!("{e:#}\n{}", _worker.log_tail(3000)));
        assert_eq!(done["state"], "succeeded", "{done}");
    }
    assert_eq!(material_count(&env).await, ids.len() as i64);
    println!(
        "{kind:?}: 4 queued jobs survived a server kill in {:.1} s",
        t0.elapsed().as_secs_f64()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_server_killed_mid_queue_loses_no_job_on_sqlite() {
    bounded(
        Duration::from_secs(600),
        server_restarted_mid_queue(DbKind::Sqlite),
    )
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_server_killed_mid_queue_loses_no_job_on_postgres() {
    bounded(
        Duration::from_secs(600),
        server_restarted_mid_queue(DbKind::Postgres),
    )
    .await;
}
