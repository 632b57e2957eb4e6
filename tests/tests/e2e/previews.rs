//! A coarse-to-fine capture publishes preview materials while it runs: its events carry them,
//! and a preview's maps are served before the capture ends. A capture at the default settings
//! shows a first material during its race of input sets.

use std::time::{Duration, Instant};

use swatch_e2e::*;

/// A pyramid capture at 128²: 25 iterations at 64², then 75 at 128², where the worker
/// snapshots every 20: previews at the first report, the first level's end (25), then 45, 65
/// and 85.
const PYRAMID: &str = r#"{"class":"wood","resolution":128,"iterations":100,"schedule":"pyramid"}"#;

async fn previews_while_running(kind: DbKind) {
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(kind).await else {
        return;
    };
    let server = start_server(&env, "server", &[]);
    let key = server.dev_key.clone().expect("a dev key");
    let worker = start_worker(&env, "worker", &weights, &["--preview-every", "20"]);
    let (c, base) = (client(), server.base.clone());
    let t0 = Instant::now();
    let form = capture_form(&flash_jpeg(256, 256), "image/jpeg", PYRAMID);
    let (status, body) = submit(&c, &base, &key, form).await.unwrap();
    assert_eq!(status, 202, "{body}");
    let id = body["id"].as_str().expect("an id").to_owned();
    let mut events = event_stream(&c, &base, &key, &id, Duration::from_secs(300))
        .await
        .unwrap();
    let mut previews: Vec<String> = Vec::new();
    let mut served_while_running = false;
    let mut last = None;
    while let Some((name, data)) = events.recv().await {
        if name != "progress" {
            last = Some((name, data));
            break;
        }
        let Some(p) = data["preview"]["material"].as_str() else {
            continue;
        };
        if previews.last().map(String::as_str) == Some(p) {
            continue;
        }
        previews.push(p.to_owned());
        if previews.len() == 1 {
            println!(
                "{kind:?}: first preview {:.1} s after upload (level {}, {}²)",
                t0.elapsed().as_secs_f64(),
                data["preview"]["level"],
                data["preview"]["resolution"]
            );
        }
        if served_while_running {
            continue;
        }
        // The preview is a material like any other: its view, its maps.
        let (status, view) = get_json(&c, &base, &key, &format!("/v1/materials/{p}"))
            .await
            .unwrap();
        assert_eq!(status, 200, "{view}");
        assert_eq!(view["preview_of"], id.as_str());
        let r = c
            .get(format!("{base}/v1/materials/{p}/maps/albedo?size=64"))
            .bearer_auth(&key)
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 200);
        let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
        assert_eq!((img.width(), img.height()), (64, 64));
        let (_, now) = get_json(&c, &base, &key, &format!("/v1/captures/{id}"))
            .await
            .unwrap();
        served_while_running = now["state"] == "running";
    }
    let (name, done) =
        last.unwrap_or_else(|| panic!("no done event\nworker log:\n{}", worker.log_tail(3000)));
    assert_eq!(name, "done", "{done}");
    assert_eq!(done["state"], "succeeded", "{done}");
    assert!(done["preview"].is_null(), "{done}");
    let result = done["result"]["material"].as_str().unwrap();
    assert!(!previews.iter().any(|p| p == result));
    assert!(
        previews.len() >= 2,
        "events carried {} previews before the result",
        previews.len()
    );
    assert!(
        served_while_running,
        "no preview was served while the capture ran"
    );
    let (_, material) = get_json(&c, &base, &key, &format!("/v1/materials/{result}"))
        .await
        .unwrap();
    assert!(material["preview_of"].is_null());
    assert_eq!(material["metadata"]["schedule"]["kind"], "pyramid");
    println!(
        "{kind:?}: {} previews, done in {:.1} s",
        previews.len(),
        t0.elapsed().as_secs_f64()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_pyramid_captures_events_carry_previews_whose_maps_are_served_meanwhile_on_sqlite() {
    bounded(
        Duration::from_secs(360),
        previews_while_running(DbKind::Sqlite),
    )
    .await;
}

/// A capture at the default settings (256², 2000 iterations, the pyramid from 64², `auto`
/// patterns): its first preview is the race's first candidate's (the class defaults), 16
/// iterations into the race at 64², long before the race ends (its first round alone is 125
/// iterations a candidate), on a worker already running; the capture is cancelled once it is
/// seen.
async fn a_default_capture_shows_its_first_candidate(kind: DbKind) {
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(kind).await else {
        return;
    };
    let server = start_server(&env, "server", &[]);
    let key = server.dev_key.clone().expect("a dev key");
    let worker = start_worker(&env, "worker", &weights, &[]);
    let (c, base) = (client(), server.base.clone());
    // A worker already running, as in service: one tiny capture first (its start-up, the
    // VGG's loading, is not the capture's time).
    let warm = capture_form(
        &flash_jpeg(64, 64),
        "image/jpeg",
        r#"{"class":"wood","resolution":64,"iterations":1}"#,
    );
    let (status, body) = submit(&c, &base, &key, warm).await.unwrap();
    assert_eq!(status, 202, "{body}");
    wait_capture(
        &c,
        &base,
        &key,
        body["id"].as_str().expect("an id"),
        Duration::from_secs(60),
        |v| v["state"] == "succeeded",
    )
    .await
    .unwrap();
    let t0 = Instant::now();
    let form = capture_form(&flash_jpeg(512, 512), "image/jpeg", r#"{"class":"wood"}"#);
    let (status, body) = submit(&c, &base, &key, form).await.unwrap();
    assert_eq!(status, 202, "{body}");
    let id = body["id"].as_str().expect("an id").to_owned();
    let mut events = event_stream(&c, &base, &key, &id, Duration::from_secs(120))
        .await
        .unwrap();
    let mut first = None;
    while let Some((name, data)) = events.recv().await {
        assert_eq!(name, "progress", "{data}");
        if !data["preview"]["material"].is_null() {
            first = Some(data);
            break;
        }
    }
    let first =
        first.unwrap_or_else(|| panic!("no preview\nworker log:\n{}", worker.log_tail(3000)));
    let seconds = t0.elapsed().as_secs_f64();
    println!("{kind:?}: default capture, first preview {seconds:.1} s after upload");
    let p = &first["preview"];
    assert_eq!(
        (&p["level"], &p["resolution"], &p["iteration"]),
        (&0.into(), &64.into(), &16.into()),
        "{first}"
    );
    // Still in the race: the bar has not moved.
    assert_eq!(first["iteration"], 0, "{first}");
    let r = c
        .get(format!(
            "{base}/v1/materials/{}/render?size=64",
            p["material"].as_str().unwrap()
        ))
        .bearer_auth(&key)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let r = c
        .delete(format!("{base}/v1/captures/{id}"))
        .bearer_auth(&key)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_default_capture_shows_a_first_material_during_its_race_on_sqlite() {
    bounded(
        Duration::from_secs(180),
        a_default_capture_shows_its_first_candidate(DbKind::Sqlite),
    )
    .await;
}
