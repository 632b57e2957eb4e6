use reqwest::StatusCode;
use reqwest::multipart::{Form, Part};
use swatch_store::{CaptureJob, JobId, JobKind, JobResult, MaterialInput};
use swatch_worker::ExecutionOutcome;

use crate::helpers::{
    SMALL_OPTIONS, capture_form, expect_problem, flash_jpeg, gray_png, png_claiming, spawn_app,
    spawn_app_with, test_material,
};

#[tokio::test]
async fn a_small_capture_is_accepted_with_its_url_and_location() {
    let app = spawn_app().await;
    let r = app
        .submit(capture_form(&flash_jpeg(64, 48), SMALL_OPTIONS))
        .await;
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    let location = r.headers()["location"].to_str().unwrap().to_owned();
    let body: serde_json::Value = r.json().await.unwrap();
    assert_eq!(body["state"], "queued");
    assert_eq!(body["url"], location.as_str());
    assert_eq!(
        location,
        format!("/v1/captures/{}", body["id"].as_str().unwrap())
    );

    let shown: serde_json::Value = app.get_json(&location).await;
    assert_eq!(shown["state"], "queued");
    assert_eq!(
        (shown["iteration"].as_u64(), shown["total"].as_u64()),
        (Some(0), Some(20))
    );
    assert!(shown["result"].is_null());

    // The job carries the options and a photo that is in storage.
    let id: JobId = body["id"].as_str().unwrap().parse().unwrap();
    let job = app.state.store.get(id, app.tenant).await.unwrap();
    assert_eq!(job.kind, JobKind::Capture);
    let payload: CaptureJob = serde_json::from_value(job.payload).unwrap();
    assert_eq!(
        (payload.resolution, payload.iterations, payload.seed),
        (64, 20, 3)
    );
    assert_eq!(payload.class, "stone");
    assert!(app.state.objects.exists(&payload.photo_key).await.unwrap());
}

#[tokio::test]
async fn a_non_image_photo_is_415() {
    let app = spawn_app().await;
    let r = app
        .submit(capture_form(b"hello, I am text", SMALL_OPTIONS))
        .await;
    let p = expect_problem(r, StatusCode::UNSUPPORTED_MEDIA_TYPE).await;
    assert!(p.detail.contains("photo"), "{}", p.detail);
}

#[tokio::test]
async fn a_heic_photo_is_415_naming_the_accepted_formats() {
    let app = spawn_app().await;
    // The start of an iPhone HEIC: an ISO-BMFF `ftyp` box with the `heic` brand.
    let mut heic = Vec::new();
    heic.extend_from_slice(&24u32.to_be_bytes());
    heic.extend_from_slice(b"ftypheic\0\0\0\0mif1heic");
    heic.extend_from_slice(&[0u8; 256]);
    let r = app.submit(capture_form(&heic, SMALL_OPTIONS)).await;
    let p = expect_problem(r, StatusCode::UNSUPPORTED_MEDIA_TYPE).await;
    assert!(
        p.detail.contains("HEIC") && p.detail.contains("JPEG") && p.detail.contains("PNG"),
        "{}",
        p.detail
    );
}

#[tokio::test]
async fn a_truncated_jpeg_is_422() {
    let app = spawn_app().await;
    let full = flash_jpeg(64, 64);
    let cut = &full[..full.len() / 2];
    let r = app.submit(capture_form(cut, SMALL_OPTIONS)).await;
    let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    assert!(p.detail.contains("truncated"), "{}", p.detail);
}

#[tokio::test]
async fn a_photo_whose_header_claims_huge_dimensions_is_422_and_nothing_is_queued() {
    let app = spawn_app().await;
    for (w, h) in [(100_000, 100_000), (9000, 16), (8192, 8193)] {
        let r = app
            .submit(capture_form(&png_claiming(w, h), SMALL_OPTIONS))
            .await;
        let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
        assert!(p.detail.contains("too large"), "{w}x{h}: {}", p.detail);
    }
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);
}

#[tokio::test]
async fn a_body_that_is_not_multipart_is_415() {
    let app = spawn_app().await;
    let r = app
        .request(reqwest::Method::POST, "/v1/captures")
        .header("content-type", "application/json")
        .body(SMALL_OPTIONS)
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNSUPPORTED_MEDIA_TYPE).await;
    let r = app
        .request(reqwest::Method::POST, "/v1/captures")
        .body(flash_jpeg(16, 16))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNSUPPORTED_MEDIA_TYPE).await;
}

#[tokio::test]
async fn an_upload_over_the_limit_is_413() {
    let app = spawn_app().await;
    let big = vec![0xFFu8; 21 * 1024 * 1024];
    let r = app.submit(capture_form(&big, SMALL_OPTIONS)).await;
    expect_problem(r, StatusCode::PAYLOAD_TOO_LARGE).await;
    // Without a declared length (chunked), the limit still holds while reading.
    let stream = futures_util::stream::iter(
        (0..22).map(|_| Ok::<_, std::io::Error>(vec![0u8; 1024 * 1024])),
    );
    let form = Form::new().part(
        "photo",
        Part::stream(reqwest::Body::wrap_stream(stream)).file_name("big.jpg"),
    );
    let r = app.submit(form).await;
    expect_problem(r, StatusCode::PAYLOAD_TOO_LARGE).await;
}

#[tokio::test]
async fn absurd_options_are_422_with_a_reason() {
    let app = spawn_app().await;
    for (options, needle) in [
        (r#"{"resolution":100}"#, "resolution"),
        (r#"{"resolution":2048}"#, "resolution"),
        (r#"{"iterations":0}"#, "iterations"),
        (r#"{"iterations":10001}"#, "iterations"),
        (r#"{"class":"cheese"}"#, "cheese"),
        (r#"{"patterns":"plaid"}"#, "plaid"),
        (
            r#"{"patterns":[{"kind":"fbm","params":{"octaves":99}}]}"#,
            "octaves",
        ),
        (r#"{"seed":-1}"#, "options"),
        (r#"{"unknown":1}"#, "unknown"),
        ("{not json", "JSON"),
    ] {
        let r = app.submit(capture_form(&flash_jpeg(64, 64), options)).await;
        let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
        assert!(p.detail.contains(needle), "{options}: {}", p.detail);
    }
}

#[tokio::test]
async fn missing_duplicate_and_unknown_parts_are_422() {
    let app = spawn_app().await;
    let only_options = Form::new().text("options", SMALL_OPTIONS);
    expect_problem(
        app.submit(only_options).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    let twice = capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS)
        .part("photo", Part::bytes(flash_jpeg(8, 8)));
    expect_problem(app.submit(twice).await, StatusCode::UNPROCESSABLE_ENTITY).await;
    let extra = capture_form(&flash_jpeg(64, 64), SMALL_OPTIONS).text("colour", "red");
    expect_problem(app.submit(extra).await, StatusCode::UNPROCESSABLE_ENTITY).await;
}

#[tokio::test]
async fn pattern_images_must_be_uploaded_decodable_and_are_stored_by_hash() {
    let app = spawn_app().await;
    let img = gray_png(32, 32, 5);
    let sha = swatch_core::patterns::hex(&swatch_core::patterns::sha256(&img));
    let options = format!(
        r#"{{"resolution":64,"iterations":20,"patterns":[{{"kind":"fbm"}},{{"kind":"image","sha256":"{sha}"}}]}}"#
    );
    // Named but not uploaded.
    let r = app
        .submit(capture_form(&flash_jpeg(64, 64), &options))
        .await;
    let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    assert!(p.detail.contains(&sha));
    // Uploaded but not an image.
    let bad = capture_form(&flash_jpeg(64, 64), &options)
        .part("pattern_image", Part::bytes(b"junk".to_vec()));
    expect_problem(app.submit(bad).await, StatusCode::UNPROCESSABLE_ENTITY).await;
    // Uploaded.
    let ok = capture_form(&flash_jpeg(64, 64), &options).part(
        "pattern_image",
        Part::bytes(img.clone()).file_name("grain.png"),
    );
    let r = app.submit(ok).await;
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    let id: JobId = r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let job = app.state.store.get(id, app.tenant).await.unwrap();
    let payload: CaptureJob = serde_json::from_value(job.payload).unwrap();
    assert_eq!(payload.pattern_images.len(), 1);
    assert_eq!(payload.pattern_images[0].sha256, sha);
    let stored = app
        .state
        .objects
        .get(&payload.pattern_images[0].object_key)
        .await
        .unwrap();
    assert_eq!(stored, img);
    assert!(
        payload
            .patterns
            .unwrap()
            .contains(&format!("image:sha256={sha}"))
    );
}

#[tokio::test]
async fn a_queued_capture_is_cancelled_and_cancelling_again_is_harmless() {
    let app = spawn_app().await;
    let id = app.submit_small().await;
    for _ in 0..2 {
        let r = app
            .request(reqwest::Method::DELETE, &format!("/v1/captures/{id}"))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), StatusCode::OK);
        let body: serde_json::Value = r.json().await.unwrap();
        assert_eq!(body["state"], "cancelled");
        assert!(body["finished_at"].is_string());
    }
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);
}

#[tokio::test]
async fn a_finished_capture_cannot_be_cancelled() {
    let app = spawn_app().await;
    let id: JobId = app.submit_small().await.parse().unwrap();
    let store = &app.state.store;
    let claimed = store
        .claim("w", &[JobKind::Capture], std::time::Duration::from_secs(30))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(claimed.id, id);
    let input = MaterialInput {
        blob: swatch_core::blob::encode(&test_material()).unwrap(),
        metadata: serde_json::json!({}),
        loss: Some(0.1),
        parent: None,
    };
    store
        .complete(id, "w", &JobResult::Material(input))
        .await
        .unwrap();
    let r = app
        .request(reqwest::Method::DELETE, &format!("/v1/captures/{id}"))
        .send()
        .await
        .unwrap();
    let p = expect_problem(r, StatusCode::CONFLICT).await;
    assert!(p.detail.contains("succeeded"), "{}", p.detail);
    let shown: serde_json::Value = app.get_json(&format!("/v1/captures/{id}")).await;
    assert_eq!(shown["state"], "succeeded");
    assert_eq!(shown["iteration"], 20);
    let material = shown["result"]["material"].as_str().unwrap();
    assert_eq!(shown["result"]["url"], format!("/v1/materials/{material}"));
}

#[tokio::test]
async fn a_small_capture_runs_to_a_material_whose_maps_render() {
    let app = spawn_app().await;
    let id = app.submit_small().await;
    let worker = app.worker().await;
    let outcome = worker.try_execute_one().await.unwrap();
    assert!(
        matches!(outcome, ExecutionOutcome::Succeeded { .. }),
        "{outcome:?}"
    );
    let shown: serde_json::Value = app.get_json(&format!("/v1/captures/{id}")).await;
    assert_eq!(shown["state"], "succeeded", "{shown}");
    let url = shown["result"]["url"].as_str().unwrap().to_owned();
    let material: serde_json::Value = app.get_json(&url).await;
    assert_eq!(material["resolution"], 64);
    assert_eq!(material["capture"], id.as_str());
    assert!(material["loss"].as_f64().unwrap().is_finite());
    // The finished capture and its material tell the same final loss and iteration count
    // (the last progress report came a few iterations before the end).
    assert_eq!(shown["loss"], material["loss"], "{shown}\n{material}");
    assert_eq!(shown["iteration"], shown["total"]);
    assert_eq!(material["metadata"]["loss"]["total"], material["loss"]);
    // The resource stays small: its history is behind a link.
    assert!(material["metadata"].get("history").is_none(), "{material}");
    let history: serde_json::Value = app
        .get_json(material["links"]["history"].as_str().unwrap())
        .await;
    let points = history["points"].as_array().unwrap();
    assert!(!points.is_empty(), "{history}");
    // The history's last point is the loss before the last update; the material's loss is
    // its final weights' (here the mean of the last iterates), evaluated apart.
    let last = points.last().unwrap();
    assert_eq!(last["iteration"], shown["total"], "{history}");
    assert!(last["total"].as_f64().unwrap().is_finite(), "{history}");
    assert_ne!(last["total"], material["loss"], "{history}\n{material}");
    let r = app
        .get(&format!("{url}/maps/albedo?size=32"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (32, 32));
    // The in-process worker's job fed the metrics.
    #[cfg(feature = "embedded-worker")]
    {
        let metrics = app.metrics().await;
        assert!(
            metrics.contains(
                r#"swatch_job_duration_seconds_count{kind="capture",outcome="succeeded"} 1"#
            ),
            "{metrics}"
        );
        let rate = metrics
            .lines()
            .find_map(|l| l.strip_prefix("swatch_capture_iterations_per_second "))
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap();
        assert!(rate > 0.0);
    }
}

#[tokio::test]
async fn a_photo_over_the_photo_limit_is_413_even_inside_the_body_limit() {
    let limits = swatch_server::Limits {
        max_upload_bytes: 4096,
        ..Default::default()
    };
    let app = spawn_app_with(Default::default(), limits).await;
    let r = app
        .submit(capture_form(&flash_jpeg(256, 256), SMALL_OPTIONS))
        .await;
    expect_problem(r, StatusCode::PAYLOAD_TOO_LARGE).await;
}

#[cfg(feature = "embedded-worker")]
#[tokio::test]
async fn the_embedded_worker_loop_runs_queued_captures_and_stops_on_shutdown() {
    let app = spawn_app().await;
    let id = app.submit_small().await;
    let token = tokio_util::sync::CancellationToken::new();
    let worker = app.worker().await;
    let handle = swatch_server::embedded::spawn(worker, &app.state.metrics, token.clone());
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    loop {
        let shown: serde_json::Value = app.get_json(&format!("/v1/captures/{id}")).await;
        if shown["state"] == "succeeded" {
            break;
        }
        assert!(
            shown["state"] == "queued" || shown["state"] == "running",
            "{shown}"
        );
        assert!(
            std::time::Instant::now() < deadline,
            "capture did not finish: {shown}"
        );
        tokio::time::sleep(std::time::Duration::from_millis(200)).await;
    }
    token.cancel();
    tokio::time::timeout(std::time::Duration::from_secs(10), handle)
        .await
        .expect("the worker loop stops on shutdown")
        .unwrap();
}
