//! The `swatch` command end to end, as a user runs it (one integration-test binary).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use image::{ImageBuffer, Luma, Rgb};

fn swatch(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swatch"))
        .args(args)
        .output()
        .expect("swatch runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// The real VGG weights, or `None` (with a printed reason) where they are not installed; a
/// failure instead where the weights are demanded (`swatch_testkit`: `CI=true`,
/// `SWATCH_REQUIRE=weights`).
fn weights() -> Option<String> {
    let why = match std::env::var("SWATCH_VGG_WEIGHTS") {
        Ok(p) if Path::new(&p).is_file() => return Some(p),
        Ok(p) => format!("SWATCH_VGG_WEIGHTS={p} is not a file"),
        Err(_) => "SWATCH_VGG_WEIGHTS is unset (scripts/test.sh imports the weights)".into(),
    };
    swatch_testkit::unavailable(swatch_testkit::Need::Weights, why);
    None
}

/// A synthetic "flash photo": a bright centre over a striped texture, not square.
fn write_photo(dir: &Path) -> PathBuf {
    let img = ImageBuffer::from_fn(300, 200, |x, y| {
        let d = ((x as f32 - 150.0).powi(2) + (y as f32 - 100.0).powi(2)).sqrt();
        let stripe = if (y / 6) % 2 == 0 { 40.0 } else { 0.0 };
        let v = (200.0 - d * 0.8 + stripe).clamp(0.0, 255.0) as u8;
        Rgb([v, (v as f32 * 0.7) as u8, (v as f32 * 0.4) as u8])
    });
    let path = dir.join("photo.jpg");
    img.save(&path).expect("write jpeg");
    path
}

fn decode(path: &Path) -> image::DynamicImage {
    image::open(path).unwrap_or_else(|e| panic!("{} does not decode: {e}", path.display()))
}

#[test]
fn a_capture_writes_every_promised_file_and_render_scales_the_maps() {
    let Some(w) = weights() else { return };
    let tmp = tempfile::tempdir().expect("tempdir");
    let photo = write_photo(tmp.path());
    let out = tmp.path().join("out");
    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--class",
        "wood",
        "--res",
        "64",
        "--iters",
        "10",
        "--weights",
        &w,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "capture failed: {}", stderr(&o));
    for f in [
        "albedo.png",
        "height.png",
        "roughness.png",
        "normal.png",
        "render.png",
    ] {
        let img = decode(&out.join(f));
        assert_eq!((img.width(), img.height()), (64, 64), "{f}");
    }
    assert!(matches!(
        decode(&out.join("height.png")),
        image::DynamicImage::ImageLuma16(_)
    ));
    assert!(decode(&out.join("preview.png")).width() > 5 * 64);
    let exr = std::fs::read(out.join("height.exr")).expect("height.exr");
    assert_eq!(&exr[..4], &[0x76, 0x2f, 0x31, 0x01], "EXR magic");
    let blob = std::fs::read(out.join("material.swatch")).expect("blob");
    assert!(blob.len() < 6 * 1024, "blob is {} bytes", blob.len());
    let history: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("loss.json")).expect("loss.json"))
            .expect("json");
    assert_eq!(history.as_array().map(Vec::len), Some(10));

    let big = tmp.path().join("big");
    let o = swatch(&[
        "render",
        out.join("material.swatch").to_str().unwrap(),
        "--size",
        "200",
        "--normal",
        "dx",
        "--out",
        big.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "render failed: {}", stderr(&o));
    for f in [
        "albedo.png",
        "height.png",
        "roughness.png",
        "normal.png",
        "render.png",
    ] {
        let img = decode(&big.join(f));
        assert_eq!((img.width(), img.height()), (200, 200), "{f}");
    }
}

#[test]
fn a_sixteen_bit_pattern_image_drives_the_capture_instead_of_turning_it_flat() {
    let Some(w) = weights() else { return };
    let tmp = tempfile::tempdir().expect("tempdir");
    let photo = write_photo(tmp.path());
    // Mid-gray 16-bit bands: read as 8-bit naively they would saturate to one flat value.
    let pattern = ImageBuffer::from_fn(64, 64, |x, _| Luma([20_000u16 + (x % 16) as u16 * 1500]));
    let ppath = tmp.path().join("bands16.png");
    pattern.save(&ppath).expect("png16");
    let out = tmp.path().join("out");
    let spec = format!("file:{}", ppath.display());
    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--patterns",
        &spec,
        "--res",
        "64",
        "--iters",
        "5",
        "--weights",
        &w,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "capture failed: {}", stderr(&o));
    let height = decode(&out.join("height.png")).to_luma16();
    let row: Vec<f64> = (0..64)
        .map(|x| height.get_pixel(x, 10).0[0] as f64)
        .collect();
    let mean = row.iter().sum::<f64>() / 64.0;
    let var = row.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 64.0;
    assert!(
        var.sqrt() > 10.0,
        "height is flat along the bands (std {})",
        var.sqrt()
    );
}

#[test]
fn bad_inputs_give_clear_errors() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let junk = tmp.path().join("junk.jpg");
    std::fs::write(&junk, b"this is not an image").expect("write");
    let out = tmp.path().join("o");
    let o = swatch(&[
        "capture",
        junk.to_str().unwrap(),
        "--weights",
        "/nonexistent",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("photo"), "{}", stderr(&o));

    let photo = write_photo(tmp.path());
    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--res",
        "100",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("multiple of 32"),
        "{}",
        stderr(&o)
    );

    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--res",
        "64",
        "--weights",
        "/nonexistent.safetensors",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("swatch weights import"),
        "{}",
        stderr(&o)
    );

    // The iteration bound is the product's one (swatch_core::limits), in --help and in the error.
    let too_many = (swatch_core::limits::MAX_ITERATIONS + 1).to_string();
    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--iters",
        &too_many,
        "--out",
        out.to_str().unwrap(),
    ]);
    let bound = swatch_core::limits::MAX_ITERATIONS.to_string();
    assert!(
        !o.status.success() && stderr(&o).contains(&bound),
        "{}",
        stderr(&o)
    );
    let help = String::from_utf8_lossy(&swatch(&["capture", "--help"]).stdout).to_string();
    assert!(help.contains(&format!("1 to {bound}")), "{help}");

    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--class",
        "plastic",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("unknown class"),
        "{}",
        stderr(&o)
    );

    let blob = tmp.path().join("bad.swatch");
    std::fs::write(&blob, b"SWCH\x01\x00").expect("write");
    let o = swatch(&[
        "render",
        blob.to_str().unwrap(),
        "--size",
        "64",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("decoding"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn patterns_lists_kinds_and_writes_previews() {
    let o = swatch(&["patterns"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for kind in ["fbm", "worley", "bricks", "wood", "weave", "scratches"] {
        assert!(text.contains(kind), "{kind} missing from the listing");
    }
    let tmp = tempfile::tempdir().expect("tempdir");
    let p = tmp.path().join("p.png");
    let o = swatch(&[
        "patterns",
        "--preview",
        "bricks:rows=8,cols=4,seed=1",
        "--size",
        "96",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(decode(&p).width(), 96);
    let o = swatch(&[
        "patterns",
        "--preview",
        "bricks:rows=0",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
}

/// A blob of a real (unfitted) material: the prior's seeded initial weights on wood patterns.
fn write_blob(dir: &Path) -> PathBuf {
    use swatch_core::patterns::{MaterialClass, class_defaults};
    let arch = swatch_core::Architecture::default();
    let m = swatch_core::Material {
        arch,
        r0: 64,
        weights: swatch_core::prior::init_weights(&arch, 4),
        height_scale: 20.0,
        light_scale: 1.0,
        specular: swatch_core::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Wood, 4),
        detail: None,
    };
    let path = dir.join("oak.swatch");
    std::fs::write(&path, swatch_core::blob::encode(&m).expect("encode")).expect("write blob");
    path
}

#[test]
fn export_writes_each_format_and_refuses_what_it_cannot_make() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let blob = write_blob(tmp.path());
    let blob = blob.to_str().unwrap();
    for (format, preset, file) in [
        ("glb", "orm", "out/oak.glb"),
        ("gltf", "gltf", "oak.gltf"),
        ("mtlx", "gltf", "oak-materialx.zip"),
        ("zip", "unreal", "oak.zip"),
    ] {
        let out = tmp.path().join(file);
        let o = swatch(&[
            "export",
            blob,
            "--format",
            format,
            "--size",
            "64",
            "--preset",
            preset,
            "--device",
            "cpu",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "export {format}: {}", stderr(&o));
        let bytes = std::fs::read(&out).expect("the export is written");
        match format {
            "glb" => {
                assert_eq!(&bytes[..4], b"glTF");
                let len = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
                assert_eq!(len as usize, bytes.len());
            }
            "gltf" => {
                let j: serde_json::Value = serde_json::from_slice(&bytes).expect("JSON");
                assert_eq!(j["asset"]["generator"], "Swatch");
                assert_eq!(j["materials"][0]["name"], "oak", "named after the blob");
                assert_eq!(j["images"].as_array().map(Vec::len), Some(3));
            }
            _ => {
                assert_eq!(&bytes[..4], b"PK\x03\x04", "{format} is a zip");
                let names = String::from_utf8_lossy(&bytes);
                assert!(names.contains("material.mtlx"), "{format}");
                if format == "zip" {
                    for n in [
                        "manifest.json",
                        "material.gltf",
                        "normal_dx.png",
                        "height.exr",
                    ] {
                        assert!(names.contains(n), "{n} missing from the zip");
                    }
                }
            }
        }
    }

    let out = tmp.path().join("big.glb");
    let too_big = (swatch_core::limits::MAX_EXPORT_SIZE + 1).to_string();
    let o = swatch(&[
        "export",
        blob,
        "--format",
        "glb",
        "--size",
        &too_big,
        "--out",
        out.to_str().unwrap(),
    ]);
    let bound = swatch_core::limits::MAX_EXPORT_SIZE.to_string();
    assert!(
        !o.status.success() && stderr(&o).contains(&bound),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    let o = swatch(&[
        "export",
        blob,
        "--format",
        "fbx",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success() && stderr(&o).contains("fbx"));
    let help = String::from_utf8_lossy(&swatch(&["export", "--help"]).stdout).to_string();
    assert!(help.contains(&format!("1 to {bound}")), "{help}");
}

#[test]
fn edit_fine_tunes_a_capture_and_writes_what_capture_writes() {
    let Some(w) = weights() else { return };
    let tmp = tempfile::tempdir().expect("tempdir");
    let photo = write_photo(tmp.path());
    let parent = tmp.path().join("parent");
    let o = swatch(&[
        "capture",
        photo.to_str().unwrap(),
        "--patterns",
        "bricks:rows=4,seed=1;fbm:seed=2",
        "--res",
        "64",
        "--iters",
        "10",
        "--weights",
        &w,
        "--out",
        parent.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "capture failed: {}", stderr(&o));
    let blob = parent.join("material.swatch");
    let before = std::fs::read(&blob).expect("blob");
    // A grayscale roughness guide, and the bricks' rows doubled.
    let guide = tmp.path().join("rough.png");
    ImageBuffer::from_fn(40, 40, |x, _| Luma([(x * 6) as u8]))
        .save(&guide)
        .expect("guide");
    let out = tmp.path().join("edit");
    let o = swatch(&[
        "edit",
        blob.to_str().unwrap(),
        "--photo",
        photo.to_str().unwrap(),
        "--pattern",
        "1=bricks:rows=8",
        "--guide-roughness",
        guide.to_str().unwrap(),
        "--iters",
        "6",
        "--weights",
        &w,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "edit failed: {}", stderr(&o));
    for f in [
        "albedo.png",
        "height.png",
        "roughness.png",
        "normal.png",
        "render.png",
    ] {
        let img = decode(&out.join(f));
        assert_eq!((img.width(), img.height()), (64, 64), "{f}");
    }
    let lineage: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("edit.json")).expect("edit.json"))
            .expect("json");
    assert_eq!(lineage["patterns"], serde_json::json!(["1=bricks:rows=8"]));
    assert_eq!(lineage["guides"], serde_json::json!(["roughness"]));
    assert_eq!(lineage["iterations"], 6);
    assert!(
        lineage["edited_patterns"]
            .as_str()
            .is_some_and(|p| p.contains("rows=8")),
        "{lineage}"
    );
    let history: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("loss.json")).expect("loss.json"))
            .expect("json");
    assert_eq!(history.as_array().map(Vec::len), Some(6));
    // The parent is untouched; the child differs from it.
    assert_eq!(std::fs::read(&blob).expect("blob"), before);
    assert_ne!(
        std::fs::read(out.join("material.swatch")).expect("child"),
        before
    );

    // Nothing to edit, an edit of a missing input, a bad guide: clear errors.
    let run = |extra: &[&str]| {
        let mut args = vec![
            "edit",
            blob.to_str().unwrap(),
            "--photo",
            photo.to_str().unwrap(),
            "--weights",
            &w,
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        swatch(&args)
    };
    let o = run(&[]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("nothing to edit"), "{}", stderr(&o));
    let o = run(&["--pattern", "5=fbm"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("2 inputs"), "{}", stderr(&o));
    let junk = tmp.path().join("junk.png");
    std::fs::write(&junk, b"not an image").expect("junk");
    let o = run(&["--guide-albedo", junk.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("albedo guide"), "{}", stderr(&o));
}
