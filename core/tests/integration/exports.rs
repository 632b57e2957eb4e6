//! Exports checked by the official validators: the glTF validator (npm `gltf-validator`,
//! through `tools/validators/validate-gltf.mjs`) on the `.gltf`, the `.glb` and the zip's
//! `material.gltf`; MaterialX (PyPI `materialx`, through `tools/validators/validate_mtlx.py`)
//! on the MaterialX zip's and the full zip's `material.mtlx`. `scripts/setup_validators.sh`
//! installs both. Broken documents are fed to each validator too, so a harness that accepts
//! everything cannot pass.

use std::io::{Cursor, Read};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;
use swatch_core::maps::{MapSet, maps_at};
use swatch_core::package::{self, ExportRequest, PackageFormat, Preset};
use swatch_core::patterns::{ImageInputs, MaterialClass, class_defaults};
use swatch_core::{Architecture, Material};
use swatch_testkit::{Need, unavailable};

const SIZE: u32 = 64;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the crate sits in the workspace")
        .to_path_buf()
}

fn validators() -> PathBuf {
    root().join("tools/validators")
}

/// A real material: the prior's seeded initial weights on the stone class's patterns.
fn material() -> (Material, MapSet) {
    let arch = Architecture::default();
    let m = Material {
        arch,
        r0: 64,
        weights: swatch_core::prior::init_weights(&arch, 11),
        height_scale: 24.0,
        light_scale: 1.0,
        specular: swatch_core::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Stone, 11),
        detail: None,
    };
    let maps = maps_at(&m, SIZE as usize, &ImageInputs::new()).expect("maps");
    let set = MapSet::new(&m, &maps);
    (m, set)
}

fn export(m: &Material, maps: &MapSet, format: PackageFormat, preset: Preset) -> Vec<u8> {
    let req = ExportRequest::new(format, SIZE, preset).expect("request");
    package::build(m, maps, &req, "validator test")
        .expect("build")
        .bytes
}

/// Unpacks a zip into `dir`.
fn extract(bytes: &[u8], dir: &Path) {
    let mut z = zip::ZipArchive::new(Cursor::new(bytes)).expect("zip");
    std::fs::create_dir_all(dir).expect("mkdir");
    for i in 0..z.len() {
        let mut f = z.by_index(i).expect("entry");
        let name = f.enclosed_name().expect("a relative name");
        let mut b = Vec::new();
        f.read_to_end(&mut b).expect("read entry");
        std::fs::write(dir.join(name), b).expect("write entry");
    }
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Why the glTF validator cannot run here, if it cannot.
fn gltf_validator_missing() -> Option<String> {
    match Command::new("node").arg("--version").output() {
        Ok(o) if o.status.success() => {}
        _ => return Some("node is not on the PATH (apt-get install nodejs npm)".into()),
    }
    let pkg = validators().join("node_modules/gltf-validator/package.json");
    if !pkg.is_file() {
        return Some(format!(
            "{} is missing (run scripts/setup_validators.sh)",
            pkg.display()
        ));
    }
    None
}

/// Runs the glTF validator on `file`: its report and whether it passed.
fn validate_gltf(file: &Path) -> (Value, Output) {
    let o = Command::new("node")
        .arg(validators().join("validate-gltf.mjs"))
        .arg(file)
        .output()
        .expect("node runs");
    let report = serde_json::from_slice(&o.stdout).unwrap_or(Value::Null);
    (report, o)
}

/// Asserts `file` validates with no error and no warning, and that the validator loaded
/// the three images at the export's size (the normal map at 16 bits).
fn assert_valid_gltf(file: &Path) {
    let (report, o) = validate_gltf(file);
    assert!(
        o.status.success(),
        "{} does not validate:\n{}",
        file.display(),
        text(&o)
    );
    let issues = &report["issues"];
    assert_eq!(issues["numErrors"], 0, "{report:#}");
    assert_eq!(issues["numWarnings"], 0, "{report:#}");
    let images: Vec<&Value> = report["info"]["resources"]
        .as_array()
        .expect("resources")
        .iter()
        .filter(|r| r.get("image").is_some())
        .collect();
    assert_eq!(images.len(), 3, "{report:#}");
    for r in &images {
        assert_eq!(r["mimeType"], "image/png", "{r}");
        assert_eq!(r["image"]["width"], SIZE, "{r}");
        assert_eq!(r["image"]["height"], SIZE, "{r}");
    }
    let normal = images
        .iter()
        .find(|r| r["image"]["bits"] == 16)
        .unwrap_or_else(|| panic!("no 16-bit image (the normal map): {report:#}"));
    assert_eq!(normal["image"]["format"], "rgb", "{normal}");
    println!(
        "{}: glTF validator {}: {} errors, {} warnings, {} infos, {} hints",
        file.file_name().unwrap_or_default().to_string_lossy(),
        report["validatorVersion"],
        issues["numErrors"],
        issues["numWarnings"],
        issues["numInfos"],
        issues["numHints"]
    );
}

#[test]
fn gltf_glb_and_the_zips_gltf_pass_the_khronos_validator() {
    if let Some(why) = gltf_validator_missing() {
        unavailable(Need::GltfValidator, why);
        return;
    }
    let (m, maps) = material();
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    for preset in Preset::ALL {
        let gltf = d.join(format!("{preset}.gltf"));
        std::fs::write(&gltf, export(&m, &maps, PackageFormat::Gltf, preset)).expect("write");
        assert_valid_gltf(&gltf);
        let glb = d.join(format!("{preset}.glb"));
        std::fs::write(&glb, export(&m, &maps, PackageFormat::Glb, preset)).expect("write");
        assert_valid_gltf(&glb);
        let unpacked = d.join(format!("zip-{preset}"));
        extract(&export(&m, &maps, PackageFormat::Zip, preset), &unpacked);
        assert_valid_gltf(&unpacked.join("material.gltf"));
    }
}

#[test]
fn the_gltf_validator_rejects_broken_exports() {
    if let Some(why) = gltf_validator_missing() {
        unavailable(Need::GltfValidator, why);
        return;
    }
    let (m, maps) = material();
    let dir = tempfile::tempdir().expect("tempdir");
    let good: Value =
        serde_json::from_slice(&export(&m, &maps, PackageFormat::Gltf, Preset::Orm)).unwrap();
    // An accessor reading past its view, and an index naming a missing vertex.
    let mut past_end = good.clone();
    past_end["accessors"][0]["count"] = 40.into();
    let mut bad_texture = good.clone();
    bad_texture["materials"][0]["normalTexture"]["index"] = 9.into();
    for (name, doc) in [("past_end", past_end), ("bad_texture", bad_texture)] {
        let file = dir.path().join(format!("{name}.gltf"));
        std::fs::write(&file, serde_json::to_vec(&doc).unwrap()).unwrap();
        let (report, o) = validate_gltf(&file);
        assert!(!o.status.success(), "{name} passed: {report:#}");
        assert!(
            report["issues"]["numErrors"].as_u64().unwrap_or(0) > 0,
            "{name}"
        );
    }
    // A GLB whose header lies about its length.
    let mut glb = export(&m, &maps, PackageFormat::Glb, Preset::Gltf);
    glb[8] ^= 0x10;
    let file = dir.path().join("bad_length.glb");
    std::fs::write(&file, glb).unwrap();
    assert!(!validate_gltf(&file).1.status.success());
    // The zip's document without one of its textures.
    let unpacked = dir.path().join("zip");
    extract(
        &export(&m, &maps, PackageFormat::Zip, Preset::Gltf),
        &unpacked,
    );
    std::fs::remove_file(unpacked.join("normal_gl.png")).unwrap();
    let (report, o) = validate_gltf(&unpacked.join("material.gltf"));
    assert!(!o.status.success(), "a missing texture passed: {report:#}");
}

/// Why MaterialX cannot run here, if it cannot.
fn materialx_missing() -> Option<String> {
    match Command::new("python3")
        .args(["-c", "import MaterialX"])
        .output()
    {
        Ok(o) if o.status.success() => None,
        Ok(o) => Some(format!(
            "python3 cannot import MaterialX (run scripts/setup_validators.sh): {}",
            text(&o).lines().last().unwrap_or_default()
        )),
        Err(e) => Some(format!("python3 does not run: {e}")),
    }
}

fn validate_mtlx(file: &Path) -> Output {
    Command::new("python3")
        .arg(validators().join("validate_mtlx.py"))
        .arg(file)
        .output()
        .expect("python3 runs")
}

#[test]
fn the_materialx_documents_validate_and_name_their_files() {
    if let Some(why) = materialx_missing() {
        unavailable(Need::Materialx, why);
        return;
    }
    let (m, maps) = material();
    let dir = tempfile::tempdir().expect("tempdir");
    for (format, preset) in [
        (PackageFormat::Mtlx, Preset::Gltf),
        (PackageFormat::Mtlx, Preset::Unreal),
        (PackageFormat::Zip, Preset::Unreal),
        (PackageFormat::Zip, Preset::Orm),
    ] {
        let unpacked = dir.path().join(format!("{format}-{preset}"));
        extract(&export(&m, &maps, format, preset), &unpacked);
        let o = validate_mtlx(&unpacked.join("material.mtlx"));
        assert!(o.status.success(), "{format} {preset}:\n{}", text(&o));
        let out = text(&o);
        for f in ["albedo.png", "roughness.png", "normal_gl.png", "height.png"] {
            assert!(out.contains(f), "{out}");
        }
        print!("{format} {preset}: {out}");
    }
}

#[test]
fn materialx_validation_rejects_broken_documents() {
    if let Some(why) = materialx_missing() {
        unavailable(Need::Materialx, why);
        return;
    }
    let (m, maps) = material();
    let dir = tempfile::tempdir().expect("tempdir");
    let unpacked = dir.path().join("mtlx");
    extract(
        &export(&m, &maps, PackageFormat::Mtlx, Preset::Gltf),
        &unpacked,
    );
    let doc = std::fs::read_to_string(unpacked.join("material.mtlx")).unwrap();
    let broken = [
        // A texture that is not in the package.
        (
            "missing_file",
            doc.replace("\"roughness.png\"", "\"rough.png\""),
        ),
        // A connection to a node that does not exist.
        (
            "dangling",
            doc.replace("nodename=\"normal_image\"", "nodename=\"nowhere\""),
        ),
        // A node category with no definition in the standard libraries.
        (
            "unknown_node",
            doc.replace("<normalmap ", "<normalmapp ")
                .replace("</normalmap>", "</normalmapp>"),
        ),
    ];
    for (name, text_) in broken {
        assert_ne!(text_, doc, "{name} changed nothing");
        let file = unpacked.join(format!("{name}.mtlx"));
        std::fs::write(&file, text_).unwrap();
        let o = validate_mtlx(&file);
        assert!(!o.status.success(), "{name} passed:\n{}", text(&o));
    }
}
