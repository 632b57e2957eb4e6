use std::time::Duration;

use reqwest::StatusCode;

use crate::helpers::{spawn_app, test_material};

#[tokio::test]
async fn shutdown_finishes_an_in_flight_request_and_ends_event_streams() {
    let mut app = spawn_app().await;
    let capture = app.submit_small().await;
    let id = app.insert_material(&test_material()).await;
    let events = app
        .get(&format!("/v1/captures/{capture}/events"))
        .send()
        .await
        .unwrap();
    assert_eq!(events.status(), StatusCode::OK);
    let slow = {
        let req = app.get(&format!("/v1/materials/{id}/maps/albedo?size=1024"));
        tokio::spawn(async move { req.send().await })
    };
    tokio::time::sleep(Duration::from_millis(150)).await;
    app.stop().await;
    let r = slow
        .await
        .unwrap()
        .expect("the in-flight request is answered");
    assert_eq!(r.status(), StatusCode::OK);
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!(img.width(), 1024);
    // The event stream was closed by the shutdown (it would never end otherwise).
    let text = tokio::time::timeout(Duration::from_secs(5), events.text())
        .await
        .expect("the stream ended")
        .expect("and ended cleanly");
    assert!(text.contains("event: progress"), "{text}");
    assert!(!text.contains("event: done"), "{text}");
    // And the listener is gone.
    assert!(
        app.client
            .get(format!("{}/healthz", app.base))
            .send()
            .await
            .is_err()
    );
}
