//! The deployment files in `docker/` against the binaries they start: every flag and
//! `SWATCH_*` variable they use must be one the binary documents, and every package the
//! Dockerfile builds must exist. (No Docker daemon or registry is reachable here, so the
//! image itself is not built in CI; this keeps its text from drifting from the code.)

use std::process::Command;

use serde_json::Value;
use swatch_e2e::{binaries, workspace_root};

fn help(binary: &std::path::Path) -> String {
    let out = Command::new(binary)
        .arg("--help")
        .output()
        .expect("run --help");
    assert!(out.status.success(), "{} --help failed", binary.display());
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn compose() -> Value {
    let text = std::fs::read_to_string(workspace_root().join("docker/compose.yaml"))
        .expect("docker/compose.yaml");
    serde_norway::from_str(&text).expect("compose.yaml parses")
}

#[test]
fn compose_services_use_only_flags_and_variables_the_binaries_know() {
    let bins = binaries();
    let server_help = help(&bins.server);
    let worker_help = help(&bins.worker);
    let doc = compose();
    let services = doc["services"].as_object().expect("services");
    let mut checked = 0;
    for (name, svc) in services {
        if svc["image"].as_str() != Some("swatch") {
            continue;
        }
        let command: Vec<&str> = svc["command"]
            .as_array()
            .unwrap_or_else(|| panic!("{name}: command as a list"))
            .iter()
            .filter_map(Value::as_str)
            .collect();
        let help = match command.first() {
            Some(&"swatch-server") => &server_help,
            Some(&"swatch-worker") => &worker_help,
            other => panic!("{name}: unexpected program {other:?}"),
        };
        for flag in command.iter().filter(|a| a.starts_with("--")) {
            assert!(
                help.contains(&format!("{flag} ")) || help.contains(&format!("{flag}\n")),
                "{name}: {flag} is not a flag of {}",
                command[0]
            );
        }
        let env = svc["environment"].as_object().expect("environment");
        for var in env.keys().filter(|k| k.starts_with("SWATCH_")) {
            assert!(
                help.contains(&format!("env: {var}")),
                "{name}: {var} is not read by {}",
                command[0]
            );
        }
        checked += 1;
    }
    assert!(checked >= 2, "compose.yaml starts no server and worker");
}

#[test]
fn the_dockerfile_builds_workspace_packages_and_ships_their_binaries() {
    let root = workspace_root();
    let dockerfile = std::fs::read_to_string(root.join("docker/Dockerfile")).expect("Dockerfile");
    let build = dockerfile
        .lines()
        .find(|l| l.contains("cargo build"))
        .expect("a cargo build line");
    let packages: Vec<&str> = build
        .split_whitespace()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0] == "-p")
        .map(|w| w[1])
        .collect();
    assert!(!packages.is_empty());
    for p in &packages {
        let dir = p.trim_start_matches("swatch-");
        let manifest = std::fs::read_to_string(root.join(dir).join("Cargo.toml"))
            .unwrap_or_else(|_| panic!("package {p}: no {dir}/Cargo.toml"));
        assert!(
            manifest.contains(&format!("name = \"{p}\"")),
            "{dir} is not {p}"
        );
    }
    for bin in ["swatch-server", "swatch-worker", "swatch"] {
        assert!(
            dockerfile.contains(&format!("target/release/{bin} ")),
            "the image does not ship {bin}"
        );
    }
    // The image's defaults name variables the server reads.
    let server_help = help(&binaries().server);
    for var in ["SWATCH_WEIGHTS", "SWATCH_LISTEN"] {
        assert!(dockerfile.contains(var) && server_help.contains(&format!("env: {var}")));
    }
}
