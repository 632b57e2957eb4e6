use reqwest::StatusCode;
use swatch_store::StoreConfig;

use crate::helpers::{SMALL_OPTIONS, capture_form, expect_problem, flash_jpeg, spawn_app_with};

#[tokio::test]
async fn a_tenant_over_its_queue_limit_gets_429_with_retry_after() {
    let config = StoreConfig {
        max_tenant_queue_len: 2,
        ..StoreConfig::default()
    };
    let app = spawn_app_with(config, Default::default()).await;
    app.submit_small().await;
    app.submit_small().await;
    let r = app
        .submit(capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS))
        .await;
    assert!(
        r.headers()["retry-after"]
            .to_str()
            .unwrap()
            .parse::<u64>()
            .unwrap()
            > 0
    );
    expect_problem(r, StatusCode::TOO_MANY_REQUESTS).await;
    // Another tenant is not held back by this one.
    let r = app
        .client
        .post(format!("{}/v1/captures", app.base))
        .bearer_auth(&app.other_key)
        .multipart(capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    assert!(
        app.metrics()
            .await
            .contains(r#"swatch_capture_submissions_total{outcome="refused"} 1"#)
    );
}

#[tokio::test]
async fn a_full_global_queue_is_503_with_retry_after() {
    let config = StoreConfig {
        max_queue_len: 1,
        ..StoreConfig::default()
    };
    let app = spawn_app_with(config, Default::default()).await;
    app.submit_small().await;
    let r = app
        .client
        .post(format!("{}/v1/captures", app.base))
        .bearer_auth(&app.other_key)
        .multipart(capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    assert!(r.headers().contains_key("retry-after"));
    expect_problem(r, StatusCode::SERVICE_UNAVAILABLE).await;
}
