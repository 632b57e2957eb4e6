use reqwest::StatusCode;
use swatch_core::patterns::{MaterialClass, PatternKind};

use crate::helpers::{expect_problem, spawn_app};

#[tokio::test]
async fn the_catalogue_lists_every_kind_with_its_parameters_and_every_class() {
    let app = spawn_app().await;
    let r = app.get("/v1/patterns").send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let c: serde_json::Value = r.json().await.unwrap();
    let kinds = c["kinds"].as_array().unwrap();
    assert_eq!(kinds.len(), PatternKind::ALL.len());
    for (k, info) in PatternKind::ALL.iter().zip(kinds) {
        assert_eq!(info["name"], k.name());
        let params = info["params"].as_array().unwrap();
        assert_eq!(params.len(), k.params().len());
        for (d, p) in k.params().iter().zip(params) {
            assert_eq!(p["name"], d.name);
            assert!(p["min"].as_f64().unwrap() <= p["default"].as_f64().unwrap());
            assert!(p["default"].as_f64().unwrap() <= p["max"].as_f64().unwrap());
        }
    }
    let classes = c["classes"].as_array().unwrap();
    assert_eq!(classes.len(), MaterialClass::ALL.len());
    for class in classes {
        let spec = class["pattern_spec"].as_str().unwrap();
        let parsed = swatch_core::patterns::parse_list(spec).unwrap();
        assert_eq!(parsed.len(), class["patterns"].as_array().unwrap().len());
    }
}

#[tokio::test]
async fn a_preview_is_a_png_of_the_asked_size_that_depends_on_the_seed() {
    let app = spawn_app().await;
    let get = |q: &'static str| {
        let req = app.get(&format!("/v1/patterns/bricks/preview?{q}"));
        async move { req.send().await.unwrap() }
    };
    let a = get("seed=1&size=64").await;
    assert_eq!(a.status(), StatusCode::OK);
    assert_eq!(a.headers()["content-type"], "image/png");
    let etag = a.headers()["etag"].to_str().unwrap().to_owned();
    let a = a.bytes().await.unwrap();
    let img = image::load_from_memory(&a).unwrap();
    assert_eq!((img.width(), img.height()), (64, 64));
    assert_eq!(get("seed=1&size=64").await.bytes().await.unwrap(), a);
    assert_ne!(get("seed=2&size=64").await.bytes().await.unwrap(), a);
    let default = get("").await.bytes().await.unwrap();
    assert_eq!(image::load_from_memory(&default).unwrap().width(), 256);
    let cached = app
        .get("/v1/patterns/bricks/preview?seed=1&size=64")
        .header("if-none-match", etag)
        .send()
        .await
        .unwrap();
    assert_eq!(cached.status(), StatusCode::NOT_MODIFIED);
}

#[tokio::test]
async fn unknown_kinds_are_404_and_bad_sizes_or_seeds_422() {
    let app = spawn_app().await;
    let r = app.get("/v1/patterns/plaid/preview").send().await.unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    for q in ["size=0", "size=5000", "size=x", "seed=-3", "seed=1.5"] {
        let r = app
            .get(&format!("/v1/patterns/fbm/preview?{q}"))
            .send()
            .await
            .unwrap();
        expect_problem(r, StatusCode::UNPROCESSABLE_ENTITY).await;
    }
}
