use reqwest::StatusCode;

use crate::helpers::{SMALL_OPTIONS, capture_form, expect_problem, flash_jpeg, spawn_app};

#[tokio::test]
async fn a_repeated_submission_with_the_same_key_returns_the_same_capture() {
    let app = spawn_app().await;
    let photo = flash_jpeg(64, 64);
    let send = || async {
        app.request(reqwest::Method::POST, "/v1/captures")
            .header("idempotency-key", "order-42")
            .multipart(capture_form(&photo, SMALL_OPTIONS))
            .send()
            .await
            .unwrap()
    };
    let first = send().await;
    assert_eq!(first.status(), StatusCode::ACCEPTED);
    assert!(first.headers().get("idempotent-replayed").is_none());
    let first: serde_json::Value = first.json().await.unwrap();
    let again = send().await;
    assert_eq!(again.status(), StatusCode::ACCEPTED);
    assert_eq!(again.headers()["idempotent-replayed"], "true");
    let again: serde_json::Value = again.json().await.unwrap();
    assert_eq!(first["id"], again["id"]);
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 1);
}

#[tokio::test]
async fn the_same_key_with_a_different_request_is_422_and_queues_nothing() {
    let app = spawn_app().await;
    let send = |photo: Vec<u8>, options: &'static str| {
        let req = app
            .request(reqwest::Method::POST, "/v1/captures")
            .header("idempotency-key", "k1")
            .multipart(capture_form(&photo, options));
        async move { req.send().await.unwrap() }
    };
    assert_eq!(
        send(flash_jpeg(64, 64), SMALL_OPTIONS).await.status(),
        StatusCode::ACCEPTED
    );
    let other_photo = send(flash_jpeg(64, 65), SMALL_OPTIONS).await;
    expect_problem(other_photo, StatusCode::UNPROCESSABLE_ENTITY).await;
    let other_options = send(flash_jpeg(64, 64), r#"{"resolution":64,"iterations":21}"#).await;
    let p = expect_problem(other_options, StatusCode::UNPROCESSABLE_ENTITY).await;
    assert!(p.detail.contains("Idempotency-Key"), "{}", p.detail);
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 1);
}

#[tokio::test]
async fn keys_are_per_tenant_and_malformed_keys_are_400() {
    let app = spawn_app().await;
    let photo = flash_jpeg(64, 64);
    let mine = app
        .request(reqwest::Method::POST, "/v1/captures")
        .header("idempotency-key", "shared")
        .multipart(capture_form(&photo, SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    let theirs = app
        .client
        .post(format!("{}/v1/captures", app.base))
        .bearer_auth(&app.other_key)
        .header("idempotency-key", "shared")
        .multipart(capture_form(&photo, SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    assert!(theirs.headers().get("idempotent-replayed").is_none());
    let (a, b): (serde_json::Value, serde_json::Value) =
        (mine.json().await.unwrap(), theirs.json().await.unwrap());
    assert_ne!(a["id"], b["id"]);

    let r = app
        .request(reqwest::Method::POST, "/v1/captures")
        .header("idempotency-key", "k".repeat(300))
        .multipart(capture_form(&photo, SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::BAD_REQUEST).await;
}
