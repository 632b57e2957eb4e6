//! The texture files a package can hold, how each is encoded, and what the manifest says about
//! it. Normal and height maps are never 8-bit: their steps would show as facets and terraces.

use rayon::prelude::*;

use crate::export::{self, ExportError};
use crate::maps::{MapFormat, MapKind, MapSet};
use crate::render::NormalConvention;

use super::orm;

/// One texture file of a package.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Texture {
    /// Base colour, 8-bit sRGB PNG.
    Albedo,
    /// Roughness, 16-bit PNG.
    Roughness,
    /// Tangent-space normals, 16-bit PNG, in a convention.
    Normal(NormalConvention),
    /// Height in [0, 1], 16-bit PNG.
    Height,
    /// Height in [0, 1], 32-bit float EXR.
    HeightExr,
    /// glTF metallic-roughness: R 1, G roughness, B metallic 0; 8-bit PNG.
    MetallicRoughness,
    /// ORM: R ambient occlusion, G roughness, B metallic 0; 8-bit PNG.
    Orm,
}

impl Texture {
    /// File name inside a package.
    pub(crate) fn file_name(self) -> &'static str {
        match self {
            Texture::Albedo => "albedo.png",
            Texture::Roughness => "roughness.png",
            Texture::Normal(NormalConvention::OpenGl) => "normal_gl.png",
            Texture::Normal(NormalConvention::DirectX) => "normal_dx.png",
            Texture::Height => "height.png",
            Texture::HeightExr => "height.exr",
            Texture::MetallicRoughness => "metallic_roughness.png",
            Texture::Orm => "orm.png",
        }
    }

    /// The map it holds, as the manifest names it.
    pub(crate) fn map(self) -> &'static str {
        match self {
            Texture::Albedo => "albedo",
            Texture::Roughness => "roughness",
            Texture::Normal(_) => "normal",
            Texture::Height | Texture::HeightExr => "height",
            Texture::MetallicRoughness => "metallic_roughness",
            Texture::Orm => "orm",
        }
    }

    /// `png` or `exr`.
    pub(crate) fn encoding(self) -> &'static str {
        match self {
            Texture::HeightExr => "exr",
            _ => "png",
        }
    }

    /// The media type of the file.
    pub(crate) fn mime_type(self) -> &'static str {
        match self {
            Texture::HeightExr => "image/x-exr",
            _ => "image/png",
        }
    }

    /// Bits per channel.
    pub(crate) fn bit_depth(self) -> u8 {
        match self {
            Texture::Albedo | Texture::MetallicRoughness | Texture::Orm => 8,
            Texture::Roughness | Texture::Normal(_) | Texture::Height => 16,
            Texture::HeightExr => 32,
        }
    }

    /// `srgb` for the base colour, `linear` for data maps.
    pub(crate) fn color_space(self) -> &'static str {
        match self {
            Texture::Albedo => "srgb",
            _ => "linear",
        }
    }

    /// What each channel holds.
    pub(crate) fn channels(self) -> &'static str {
        match self {
            Texture::Albedo => "RGB base colour",
            Texture::Roughness => "gray: perceptual roughness (GGX alpha = roughness^2)",
            Texture::Normal(_) => "RGB: tangent-space normal, xyz * 0.5 + 0.5",
            Texture::Height | Texture::HeightExr => "gray: height in [0, 1]",
            Texture::MetallicRoughness => "R 1 (unused), G roughness, B metallic (0)",
            Texture::Orm => "R ambient occlusion (from height), G roughness, B metallic (0)",
        }
    }

    /// The normal convention, for normal maps.
    pub(crate) fn normal_convention(self) -> Option<NormalConvention> {
        match self {
            Texture::Normal(c) => Some(c),
            _ => None,
        }
    }

    /// The encoded file; `height_scale` is the material's H (for occlusion).
    pub(crate) fn encode(
        self,
        maps: &MapSet,
        height_scale: f32,
    ) -> Result<TextureFile, ExportError> {
        Ok(TextureFile {
            texture: self,
            bytes: self.bytes(maps, height_scale)?,
        })
    }

    fn bytes(self, maps: &MapSet, height_scale: f32) -> Result<Vec<u8>, ExportError> {
        let gl = NormalConvention::OpenGl;
        match self {
            Texture::Albedo => maps.encode(MapKind::Albedo, MapFormat::Png, gl),
            Texture::Roughness => maps.encode(MapKind::Roughness, MapFormat::Png16, gl),
            Texture::Normal(c) => maps.encode(MapKind::Normal, MapFormat::Png16, c),
            Texture::Height => maps.encode(MapKind::Height, MapFormat::Png16, gl),
            Texture::HeightExr => maps.encode(MapKind::Height, MapFormat::Exr, gl),
            Texture::MetallicRoughness => {
                export::png_rgb8(&orm::pack_metallic_roughness(&maps.roughness, maps.size))
            }
            Texture::Orm => {
                let ao = orm::ambient_occlusion(&maps.height, maps.size, height_scale);
                export::png_rgb8(&orm::pack_orm(&ao, &maps.roughness, maps.size))
            }
        }
    }
}

/// An encoded texture file.
#[derive(Debug, Clone)]
pub(crate) struct TextureFile {
    /// Which texture.
    pub(crate) texture: Texture,
    /// Its bytes.
    pub(crate) bytes: Vec<u8>,
}

/// Encodes `textures` in parallel (PNG compression dominates a package's time), in order.
pub(crate) fn encode_all(
    textures: &[Texture],
    maps: &MapSet,
    height_scale: f32,
) -> Result<Vec<TextureFile>, ExportError> {
    textures
        .par_iter()
        .map(|&t| t.encode(maps, height_scale))
        .collect()
}
