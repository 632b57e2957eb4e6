//! glTF 2.0: one quad of side `QUAD_TILES × TILE_SIZE` with the material tiled across it,
//! as a `.gltf` JSON document (images inline as `data:` URIs, or beside it as files) or as a
//! binary `.glb` (images in the BIN chunk).
//!
//! The quad stands in the XY plane facing +Z, as the captured sample faced the camera. UV
//! (0, 0) is the image's top-left corner (glTF's convention), at the quad's top-left; u grows
//! with +X and v with −Y, and the tangent is +X with w = 1, so the bitangent is +Y: a normal
//! map with green up (OpenGL, glTF's only convention) reads the right way round.

use base64::Engine;
use base64::engine::general_purpose::STANDARD as BASE64;
use serde_json::{Value, json};

use super::About;
use super::files::{Texture, TextureFile};

/// Tiles along each side of the quad (UVs run 0..QUAD_TILES with REPEAT wrapping).
pub(crate) const QUAD_TILES: f32 = 2.0;

/// `ARRAY_BUFFER` and `ELEMENT_ARRAY_BUFFER` bufferView targets.
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// Component types.
const FLOAT: u32 = 5126;
const UNSIGNED_SHORT: u32 = 5123;
/// Sampler constants: REPEAT wrapping, trilinear filtering.
const REPEAT: u32 = 10497;
const LINEAR: u32 = 9729;
const LINEAR_MIPMAP_LINEAR: u32 = 9987;
/// Primitive mode TRIANGLES.
const TRIANGLES: u32 = 4;

/// GLB magic (`glTF`), version and chunk types (`JSON`, `BIN\0`), little-endian.
const GLB_MAGIC: u32 = 0x4654_6C67;
const GLB_VERSION: u32 = 2;
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// The three images a glTF material uses, in the order base colour, metallic-roughness (or
/// ORM), normal; and where their bytes go.
pub(crate) enum Images<'a> {
    /// Inline as base64 `data:` URIs (a self-contained `.gltf`).
    Embedded([&'a TextureFile; 3]),
    /// In the BIN chunk through bufferViews (a `.glb`).
    Binary([&'a TextureFile; 3]),
    /// Files beside the document, by relative name (the zip's `material.gltf`).
    Files([Texture; 3]),
}

/// A glTF document and, for [`Images::Binary`], the BIN chunk it refers to (empty otherwise).
pub(crate) struct Document {
    /// The JSON.
    pub(crate) json: Value,
    /// The BIN chunk's data, padded to 4 bytes.
    pub(crate) bin: Vec<u8>,
}

/// Bytes with bufferViews laid end to end, each starting on a 4-byte boundary (the glTF rule
/// for accessor data, kept for images too so every view is aligned).
#[derive(Default)]
struct Buffer {
    data: Vec<u8>,
    views: Vec<Value>,
}

impl Buffer {
    /// Appends `bytes` as a new view and returns its index.
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        self.pad();
        let mut v = json!({
            "buffer": 0,
            "byteOffset": self.data.len(),
            "byteLength": bytes.len(),
        });
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.data.extend_from_slice(bytes);
        self.views.push(v);
        self.views.len() - 1
    }

    fn pad(&mut self) {
        while !self.data.len().is_multiple_of(4) {
            self.data.push(0);
        }
    }
}

fn floats(values: &[[f32; 4]], n: usize) -> Vec<u8> {
    values
        .iter()
        .flat_map(|v| v[..n].iter().flat_map(|f| f.to_le_bytes()))
        .collect()
}

/// Per-component minimum and maximum of the first `n` components.
fn bounds(values: &[[f32; 4]], n: usize) -> (Vec<f32>, Vec<f32>) {
    let min = (0..n)
        .map(|c| values.iter().map(|v| v[c]).fold(f32::INFINITY, f32::min))
        .collect();
    let max = (0..n)
        .map(|c| {
            values
                .iter()
                .map(|v| v[c])
                .fold(f32::NEG_INFINITY, f32::max)
        })
        .collect();
    (min, max)
}

/// The quad's vertex data: positions, normals, tangents, UVs (padded to 4 components) and
/// the two counter-clockwise triangles seen from +Z.
fn quad() -> ([[[f32; 4]; 4]; 4], [u16; 6]) {
    let half = QUAD_TILES * super::TILE_SIZE / 2.0;
    let t = QUAD_TILES;
    let positions = [
        [-half, -half, 0.0, 0.0],
        [half, -half, 0.0, 0.0],
        [half, half, 0.0, 0.0],
        [-half, half, 0.0, 0.0],
    ];
    let normals = [[0.0, 0.0, 1.0, 0.0]; 4];
    let tangents = [[1.0, 0.0, 0.0, 1.0]; 4];
    let uvs = [
        [0.0, t, 0.0, 0.0],
        [t, t, 0.0, 0.0],
        [t, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
    ];
    ([positions, normals, tangents, uvs], [0, 1, 2, 0, 2, 3])
}

/// What the material's `extras.swatch` records: the physical size, how the quad shows it, and
/// the preset (whose normal convention glTF overrides: its normals are always OpenGL).
fn extras(about: &About) -> Value {
    let mut e = about.describe();
    e["quad_side"] = json!(QUAD_TILES * super::TILE_SIZE);
    e["uv_repeat"] = json!(QUAD_TILES);
    e["map_size"] = json!(about.size);
    e["preset"] = json!(about.preset.name());
    e["preset_label"] = json!(about.preset.label());
    e["normal_convention"] = json!("opengl");
    e
}

/// The document for the material described by `about`, with `images`. With `occlusion` the
/// metallic-roughness image is an ORM texture and also the occlusion texture.
pub(crate) fn document(about: &About, images: Images<'_>, occlusion: bool) -> Document {
    let mut geometry = Buffer::default();
    let ([positions, normals, tangents, uvs], indices) = quad();
    let mut accessors = Vec::new();
    let attributes = [
        ("POSITION", &positions, 3, "VEC3"),
        ("NORMAL", &normals, 3, "VEC3"),
        ("TANGENT", &tangents, 4, "VEC4"),
        ("TEXCOORD_0", &uvs, 2, "VEC2"),
    ];
    let mut attribute_map = serde_json::Map::new();
    for (name, values, n, kind) in attributes {
        let view = geometry.view(&floats(values, n), Some(ARRAY_BUFFER));
        let (min, max) = bounds(values, n);
        attribute_map.insert(name.into(), json!(accessors.len()));
        accessors.push(json!({
            "bufferView": view, "componentType": FLOAT, "count": values.len(),
            "type": kind, "min": min, "max": max,
        }));
    }
    let index_bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
    let view = geometry.view(&index_bytes, Some(ELEMENT_ARRAY_BUFFER));
    let index_accessor = accessors.len();
    accessors.push(json!({
        "bufferView": view, "componentType": UNSIGNED_SHORT, "count": indices.len(),
        "type": "SCALAR",
        "min": [indices.iter().min().copied().unwrap_or(0)],
        "max": [indices.iter().max().copied().unwrap_or(0)],
    }));

    // Images: in the same buffer after the geometry for a GLB, as URIs otherwise.
    let image_json: Vec<Value> = match &images {
        Images::Embedded(files) => files
            .iter()
            .map(|f| {
                let uri = format!(
                    "data:{};base64,{}",
                    f.texture.mime_type(),
                    BASE64.encode(&f.bytes)
                );
                json!({ "name": f.texture.map(), "uri": uri })
            })
            .collect(),
        Images::Binary(files) => files
            .iter()
            .map(|f| {
                let view = geometry.view(&f.bytes, None);
                json!({
                    "name": f.texture.map(), "bufferView": view,
                    "mimeType": f.texture.mime_type(),
                })
            })
            .collect(),
        Images::Files(textures) => textures
            .iter()
            .map(|t| json!({ "name": t.map(), "uri": t.file_name() }))
            .collect(),
    };
    geometry.pad();
    let buffer = match images {
        Images::Binary(_) => json!({ "byteLength": geometry.data.len() }),
        Images::Embedded(_) | Images::Files(_) => json!({
            "byteLength": geometry.data.len(),
            "uri": format!("data:application/octet-stream;base64,{}", BASE64.encode(&geometry.data)),
        }),
    };
    let bin = match images {
        Images::Binary(_) => std::mem::take(&mut geometry.data),
        _ => Vec::new(),
    };

    let mut material = json!({
        "name": about.name,
        "pbrMetallicRoughness": {
            "baseColorTexture": { "index": 0 },
            // Metallic comes from B, which is 0: the material is a dielectric.
            "metallicFactor": 1.0,
            "roughnessFactor": 1.0,
            "metallicRoughnessTexture": { "index": 1 },
        },
        "normalTexture": { "index": 2, "scale": 1.0 },
        "extras": { "swatch": extras(about) },
    });
    // glTF's dielectric F0 is 0.04 (ior 1.5) unless KHR_materials_ior says otherwise.
    let ior = about.ior();
    let extensions_used: Vec<&str> = if ior != 1.5 {
        material["extensions"] = json!({ "KHR_materials_ior": { "ior": ior } });
        vec!["KHR_materials_ior"]
    } else {
        Vec::new()
    };
    if occlusion {
        material["occlusionTexture"] = json!({ "index": 1, "strength": 1.0 });
    }
    let textures: Vec<Value> = (0..3)
        .map(|i| json!({ "sampler": 0, "source": i }))
        .collect();
    let mut json = json!({
        "asset": { "version": "2.0", "generator": "Swatch" },
        "scene": 0,
        "scenes": [{ "name": about.name, "nodes": [0] }],
        "nodes": [{ "name": about.name, "mesh": 0 }],
        "meshes": [{
            "name": about.name,
            "primitives": [{
                "attributes": attribute_map,
                "indices": index_accessor,
                "material": 0,
                "mode": TRIANGLES,
            }],
        }],
        "materials": [material],
        "textures": textures,
        "samplers": [{
            "magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR,
            "wrapS": REPEAT, "wrapT": REPEAT,
        }],
        "images": image_json,
        "accessors": accessors,
        "bufferViews": geometry.views,
        "buffers": [buffer],
    });
    if !extensions_used.is_empty() {
        json["extensionsUsed"] = json!(extensions_used);
    }
    Document { json, bin }
}

/// The `.gltf` text of a document.
pub(crate) fn gltf_bytes(doc: &Document) -> Result<Vec<u8>, serde_json::Error> {
    serde_json::to_vec_pretty(&doc.json)
}

/// A GLB container: 12-byte header, the JSON chunk padded with spaces, the BIN chunk padded
/// with zeros (glTF 2.0 §4.4).
pub(crate) fn glb_bytes(doc: &Document) -> Result<Vec<u8>, serde_json::Error> {
    let mut json = serde_json::to_vec(&doc.json)?;
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let mut bin = doc.bin.clone();
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let chunk = |len: usize| 8 + len;
    let total = 12 + chunk(json.len()) + if bin.is_empty() { 0 } else { chunk(bin.len()) };
    let mut out = Vec::with_capacity(total);
    // glTF lengths are u32; a package is bounded far below 4 GiB by MAX_EXPORT_SIZE.
    let u32le = |v: usize| (v as u32).to_le_bytes();
    out.extend_from_slice(&GLB_MAGIC.to_le_bytes());
    out.extend_from_slice(&GLB_VERSION.to_le_bytes());
    out.extend_from_slice(&u32le(total));
    out.extend_from_slice(&u32le(json.len()));
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(&json);
    if !bin.is_empty() {
        out.extend_from_slice(&u32le(bin.len()));
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(&bin);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::package::Preset;

    fn about() -> About {
        About {
            name: "oak".into(),
            size: 8,
            preset: Preset::Gltf,
            r0: 64,
            height_scale: 19.2,
            specular: crate::render::DEFAULT_SPECULAR,
        }
    }

    fn file(texture: Texture, len: usize) -> TextureFile {
        TextureFile {
            texture,
            bytes: (0..len).map(|i| i as u8).collect(),
        }
    }

    fn u32_at(b: &[u8], at: usize) -> u32 {
        u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
    }

    #[test]
    fn the_quad_has_two_counter_clockwise_triangles_and_bounded_positions() {
        let files = [
            file(Texture::Albedo, 5),
            file(Texture::MetallicRoughness, 6),
            file(Texture::Normal(crate::render::NormalConvention::OpenGl), 7),
        ];
        let doc = document(
            &about(),
            Images::Embedded([&files[0], &files[1], &files[2]]),
            false,
        );
        let j = &doc.json;
        assert_eq!(j["asset"]["version"], "2.0");
        assert_eq!(j["asset"]["generator"], "Swatch");
        let prim = &j["meshes"][0]["primitives"][0];
        let pos = &j["accessors"][prim["attributes"]["POSITION"].as_u64().unwrap() as usize];
        assert_eq!(pos["min"], json!([-4.0, -4.0, 0.0]));
        assert_eq!(pos["max"], json!([4.0, 4.0, 0.0]));
        let uv = &j["accessors"][prim["attributes"]["TEXCOORD_0"].as_u64().unwrap() as usize];
        assert_eq!(uv["max"], json!([2.0, 2.0]), "the tile repeats 2×2");
        let idx = &j["accessors"][prim["indices"].as_u64().unwrap() as usize];
        assert_eq!(
            (idx["count"].as_u64(), idx["componentType"].as_u64()),
            (Some(6), Some(5123))
        );
        assert_eq!(
            (idx["min"][0].as_u64(), idx["max"][0].as_u64()),
            (Some(0), Some(3))
        );
        // Winding: (p1 − p0) × (p2 − p1) points to +Z for both triangles.
        let ([p, ..], tris) = quad();
        for t in tris.chunks(3) {
            let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
            let z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            assert!(z > 0.0, "{t:?}");
        }
        // Embedded: no BIN, images and geometry as data URIs.
        assert!(doc.bin.is_empty());
        assert!(
            j["images"][0]["uri"]
                .as_str()
                .unwrap()
                .starts_with("data:image/png;base64,")
        );
        let buf = j["buffers"][0]["uri"].as_str().unwrap();
        let geometry = BASE64
            .decode(buf.trim_start_matches("data:application/octet-stream;base64,"))
            .unwrap();
        assert_eq!(
            geometry.len() as u64,
            j["buffers"][0]["byteLength"].as_u64().unwrap()
        );
        assert_eq!(j["samplers"][0]["wrapS"], 10497);
        assert_eq!(j["samplers"][0]["wrapT"], 10497);
        let m = &j["materials"][0];
        assert_eq!(m["extras"]["swatch"]["tile_size"], 4.0);
        assert_eq!(
            m["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"],
            1
        );
        assert!(m.get("occlusionTexture").is_none());
    }

    #[test]
    fn glb_views_are_aligned_and_chunk_lengths_add_up() {
        // Odd image lengths force padding between views.
        let files = [
            file(Texture::Albedo, 13),
            file(Texture::Orm, 1),
            file(Texture::Normal(crate::render::NormalConvention::OpenGl), 6),
        ];
        let doc = document(
            &about(),
            Images::Binary([&files[0], &files[1], &files[2]]),
            true,
        );
        let views = doc.json["bufferViews"].as_array().unwrap();
        assert_eq!(views.len(), 5 + 3);
        for v in views {
            let off = v["byteOffset"].as_u64().unwrap();
            let len = v["byteLength"].as_u64().unwrap();
            assert_eq!(off % 4, 0, "{v}");
            assert!(off + len <= doc.bin.len() as u64);
        }
        for (i, f) in files.iter().enumerate() {
            let v = &views[doc.json["images"][i]["bufferView"].as_u64().unwrap() as usize];
            let off = v["byteOffset"].as_u64().unwrap() as usize;
            assert_eq!(&doc.bin[off..off + f.bytes.len()], f.bytes.as_slice());
            assert!(v.get("target").is_none(), "image views have no target");
        }
        assert!(doc.json["buffers"][0].get("uri").is_none());
        let m = &doc.json["materials"][0];
        assert_eq!(
            m["occlusionTexture"]["index"], 1,
            "ORM is also the occlusion"
        );

        let glb = glb_bytes(&doc).unwrap();
        assert_eq!(&glb[0..4], b"glTF");
        assert_eq!(u32_at(&glb, 4), 2);
        assert_eq!(u32_at(&glb, 8) as usize, glb.len());
        let json_len = u32_at(&glb, 12) as usize;
        assert_eq!(&glb[16..20], b"JSON");
        assert_eq!(json_len % 4, 0);
        let parsed: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
        assert_eq!(parsed, doc.json);
        let bin_at = 20 + json_len;
        let bin_len = u32_at(&glb, bin_at) as usize;
        assert_eq!(&glb[bin_at + 4..bin_at + 8], b"BIN\0");
        assert_eq!(bin_len % 4, 0);
        assert_eq!(bin_at + 8 + bin_len, glb.len());
        assert_eq!(
            parsed["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
            bin_len
        );
    }

    #[test]
    fn a_document_of_files_names_them_relatively() {
        let doc = document(
            &about(),
            Images::Files([
                Texture::Albedo,
                Texture::MetallicRoughness,
                Texture::Normal(crate::render::NormalConvention::OpenGl),
            ]),
            false,
        );
        let uris: Vec<&str> = doc.json["images"]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| i["uri"].as_str().unwrap())
            .collect();
        assert_eq!(
            uris,
            ["albedo.png", "metallic_roughness.png", "normal_gl.png"]
        );
        assert!(doc.bin.is_empty());
        let text = String::from_utf8(gltf_bytes(&doc).unwrap()).unwrap();
        assert!(text.contains("\"generator\": \"Swatch\""));
    }

    #[test]
    fn a_fitted_specular_level_is_written_as_khr_materials_ior() {
        let files = [
            Texture::Albedo,
            Texture::MetallicRoughness,
            Texture::Normal(crate::render::NormalConvention::OpenGl),
        ];
        let plain = document(&about(), Images::Files(files), false);
        assert!(plain.json.get("extensionsUsed").is_none());
        assert!(plain.json["materials"][0].get("extensions").is_none());
        let shiny = About {
            specular: 0.25,
            ..about()
        };
        let doc = document(&shiny, Images::Files(files), false);
        assert_eq!(doc.json["extensionsUsed"], json!(["KHR_materials_ior"]));
        let ior = doc.json["materials"][0]["extensions"]["KHR_materials_ior"]["ior"]
            .as_f64()
            .unwrap();
        // F0 = ((n − 1)/(n + 1))² gives the level back: √0.25 = 0.5 is n = 3.
        assert!((ior - 3.0).abs() < 1e-5, "{ior}");
    }
}
