use reqwest::StatusCode;
use swatch_core::Material;
use swatch_core::blob;
use swatch_core::maps::DetailLaw;
use swatch_core::patterns::PatternSpec;

use crate::helpers::{TestApp, expect_problem, spawn_app, test_material};

async fn import(app: &TestApp, bytes: Vec<u8>, content_type: &str) -> reqwest::Response {
    app.request(reqwest::Method::POST, "/v1/materials")
        .header("content-type", content_type)
        .body(bytes)
        .send()
        .await
        .unwrap()
}

#[tokio::test]
async fn an_imported_blob_is_shown_and_downloaded_byte_for_byte() {
    let app = spawn_app().await;
    let material = test_material();
    let bytes = blob::encode(&material).unwrap();
    let r = import(&app, bytes.clone(), "application/octet-stream").await;
    assert_eq!(r.status(), StatusCode::CREATED);
    let location = r.headers()["location"].to_str().unwrap().to_owned();
    let created: serde_json::Value = r.json().await.unwrap();
    assert_eq!(created["url"], location.as_str());

    let shown: serde_json::Value = app.get_json(&location).await;
    assert_eq!(shown["blob_bytes"], bytes.len());
    assert_eq!(shown["resolution"], 64);
    assert_eq!(shown["architecture"]["inputs"], 5);
    assert!(shown["capture"].is_null());
    assert_eq!(shown["patterns"].as_array().unwrap().len(), 5);
    assert_eq!(shown["patterns"][0]["kind"], "fbm");
    let specs = swatch_core::patterns::parse_list(shown["pattern_spec"].as_str().unwrap()).unwrap();
    assert_eq!(specs, material.patterns);
    assert!(shown["detail"].is_null(), "no detail law in this blob");
    assert_eq!(
        shown["links"]["maps"]["normal"],
        format!("{location}/maps/normal")
    );

    let r = app.get(&format!("{location}/blob")).send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert_eq!(r.headers()["content-type"], "application/octet-stream");
    let etag = r.headers()["etag"].to_str().unwrap().to_owned();
    assert_eq!(r.bytes().await.unwrap(), bytes);
    let again = app
        .get(&format!("{location}/blob"))
        .header("if-none-match", etag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status(), StatusCode::NOT_MODIFIED);
}

#[tokio::test]
async fn a_blobs_detail_law_is_shown_typed() {
    let app = spawn_app().await;
    let material = Material {
        detail: Some(DetailLaw {
            at: 32,
            levels: vec![0.5, 0.125, 0.03125],
        }),
        ..test_material()
    };
    let r = import(
        &app,
        blob::encode(&material).unwrap(),
        "application/octet-stream",
    )
    .await;
    assert_eq!(r.status(), StatusCode::CREATED);
    let location = r.headers()["location"].to_str().unwrap().to_owned();
    let shown: serde_json::Value = app.get_json(&location).await;
    assert_eq!(
        shown["detail"],
        serde_json::json!({"at": 32, "levels": [0.5, 0.125, 0.03125]})
    );
}

#[tokio::test]
async fn malformed_blobs_are_422() {
    let app = spawn_app().await;
    let good = blob::encode(&test_material()).unwrap();
    let mut flipped = good.clone();
    flipped[40] ^= 0x55;
    let mut bad_magic = good.clone();
    bad_magic[0] = b'X';
    for (name, bytes) in [
        ("garbage", b"definitely not a blob".to_vec()),
        ("truncated", good[..good.len() / 2].to_vec()),
        ("checksum", flipped),
        ("magic", bad_magic),
        ("empty", Vec::new()),
    ] {
        let r = import(&app, bytes, "application/octet-stream").await;
        let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
        assert!(p.detail.contains("blob"), "{name}: {}", p.detail);
    }
}

#[tokio::test]
async fn a_blob_using_an_image_the_tenant_never_uploaded_is_422() {
    let app = spawn_app().await;
    let mut m = test_material();
    m.patterns[1] = PatternSpec::Image { sha256: [9; 32] };
    let r = import(&app, blob::encode(&m).unwrap(), "application/octet-stream").await;
    let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    assert!(p.detail.contains("0909"), "{}", p.detail);
}

#[tokio::test]
async fn an_import_with_the_wrong_content_type_is_415_and_an_oversized_one_413() {
    let app = spawn_app().await;
    let good = blob::encode(&test_material()).unwrap();
    expect_problem(
        import(&app, good.clone(), "application/json").await,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
    )
    .await;
    expect_problem(
        import(&app, vec![0; 200 * 1024], "application/octet-stream").await,
        StatusCode::PAYLOAD_TOO_LARGE,
    )
    .await;
}

#[tokio::test]
async fn unknown_and_malformed_material_ids_are_404() {
    let app = spawn_app().await;
    for id in [
        swatch_store::MaterialId::new().to_string(),
        "nope".to_owned(),
    ] {
        for suffix in ["", "/blob", "/render"] {
            let r = app
                .get(&format!("/v1/materials/{id}{suffix}"))
                .send()
                .await
                .unwrap();
            expect_problem(r, StatusCode::NOT_FOUND).await;
        }
    }
}

#[tokio::test]
async fn a_material_using_an_uploaded_image_renders_and_its_blob_reimports() {
    use reqwest::multipart::Part;
    let app = spawn_app().await;
    let img = crate::helpers::gray_png(48, 48, 3);
    let sha = swatch_core::patterns::hex(&swatch_core::patterns::sha256(&img));
    let options = format!(
        r#"{{"resolution":64,"iterations":10,"patterns":"fbm;clouds;image:sha256={sha}"}}"#
    );
    let form = crate::helpers::capture_form(&crate::helpers::flash_jpeg(64, 64), &options)
        .part("pattern_image", Part::bytes(img));
    let r = app.submit(form).await;
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    let worker = app.worker().await;
    let outcome = worker.try_execute_one().await.unwrap();
    let swatch_worker::ExecutionOutcome::Succeeded {
        output: swatch_store::JobOutput::Material(id),
        ..
    } = outcome
    else {
        panic!("{outcome:?}");
    };
    let map = |id: String| {
        let req = app.get(&format!("/v1/materials/{id}/maps/height?size=24"));
        async move { req.send().await.unwrap() }
    };
    let r = map(id.to_string()).await;
    assert_eq!(r.status(), StatusCode::OK);
    let original = r.bytes().await.unwrap();

    let bytes = app
        .get(&format!("/v1/materials/{id}/blob"))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    let r = import(&app, bytes.to_vec(), "application/octet-stream").await;
    assert_eq!(r.status(), StatusCode::CREATED);
    let copy: serde_json::Value = r.json().await.unwrap();
    assert_eq!(copy["patterns"][2]["sha256"], sha.as_str());
    let r = map(copy["id"].as_str().unwrap().to_owned()).await;
    assert_eq!(r.status(), StatusCode::OK);
    assert_eq!(r.bytes().await.unwrap(), original, "same blob, same map");

    // Another tenant never uploaded that image, so it cannot import the blob.
    let r = app
        .client
        .post(format!("{}/v1/materials", app.base))
        .bearer_auth(&app.other_key)
        .header("content-type", "application/octet-stream")
        .body(bytes.to_vec())
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
}
