use reqwest::StatusCode;

use crate::helpers::{expect_problem, spawn_app, test_material};

#[tokio::test]
async fn health_and_readiness_answer_200_without_a_key() {
    let app = spawn_app().await;
    for path in ["/healthz", "/readyz"] {
        let r = app.get_anonymous(path).send().await.unwrap();
        assert_eq!(r.status(), StatusCode::OK, "{path}");
        assert!(r.headers().contains_key("x-request-id"));
    }
}

#[tokio::test]
async fn readiness_fails_with_503_once_the_database_is_closed() {
    let app = spawn_app().await;
    app.state.store.close().await;
    let r = app.get_anonymous("/readyz").send().await.unwrap();
    expect_problem(r, StatusCode::SERVICE_UNAVAILABLE).await;
    let r = app.get_anonymous("/healthz").send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
}

#[tokio::test]
async fn metrics_expose_queue_depth_request_counts_and_render_latency() {
    let app = spawn_app().await;
    app.submit_small().await;
    let id = app.insert_material(&test_material()).await;
    app.get(&format!("/v1/materials/{id}/render?size=32"))
        .send()
        .await
        .unwrap();
    let r = app.get_anonymous("/metrics").send().await.unwrap();
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/plain")
    );
    let text = r.text().await.unwrap();
    for needle in [
        r#"swatch_queue_depth{state="queued"} 1"#,
        r#"swatch_queue_depth{state="running"} 0"#,
        r#"swatch_http_requests_total{method="POST",route="/v1/captures",status="202"} 1"#,
        r#"swatch_http_requests_total{method="GET",route="/v1/materials/{id}/render",status="200"} 1"#,
        r#"swatch_render_duration_seconds_count{target="render"} 1"#,
        r#"swatch_capture_submissions_total{outcome="accepted"} 1"#,
        "# TYPE swatch_job_duration_seconds histogram",
        "# TYPE swatch_capture_iterations_per_second gauge",
    ] {
        assert!(text.contains(needle), "missing {needle} in\n{text}");
    }
}

#[tokio::test]
async fn unknown_paths_and_methods_answer_problem_json() {
    let app = spawn_app().await;
    let r = app.get("/v2/nothing").send().await.unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    let r = app
        .request(reqwest::Method::PUT, "/v1/patterns")
        .send()
        .await
        .unwrap();
    assert!(r.headers().contains_key("allow"));
    expect_problem(r, StatusCode::METHOD_NOT_ALLOWED).await;
}

#[tokio::test]
async fn a_request_id_is_echoed_or_made() {
    let app = spawn_app().await;
    let r = app
        .get_anonymous("/healthz")
        .header("x-request-id", "abc-123")
        .send()
        .await
        .unwrap();
    assert_eq!(r.headers()["x-request-id"], "abc-123");
    let r = app.get_anonymous("/healthz").send().await.unwrap();
    assert_eq!(r.headers()["x-request-id"].to_str().unwrap().len(), 36);
}
