use std::io::Cursor;

use reqwest::StatusCode;
use swatch_worker::ExecutionOutcome;

use crate::helpers::{expect_problem, spawn_app, spawn_app_with, test_material};

/// Width, height and channel count of an EXR.
fn exr_size(bytes: &[u8]) -> (usize, usize, usize) {
    use exr::prelude::*;
    let img = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .non_parallel()
        .from_buffered(Cursor::new(bytes))
        .unwrap();
    let layer = &img.layer_data;
    (layer.size.0, layer.size.1, layer.channel_data.list.len())
}

#[tokio::test]
async fn every_map_in_every_format_decodes_at_the_asked_size() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let size = 40;
    for map in ["albedo", "height", "roughness", "normal"] {
        let rgb = matches!(map, "albedo" | "normal");
        for normal in ["gl", "dx"] {
            for format in ["png", "png16", "exr"] {
                let path = format!(
                    "/v1/materials/{id}/maps/{map}?size={size}&format={format}&normal={normal}"
                );
                let r = app.get(&path).send().await.unwrap();
                assert_eq!(r.status(), StatusCode::OK, "{path}");
                let ct = r.headers()["content-type"].to_str().unwrap().to_owned();
                let bytes = r.bytes().await.unwrap();
                if format == "exr" {
                    assert_eq!(ct, "image/x-exr");
                    let (w, h, channels) = exr_size(&bytes);
                    assert_eq!((w, h), (size, size), "{path}");
                    assert_eq!(channels, if rgb { 3 } else { 1 }, "{path}");
                } else {
                    assert_eq!(ct, "image/png");
                    let img = image::load_from_memory(&bytes).unwrap();
                    assert_eq!(
                        (img.width(), img.height()),
                        (size as u32, size as u32),
                        "{path}"
                    );
                    let sixteen =
                        matches!(img.color(), image::ColorType::L16 | image::ColorType::Rgb16);
                    assert_eq!(sixteen, format == "png16", "{path}: {:?}", img.color());
                    assert_eq!(img.color().has_color(), rgb, "{path}");
                }
            }
        }
    }
}

#[tokio::test]
async fn normal_maps_differ_between_conventions_and_other_maps_do_not() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let get = |map: &'static str, normal: &'static str| {
        let req = app.get(&format!(
            "/v1/materials/{id}/maps/{map}?size=32&normal={normal}"
        ));
        async move { req.send().await.unwrap().bytes().await.unwrap() }
    };
    assert_ne!(get("normal", "gl").await, get("normal", "dx").await);
    assert_eq!(get("height", "gl").await, get("height", "dx").await);
}

#[tokio::test]
async fn a_map_is_cached_with_a_strong_etag_and_answers_304() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let path = format!("/v1/materials/{id}/maps/roughness?size=48");
    let first = app.get(&path).send().await.unwrap();
    assert_eq!(first.status(), StatusCode::OK);
    let etag = first.headers()["etag"].to_str().unwrap().to_owned();
    assert_eq!(
        first.headers()["cache-control"],
        "public, max-age=31536000, immutable"
    );
    let hex = etag.trim_matches('"');
    assert!(
        etag.starts_with('"') && etag.ends_with('"') && hex.len() == 64,
        "{etag}"
    );
    let bytes = first.bytes().await.unwrap();
    assert_eq!(
        hex,
        swatch_core::patterns::hex(&swatch_core::patterns::sha256(&bytes))
    );

    // Recorded in the render index and object storage.
    let entry = app
        .state
        .store
        .get_render(app.tenant, id, "roughness-48-png-s4")
        .await
        .unwrap()
        .expect("cached");
    assert_eq!(entry.render.etag, hex);
    assert_eq!(
        app.state
            .objects
            .get(&entry.render.object_key)
            .await
            .unwrap(),
        bytes
    );

    let second = app.get(&path).send().await.unwrap();
    assert_eq!(second.headers()["etag"].to_str().unwrap(), etag);
    assert_eq!(second.bytes().await.unwrap(), bytes);
    let not_modified = app
        .get(&path)
        .header("if-none-match", etag.as_str())
        .send()
        .await
        .unwrap();
    assert_eq!(not_modified.status(), StatusCode::NOT_MODIFIED);
    assert_eq!(not_modified.headers()["etag"].to_str().unwrap(), etag);
    let stale = app
        .get(&path)
        .header("if-none-match", "\"0000\"")
        .send()
        .await
        .unwrap();
    assert_eq!(stale.status(), StatusCode::OK);
    let metrics = app.metrics().await;
    assert!(metrics.contains(r#"swatch_render_requests_total{outcome="not_modified"} 1"#));
    assert!(
        metrics.contains(r#"swatch_render_duration_seconds_count{target="map"} 1"#),
        "{metrics}"
    );
}

#[tokio::test]
async fn the_render_is_a_png_at_the_asked_size() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let r = app
        .get(&format!("/v1/materials/{id}/render?size=100"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert!(r.headers().contains_key("etag"));
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (100, 100));
    assert!(img.color().has_color());
}

#[tokio::test]
async fn bad_map_parameters_are_422_and_unknown_maps_or_materials_404() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    for query in [
        "size=0",
        "size=8193",
        "size=-1",
        "size=abc",
        "format=jpeg",
        "normal=up",
    ] {
        let r = app
            .get(&format!("/v1/materials/{id}/maps/albedo?{query}"))
            .send()
            .await
            .unwrap();
        expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    }
    let r = app
        .get(&format!("/v1/materials/{id}/render?format=exr"))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    let r = app
        .get(&format!("/v1/materials/{id}/maps/metalness"))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    let missing = swatch_store::MaterialId::new();
    let r = app
        .get(&format!("/v1/materials/{missing}/maps/albedo?size=8"))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
}

#[tokio::test]
async fn sizes_above_the_inline_limit_are_queued_once_and_served_once_rendered() {
    let limits = swatch_server::Limits {
        inline_render_max: 64,
        ..Default::default()
    };
    let app = spawn_app_with(Default::default(), limits).await;
    let id = app.insert_material(&test_material()).await;
    let path = format!("/v1/materials/{id}/maps/normal?size=96&format=png16&normal=dx");
    let mut jobs = Vec::new();
    for _ in 0..2 {
        let r = app.get(&path).send().await.unwrap();
        assert_eq!(r.status(), StatusCode::ACCEPTED);
        assert!(
            r.headers()["retry-after"]
                .to_str()
                .unwrap()
                .parse::<u64>()
                .unwrap()
                > 0
        );
        let body: serde_json::Value = r.json().await.unwrap();
        assert_eq!(body["state"], "queued");
        jobs.push(body["job"].as_str().unwrap().to_owned());
    }
    assert_eq!(jobs[0], jobs[1], "one render job per variant");
    assert_eq!(app.state.store.queue_depth().await.unwrap().queued, 1);

    let worker = app.worker().await;
    let outcome = worker.try_execute_one().await.unwrap();
    assert!(
        matches!(outcome, ExecutionOutcome::Succeeded { .. }),
        "{outcome:?}"
    );
    let r = app.get(&path).send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let etag = r.headers()["etag"].to_str().unwrap().to_owned();
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (96, 96));
    assert_eq!(img.color(), image::ColorType::Rgb16);
    let again = app
        .get(&path)
        .header("if-none-match", etag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status(), StatusCode::NOT_MODIFIED);
    // The worker's job fed the server's metrics (through the in-process worker's hook).
    #[cfg(feature = "embedded-worker")]
    assert!(
        app.metrics()
            .await
            .contains(r#"swatch_job_duration_seconds_count{kind="render",outcome="succeeded"} 1"#)
    );
}

#[tokio::test]
async fn concurrent_requests_for_one_variant_render_it_once() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let path = format!("/v1/materials/{id}/maps/albedo?size=128");
    let requests = (0..6).map(|_| {
        let req = app.get(&path);
        async move { req.send().await.unwrap().bytes().await.unwrap() }
    });
    let bodies = futures_util::future::join_all(requests).await;
    assert!(bodies.windows(2).all(|w| w[0] == w[1]));
    let metrics = app.metrics().await;
    assert!(
        metrics.contains(r#"swatch_render_duration_seconds_count{target="map"} 1"#),
        "{metrics}"
    );
}

#[tokio::test]
async fn pattern_edits_preview_instantly_and_bad_ones_are_named() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let m: serde_json::Value = app.get_json(&format!("/v1/materials/{id}")).await;
    let kind = m["patterns"][0]["kind"].as_str().unwrap().to_owned();
    let url = |q: &str| format!("/v1/materials/{id}/maps/albedo?size=32{q}");
    let plain = app
        .get(&url(""))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    // Re-seeding input 1 changes the map; the same edit gives the same bytes.
    let edit = format!("&edits=1%3D{kind}%3Aseed%3D99");
    let a = app.get(&url(&edit)).send().await.unwrap();
    assert_eq!(a.status(), StatusCode::OK);
    assert!(
        a.headers()["cache-control"]
            .to_str()
            .unwrap()
            .starts_with("private")
    );
    let a = a.bytes().await.unwrap();
    let b = app
        .get(&url(&edit))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    assert_ne!(a, plain);
    assert_eq!(a, b);
    let render = app
        .get(&format!("/v1/materials/{id}/render?size=32{edit}"))
        .send()
        .await
        .unwrap();
    assert_eq!(render.status(), StatusCode::OK);
    for (q, needle) in [
        ("&edits=9%3Dfbm", "inputs"),
        ("&edits=1%3Dteapot", "unknown kind"),
        ("&edits=nonsense", "N="),
        ("&edits=1%3Dfbm;1%3Dvalue", "twice"),
    ] {
        let r = app.get(&url(q)).send().await.unwrap();
        let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
        assert!(p.detail.contains(needle), "{q}: {}", p.detail);
    }
    let big = app
        .get(&format!("/v1/materials/{id}/maps/albedo?size=4096{edit}"))
        .send()
        .await
        .unwrap();
    expect_problem(big, StatusCode::UNPROCESSABLE_ENTITY).await;
}
