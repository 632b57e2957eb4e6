//! `POST /v1/materials/{id}/edits` and lineage: edit jobs are queued, followed and cancelled as
//! captures are, an imported material needs a photo, bad edits and guides are refused before
//! anything is queued, and a material shows its parent, its edit and its children.

use std::time::Duration;

use futures_util::StreamExt;
use reqwest::StatusCode;
use reqwest::multipart::{Form, Part};
use swatch_core::blob;
use swatch_core::patterns;
use swatch_server::config::Limits;
use swatch_store::{
    EditJob, JobId, JobKind, MaterialId, MaterialInput, Progress, StoreConfig, guide_key,
    pattern_image_key, photo_key,
};

use crate::helpers::{
    TestApp, expect_problem, flash_jpeg, png_claiming, spawn_app, spawn_app_with, test_material,
};

/// A stored material whose metadata names its photo (as workers record it); returns its id
/// and the photo's key.
async fn captured(app: &TestApp) -> (MaterialId, String) {
    let photo = flash_jpeg(64, 64);
    let key = photo_key(app.tenant, &patterns::hex(&patterns::sha256(&photo)));
    app.state.objects.put(&key, photo).await.unwrap();
    let input = MaterialInput {
        blob: blob::encode(&test_material()).unwrap(),
        metadata: serde_json::json!({"class": "stone", "photo_key": key}),
        loss: Some(0.5),
        parent: None,
    };
    let id = app
        .state
        .store
        .insert_material(app.tenant, &input)
        .await
        .unwrap();
    (id, key)
}

/// `POST /v1/materials/{id}/edits` of a JSON body with the development key.
async fn post_json(app: &TestApp, id: &str, body: &str) -> reqwest::Response {
    app.request(reqwest::Method::POST, &format!("/v1/materials/{id}/edits"))
        .header("content-type", "application/json")
        .body(body.to_owned())
        .send()
        .await
        .unwrap()
}

/// The same with a multipart form.
async fn post_form(app: &TestApp, id: &str, form: Form) -> reqwest::Response {
    app.request(reqwest::Method::POST, &format!("/v1/materials/{id}/edits"))
        .multipart(form)
        .send()
        .await
        .unwrap()
}

fn options(json: &str) -> Part {
    Part::text(json.to_owned())
        .mime_str("application/json")
        .unwrap()
}

fn image(bytes: Vec<u8>) -> Part {
    Part::bytes(bytes)
        .file_name("image.jpg")
        .mime_str("image/jpeg")
        .unwrap()
}

/// The accepted job's id and payload.
async fn accepted(app: &TestApp, r: reqwest::Response) -> (JobId, EditJob) {
    let status = r.status();
    let location = r
        .headers()
        .get("location")
        .map(|v| v.to_str().unwrap().to_owned());
    let body: serde_json::Value = r.json().await.unwrap();
    assert_eq!(status, StatusCode::ACCEPTED, "{body}");
    let id: JobId = body["id"].as_str().unwrap().parse().unwrap();
    assert_eq!(
        location.as_deref(),
        Some(format!("/v1/captures/{id}").as_str())
    );
    assert_eq!(body["url"], format!("/v1/captures/{id}"));
    let job = app.state.store.get(id, app.tenant).await.unwrap();
    assert_eq!(job.kind, JobKind::Edit);
    (id, serde_json::from_value(job.payload).unwrap())
}

#[tokio::test]
async fn an_edit_is_queued_followed_and_cancelled_like_a_capture() {
    let app = spawn_app().await;
    let (parent, photo) = captured(&app).await;
    let r = post_json(
        &app,
        &parent.to_string(),
        r#"{"patterns":["1=fbm:seed=3"],"iterations":20}"#,
    )
    .await;
    let (id, payload) = accepted(&app, r).await;
    assert_eq!(payload.parent, parent);
    assert_eq!(payload.photo_key, photo);
    assert_eq!(payload.edits, vec!["1=fbm:seed=3".to_owned()]);
    assert_eq!(payload.iterations, 20);
    assert!(payload.guides.is_empty() && payload.pattern_images.is_empty());

    let url = format!("/v1/captures/{id}");
    let shown = app.get_json(&url).await;
    assert_eq!(
        (&shown["kind"], &shown["state"]),
        (&"edit".into(), &"queued".into())
    );
    assert_eq!(shown["total"], 20);

    // A worker that takes edits claims it and reports progress, which the view shows.
    let store = &app.state.store;
    let lease = Duration::from_secs(30);
    assert!(
        store
            .claim("w", &[JobKind::Render], lease)
            .await
            .unwrap()
            .is_none()
    );
    let claimed = store
        .claim("w", &[JobKind::Edit], lease)
        .await
        .unwrap()
        .unwrap();
    assert_eq!(claimed.id, id);
    let progress = Progress {
        iteration: 5,
        total: 20,
        loss: Some(0.25),
        eta_seconds: Some(2.0),
        preview: None,
    };
    store.heartbeat(id, "w", Some(&progress)).await.unwrap();
    let shown = app.get_json(&url).await;
    assert_eq!(
        (&shown["state"], &shown["iteration"]),
        (&"running".into(), &5.into())
    );
    assert_eq!(shown["loss"], 0.25);

    // Cancelled with DELETE there; its event stream then says `done` and ends.
    let r = app
        .request(reqwest::Method::DELETE, &url)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let body: serde_json::Value = r.json().await.unwrap();
    assert_eq!(
        (&body["kind"], &body["state"]),
        (&"edit".into(), &"cancelled".into())
    );
    let r = app.get(&format!("{url}/events")).send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let text = tokio::time::timeout(Duration::from_secs(30), async {
        let mut stream = r.bytes_stream();
        let mut text = String::new();
        while let Some(chunk) = stream.next().await {
            text.push_str(&String::from_utf8_lossy(&chunk.unwrap()));
        }
        text
    })
    .await
    .expect("the stream of a finished edit ends");
    assert!(text.contains("event: done"), "{text}");
    assert!(text.contains(r#""kind":"edit""#), "{text}");
}

#[tokio::test]
async fn an_imported_material_needs_a_photo_with_its_edit() {
    let app = spawn_app().await;
    let imported = app.insert_material(&test_material()).await.to_string();
    let r = post_json(&app, &imported, r#"{"patterns":["2=fbm:seed=9"]}"#).await;
    let p = expect_problem(r, StatusCode::CONFLICT).await;
    assert!(p.detail.contains("no photo"), "{}", p.detail);
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);

    let photo = flash_jpeg(64, 64);
    let form = Form::new()
        .part("options", options(r#"{"patterns":["2=fbm:seed=9"]}"#))
        .part("photo", image(photo.clone()));
    let (_, payload) = accepted(&app, post_form(&app, &imported, form).await).await;
    assert_eq!(
        payload.photo_key,
        photo_key(app.tenant, &patterns::hex(&patterns::sha256(&photo)))
    );
    assert_eq!(
        payload.iterations,
        swatch_core::limits::DEFAULT_EDIT_ITERATIONS
    );
    assert_eq!(
        app.state.objects.get(&payload.photo_key).await.unwrap(),
        photo
    );

    // The uploaded photo is checked like a capture's.
    let form = Form::new()
        .part("options", options(r#"{"patterns":["2=fbm:seed=9"]}"#))
        .part("photo", image(b"not an image".to_vec()));
    let p = expect_problem(
        post_form(&app, &imported, form).await,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
    )
    .await;
    assert!(p.detail.contains("photo"), "{}", p.detail);
}

#[tokio::test]
async fn edits_without_changes_or_with_bad_ones_are_422_and_queue_nothing() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let id = parent.to_string();
    for body in ["{}", "", r#"{"patterns":[]}"#, r#"{"patterns":null}"#] {
        let p = expect_problem(
            post_json(&app, &id, body).await,
            StatusCode::UNPROCESSABLE_ENTITY,
        )
        .await;
        assert!(p.detail.contains("at least one"), "{body}: {}", p.detail);
    }
    for (body, named) in [
        (r#"{"patterns":["9=fbm"]}"#, "9=fbm"),
        (r#"{"patterns":["bricks:rows=8"]}"#, "bricks:rows=8"),
        (r#"{"patterns":["1=nosuchkind"]}"#, "nosuchkind"),
        (r#"{"patterns":["1=bricks:rows=100000"]}"#, "rows"),
        (r#"{"patterns":["1=fbm","1=value"]}"#, "twice"),
        (r#"{"patterns":["1=fbm"],"iterations":0}"#, "iterations"),
        (r#"{"patterns":["1=fbm"],"iterations":10001}"#, "iterations"),
        (r#"{"patterns":["1=fbm"],"colour":"red"}"#, "colour"),
        (r#"{"patterns":"1=fbm"}"#, "edit options"),
    ] {
        let p = expect_problem(
            post_json(&app, &id, body).await,
            StatusCode::UNPROCESSABLE_ENTITY,
        )
        .await;
        assert!(p.detail.contains(named), "{body}: {}", p.detail);
    }
    // A user image that is stored neither with the material nor for the tenant.
    let sha = "ab".repeat(32);
    let body = format!(r#"{{"patterns":["1=image:sha256={sha}"]}}"#);
    let p = expect_problem(
        post_json(&app, &id, &body).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    assert!(p.detail.contains(&sha), "{}", p.detail);
    // Neither JSON nor multipart.
    let r = app
        .request(reqwest::Method::POST, &format!("/v1/materials/{id}/edits"))
        .header("content-type", "text/plain")
        .body("1=fbm")
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNSUPPORTED_MEDIA_TYPE).await;
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);
}

#[tokio::test]
async fn an_edit_may_bring_in_an_image_the_tenant_uploaded() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let img = crate::helpers::gray_png(32, 32, 5);
    let sha = patterns::hex(&patterns::sha256(&img));
    let key = pattern_image_key(app.tenant, &sha);
    app.state.objects.put(&key, img).await.unwrap();
    let body = format!(r#"{{"patterns":["3=image:sha256={sha}"]}}"#);
    let (_, payload) = accepted(&app, post_json(&app, &parent.to_string(), &body).await).await;
    assert_eq!(payload.pattern_images.len(), 1);
    assert_eq!(
        (
            &payload.pattern_images[0].sha256,
            &payload.pattern_images[0].object_key
        ),
        (&sha, &key)
    );
}

#[tokio::test]
async fn guides_are_checked_like_photos_and_stored() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let id = parent.to_string();
    let guide = flash_jpeg(48, 40);
    let form = Form::new()
        .part("guide_albedo", image(guide.clone()))
        .part("guide_height", image(flash_jpeg(32, 32)));
    let (_, payload) = accepted(&app, post_form(&app, &id, form).await).await;
    assert!(payload.edits.is_empty());
    let maps: Vec<&str> = payload.guides.iter().map(|g| g.map.as_str()).collect();
    assert_eq!(maps, ["albedo", "height"]);
    let albedo = &payload.guides[0];
    assert_eq!(albedo.sha256, patterns::hex(&patterns::sha256(&guide)));
    assert_eq!(albedo.object_key, guide_key(app.tenant, &albedo.sha256));
    assert_eq!(
        app.state.objects.get(&albedo.object_key).await.unwrap(),
        guide
    );

    let send = |name: &'static str, bytes: Vec<u8>| {
        let form = Form::new().part(name, image(bytes));
        post_form(&app, &id, form)
    };
    let p = expect_problem(
        send("guide_roughness", b"hello, I am text".to_vec()).await,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
    )
    .await;
    assert!(p.detail.contains("guide_roughness"), "{}", p.detail);
    let full = flash_jpeg(64, 64);
    let p = expect_problem(
        send("guide_albedo", full[..full.len() / 2].to_vec()).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    assert!(p.detail.contains("guide_albedo"), "{}", p.detail);
    expect_problem(
        send("guide_height", png_claiming(100_000, 100_000)).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    // Parts it does not take, or twice.
    expect_problem(
        send("guide_normal", guide.clone()).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    let twice = Form::new()
        .part("guide_albedo", image(guide.clone()))
        .part("guide_albedo", image(guide.clone()));
    let p = expect_problem(
        post_form(&app, &id, twice).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    assert!(p.detail.contains("more than once"), "{}", p.detail);
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 1);
}

#[tokio::test]
async fn a_guide_over_the_upload_limit_is_413() {
    let limits = Limits {
        max_upload_bytes: 4096,
        ..Limits::default()
    };
    let app = spawn_app_with(StoreConfig::default(), limits).await;
    let (parent, _) = captured(&app).await;
    // The body bound is the upload limit plus the multipart envelope (256 KiB).
    let over = app.state.limits.upload_body_bytes() + 1024;
    let big: Vec<u8> = (0..over).map(|i| (i * 7919 % 251) as u8).collect();
    let form = Form::new().part("guide_albedo", image(big));
    let r = post_form(&app, &parent.to_string(), form).await;
    expect_problem(r, StatusCode::PAYLOAD_TOO_LARGE).await;
    let r = post_json(
        &app,
        &parent.to_string(),
        &format!(r#"{{"patterns":["{}"]}}"#, "x".repeat(over)),
    )
    .await;
    expect_problem(r, StatusCode::PAYLOAD_TOO_LARGE).await;
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);
}

#[tokio::test]
async fn another_tenants_or_an_unknown_material_is_404() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let body = r#"{"patterns":["1=fbm:seed=3"]}"#;
    let r = app
        .client
        .post(format!("{}/v1/materials/{parent}/edits", app.base))
        .bearer_auth(&app.other_key)
        .header("content-type", "application/json")
        .body(body)
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    for id in [MaterialId::new().to_string(), "not-an-id".to_owned()] {
        expect_problem(post_json(&app, &id, body).await, StatusCode::NOT_FOUND).await;
    }
    let r = app
        .client
        .get(format!("{}/v1/materials/{parent}/children", app.base))
        .bearer_auth(&app.other_key)
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 0);
}

#[tokio::test]
async fn an_idempotency_key_returns_the_same_edit_or_a_conflict() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let (other, _) = captured(&app).await;
    let send = |material: MaterialId, body: &'static str| {
        let req = app
            .request(
                reqwest::Method::POST,
                &format!("/v1/materials/{material}/edits"),
            )
            .header("idempotency-key", "edit-1")
            .header("content-type", "application/json")
            .body(body);
        async move { req.send().await.unwrap() }
    };
    let body = r#"{"patterns":["1=fbm:seed=3"]}"#;
    let first = send(parent, body).await;
    assert!(first.headers().get("idempotent-replayed").is_none());
    let (first, _) = accepted(&app, first).await;
    let again = send(parent, body).await;
    assert_eq!(again.headers()["idempotent-replayed"], "true");
    let (again, _) = accepted(&app, again).await;
    assert_eq!(first, again);
    let metrics = app.metrics().await;
    assert!(
        metrics.contains(r#"swatch_edit_submissions_total{outcome="replayed"} 1"#),
        "{metrics}"
    );
    let p = expect_problem(
        send(parent, r#"{"patterns":["1=fbm:seed=4"]}"#).await,
        StatusCode::UNPROCESSABLE_ENTITY,
    )
    .await;
    assert!(p.detail.contains("Idempotency-Key"), "{}", p.detail);
    // The same body for another material is another request.
    expect_problem(send(other, body).await, StatusCode::UNPROCESSABLE_ENTITY).await;
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 1);
}

#[tokio::test]
async fn a_material_shows_its_parent_its_edit_and_its_children() {
    let app = spawn_app().await;
    let (parent, _) = captured(&app).await;
    let edit = serde_json::json!({
        "parent": parent.to_string(),
        "patterns": ["1=fbm:seed=3"],
        "guides": ["albedo"],
        "iterations": 50,
        "loss": 0.4,
        "parent_loss": 0.5,
    });
    let mut children = Vec::new();
    for _ in 0..3 {
        let input = MaterialInput {
            blob: blob::encode(&test_material()).unwrap(),
            metadata: serde_json::json!({"class": "stone", "edit": edit}),
            loss: Some(0.4),
            parent: Some(parent),
        };
        children.push(
            app.state
                .store
                .insert_material(app.tenant, &input)
                .await
                .unwrap(),
        );
    }

    let shown = app.get_json(&format!("/v1/materials/{parent}")).await;
    assert!(
        shown["parent"].is_null() && shown["edit"].is_null(),
        "{shown}"
    );
    let links = &shown["links"];
    assert_eq!(
        links["children"],
        format!("/v1/materials/{parent}/children")
    );
    assert_eq!(links["edits"], format!("/v1/materials/{parent}/edits"));
    assert!(links.get("parent").is_none());

    let child = app
        .get_json(&format!("/v1/materials/{}", children[0]))
        .await;
    assert_eq!(child["parent"], parent.to_string());
    assert_eq!(child["edit"], edit);
    assert!(child["metadata"].get("edit").is_none(), "{child}");
    assert_eq!(child["links"]["parent"], format!("/v1/materials/{parent}"));

    let listed = app
        .get_json(&format!("/v1/materials/{parent}/children"))
        .await;
    assert_eq!(listed["material"], format!("/v1/materials/{parent}"));
    let ids: Vec<String> = listed["children"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["id"].as_str().unwrap().to_owned())
        .collect();
    let want: Vec<String> = children.iter().map(ToString::to_string).collect();
    assert_eq!(ids, want);
    assert_eq!(listed["children"][0]["edit"], edit);
    let first = app
        .get_json(&format!("/v1/materials/{parent}/children?limit=1"))
        .await;
    assert_eq!(first["children"].as_array().unwrap().len(), 1);
    let none = app
        .get_json(&format!("/v1/materials/{}/children", children[0]))
        .await;
    assert_eq!(none["children"], serde_json::json!([]));
    for bad in ["0", "1001", "x"] {
        let r = app
            .get(&format!("/v1/materials/{parent}/children?limit={bad}"))
            .send()
            .await
            .unwrap();
        expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    }

    // The signed link lists them without a key; the edit link is not signed (it is a POST).
    let signed = &shown["signed"];
    assert!(signed.get("edits").is_none(), "{signed}");
    let url = signed["children"].as_str().unwrap();
    let r = app.get_anonymous(url).send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let body: serde_json::Value = r.json().await.unwrap();
    assert_eq!(body["children"].as_array().unwrap().len(), 3);
}

/// The whole path through the API and a worker: a capture, then an edit of its material run
/// against the photo the capture stored, whose result names its parent and its edit, is
/// listed among the parent's children, and leaves the parent as it was.
#[tokio::test]
async fn an_edit_of_a_capture_runs_to_a_child_material() {
    use swatch_worker::ExecutionOutcome;
    let app = spawn_app().await;
    let capture = app.submit_small().await;
    let worker = app.worker().await;
    let outcome = worker.try_execute_one().await.unwrap();
    assert!(
        matches!(outcome, ExecutionOutcome::Succeeded { .. }),
        "{outcome:?}"
    );
    let shown = app.get_json(&format!("/v1/captures/{capture}")).await;
    let parent_url = shown["result"]["url"].as_str().unwrap().to_owned();
    let parent = app.get_json(&parent_url).await;
    let parent_id = parent["id"].as_str().unwrap().to_owned();
    let parent_blob = app.get(&format!("{parent_url}/blob")).send().await.unwrap();
    let parent_blob = parent_blob.bytes().await.unwrap();

    let r = post_json(
        &app,
        &parent_id,
        r#"{"patterns":["1=fbm:seed=97"],"iterations":12}"#,
    )
    .await;
    let (job, payload) = accepted(&app, r).await;
    assert_eq!(payload.iterations, 12);
    let outcome = worker.try_execute_one().await.unwrap();
    assert!(
        matches!(outcome, ExecutionOutcome::Succeeded { .. }),
        "{outcome:?}"
    );
    let done = app.get_json(&format!("/v1/captures/{job}")).await;
    assert_eq!(done["kind"], "edit", "{done}");
    assert_eq!(done["state"], "succeeded", "{done}");
    assert_eq!(
        (&done["iteration"], &done["total"]),
        (&12.into(), &12.into())
    );
    let child = app.get_json(done["result"]["url"].as_str().unwrap()).await;
    assert_eq!(child["parent"], parent_id.as_str(), "{child}");
    let edit = &child["edit"];
    assert_eq!(edit["parent"], parent_id.as_str());
    assert_eq!(edit["patterns"], serde_json::json!(["1=fbm:seed=97"]));
    assert_eq!(edit["guides"], serde_json::json!([]));
    assert_eq!(edit["iterations"], 12);
    assert!(edit["loss"].as_f64().is_some_and(f64::is_finite), "{edit}");
    assert_eq!(edit["parent_loss"], parent["loss"]);
    assert_eq!(child["loss"], edit["loss"]);
    let listed = app
        .get_json(&format!("/v1/materials/{parent_id}/children"))
        .await;
    assert_eq!(listed["children"][0]["id"], child["id"]);
    // The parent is unchanged; the child's maps render.
    let again = app.get(&format!("{parent_url}/blob")).send().await.unwrap();
    assert_eq!(again.bytes().await.unwrap(), parent_blob);
    let map = app
        .get(&format!(
            "/v1/materials/{}/maps/albedo?size=64",
            child["id"].as_str().unwrap()
        ))
        .send()
        .await
        .unwrap();
    assert_eq!(map.status(), StatusCode::OK);
}
