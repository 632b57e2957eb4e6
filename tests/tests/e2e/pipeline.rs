//! Upload a photo, follow the events to success, fetch every map in every format.

use std::time::{Duration, Instant};

use swatch_e2e::*;

/// Options of a small wood capture.
pub const WOOD: &str = r#"{"class":"wood","resolution":64,"iterations":20}"#;

const SIZE: u32 = 96;

async fn photo_to_maps(kind: DbKind) {
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(kind).await else {
        return;
    };
    let t0 = Instant::now();
    let server = start_server(&env, "server", &[]);
    let key = server
        .dev_key
        .clone()
        .expect("a first start prints a dev key");
    assert!(key.starts_with("swk_") && key[4..].chars().all(|c| c.is_ascii_alphanumeric()));
    let _worker = start_worker(&env, "worker", &weights, &[]);
    let c = client();
    let (status, body) = submit(
        &c,
        &server.base,
        &key,
        capture_form(&flash_jpeg(256, 256), "image/jpeg", WOOD),
    )
    .await
    .unwrap();
    assert_eq!(status, 202, "{body}");
    let id = body["id"].as_str().expect("an id").to_owned();

    let (names, last) = follow_events(&c, &server.base, &key, &id, Duration::from_secs(300))
        .await
        .unwrap_or_else(|e| panic!("{e:#}\nworker log:\n{}", _worker.log_tail(3000)));
    assert_eq!(names.last().map(String::as_str), Some("done"), "{names:?}");
    assert_eq!(last["state"], "succeeded", "{last}");
    assert_eq!(last["iteration"], 20);
    let material = last["result"]["material"]
        .as_str()
        .expect("a material")
        .to_owned();
    println!(
        "{kind:?}: capture done in {:.1} s ({} events)",
        t0.elapsed().as_secs_f64(),
        names.len()
    );

    let (status, meta) = get_json(&c, &server.base, &key, &format!("/v1/materials/{material}"))
        .await
        .unwrap();
    assert_eq!(status, 200, "{meta}");

    for map in ["albedo", "height", "roughness", "normal"] {
        let conventions: &[&str] = if map == "normal" {
            &["gl", "dx"]
        } else {
            &["gl"]
        };
        for normal in conventions {
            for format in ["png", "png16", "exr"] {
                let path = format!(
                    "/v1/materials/{material}/maps/{map}?size={SIZE}&format={format}&normal={normal}"
                );
                let r = c
                    .get(format!("{}{path}", server.base))
                    .bearer_auth(&key)
                    .send()
                    .await
                    .unwrap();
                assert_eq!(r.status().as_u16(), 200, "{path}");
                let bytes = r.bytes().await.unwrap();
                if format == "exr" {
                    let (w, h, _) = exr_size(&bytes).unwrap_or_else(|e| panic!("{path}: {e:#}"));
                    assert_eq!((w, h), (SIZE as usize, SIZE as usize), "{path}");
                } else {
                    let img =
                        image::load_from_memory(&bytes).unwrap_or_else(|e| panic!("{path}: {e}"));
                    assert_eq!((img.width(), img.height()), (SIZE, SIZE), "{path}");
                    let sixteen = matches!(
                        img.color(),
                        image::ColorType::L16 | image::ColorType::Rgb16 | image::ColorType::Rgba16
                    );
                    assert_eq!(sixteen, format == "png16", "{path}: {:?}", img.color());
                }
            }
        }
    }
    let r = c
        .get(format!(
            "{}/v1/materials/{material}/render?size={SIZE}",
            server.base
        ))
        .bearer_auth(&key)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (SIZE, SIZE));
    println!("{kind:?}: whole test {:.1} s", t0.elapsed().as_secs_f64());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_photo_becomes_maps_in_every_format_on_sqlite() {
    bounded(Duration::from_secs(360), photo_to_maps(DbKind::Sqlite)).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_photo_becomes_maps_in_every_format_on_postgres() {
    bounded(Duration::from_secs(360), photo_to_maps(DbKind::Postgres)).await;
}
