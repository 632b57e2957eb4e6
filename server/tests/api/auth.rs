use reqwest::StatusCode;

use crate::helpers::{
    SMALL_OPTIONS, capture_form, expect_problem, flash_jpeg, spawn_app, test_material,
};

#[tokio::test]
async fn requests_without_a_key_are_401_with_a_bearer_challenge() {
    let app = spawn_app().await;
    for path in ["/v1/patterns", "/v1/captures/x", "/v1/materials/x"] {
        let r = app.get_anonymous(path).send().await.unwrap();
        let challenge = r.headers()["www-authenticate"].to_str().unwrap().to_owned();
        assert!(challenge.starts_with("Bearer"), "{challenge}");
        expect_problem(r, StatusCode::UNAUTHORIZED).await;
    }
}

#[tokio::test]
async fn unknown_malformed_and_non_bearer_keys_are_401() {
    let app = spawn_app().await;
    let unknown = format!("swk_{}", "A".repeat(32));
    for value in [
        format!("Bearer {unknown}"),
        "Bearer not-a-key".to_owned(),
        "Basic dXNlcjpwYXNz".to_owned(),
        "Bearer".to_owned(),
    ] {
        let r = app
            .get_anonymous("/v1/patterns")
            .header("authorization", value.as_str())
            .send()
            .await
            .unwrap();
        expect_problem(r, StatusCode::UNAUTHORIZED).await;
    }
}

#[tokio::test]
async fn a_new_key_made_for_a_tenant_authenticates() {
    let app = spawn_app().await;
    let r = app
        .get_anonymous("/v1/patterns")
        .bearer_auth(&app.other_key)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
}

#[tokio::test]
async fn another_tenants_captures_and_materials_are_404() {
    let app = spawn_app().await;
    let capture = app.submit_small().await;
    let material = app.insert_material(&test_material()).await;
    let as_other = |method: reqwest::Method, path: String| {
        app.client
            .request(method, format!("{}{path}", app.base))
            .bearer_auth(&app.other_key)
    };
    for (method, path) in [
        (reqwest::Method::GET, format!("/v1/captures/{capture}")),
        (
            reqwest::Method::GET,
            format!("/v1/captures/{capture}/events"),
        ),
        (reqwest::Method::DELETE, format!("/v1/captures/{capture}")),
        (reqwest::Method::GET, format!("/v1/materials/{material}")),
        (
            reqwest::Method::GET,
            format!("/v1/materials/{material}/blob"),
        ),
        (
            reqwest::Method::GET,
            format!("/v1/materials/{material}/maps/albedo?size=16"),
        ),
        (
            reqwest::Method::GET,
            format!("/v1/materials/{material}/render?size=16"),
        ),
    ] {
        let r = as_other(method.clone(), path.clone()).send().await.unwrap();
        assert_eq!(r.status(), StatusCode::NOT_FOUND, "{method} {path}");
        expect_problem(r, StatusCode::NOT_FOUND).await;
    }
    // The owner still sees both, and the other tenant's DELETE changed nothing.
    let mine = app
        .get(&format!("/v1/captures/{capture}"))
        .send()
        .await
        .unwrap();
    let body: serde_json::Value = mine.json().await.unwrap();
    assert_eq!(body["state"], "queued");
    let r = app
        .get(&format!("/v1/materials/{material}"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    // A submission by the other tenant is theirs alone.
    let r = app
        .client
        .post(format!("{}/v1/captures", app.base))
        .bearer_auth(&app.other_key)
        .multipart(capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS))
        .send()
        .await
        .unwrap();
    let theirs: serde_json::Value = r.json().await.unwrap();
    let r = app
        .get(&format!("/v1/captures/{}", theirs["id"].as_str().unwrap()))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::NOT_FOUND);
}
