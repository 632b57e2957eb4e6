//! The static pages: the web client at `/`, the API reference at `/docs`, the contract at
//! `/openapi.yaml`, and their assets; served without a key, revalidated by ETag.

use reqwest::StatusCode;

use crate::helpers::spawn_app;

#[tokio::test]
async fn the_client_the_docs_and_the_contract_are_served_without_a_key() {
    let app = spawn_app().await;
    let page = app.get_anonymous("/").send().await.unwrap();
    assert_eq!(page.status(), StatusCode::OK);
    assert!(
        page.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/html")
    );
    let html = page.text().await.unwrap();
    assert!(html.contains("assets/app.js"), "{html}");
    let docs = app.get_anonymous("/docs").send().await.unwrap();
    assert_eq!(docs.status(), StatusCode::OK);
    assert!(docs.text().await.unwrap().contains("openapi.yaml"));
    let spec = app.get_anonymous("/openapi.yaml").send().await.unwrap();
    assert_eq!(spec.status(), StatusCode::OK);
    let served = spec.text().await.unwrap();
    let committed =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../openapi.yaml")).unwrap();
    assert_eq!(served, committed);
    let js = app.get_anonymous("/assets/app.js").send().await.unwrap();
    assert_eq!(js.status(), StatusCode::OK);
    assert!(
        js.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/javascript")
    );
    let etag = js.headers()["etag"].to_str().unwrap().to_owned();
    let again = app
        .get_anonymous("/assets/app.js")
        .header("if-none-match", &etag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status(), StatusCode::NOT_MODIFIED);
    let missing = app.get_anonymous("/assets/nope.js").send().await.unwrap();
    assert_eq!(missing.status(), StatusCode::NOT_FOUND);
}
