//! Load on loopback: 200 concurrent submissions and 1000 map requests, bounded in time.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use swatch_e2e::*;

const SUBMISSIONS: usize = 200;
const MAP_REQUESTS: usize = 1000;
/// Map requests in flight at once.
const MAP_CONCURRENCY: usize = 32;

async fn load() {
    let Some(env) = Env::new(DbKind::Sqlite).await else {
        return;
    };
    // A tenant bound below the burst, so some submissions are refused (429) and counted.
    let server = start_server(&env, "server", &["--max-tenant-queue", "150"]);
    let key = server.dev_key.clone().unwrap();
    let c = client();
    let photo = Arc::new(flash_jpeg(64, 64));
    let opts = r#"{"class":"wood","resolution":64,"iterations":20}"#;

    let t0 = Instant::now();
    let mut tasks = Vec::new();
    for _ in 0..SUBMISSIONS {
        let (c, base, key, photo) = (c.clone(), server.base.clone(), key.clone(), photo.clone());
        tasks.push(tokio::spawn(async move {
            submit(&c, &base, &key, capture_form(&photo, "image/jpeg", opts)).await
        }));
    }
    let mut by_status = BTreeMap::<u16, usize>::new();
    let mut accepted = Vec::new();
    for t in tasks {
        let (status, body) = t.await.unwrap().expect("every submission is answered");
        *by_status.entry(status).or_default() += 1;
        match status {
            202 => accepted.push(body["id"].as_str().expect("an id").to_owned()),
            429 | 503 => assert!(body["status"] == status, "a problem body: {body}"),
            other => panic!("submission answered {other}: {body}"),
        }
    }
    let submit_secs = t0.elapsed().as_secs_f64();
    println!("{SUBMISSIONS} submissions answered in {submit_secs:.1} s: {by_status:?}");
    assert_eq!(by_status.values().sum::<usize>(), SUBMISSIONS);
    assert!(!accepted.is_empty());
    for id in &accepted {
        let (status, v) = get_json(&c, &server.base, &key, &format!("/v1/captures/{id}"))
            .await
            .unwrap();
        assert_eq!(status, 200, "accepted capture {id} is retrievable");
        assert_eq!(v["state"], "queued", "{v}");
    }
    println!("{} accepted captures retrievable", accepted.len());

    let (status, body) = import_blob(
        &c,
        &server.base,
        &key,
        material_blob(11),
        "application/octet-stream",
    )
    .await
    .unwrap();
    assert_eq!(status, 201, "{body}");
    let material = body["id"].as_str().unwrap().to_owned();
    let t1 = Instant::now();
    let sem = Arc::new(tokio::sync::Semaphore::new(MAP_CONCURRENCY));
    let mut tasks = Vec::new();
    for i in 0..MAP_REQUESTS {
        let map = ["albedo", "height", "roughness", "normal"][i % 4];
        let size = [32, 48, 64][(i / 4) % 3];
        let path = format!(
            "{}/v1/materials/{material}/maps/{map}?size={size}",
            server.base
        );
        let (c, key, sem) = (c.clone(), key.clone(), sem.clone());
        tasks.push(tokio::spawn(async move {
            let _permit = sem.acquire_owned().await.unwrap();
            let r = c.get(&path).bearer_auth(&key).send().await?;
            let status = r.status().as_u16();
            let len = r.bytes().await?.len();
            anyhow::Ok((status, len))
        }));
    }
    let mut map_status = BTreeMap::<u16, usize>::new();
    for t in tasks {
        let (status, len) = t.await.unwrap().expect("every map request is answered");
        assert!(len > 0 || status != 200);
        *map_status.entry(status).or_default() += 1;
    }
    let map_secs = t1.elapsed().as_secs_f64();
    println!(
        "{MAP_REQUESTS} map requests in {map_secs:.1} s ({:.0}/s): {map_status:?}",
        MAP_REQUESTS as f64 / map_secs
    );
    assert_eq!(map_status.get(&200), Some(&MAP_REQUESTS), "{map_status:?}");
    let r = c
        .get(format!("{}/healthz", server.base))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn two_hundred_submissions_and_a_thousand_maps_are_all_accounted_for() {
    bounded(Duration::from_secs(120), load()).await;
}
