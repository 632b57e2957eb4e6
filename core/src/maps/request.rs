//! One map of a material at one size, as the API names it: the request and its parsing, the
//! cache variant that identifies the result, and the encoded bytes with their content type and
//! strong ETag. The server (maps drawn in the request) and the worker (render jobs) both go
//! through here, so the same request gives the same bytes and the same ETag on either. (The
//! CLI's `swatch render` writes its fixed set of files through [`MapView`] too.)

use crate::limits::{MAX_MAP_SIZE, check_map_size};
use crate::patterns::ImageInputs;
use crate::render::NormalConvention;
use crate::{Material, Tensor, export};

use super::{MapFormat, MapKind, MapPlanes, MapView, MapsError, planes_at};

/// Default side of a map or render when no size is given.
pub const DEFAULT_SIZE: u32 = 1024;

/// What to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// One of the four material maps.
    Map(MapKind),
    /// The material lit by the capture flash (the re-rendered photo).
    Render,
}

impl Target {
    /// Every target, in the API's order.
    pub const ALL: [Target; 5] = [
        Target::Map(MapKind::Albedo),
        Target::Map(MapKind::Height),
        Target::Map(MapKind::Roughness),
        Target::Map(MapKind::Normal),
        Target::Render,
    ];

    /// `albedo`, `height`, `roughness`, `normal` or `render`.
    pub fn name(self) -> &'static str {
        match self {
            Target::Map(MapKind::Albedo) => "albedo",
            Target::Map(MapKind::Height) => "height",
            Target::Map(MapKind::Roughness) => "roughness",
            Target::Map(MapKind::Normal) => "normal",
            Target::Render => "render",
        }
    }

    /// The target called `name` (`render` included).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The map called `name`: one of the four map names, not `render`.
    pub fn map(name: &str) -> Option<Self> {
        Self::from_name(name).filter(|t| *t != Target::Render)
    }
}

/// A validated request for one image of a material.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MapRequest {
    /// What to draw.
    pub target: Target,
    /// Side in pixels, 1..=[`MAX_MAP_SIZE`].
    pub size: u32,
    /// File format (renders are always 8-bit PNG).
    pub format: MapFormat,
    /// Normal-map convention (only normal maps depend on it).
    pub normal: NormalConvention,
}

/// Why a map request was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MapRequestError {
    /// Not one of the target names.
    #[error("unknown map `{0}` (expected albedo, height, roughness, normal or render)")]
    Target(String),
    /// `size` is not a whole number in range.
    #[error("size must be a whole number in 1..={MAX_MAP_SIZE}, got `{0}`")]
    Size(String),
    /// Unknown `format`, or one the target does not come in.
    #[error("format must be png, png16 or exr, got `{0}`")]
    Format(String),
    /// Unknown `normal`.
    #[error("normal must be gl or dx, got `{0}`")]
    Normal(String),
}

/// At most 32 characters of a user's value, for an error message.
fn shown(s: &str) -> String {
    s.chars().take(32).collect()
}

impl MapRequest {
    /// Parses the API's names; a missing `size` is [`DEFAULT_SIZE`], a missing `format` is
    /// `png` and a missing `normal` is `gl`. Formats are `png|png16|exr` (renders: `png`),
    /// conventions `gl|dx`.
    pub fn parse(
        target: Target,
        size: Option<&str>,
        format: Option<&str>,
        normal: Option<&str>,
    ) -> Result<Self, MapRequestError> {
        let size = match size {
            None => DEFAULT_SIZE,
            Some(s) => s
                .trim()
                .parse::<u32>()
                .ok()
                .filter(|&n| check_map_size(n).is_ok())
                .ok_or_else(|| MapRequestError::Size(shown(s)))?,
        };
        let format = match format {
            None | Some("png") => MapFormat::Png,
            Some("png16") => MapFormat::Png16,
            Some("exr") => MapFormat::Exr,
            Some(other) => return Err(MapRequestError::Format(shown(other))),
        };
        if target == Target::Render && format != MapFormat::Png {
            return Err(MapRequestError::Format(format!(
                "{} (renders are png)",
                format_name(format)
            )));
        }
        let normal = match normal {
            None | Some("gl") => NormalConvention::OpenGl,
            Some("dx") => NormalConvention::DirectX,
            Some(other) => return Err(MapRequestError::Normal(shown(other))),
        };
        Ok(Self {
            target,
            size,
            format,
            normal,
        })
    }

    /// `png`, `png16` or `exr`.
    pub fn format_name(&self) -> &'static str {
        format_name(self.format)
    }

    /// `gl` or `dx`.
    pub fn normal_name(&self) -> &'static str {
        match self.normal {
            NormalConvention::OpenGl => "gl",
            NormalConvention::DirectX => "dx",
        }
    }

    /// The cache variant: `albedo-512-png-s4`, `normal-4096-png16-s4-dx`, `render-1024-png-s4`
    /// (`s2`: the synthesis rules' version, [`super::SYNTHESIS_VERSION`]). The normal
    /// convention is part of it only for normal maps, so other maps share one entry.
    pub fn variant(&self) -> String {
        let base = format!(
            "{}-{}-{}-s{}",
            self.target.name(),
            self.size,
            self.format_name(),
            super::SYNTHESIS_VERSION
        );
        match self.target {
            Target::Map(MapKind::Normal) => format!("{base}-{}", self.normal_name()),
            _ => base,
        }
    }

    /// The media type of the encoded result.
    pub fn content_type(&self) -> &'static str {
        content_type(self.format)
    }
}

fn format_name(format: MapFormat) -> &'static str {
    match format {
        MapFormat::Png => "png",
        MapFormat::Png16 => "png16",
        MapFormat::Exr => "exr",
    }
}

/// The media type of a format.
pub fn content_type(format: MapFormat) -> &'static str {
    match format {
        MapFormat::Png | MapFormat::Png16 => "image/png",
        MapFormat::Exr => "image/x-exr",
    }
}

/// A strong ETag for `bytes` (without quotes): their hex SHA-256.
pub fn strong_etag(bytes: &[u8]) -> String {
    crate::patterns::hex(&crate::patterns::sha256(bytes))
}

/// An encoded map.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EncodedMap {
    /// The file bytes.
    pub bytes: Vec<u8>,
    /// Its media type.
    pub content_type: &'static str,
    /// Strong ETag (without quotes): hex SHA-256 of the bytes.
    pub etag: String,
}

/// Why a map could not be produced.
#[derive(Debug, thiserror::Error)]
pub enum DrawError {
    /// The maps could not be synthesised (a missing user image, for instance).
    #[error(transparent)]
    Maps(#[from] MapsError),
    /// The image could not be encoded.
    #[error(transparent)]
    Export(#[from] export::ExportError),
}

/// Encodes `request` from the material's five synthesised maps at the request's size
/// (whichever engine made them).
pub fn encode(
    material: &Material,
    maps: &Tensor<f32>,
    request: &MapRequest,
) -> Result<EncodedMap, export::ExportError> {
    encode_planes(material, &MapPlanes::from_tensor(maps), request)
}

/// [`encode`] from the maps' planes, streamed row by row into the file's bytes.
pub fn encode_planes(
    material: &Material,
    planes: &MapPlanes,
    request: &MapRequest,
) -> Result<EncodedMap, export::ExportError> {
    let bytes =
        MapView::new(material, planes).encode(request.target, request.format, request.normal)?;
    Ok(EncodedMap {
        etag: strong_etag(&bytes),
        content_type: request.content_type(),
        bytes,
    })
}

/// Synthesises `request` on the CPU and encodes it (blocking: run it off an async runtime).
/// `images` must hold every user image the material refers to.
pub fn draw(
    material: &Material,
    images: &ImageInputs,
    request: &MapRequest,
) -> Result<EncodedMap, DrawError> {
    let planes = planes_at(material, request.size as usize, images)?;
    Ok(encode_planes(material, &planes, request)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Architecture;
    use crate::patterns::{MaterialClass, PatternSpec, class_defaults};

    fn material() -> Material {
        let arch = Architecture::default();
        Material {
            arch,
            r0: 64,
            weights: crate::prior::init_weights(&arch, 3),
            height_scale: 10.0,
            light_scale: 1.0,
            specular: crate::render::DEFAULT_SPECULAR,
            patterns: class_defaults(MaterialClass::Stone, 3),
            detail: None,
        }
    }

    fn parse(
        target: &str,
        size: Option<&str>,
        format: Option<&str>,
        normal: Option<&str>,
    ) -> Result<MapRequest, MapRequestError> {
        let t = Target::from_name(target).ok_or(MapRequestError::Target(target.into()))?;
        MapRequest::parse(t, size, format, normal)
    }

    #[test]
    fn defaults_are_a_1024_png_in_the_opengl_convention() {
        let r = parse("albedo", None, None, None).unwrap();
        assert_eq!(
            (r.size, r.format, r.normal),
            (1024, MapFormat::Png, NormalConvention::OpenGl)
        );
        assert_eq!(r.variant(), "albedo-1024-png-s4");
        assert_eq!(r.content_type(), "image/png");
    }

    #[test]
    fn only_normal_maps_carry_the_convention_in_their_variant() {
        let n = parse("normal", Some("512"), Some("png16"), Some("dx")).unwrap();
        assert_eq!(n.variant(), "normal-512-png16-s4-dx");
        let h = parse("height", None, None, Some("dx")).unwrap();
        assert_eq!(h.variant(), "height-1024-png-s4");
        assert_eq!(
            parse("render", Some("64"), None, None).unwrap().variant(),
            "render-64-png-s4"
        );
    }

    #[test]
    fn junk_names_sizes_and_formats_are_refused() {
        assert!(Target::from_name("specular").is_none());
        assert!(Target::map("render").is_none());
        for n in ["albedo", "height", "roughness", "normal", "render"] {
            assert_eq!(Target::from_name(n).unwrap().name(), n);
        }
        for (size, format, normal) in [
            (Some("0"), None, None),
            (Some("8193"), None, None),
            (Some("-4"), None, None),
            (Some("1.5"), None, None),
            (Some("big"), None, None),
            (None, Some("jpeg"), None),
            (None, None, Some("up")),
        ] {
            assert!(
                parse("roughness", size, format, normal).is_err(),
                "{size:?} {format:?} {normal:?}"
            );
        }
        assert!(matches!(
            parse("render", None, Some("exr"), None),
            Err(MapRequestError::Format(_))
        ));
        assert!(parse("roughness", Some("8192"), Some("exr"), None).is_ok());
    }

    #[test]
    fn a_drawn_map_decodes_at_the_asked_size_with_its_hash_as_etag() {
        let m = material();
        for (target, format) in [
            ("albedo", "png"),
            ("height", "png16"),
            ("render", "png"),
            ("normal", "png"),
        ] {
            let req = parse(target, Some("40"), Some(format), None).unwrap();
            let out = draw(&m, &ImageInputs::new(), &req).unwrap();
            assert_eq!(out.content_type, "image/png");
            assert_eq!(out.etag, strong_etag(&out.bytes));
            assert_eq!(out.etag.len(), 64);
            let img = image::load_from_memory(&out.bytes).unwrap();
            assert_eq!((img.width(), img.height()), (40, 40), "{target}");
        }
        let exr = draw(
            &m,
            &ImageInputs::new(),
            &parse("normal", Some("16"), Some("exr"), None).unwrap(),
        )
        .unwrap();
        assert_eq!(exr.content_type, "image/x-exr");
        assert_eq!(&exr.bytes[..4], &[0x76, 0x2f, 0x31, 0x01]);
    }

    #[test]
    fn a_material_whose_image_is_missing_fails_with_an_error() {
        let mut m = material();
        m.patterns[0] = PatternSpec::Image { sha256: [7; 32] };
        let req = parse("albedo", Some("16"), None, None).unwrap();
        assert!(matches!(
            draw(&m, &ImageInputs::new(), &req),
            Err(DrawError::Maps(_))
        ));
    }

    #[test]
    fn a_render_uses_the_materials_own_specular_level() {
        let dull = material();
        let shiny = Material {
            specular: 0.5,
            ..material()
        };
        let req = parse("render", Some("32"), None, None).unwrap();
        let luma = |m: &Material| -> u64 {
            let out = draw(m, &ImageInputs::new(), &req).unwrap();
            let img = image::load_from_memory(&out.bytes).unwrap().to_rgb8();
            img.pixels()
                .map(|p| p.0.iter().map(|&c| u64::from(c)).sum::<u64>())
                .sum()
        };
        assert!(
            luma(&shiny) > luma(&dull),
            "a higher level reflects more flash"
        );
    }
}
