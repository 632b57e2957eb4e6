//! `GET /v1/materials/{id}/export`: every format as an attachment with the right media type,
//! cached with a strong ETag, bad parameters named, and reachable through a signed link.

use reqwest::StatusCode;

use crate::helpers::{expect_problem, spawn_app, test_material};

#[tokio::test]
async fn every_format_is_served_as_an_attachment_and_cached() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    for (format, content_type, magic) in [
        ("glb", "model/gltf-binary", &b"glTF"[..]),
        ("gltf", "model/gltf+json", &b"{"[..]),
        ("mtlx", "application/zip", &b"PK"[..]),
        ("zip", "application/zip", &b"PK"[..]),
    ] {
        let url = format!("/v1/materials/{id}/export?format={format}&size=32&preset=orm");
        let r = app.get(&url).send().await.unwrap();
        assert_eq!(r.status(), StatusCode::OK, "{format}");
        assert_eq!(r.headers()["content-type"], content_type, "{format}");
        let disposition = r.headers()["content-disposition"]
            .to_str()
            .unwrap()
            .to_owned();
        assert!(
            disposition.starts_with("attachment; filename=\"")
                && disposition.contains(&id.to_string()),
            "{disposition}"
        );
        let etag = r.headers()["etag"].to_str().unwrap().to_owned();
        let bytes = r.bytes().await.unwrap();
        assert!(bytes.starts_with(magic), "{format}");
        if format == "gltf" {
            let doc: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
            assert_eq!(doc["asset"]["version"], "2.0");
        }
        let again = app
            .get(&url)
            .header("if-none-match", &etag)
            .send()
            .await
            .unwrap();
        assert_eq!(again.status(), StatusCode::NOT_MODIFIED, "{format}");
    }
}

#[tokio::test]
async fn bad_export_parameters_are_named() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    for (query, needle) in [
        ("", "format"),
        ("format=fbx", "format"),
        ("format=glb&size=0", "size"),
        ("format=glb&size=4096", "size"),
        ("format=glb&preset=maya", "preset"),
    ] {
        let r = app
            .get(&format!("/v1/materials/{id}/export?{query}"))
            .send()
            .await
            .unwrap();
        let p = expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
        assert!(p.detail.contains(needle), "{query}: {}", p.detail);
    }
}

#[tokio::test]
async fn the_signed_export_link_downloads_without_a_key() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await;
    let m: serde_json::Value = app.get_json(&format!("/v1/materials/{id}")).await;
    let glb = m["signed"]["exports"]["glb"].as_str().unwrap();
    assert!(
        glb.contains("signature=") && glb.ends_with("&format=glb"),
        "{glb}"
    );
    let r = app
        .get_anonymous(&format!("{glb}&size=32"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert!(r.bytes().await.unwrap().starts_with(b"glTF"));
    assert_eq!(
        m["links"]["exports"]["zip"],
        format!("/v1/materials/{id}/export?format=zip")
    );
}
