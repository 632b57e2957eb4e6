//! Bad input against the live process: each gets the right 4xx, and the server stays up.

use std::time::Duration;

use swatch_e2e::*;

async fn expect(status: u16, got: (u16, serde_json::Value), what: &str) {
    assert_eq!(got.0, status, "{what}: {}", got.1);
    assert_eq!(
        got.1["status"], status,
        "{what}: a problem body, got {}",
        got.1
    );
}

async fn bad_input() {
    let Some(env) = Env::new(DbKind::Sqlite).await else {
        return;
    };
    let server = start_server(&env, "server", &[]);
    let key = server.dev_key.clone().unwrap();
    let other = env.create_key("other");
    let c = client();
    let base = server.base.as_str();
    let ok_opts = r#"{"class":"wood","resolution":64,"iterations":20}"#;
    let photo = flash_jpeg(64, 64);

    let form = capture_form(b"this is not an image at all", "image/jpeg", ok_opts);
    expect(
        415,
        submit(&c, base, &key, form).await.unwrap(),
        "non-image",
    )
    .await;
    let form = capture_form(&photo[..photo.len() / 2], "image/jpeg", ok_opts);
    expect(
        422,
        submit(&c, base, &key, form).await.unwrap(),
        "truncated JPEG",
    )
    .await;
    let form = capture_form(&png_claiming(100_000, 100_000), "image/png", ok_opts);
    expect(
        422,
        submit(&c, base, &key, form).await.unwrap(),
        "100000² PNG",
    )
    .await;
    let form = capture_form(&png_claiming(20_000, 20_000), "image/png", ok_opts);
    expect(
        422,
        submit(&c, base, &key, form).await.unwrap(),
        "decompression bomb",
    )
    .await;

    let r = c
        .post(format!("{base}/v1/captures"))
        .bearer_auth(&key)
        .header("content-type", "application/json")
        .body(r#"{"class":"wood"}"#)
        .send()
        .await
        .unwrap();
    let got = (r.status().as_u16(), r.json().await.unwrap_or_default());
    expect(415, got, "JSON instead of multipart").await;

    for opts in [
        r#"{"resolution":100}"#,
        r#"{"resolution":1000000}"#,
        r#"{"iterations":0}"#,
        r#"{"iterations":99999999}"#,
        r#"{"class":"cheese"}"#,
        r#"{"seed":-1}"#,
        r#"{"patterns":[{"kind":"fbm","params":{"octaves":99}}]}"#,
        "{not json",
    ] {
        let form = capture_form(&photo, "image/jpeg", opts);
        expect(422, submit(&c, base, &key, form).await.unwrap(), opts).await;
    }

    // Blobs: garbage, a truncated valid blob, the wrong content type.
    let blob = material_blob(3);
    let got = import_blob(
        &c,
        base,
        &key,
        b"garbage".to_vec(),
        "application/octet-stream",
    );
    expect(422, got.await.unwrap(), "garbage blob").await;
    let got = import_blob(
        &c,
        base,
        &key,
        blob[..blob.len() - 9].to_vec(),
        "application/octet-stream",
    );
    expect(422, got.await.unwrap(), "truncated blob").await;
    let got = import_blob(&c, base, &key, blob.clone(), "image/png");
    expect(415, got.await.unwrap(), "blob as image/png").await;

    // Another tenant's ids are invisible.
    let (status, body) = import_blob(&c, base, &key, blob, "application/octet-stream")
        .await
        .unwrap();
    assert_eq!(status, 201, "{body}");
    let material = body["id"].as_str().unwrap().to_owned();
    let (status, body) = submit(&c, base, &key, capture_form(&photo, "image/jpeg", ok_opts))
        .await
        .unwrap();
    assert_eq!(status, 202, "{body}");
    let capture = body["id"].as_str().unwrap().to_owned();
    for path in [
        format!("/v1/materials/{material}"),
        format!("/v1/materials/{material}/blob"),
        format!("/v1/materials/{material}/maps/albedo?size=32"),
        format!("/v1/materials/{material}/render?size=32"),
        format!("/v1/captures/{capture}"),
        format!("/v1/captures/{capture}/events"),
    ] {
        let got = get_json(&c, base, &other, &path).await.unwrap();
        expect(404, got, &format!("other tenant {path}")).await;
        // The owner sees it (an event stream would wait for a worker: not asked).
        if !path.ends_with("/events") {
            let got = get_json(&c, base, &key, &path).await.unwrap();
            assert_eq!(got.0, 200, "owner {path}");
        }
    }
    let r = c
        .delete(format!("{base}/v1/captures/{capture}"))
        .bearer_auth(&other)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 404, "other tenant cancels");
    expect(
        401,
        get_json(&c, base, "swk_nope", "/v1/captures/x")
            .await
            .unwrap(),
        "bad key",
    )
    .await;

    // Absurd map parameters.
    for q in ["size=0", "size=9000", "size=abc", "format=gif", "normal=up"] {
        let path = format!("/v1/materials/{material}/maps/normal?{q}");
        expect(422, get_json(&c, base, &key, &path).await.unwrap(), &path).await;
    }

    let r = c.get(format!("{base}/healthz")).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200, "the server is still up");
    let mut proc = server.proc;
    assert!(proc.alive(), "the server process is alive");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_input_is_refused_with_the_right_4xx_and_the_server_stays_up() {
    bounded(Duration::from_secs(120), bad_input()).await;
}
