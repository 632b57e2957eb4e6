//! Zip archives of a package's files, and the JSON manifest that describes the full zip.
//!
//! Entries carry a fixed timestamp (1980-01-01, zip's epoch), so the same material and request
//! give the same bytes: the archive can be cached and served with a strong ETag. PNG and EXR
//! are already compressed and are stored; text documents are deflated.

use std::io::{Cursor, Write};

use serde_json::{Value, json};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use super::About;
use super::files::TextureFile;
use crate::render::NormalConvention;

/// Version of the manifest's layout; bumped when a field changes meaning.
pub(crate) const MANIFEST_VERSION: u32 = 1;
/// The manifest's name inside the full zip.
pub(crate) const MANIFEST: &str = "manifest.json";
/// The glTF document's name inside the full zip.
pub(crate) const GLTF: &str = "material.gltf";
/// The MaterialX document's name inside zips.
pub(crate) const MTLX: &str = "material.mtlx";

/// A zip of `entries` (name, bytes), in order.
pub(crate) fn zip(entries: &[(&str, &[u8])]) -> Result<Vec<u8>, zip::result::ZipError> {
    let mut w = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, bytes) in entries {
        let already_compressed = name.ends_with(".png") || name.ends_with(".exr");
        let method = if already_compressed {
            CompressionMethod::Stored
        } else {
            CompressionMethod::Deflated
        };
        let options = SimpleFileOptions::default()
            .compression_method(method)
            .last_modified_time(DateTime::default())
            .unix_permissions(0o644);
        w.start_file(*name, options)?;
        w.write_all(bytes)?;
    }
    Ok(w.finish()?.into_inner())
}

fn convention(c: NormalConvention) -> &'static str {
    match c {
        NormalConvention::OpenGl => "opengl",
        NormalConvention::DirectX => "directx",
    }
}

/// The manifest of a full zip holding `files` besides the two documents.
pub(crate) fn manifest(about: &About, files: &[TextureFile]) -> Value {
    let preset = about.preset;
    let entries: Vec<Value> = files
        .iter()
        .map(|f| {
            let t = f.texture;
            let mut e = json!({
                "name": t.file_name(),
                "map": t.map(),
                "encoding": t.encoding(),
                "bit_depth": t.bit_depth(),
                "color_space": t.color_space(),
                "channels": t.channels(),
                "bytes": f.bytes.len(),
            });
            if let Some(c) = t.normal_convention() {
                e["normal_convention"] = json!(convention(c));
            }
            e
        })
        .collect();
    // The preset's own map of each kind: the normal map in the preset's convention, the
    // 16-bit height (its float twin is listed as height_float).
    let mut maps = serde_json::Map::new();
    for f in files {
        let t = f.texture;
        let key = match (t.map(), t.encoding(), t.normal_convention()) {
            ("height", "exr", _) => "height_float",
            ("normal", _, Some(c)) if c != preset.normal_convention() => continue,
            (m, _, _) => m,
        };
        maps.insert(key.into(), json!(t.file_name()));
    }
    json!({
        "format_version": MANIFEST_VERSION,
        "generator": "Swatch",
        "material": about.name,
        "size": about.size,
        "preset": { "name": preset.name(), "label": preset.label() },
        "normal_convention": convention(preset.normal_convention()),
        "tile": about.describe(),
        "source": {
            "resolution": about.r0,
            "height_scale": about.height_scale,
            "specular": about.specular,
            "ior": about.ior(),
        },
        "documents": {
            "gltf": { "name": GLTF, "normal_convention": "opengl" },
            "mtlx": { "name": MTLX, "normal_convention": "opengl" },
        },
        "notes": [
            "glTF and MaterialX take OpenGL (+Y green) normals whatever the preset, so \
             material.gltf and material.mtlx use normal_gl.png; the preset's own normal map is \
             maps.normal.",
            "Normal and height maps are 16-bit (height also as 32-bit float EXR); roughness is \
             perceptual (GGX alpha = roughness^2); metallic is 0.",
        ],
        "maps": maps,
        "files": entries,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::package::Preset;
    use crate::package::files::Texture;
    use std::io::Read;

    fn about(preset: Preset) -> About {
        About {
            name: "slate".into(),
            size: 32,
            preset,
            r0: 128,
            height_scale: 12.0,
            specular: crate::render::DEFAULT_SPECULAR,
        }
    }

    fn file(texture: Texture) -> TextureFile {
        TextureFile {
            texture,
            bytes: vec![1, 2, 3],
        }
    }

    #[test]
    fn a_zip_round_trips_and_stores_images_uncompressed() {
        let big = vec![7u8; 10_000];
        let bytes = zip(&[("a.png", &big), ("b.json", &big)]).unwrap();
        let mut z = zip::ZipArchive::new(Cursor::new(&bytes)).unwrap();
        assert_eq!(z.len(), 2);
        let mut png = z.by_name("a.png").unwrap();
        assert_eq!(png.compression(), CompressionMethod::Stored);
        let mut got = Vec::new();
        png.read_to_end(&mut got).unwrap();
        assert_eq!(got, big);
        drop(png);
        let json = z.by_name("b.json").unwrap();
        assert_eq!(json.compression(), CompressionMethod::Deflated);
        assert!(json.compressed_size() < 1000);
        drop(json);
        // Same input, same bytes: no clock in the archive.
        assert_eq!(zip(&[("a.png", &big), ("b.json", &big)]).unwrap(), bytes);
    }

    #[test]
    fn the_unreal_manifest_points_at_directx_normals_and_lists_every_file() {
        let files: Vec<TextureFile> = [
            Texture::Albedo,
            Texture::Normal(NormalConvention::OpenGl),
            Texture::Normal(NormalConvention::DirectX),
            Texture::Height,
            Texture::HeightExr,
        ]
        .into_iter()
        .map(file)
        .collect();
        let m = manifest(&about(Preset::Unreal), &files);
        assert_eq!(m["format_version"], 1);
        assert_eq!(m["material"], "slate");
        assert_eq!(m["size"], 32);
        assert_eq!(m["preset"]["name"], "unreal");
        assert_eq!(m["preset"]["label"], Preset::Unreal.label());
        assert_eq!(m["normal_convention"], "directx");
        assert_eq!(m["maps"]["normal"], "normal_dx.png");
        assert_eq!(m["maps"]["height"], "height.png");
        assert_eq!(m["maps"]["height_float"], "height.exr");
        assert_eq!(m["tile"]["tile_size"], 4.0);
        assert_eq!(m["documents"]["gltf"]["name"], "material.gltf");
        let listed = m["files"].as_array().unwrap();
        assert_eq!(listed.len(), files.len());
        let dx = listed
            .iter()
            .find(|f| f["name"] == "normal_dx.png")
            .unwrap();
        assert_eq!(dx["normal_convention"], "directx");
        assert_eq!(dx["bit_depth"], 16);
        assert_eq!(dx["color_space"], "linear");
        let exr = listed.iter().find(|f| f["name"] == "height.exr").unwrap();
        assert_eq!(
            (exr["encoding"].as_str(), exr["bit_depth"].as_u64()),
            (Some("exr"), Some(32))
        );
        let albedo = listed.iter().find(|f| f["name"] == "albedo.png").unwrap();
        assert_eq!(
            (albedo["color_space"].as_str(), albedo["bit_depth"].as_u64()),
            (Some("srgb"), Some(8))
        );
    }

    #[test]
    fn the_gltf_manifest_uses_opengl_normals() {
        let files = vec![
            file(Texture::Normal(NormalConvention::OpenGl)),
            file(Texture::Orm),
        ];
        let m = manifest(&about(Preset::Orm), &files);
        assert_eq!(m["normal_convention"], "opengl");
        assert_eq!(m["maps"]["normal"], "normal_gl.png");
        assert_eq!(m["maps"]["orm"], "orm.png");
    }
}
