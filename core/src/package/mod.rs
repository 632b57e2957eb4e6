//! Material exports: a material's maps packaged for other tools, as one download.
//!
//! - [`PackageFormat::Gltf`]: one self-contained glTF 2.0 `.gltf` (images as `data:` URIs);
//! - [`PackageFormat::Glb`]: the same as a binary `.glb` (images in the BIN chunk);
//! - [`PackageFormat::Mtlx`]: a zip of a MaterialX document and the textures it names;
//! - [`PackageFormat::Zip`]: every map (albedo, roughness, normal, height as 16-bit PNG and
//!   32-bit EXR, the packed glTF texture), `manifest.json`, and `material.gltf` and
//!   `material.mtlx` naming those files, so the unpacked folder is usable as it is.
//!
//! A [`Preset`] picks the zip's normal convention and whether glTF gets an ORM texture. glTF
//! and MaterialX always take OpenGL normals (glTF requires +Y green), so an Unreal zip holds
//! `normal_dx.png` for the engine and `normal_gl.png` for the two documents.
//!
//! Physical size: the photo covers a plane of side [`TILE_SIZE`] (SPEC: "a plane of side 4
//! centred at the origin"), which is one tile of the maps. The glTF quad has side
//! 2 × [`TILE_SIZE`] with UVs 0..2, so the tile shows 2×2 at its captured scale; the glTF
//! material's `extras.swatch` and the manifest record the tile size and the height range.

mod archive;
mod files;
mod gltf;
mod mtlx;
mod orm;
mod preset;

use std::fmt;
use std::str::FromStr;

use serde_json::{Value, json};

use crate::Material;
use crate::export::ExportError;
use crate::limits::{DEFAULT_EXPORT_SIZE, MAX_EXPORT_SIZE, check_export_size};
use crate::maps::MapSet;
use crate::render::{NormalConvention, export_normal_scale};

use files::Texture;

pub use orm::{ambient_occlusion, pack_metallic_roughness, pack_orm};
pub use preset::Preset;

/// Side of one tile of the maps, in capture-plane units: the photographed plane's side.
pub const TILE_SIZE: f32 = 4.0;

/// What the unit of [`TILE_SIZE`] is, as documents spell it.
const UNIT: &str = "capture plane units (the photo covers a plane of side 4)";

/// SPEC's normals use the slope `s = H·R/768` per pixel, and a pixel is `TILE_SIZE / R`
/// units wide, so height 0..1 spans `|H| · TILE_SIZE / 768` units.
const HEIGHT_RANGE_PER_H: f32 = TILE_SIZE / 768.0;

/// The file formats of an export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PackageFormat {
    /// A self-contained glTF 2.0 JSON document.
    Gltf,
    /// A binary glTF 2.0 container.
    Glb,
    /// A zip of a MaterialX document and its textures.
    Mtlx,
    /// A zip of every map, a manifest, and glTF and MaterialX documents.
    Zip,
}

impl PackageFormat {
    /// Every format, in the API's order.
    pub const ALL: [PackageFormat; 4] = [
        PackageFormat::Gltf,
        PackageFormat::Glb,
        PackageFormat::Mtlx,
        PackageFormat::Zip,
    ];

    /// `gltf`, `glb`, `mtlx` or `zip`.
    pub fn name(self) -> &'static str {
        match self {
            PackageFormat::Gltf => "gltf",
            PackageFormat::Glb => "glb",
            PackageFormat::Mtlx => "mtlx",
            PackageFormat::Zip => "zip",
        }
    }

    /// The media type of the download.
    pub fn content_type(self) -> &'static str {
        match self {
            PackageFormat::Gltf => "model/gltf+json",
            PackageFormat::Glb => "model/gltf-binary",
            PackageFormat::Mtlx | PackageFormat::Zip => "application/zip",
        }
    }

    /// How the download's file name ends.
    pub fn file_suffix(self) -> &'static str {
        match self {
            PackageFormat::Gltf => ".gltf",
            PackageFormat::Glb => ".glb",
            PackageFormat::Mtlx => "-materialx.zip",
            PackageFormat::Zip => ".zip",
        }
    }
}

impl FromStr for PackageFormat {
    type Err = ExportRequestError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        PackageFormat::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| ExportRequestError::Format(shown(s)))
    }
}

impl fmt::Display for PackageFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A validated export request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ExportRequest {
    /// What to produce.
    pub format: PackageFormat,
    /// Side of every map in pixels, 1..=[`MAX_EXPORT_SIZE`].
    pub size: u32,
    /// Who it is for.
    pub preset: Preset,
}

/// Why an export request was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExportRequestError {
    /// Not one of the format names.
    #[error("format must be gltf, glb, mtlx or zip, got `{0}`")]
    Format(String),
    /// `size` is not a whole number in range.
    #[error("size must be a whole number in 1..={MAX_EXPORT_SIZE}, got `{0}`")]
    Size(String),
    /// Not one of the preset names.
    #[error("preset must be gltf, unreal or orm, got `{0}`")]
    Preset(String),
}

/// At most 32 characters of a user's value, for an error message.
fn shown(s: &str) -> String {
    s.chars().take(32).collect()
}

impl ExportRequest {
    /// Parses the API's names: `format` is `gltf|glb|mtlx|zip`; a missing `size` is
    /// [`DEFAULT_EXPORT_SIZE`], a missing `preset` is `gltf` (`gltf|unreal|orm`).
    pub fn parse(
        format: &str,
        size: Option<&str>,
        preset: Option<&str>,
    ) -> Result<Self, ExportRequestError> {
        let format = format.parse()?;
        let size = match size {
            None => DEFAULT_EXPORT_SIZE,
            Some(s) => s
                .trim()
                .parse::<u32>()
                .ok()
                .filter(|&n| check_export_size(n).is_ok())
                .ok_or_else(|| ExportRequestError::Size(shown(s)))?,
        };
        let preset = preset.map(str::parse).transpose()?.unwrap_or_default();
        Ok(Self {
            format,
            size,
            preset,
        })
    }

    /// A request from typed values, with the size checked.
    pub fn new(
        format: PackageFormat,
        size: u32,
        preset: Preset,
    ) -> Result<Self, ExportRequestError> {
        check_export_size(size).map_err(|_| ExportRequestError::Size(size.to_string()))?;
        Ok(Self {
            format,
            size,
            preset,
        })
    }

    /// The cache variant, e.g. `export-glb-1024-gltf-s4`: every field and the synthesis
    /// rules' version, so two requests share an entry exactly when they give the same bytes.
    pub fn variant(&self) -> String {
        format!(
            "export-{}-{}-{}-s{}",
            self.format.name(),
            self.size,
            self.preset.name(),
            crate::maps::SYNTHESIS_VERSION
        )
    }

    /// The media type of the result.
    pub fn content_type(&self) -> &'static str {
        self.format.content_type()
    }

    /// The download's file name for a material called `name` (sanitised), e.g.
    /// `oak-1024-gltf.glb`.
    pub fn file_name(&self, name: &str) -> String {
        format!(
            "{}-{}-{}{}",
            sanitize_name(name),
            self.size,
            self.preset.name(),
            self.format.file_suffix()
        )
    }
}

/// An export, ready to send or write.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Package {
    /// The file bytes.
    pub bytes: Vec<u8>,
    /// Its media type.
    pub content_type: &'static str,
    /// A download file name (safe for `Content-Disposition` and file systems).
    pub file_name: String,
}

/// Why an export could not be built.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// The maps were synthesised at another size than the request's.
    #[error("the maps are {maps}×{maps} but the export asks for {requested}×{requested}")]
    MapSize {
        /// The request's side.
        requested: u32,
        /// The maps' side.
        maps: usize,
    },
    /// A texture could not be encoded.
    #[error(transparent)]
    Export(#[from] ExportError),
    /// A JSON document could not be written.
    #[error("writing JSON failed: {0}")]
    Json(#[from] serde_json::Error),
    /// The zip could not be written.
    #[error("writing the zip failed: {0}")]
    Zip(#[from] zip::result::ZipError),
}

/// A name fit for file names and document names: ASCII letters, digits, `-`, `_` and `.`
/// (anything else becomes `_`), no leading `.` or `-`, at most 64 characters, `material` when
/// nothing is left.
pub fn sanitize_name(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .take(64)
        .collect();
    let s = s.trim_start_matches(['.', '-']);
    if s.is_empty() {
        "material".into()
    } else {
        s.into()
    }
}

/// What every document of a package says about its material.
#[derive(Debug, Clone)]
pub(crate) struct About {
    /// Sanitised name.
    pub(crate) name: String,
    /// Map side in pixels.
    pub(crate) size: u32,
    /// The preset.
    pub(crate) preset: Preset,
    /// The material's optimisation resolution R0.
    pub(crate) r0: u32,
    /// The material's height scale H.
    pub(crate) height_scale: f32,
    /// The material's specular level F0.
    pub(crate) specular: f32,
}

impl About {
    /// Capture-plane units that exported height 0..1 spans (`|H|·4/768`): the relief that
    /// gives the normal map's slopes.
    pub(crate) fn height_range(&self) -> f32 {
        export_normal_scale(self.height_scale) * HEIGHT_RANGE_PER_H
    }

    /// The index of refraction that gives the material's specular level (1.5 at SPEC.md's).
    pub(crate) fn ior(&self) -> f32 {
        crate::render::specular_ior(self.specular)
    }

    /// The material's physical size, as glTF `extras` and the manifest record it.
    pub(crate) fn describe(&self) -> Value {
        json!({
            "tile_size": TILE_SIZE,
            "unit": UNIT,
            "height_range": self.height_range(),
        })
    }
}

/// Builds the export `req` asks for from `maps` (synthesised at `req.size`) of `material`,
/// which is named `name` (a material id or label; sanitised) in file and document names.
pub fn build(
    material: &Material,
    maps: &MapSet,
    req: &ExportRequest,
    name: &str,
) -> Result<Package, PackageError> {
    if maps.size != req.size as usize {
        return Err(PackageError::MapSize {
            requested: req.size,
            maps: maps.size,
        });
    }
    let about = About {
        name: sanitize_name(name),
        size: req.size,
        preset: req.preset,
        r0: material.r0,
        height_scale: material.height_scale,
        specular: material.specular,
    };
    let h = material.height_scale;
    let orm = req.preset.packs_orm();
    let packed = if orm {
        Texture::Orm
    } else {
        Texture::MetallicRoughness
    };
    let gl = Texture::Normal(NormalConvention::OpenGl);
    let bytes = match req.format {
        PackageFormat::Gltf | PackageFormat::Glb => {
            let (albedo, (mr, normal)) = rayon::join(
                || Texture::Albedo.encode(maps, h),
                || rayon::join(|| packed.encode(maps, h), || gl.encode(maps, h)),
            );
            let files = [&albedo?, &mr?, &normal?];
            if req.format == PackageFormat::Gltf {
                gltf::gltf_bytes(&gltf::document(&about, gltf::Images::Embedded(files), orm))?
            } else {
                gltf::glb_bytes(&gltf::document(&about, gltf::Images::Binary(files), orm))?
            }
        }
        PackageFormat::Mtlx => {
            let files = files::encode_all(&mtlx::TEXTURES, maps, h)?;
            let doc = mtlx::document(&about);
            let mut entries = vec![(archive::MTLX, doc.as_bytes())];
            entries.extend(files.iter().map(|f| (f.texture.file_name(), &f.bytes[..])));
            archive::zip(&entries)?
        }
        PackageFormat::Zip => {
            let mut list = vec![Texture::Albedo, Texture::Roughness, gl];
            if req.preset.normal_convention() == NormalConvention::DirectX {
                list.push(Texture::Normal(NormalConvention::DirectX));
            }
            list.extend([Texture::Height, Texture::HeightExr, packed]);
            let files = files::encode_all(&list, maps, h)?;
            let manifest = serde_json::to_vec_pretty(&archive::manifest(&about, &files))?;
            let gltf_doc = gltf::document(
                &about,
                gltf::Images::Files([Texture::Albedo, packed, gl]),
                orm,
            );
            let gltf = gltf::gltf_bytes(&gltf_doc)?;
            let mtlx = mtlx::document(&about);
            let mut entries = vec![
                (archive::MANIFEST, &manifest[..]),
                (archive::GLTF, &gltf[..]),
                (archive::MTLX, mtlx.as_bytes()),
            ];
            entries.extend(files.iter().map(|f| (f.texture.file_name(), &f.bytes[..])));
            archive::zip(&entries)?
        }
    };
    Ok(Package {
        bytes,
        content_type: req.content_type(),
        file_name: req.file_name(&about.name),
    })
}

#[cfg(test)]
mod tests;
