//! Requests, names, and whole packages built from a real (initial) material.

use std::io::{Cursor, Read};

use super::*;
use crate::patterns::{ImageInputs, MaterialClass, class_defaults};
use crate::{Architecture, maps};

fn material(height_scale: f32) -> Material {
    let arch = Architecture::default();
    Material {
        arch,
        r0: 64,
        weights: crate::prior::init_weights(&arch, 5),
        height_scale,
        light_scale: 1.0,
        specular: crate::render::DEFAULT_SPECULAR,
        patterns: class_defaults(MaterialClass::Stone, 5),
        detail: None,
    }
}

fn set(m: &Material, size: usize) -> MapSet {
    let t = maps::maps_at(m, size, &ImageInputs::new()).unwrap();
    MapSet::new(m, &t)
}

fn unzip(bytes: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = Vec::new();
            f.read_to_end(&mut b).unwrap();
            (f.name().unwrap().to_string(), b)
        })
        .collect()
}

fn entry<'a>(entries: &'a [(String, Vec<u8>)], name: &str) -> &'a [u8] {
    &entries
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} missing"))
        .1
}

#[test]
fn defaults_are_a_1024_gltf_preset() {
    let r = ExportRequest::parse("glb", None, None).unwrap();
    assert_eq!(
        (r.format, r.size, r.preset),
        (PackageFormat::Glb, DEFAULT_EXPORT_SIZE, Preset::Gltf)
    );
    assert_eq!(r.variant(), "export-glb-1024-gltf-s4");
    assert_eq!(r.content_type(), "model/gltf-binary");
    assert_eq!(r.file_name("oak"), "oak-1024-gltf.glb");
}

#[test]
fn every_field_is_in_the_variant_and_formats_have_their_types_and_names() {
    let r = ExportRequest::parse("zip", Some(" 512 "), Some("unreal")).unwrap();
    assert_eq!(r.variant(), "export-zip-512-unreal-s4");
    for (f, ct, name) in [
        ("gltf", "model/gltf+json", "m-64-orm.gltf"),
        ("glb", "model/gltf-binary", "m-64-orm.glb"),
        ("mtlx", "application/zip", "m-64-orm-materialx.zip"),
        ("zip", "application/zip", "m-64-orm.zip"),
    ] {
        let r = ExportRequest::parse(f, Some("64"), Some("orm")).unwrap();
        assert_eq!(r.format.name(), f);
        assert_eq!(r.format.to_string(), f);
        assert_eq!(r.content_type(), ct);
        assert_eq!(r.file_name("m"), name);
    }
    assert_eq!(
        ExportRequest::new(PackageFormat::Mtlx, 2048, Preset::Orm)
            .unwrap()
            .variant(),
        "export-mtlx-2048-orm-s4"
    );
}

#[test]
fn bad_formats_sizes_and_presets_are_typed_errors() {
    let kind = |e: &ExportRequestError| match e {
        ExportRequestError::Format(_) => "format",
        ExportRequestError::Size(_) => "size",
        ExportRequestError::Preset(_) => "preset",
    };
    for (f, s, p, want) in [
        ("fbx", None, None, "format"),
        ("GLB", None, None, "format"),
        ("", None, None, "format"),
        ("glb", Some("0"), None, "size"),
        ("glb", Some("2049"), None, "size"),
        ("glb", Some("-1"), None, "size"),
        ("glb", Some("1e3"), None, "size"),
        ("glb", Some(""), None, "size"),
        ("glb", None, Some("unity"), "preset"),
        ("glb", None, Some(""), "preset"),
    ] {
        let e = ExportRequest::parse(f, s, p).unwrap_err();
        assert_eq!(kind(&e), want, "{f:?} {s:?} {p:?}: {e:?}");
    }
    assert!(ExportRequest::parse("glb", Some("2048"), None).is_ok());
    assert!(ExportRequest::parse("glb", Some("1"), None).is_ok());
    assert!(ExportRequest::new(PackageFormat::Glb, 0, Preset::Gltf).is_err());
    assert!(ExportRequest::new(PackageFormat::Glb, MAX_EXPORT_SIZE + 1, Preset::Gltf).is_err());
    // Messages name the bound and a bounded piece of the user's value.
    let e = ExportRequest::parse("glb", Some("99999"), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("2048") && e.contains("99999"), "{e}");
    let long = "x".repeat(1000);
    let e = ExportRequest::parse(&long, None, None)
        .unwrap_err()
        .to_string();
    assert!(e.len() < 100, "{e}");
}

#[test]
fn names_are_sanitised_for_files_and_documents() {
    assert_eq!(sanitize_name("oak board/../é"), "oak_board_..__");
    assert_eq!(sanitize_name("..hidden"), "hidden");
    assert_eq!(sanitize_name("-rf"), "rf");
    assert_eq!(sanitize_name(""), "material");
    assert_eq!(sanitize_name("..."), "material");
    assert_eq!(
        sanitize_name("0190f4c2-7a1b-7c3d-9e8f-0123456789ab"),
        "0190f4c2-7a1b-7c3d-9e8f-0123456789ab"
    );
    assert_eq!(sanitize_name(&"a".repeat(200)).len(), 64);
    let r = ExportRequest::parse("zip", Some("8"), None).unwrap();
    assert_eq!(r.file_name("a b\"c\r\n"), "a_b_c__-8-gltf.zip");
}

#[test]
fn maps_of_another_size_are_refused() {
    let m = material(10.0);
    let req = ExportRequest::parse("glb", Some("32"), None).unwrap();
    assert!(matches!(
        build(&m, &set(&m, 16), &req, "x"),
        Err(PackageError::MapSize {
            requested: 32,
            maps: 16
        })
    ));
}

/// The images of a glTF document, decoded: the GLB's through its BIN chunk, the .gltf's from
/// their data URIs.
fn gltf_images(json: &Value, bin: Option<&[u8]>) -> Vec<image::DynamicImage> {
    use base64::Engine;
    json["images"]
        .as_array()
        .unwrap()
        .iter()
        .map(|img| {
            let bytes = match bin {
                Some(bin) => {
                    let v = &json["bufferViews"][img["bufferView"].as_u64().unwrap() as usize];
                    let off = v["byteOffset"].as_u64().unwrap() as usize;
                    let len = v["byteLength"].as_u64().unwrap() as usize;
                    bin[off..off + len].to_vec()
                }
                None => {
                    let uri = img["uri"].as_str().unwrap();
                    let b64 = uri.strip_prefix("data:image/png;base64,").unwrap();
                    base64::engine::general_purpose::STANDARD
                        .decode(b64)
                        .unwrap()
                }
            };
            image::load_from_memory(&bytes).unwrap()
        })
        .collect()
}

#[test]
fn gltf_and_glb_hold_srgb_albedo_packed_roughness_and_16_bit_gl_normals() {
    let m = material(25.0);
    let maps = set(&m, 32);
    let glb_req = ExportRequest::parse("glb", Some("32"), Some("orm")).unwrap();
    let glb = build(&m, &maps, &glb_req, "stone 1").unwrap();
    assert_eq!(glb.content_type, "model/gltf-binary");
    assert_eq!(glb.file_name, "stone_1-32-orm.glb");
    let json_len = u32::from_le_bytes(glb.bytes[12..16].try_into().unwrap()) as usize;
    let json: Value = serde_json::from_slice(&glb.bytes[20..20 + json_len]).unwrap();
    let bin = &glb.bytes[20 + json_len + 8..];
    let images = gltf_images(&json, Some(bin));
    assert_eq!(json["materials"][0]["name"], "stone_1");
    assert_eq!(json["materials"][0]["occlusionTexture"]["index"], 1);
    let (albedo, orm, normal) = (&images[0], &images[1], &images[2]);
    assert!(matches!(albedo, image::DynamicImage::ImageRgb8(_)));
    assert!(matches!(normal, image::DynamicImage::ImageRgb16(_)));
    // Albedo is sRGB-encoded, ORM's G is roughness and B is 0, normals are OpenGL.
    let a = albedo.to_rgb8();
    let want = (crate::export::srgb_encode(maps.albedo.at(0, 3, 5)) * 255.0).round() as u8;
    assert_eq!(a.get_pixel(5, 3).0[0], want);
    let o = orm.to_rgb8();
    let ao = ambient_occlusion(&maps.height, 32, m.height_scale);
    for (i, p) in o.pixels().enumerate() {
        assert_eq!(p.0[0], (ao[i] * 255.0).round() as u8);
        assert_eq!(p.0[1], (maps.roughness[i] * 255.0).round() as u8);
        assert_eq!(p.0[2], 0);
    }
    let n = normal.to_rgb16();
    let ny = maps.normal.at(1, 4, 7);
    let got = n.get_pixel(7, 4).0[1] as f32 / 65535.0 * 2.0 - 1.0;
    assert!((got - ny).abs() < 1e-3, "{got} vs {ny}");

    // The .gltf of the unreal preset: still OpenGL normals, no occlusion texture.
    let gltf_req = ExportRequest::parse("gltf", Some("32"), Some("unreal")).unwrap();
    let gltf = build(&m, &maps, &gltf_req, "stone").unwrap();
    assert_eq!(gltf.content_type, "model/gltf+json");
    let json: Value = serde_json::from_slice(&gltf.bytes).unwrap();
    assert!(json["materials"][0].get("occlusionTexture").is_none());
    let extras = &json["materials"][0]["extras"]["swatch"];
    assert_eq!(extras["preset"], "unreal");
    assert_eq!(extras["normal_convention"], "opengl");
    assert_eq!(extras["tile_size"], 4.0);
    assert!((extras["height_range"].as_f64().unwrap() - 25.0 * 4.0 / 768.0).abs() < 1e-6);
    let images = gltf_images(&json, None);
    let n2 = images[2].to_rgb16();
    assert_eq!(n2.get_pixel(7, 4), n.get_pixel(7, 4), "the same GL normals");
    let mr = images[1].to_rgb8();
    assert!(mr.pixels().all(|p| p.0[0] == 255 && p.0[2] == 0));
}

#[test]
fn the_mtlx_zip_holds_the_document_and_exactly_the_files_it_names() {
    let m = material(10.0);
    let req = ExportRequest::parse("mtlx", Some("16"), Some("unreal")).unwrap();
    let p = build(&m, &set(&m, 16), &req, "brick").unwrap();
    assert_eq!(p.content_type, "application/zip");
    assert_eq!(p.file_name, "brick-16-unreal-materialx.zip");
    let entries = unzip(&p.bytes);
    let names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "material.mtlx",
            "albedo.png",
            "roughness.png",
            "normal_gl.png",
            "height.png"
        ]
    );
    let doc = String::from_utf8(entry(&entries, "material.mtlx").to_vec()).unwrap();
    for n in &names[1..] {
        assert!(doc.contains(&format!("value=\"{n}\"")), "{n}");
    }
    for n in ["roughness.png", "normal_gl.png", "height.png"] {
        let img = image::load_from_memory(entry(&entries, n)).unwrap();
        assert!(
            matches!(
                img,
                image::DynamicImage::ImageLuma16(_) | image::DynamicImage::ImageRgb16(_)
            ),
            "{n} is 16-bit"
        );
    }
}

#[test]
fn the_full_zip_has_every_map_a_manifest_and_documents_naming_its_files() {
    let m = material(-30.0);
    let maps = set(&m, 16);
    for preset in Preset::ALL {
        let req = ExportRequest::new(PackageFormat::Zip, 16, preset).unwrap();
        let p = build(&m, &maps, &req, "tile").unwrap();
        let entries = unzip(&p.bytes);
        let names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
        let mut want = vec![
            "manifest.json",
            "material.gltf",
            "material.mtlx",
            "albedo.png",
            "roughness.png",
            "normal_gl.png",
        ];
        if preset == Preset::Unreal {
            want.push("normal_dx.png");
        }
        want.extend(["height.png", "height.exr"]);
        want.push(if preset == Preset::Orm {
            "orm.png"
        } else {
            "metallic_roughness.png"
        });
        assert_eq!(names, want, "{preset}");

        let manifest: Value = serde_json::from_slice(entry(&entries, "manifest.json")).unwrap();
        assert_eq!(manifest["preset"]["name"], preset.name());
        assert_eq!(manifest["preset"]["label"], preset.label());
        assert_eq!(manifest["size"], 16);
        assert_eq!(manifest["material"], "tile");
        assert_eq!(manifest["source"]["height_scale"], -30.0);
        let files = manifest["files"].as_array().unwrap();
        assert_eq!(files.len(), names.len() - 3);
        for f in files {
            let name = f["name"].as_str().unwrap();
            let bytes = entry(&entries, name);
            assert_eq!(f["bytes"].as_u64().unwrap() as usize, bytes.len());
            if f["map"] == "normal" || f["map"] == "height" {
                assert!(
                    f["bit_depth"].as_u64().unwrap() >= 16,
                    "{name} is never 8-bit"
                );
            }
            if f["encoding"] == "png" {
                let img = image::load_from_memory(bytes).unwrap();
                let bits = img.color().bits_per_pixel() / img.color().channel_count() as u16;
                assert_eq!(bits as u64, f["bit_depth"].as_u64().unwrap(), "{name}");
                assert_eq!((img.width(), img.height()), (16, 16));
            } else {
                assert_eq!(&bytes[..4], &[0x76, 0x2f, 0x31, 0x01], "{name} is EXR");
            }
        }
        let dx = if preset == Preset::Unreal {
            "directx"
        } else {
            "opengl"
        };
        assert_eq!(manifest["normal_convention"], dx);

        // The documents name files that are in the archive.
        let gltf: Value = serde_json::from_slice(entry(&entries, "material.gltf")).unwrap();
        for img in gltf["images"].as_array().unwrap() {
            let uri = img["uri"].as_str().unwrap();
            assert!(names.contains(&uri), "{uri}");
        }
        assert_eq!(gltf["images"][2]["uri"], "normal_gl.png");
        let mtlx = String::from_utf8(entry(&entries, "material.mtlx").to_vec()).unwrap();
        assert!(mtlx.contains("value=\"normal_gl.png\""));

        // DirectX flips green only.
        if preset == Preset::Unreal {
            let gl = image::load_from_memory(entry(&entries, "normal_gl.png"))
                .unwrap()
                .to_rgb16();
            let dx = image::load_from_memory(entry(&entries, "normal_dx.png"))
                .unwrap()
                .to_rgb16();
            for (a, b) in gl.pixels().zip(dx.pixels()) {
                assert_eq!(a.0[0], b.0[0]);
                assert!((a.0[1] as i32 + b.0[1] as i32 - 65535).abs() <= 1);
            }
        }
    }
}

#[test]
fn the_same_request_gives_the_same_bytes() {
    let m = material(10.0);
    let maps = set(&m, 16);
    for f in PackageFormat::ALL {
        let req = ExportRequest::new(f, 16, Preset::Orm).unwrap();
        let a = build(&m, &maps, &req, "x").unwrap();
        let b = build(&m, &maps, &req, "x").unwrap();
        assert_eq!(a, b, "{f}");
    }
}
