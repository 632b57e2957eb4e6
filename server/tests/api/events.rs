use std::time::Duration;

use futures_util::StreamExt;
use reqwest::StatusCode;
use swatch_store::{JobId, JobKind, JobResult, MaterialInput, Progress};

use crate::helpers::{TestApp, spawn_app, test_material};

/// Reads server-sent events from `r` until the stream ends: (event name, JSON data).
async fn read_events(r: reqwest::Response) -> Vec<(String, serde_json::Value)> {
    let mut stream = r.bytes_stream();
    let mut buffer = String::new();
    let mut events = Vec::new();
    while let Some(chunk) = stream.next().await {
        buffer.push_str(&String::from_utf8_lossy(&chunk.unwrap()));
        while let Some(end) = buffer.find("\n\n") {
            let block: String = buffer.drain(..end + 2).collect();
            let mut name = String::from("message");
            let mut data = String::new();
            for line in block.lines() {
                if let Some(v) = line.strip_prefix("event:") {
                    name = v.trim().to_owned();
                } else if let Some(v) = line.strip_prefix("data:") {
                    data.push_str(v.trim());
                }
            }
            if !data.is_empty() {
                events.push((name, serde_json::from_str(&data).unwrap()));
            }
        }
    }
    events
}

async fn open(app: &TestApp, id: &str) -> reqwest::Response {
    let r = app
        .get(&format!("/v1/captures/{id}/events"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/event-stream")
    );
    r
}

#[tokio::test]
async fn the_event_stream_reports_progress_then_done_and_ends() {
    let app = spawn_app().await;
    let id = app.submit_small().await;
    let job: JobId = id.parse().unwrap();
    let reader = tokio::spawn(read_events(open(&app, &id).await));

    // Play the worker: claim, report progress twice, finish.
    let store = app.state.store.clone();
    let lease = Duration::from_secs(30);
    store
        .claim("w", &[JobKind::Capture], lease)
        .await
        .unwrap()
        .unwrap();
    for i in [5, 15] {
        tokio::time::sleep(Duration::from_millis(700)).await;
        let p = Progress {
            iteration: i,
            total: 20,
            loss: Some(1.0 / f64::from(i)),
            eta_seconds: Some(1.0),
            preview: None,
        };
        store.heartbeat(job, "w", Some(&p)).await.unwrap();
    }
    tokio::time::sleep(Duration::from_millis(700)).await;
    let input = MaterialInput {
        blob: swatch_core::blob::encode(&test_material()).unwrap(),
        metadata: serde_json::json!({}),
        loss: Some(0.05),
        parent: None,
    };
    store
        .complete(job, "w", &JobResult::Material(input))
        .await
        .unwrap();

    let events = tokio::time::timeout(Duration::from_secs(20), reader)
        .await
        .expect("the stream ends after the capture does")
        .unwrap();
    let (last_name, last) = events.last().unwrap();
    assert_eq!(last_name, "done");
    assert_eq!(last["state"], "succeeded");
    assert!(last["result"]["material"].is_string());
    assert_eq!(events.iter().filter(|(n, _)| n == "done").count(), 1);
    let iterations: Vec<u64> = events
        .iter()
        .filter(|(n, _)| n == "progress")
        .map(|(_, v)| v["iteration"].as_u64().unwrap())
        .collect();
    assert_eq!(iterations.first(), Some(&0), "{events:?}");
    assert!(
        iterations.contains(&5) && iterations.contains(&15),
        "{iterations:?}"
    );
    assert!(iterations.windows(2).all(|w| w[0] <= w[1]));
}

#[tokio::test]
async fn a_cancelled_captures_stream_ends_with_done_cancelled() {
    let app = spawn_app().await;
    let id = app.submit_small().await;
    let reader = tokio::spawn(read_events(open(&app, &id).await));
    tokio::time::sleep(Duration::from_millis(300)).await;
    app.request(reqwest::Method::DELETE, &format!("/v1/captures/{id}"))
        .send()
        .await
        .unwrap();
    let events = tokio::time::timeout(Duration::from_secs(20), reader)
        .await
        .unwrap()
        .unwrap();
    let (name, last) = events.last().unwrap();
    assert_eq!(
        (name.as_str(), last["state"].as_str()),
        ("done", Some("cancelled"))
    );
}
