//! Signed URLs: what `<img>`, texture loaders and `EventSource` use instead of a key. Valid,
//! expired, tampered and other-tenant signatures, on maps and on the event stream.

use chrono::{Duration, Utc};
use reqwest::StatusCode;
use swatch_server::signing::Signer;

use crate::helpers::{TestApp, expect_problem, spawn_app, test_material};

/// The material's JSON, with the development key.
async fn material_json(app: &TestApp, id: &str) -> serde_json::Value {
    let r = app
        .get(&format!("/v1/materials/{id}"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    r.json().await.unwrap()
}

#[tokio::test]
async fn a_materials_signed_links_work_without_a_key_until_they_expire() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await.to_string();
    let m = material_json(&app, &id).await;
    let signed = &m["signed"];
    let expires: chrono::DateTime<Utc> = signed["expires_at"].as_str().unwrap().parse().unwrap();
    assert!(expires > Utc::now() + Duration::minutes(10), "{signed}");
    assert!(expires <= Utc::now() + Duration::minutes(16), "{signed}");
    // Every link is signed, and the map link takes the caller's own parameters too.
    let albedo = signed["maps"]["albedo"].as_str().unwrap();
    assert!(albedo.starts_with(&format!("/v1/materials/{id}/maps/albedo?expires=")));
    let r = app
        .get_anonymous(&format!("{albedo}&size=32"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert_eq!(r.headers()["content-type"], "image/png");
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!(img.width(), 32);
    for link in [&signed["self"], &signed["blob"], &signed["history"]] {
        let r = app
            .get_anonymous(link.as_str().unwrap())
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), StatusCode::OK, "{link}");
    }
    // Unsigned, the same path needs the key.
    let r = app
        .get_anonymous(&format!("/v1/materials/{id}/maps/albedo?size=32"))
        .send()
        .await
        .unwrap();
    expect_problem(r, StatusCode::UNAUTHORIZED).await;

    // Expired: signed a second ago by the server's own key.
    let path = format!("/v1/materials/{id}/maps/albedo");
    let past = Utc::now() - Duration::seconds(1);
    let stale = app.state.signer.sign(&path, app.tenant, past);
    let p = expect_problem(
        app.get_anonymous(&stale).send().await.unwrap(),
        StatusCode::UNAUTHORIZED,
    )
    .await;
    assert!(p.detail.contains("expired"), "{}", p.detail);
}

#[tokio::test]
async fn tampered_signatures_are_refused() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await.to_string();
    let other = app.insert_material(&test_material()).await.to_string();
    let m = material_json(&app, &id).await;
    let good = m["signed"]["maps"]["albedo"].as_str().unwrap().to_owned();
    let (path, query) = good.split_once('?').unwrap();
    let exp = m["signed"]["expires_at"].as_str().unwrap();
    let exp = exp.parse::<chrono::DateTime<Utc>>().unwrap().timestamp();
    let sig = query.rsplit_once("signature=").unwrap().1;
    let flipped = {
        let mut s = sig.to_owned();
        let last = if s.ends_with('0') { '1' } else { '0' };
        s.pop();
        s.push(last);
        s
    };
    let tampered = [
        // Another material's path with this signature.
        format!("{}?{query}", path.replace(&id, &other)),
        // Another map of the same material.
        format!("{}?{query}", path.replace("albedo", "height")),
        // A later expiry.
        good.replace(
            &format!("expires={exp}"),
            &format!("expires={}", exp + 3600),
        ),
        // One hex digit changed.
        good.replace(sig, &flipped),
        // A signature that is not hex, and one cut short.
        good.replace(sig, "not-hex"),
        good.replace(sig, &sig[..10]),
    ];
    for url in tampered {
        let r = app.get_anonymous(&url).send().await.unwrap();
        expect_problem(r, StatusCode::UNAUTHORIZED).await;
    }
    // Without its tenant or expiry the URL is malformed (still 401, and says why).
    let no_tenant = good.replace("&tenant=", "&tenant_=");
    let p = expect_problem(
        app.get_anonymous(&no_tenant).send().await.unwrap(),
        StatusCode::UNAUTHORIZED,
    )
    .await;
    assert!(p.detail.contains("tenant"), "{}", p.detail);
    // A key of another deployment signs nothing here.
    let foreign = Signer::new(&[9u8; 32], std::time::Duration::from_secs(60)).unwrap();
    let url = foreign.sign(path, app.tenant, Utc::now() + Duration::minutes(5));
    let r = app.get_anonymous(&url).send().await.unwrap();
    expect_problem(r, StatusCode::UNAUTHORIZED).await;
    // Signed URLs only read: a genuine signature does not import a material.
    let import = app.state.signer.sign(
        "/v1/materials",
        app.tenant,
        Utc::now() + Duration::minutes(5),
    );
    let r = app
        .client
        .post(format!("{}{import}", app.base))
        .header("content-type", "application/octet-stream")
        .body(swatch_core::blob::encode(&test_material()).unwrap())
        .send()
        .await
        .unwrap();
    let p = expect_problem(r, StatusCode::UNAUTHORIZED).await;
    assert!(p.detail.contains("GET"), "{}", p.detail);
}

#[tokio::test]
async fn another_tenants_signature_reaches_nothing_of_this_tenant() {
    let app = spawn_app().await;
    let id = app.insert_material(&test_material()).await.to_string();
    let other_tenant = app
        .state
        .store
        .authenticate(&app.other_key)
        .await
        .unwrap()
        .unwrap();
    // A genuine signature, made for the other tenant, on this tenant's material: the
    // signature holds, the material is not theirs, so it is 404 like any other id of theirs.
    let path = format!("/v1/materials/{id}/maps/albedo");
    let url = app
        .state
        .signer
        .sign(&path, other_tenant, Utc::now() + Duration::minutes(5));
    let r = app.get_anonymous(&url).send().await.unwrap();
    expect_problem(r, StatusCode::NOT_FOUND).await;
    // The owner's tenant in the same URL breaks the signature.
    let swapped = url.replace(&other_tenant.to_string(), &app.tenant.to_string());
    let r = app.get_anonymous(&swapped).send().await.unwrap();
    expect_problem(r, StatusCode::UNAUTHORIZED).await;
}

#[tokio::test]
async fn a_captures_signed_event_stream_opens_without_a_key() {
    let app = spawn_app().await;
    let r = app
        .submit(crate::helpers::capture_form(
            &crate::helpers::flash_jpeg(64, 64),
            crate::helpers::SMALL_OPTIONS,
        ))
        .await;
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    let accepted: serde_json::Value = r.json().await.unwrap();
    let events = accepted["signed"]["events"].as_str().unwrap().to_owned();
    let id = accepted["id"].as_str().unwrap();
    assert!(events.starts_with(&format!("/v1/captures/{id}/events?expires=")));
    // The capture itself shows the same kind of links.
    let shown: serde_json::Value = app.get_json(&format!("/v1/captures/{id}")).await;
    assert!(
        shown["signed"]["events"]
            .as_str()
            .unwrap()
            .contains("signature=")
    );
    let mut r = app.get_anonymous(&events).send().await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/event-stream")
    );
    // The first event is the capture's state.
    let first = tokio::time::timeout(std::time::Duration::from_secs(10), r.chunk())
        .await
        .expect("an event within 10 s")
        .unwrap()
        .unwrap();
    let text = String::from_utf8_lossy(&first);
    assert!(text.contains("event: progress"), "{text}");
}
