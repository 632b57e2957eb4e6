//! The web client in headless Chromium, served from another origin than the API: it uploads a
//! real photo, sees progress events arrive, renders the lit 3D preview (non-blank, and changed
//! when the light moves) and downloads a GLB that the Khronos validator accepts. The page
//! logic runs in `web/tests/browser.mjs` (playwright-core); this test starts the processes,
//! runs it and checks its verdict. Screenshots land in `target/e2e-browser/`.

use std::net::TcpListener;
use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

use swatch_e2e::*;
use swatch_testkit::{Need, unavailable};

/// A free loopback port for the page's own origin.
fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

/// What the browser run needs, or why it cannot run.
fn prerequisites(root: &std::path::Path) -> Result<PathBuf, String> {
    let chromium = PathBuf::from("/usr/bin/chromium");
    if !chromium.is_file() {
        return Err("no /usr/bin/chromium (apt-get install -y chromium)".into());
    }
    if !root.join("web/node_modules/playwright-core").is_dir() {
        return Err("web/node_modules is missing (scripts/build_web.sh)".into());
    }
    let photo = root.join("../shared/photos/leather/book_brown.jpg");
    if !photo.is_file() {
        return Err(format!("no photo at {}", photo.display()));
    }
    Ok(photo)
}

async fn browser_capture() {
    let root = workspace_root();
    let photo = match prerequisites(&root) {
        Ok(p) => p,
        Err(why) => {
            unavailable(Need::Browser, why);
            return;
        }
    };
    let Some(weights) = weights() else { return };
    let Some(env) = Env::new(DbKind::Sqlite).await else {
        return;
    };
    let web_port = free_port();
    let origin = format!("http://127.0.0.1:{web_port}");
    let server = start_server(&env, "server", &["--cors-origin", &origin]);
    let key = server.dev_key.clone().expect("a development key");
    let mut worker = start_worker(&env, "worker", &weights, &[]);
    let out = root.join("target/e2e-browser");
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).expect("screenshot folder");
    let base = server.base.clone();
    let run = tokio::task::spawn_blocking(move || {
        Command::new("node")
            .arg(root.join("web/tests/browser.mjs"))
            .args(["--api", &base, "--key", &key])
            .arg("--photo")
            .arg(&photo)
            .arg("--out")
            .arg(&out)
            .args(["--web-port", &web_port.to_string()])
            .args(["--resolution", "64", "--iterations", "30"])
            .output()
    })
    .await
    .expect("the browser run finishes");
    let output = run.expect("node runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "browser test failed ({}):\n{stdout}\n{stderr}\nworker log:\n{}",
        output.status,
        worker.log_tail(3000)
    );
    let verdict: serde_json::Value = stdout
        .lines()
        .rev()
        .find_map(|l| serde_json::from_str(l).ok())
        .unwrap_or_else(|| panic!("no JSON verdict in:\n{stdout}\n{stderr}"));
    println!("browser verdict: {verdict}");
    assert_eq!(verdict["ok"], true, "{verdict}");
    assert!(
        verdict["progress_events"].as_u64().unwrap_or(0) >= 1,
        "{verdict}"
    );
    assert_eq!(verdict["gltf_errors"], 0, "{verdict}");
    assert_eq!(verdict["signed_urls_used"], true, "{verdict}");
    assert!(
        verdict["glb_bytes"].as_u64().unwrap_or(0) > 1000,
        "{verdict}"
    );
    worker.terminate(Duration::from_secs(10));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_web_client_captures_previews_and_exports_in_chromium_from_another_origin() {
    bounded(Duration::from_secs(300), browser_capture()).await;
}
