//! What a map or render request asks for: the target, its size, format and normal convention,
//! parsed from the path and query, and the cache variant name that identifies the result.

use std::collections::HashMap;

use swatch_core::maps::{MAX_SIZE, MapFormat, MapKind};
use swatch_core::render::NormalConvention;

/// Default side of a map or render when `size` is not given.
pub const DEFAULT_SIZE: u32 = 1024;

/// What to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// One material map.
    Map(MapKind),
    /// The flash render (the re-rendered photo), as an 8-bit PNG.
    Render,
}

impl Target {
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

    /// The map called `name` (the four map names; `render` has its own route).
    pub fn map(name: &str) -> Option<Self> {
        Some(Target::Map(match name {
            "albedo" => MapKind::Albedo,
            "height" => MapKind::Height,
            "roughness" => MapKind::Roughness,
            "normal" => MapKind::Normal,
            _ => return None,
        }))
    }
}

/// A parsed map request.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MapRequest {
    /// What to draw.
    pub target: Target,
    /// Side in pixels, 1..=8192.
    pub size: u32,
    /// File format (renders are always PNG).
    pub format: MapFormat,
    /// Normal-map convention (only normal maps depend on it).
    pub normal: NormalConvention,
}

/// Why a map request was refused (422).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MapRequestError {
    /// `size` is not a whole number in range.
    #[error("size must be a whole number in 1..={MAX_SIZE}, got `{0}`")]
    Size(String),
    /// Unknown `format`.
    #[error("format must be png, png16 or exr, got `{0}`")]
    Format(String),
    /// Unknown `normal`.
    #[error("normal must be gl or dx, got `{0}`")]
    Normal(String),
}

/// `size` from a query, 1..=`max`, [`DEFAULT_SIZE`] (capped at `max`) when absent.
pub fn parse_size(query: &HashMap<String, String>, max: usize) -> Result<u32, MapRequestError> {
    match query.get("size") {
        None => Ok(DEFAULT_SIZE.min(max as u32)),
        Some(s) => s
            .trim()
            .parse::<u32>()
            .ok()
            .filter(|&n| n >= 1 && n as usize <= max)
            .ok_or_else(|| MapRequestError::Size(s.chars().take(32).collect())),
    }
}

impl MapRequest {
    /// Parses `size`, `format` and `normal` (other query keys are ignored).
    pub fn parse(target: Target, query: &HashMap<String, String>) -> Result<Self, MapRequestError> {
        let size = parse_size(query, MAX_SIZE)?;
        let format = match query.get("format").map(String::as_str) {
            None | Some("png") => MapFormat::Png,
            Some("png16") => MapFormat::Png16,
            Some("exr") => MapFormat::Exr,
            Some(other) if target == Target::Render => {
                return Err(MapRequestError::Format(format!(
                    "{other} (renders are png)"
                )));
            }
            Some(other) => return Err(MapRequestError::Format(other.chars().take(32).collect())),
        };
        if target == Target::Render && format != MapFormat::Png {
            return Err(MapRequestError::Format("renders are png only".into()));
        }
        let normal = match query.get("normal").map(String::as_str) {
            None | Some("gl") => NormalConvention::OpenGl,
            Some("dx") => NormalConvention::DirectX,
            Some(other) => return Err(MapRequestError::Normal(other.chars().take(32).collect())),
        };
        Ok(Self {
            target,
            size,
            format,
            normal,
        })
    }

    /// The file extension / format name.
    pub fn format_name(&self) -> &'static str {
        match self.format {
            MapFormat::Png => "png",
            MapFormat::Png16 => "png16",
            MapFormat::Exr => "exr",
        }
    }

    /// `gl` or `dx`.
    pub fn normal_name(&self) -> &'static str {
        match self.normal {
            NormalConvention::OpenGl => "gl",
            NormalConvention::DirectX => "dx",
        }
    }

    /// The cache variant: `albedo-512-png`, `normal-4096-png16-dx`, `render-1024-png`. The
    /// normal convention is part of it only for normal maps, so other maps share one entry.
    pub fn variant(&self) -> String {
        let base = format!(
            "{}-{}-{}",
            self.target.name(),
            self.size,
            self.format_name()
        );
        match self.target {
            Target::Map(MapKind::Normal) => format!("{base}-{}", self.normal_name()),
            _ => base,
        }
    }

    /// The media type of the encoded result.
    pub fn content_type(&self) -> &'static str {
        match self.format {
            MapFormat::Png | MapFormat::Png16 => "image/png",
            MapFormat::Exr => "image/x-exr",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(pairs: &[(&str, &str)]) -> HashMap<String, String> {
        pairs
            .iter()
            .map(|&(k, v)| (k.to_owned(), v.to_owned()))
            .collect()
    }

    #[test]
    fn defaults_are_a_1024_png_in_the_opengl_convention() {
        let r = MapRequest::parse(Target::map("albedo").unwrap(), &q(&[])).unwrap();
        assert_eq!(r.size, 1024);
        assert_eq!(r.variant(), "albedo-1024-png");
        assert_eq!(r.content_type(), "image/png");
    }

    #[test]
    fn only_normal_maps_carry_the_convention_in_their_variant() {
        let n = MapRequest::parse(Target::map("normal").unwrap(), &q(&[("normal", "dx")]));
        assert_eq!(n.unwrap().variant(), "normal-1024-png-dx");
        let h = MapRequest::parse(Target::map("height").unwrap(), &q(&[("normal", "dx")]));
        assert_eq!(h.unwrap().variant(), "height-1024-png");
    }

    #[test]
    fn sizes_formats_and_conventions_out_of_range_are_refused() {
        let t = Target::map("roughness").unwrap();
        for bad in [
            q(&[("size", "0")]),
            q(&[("size", "8193")]),
            q(&[("size", "-4")]),
            q(&[("size", "1.5")]),
            q(&[("size", "big")]),
            q(&[("format", "jpeg")]),
            q(&[("normal", "up")]),
        ] {
            assert!(MapRequest::parse(t, &bad).is_err(), "{bad:?}");
        }
        assert!(MapRequest::parse(Target::Render, &q(&[("format", "exr")])).is_err());
        assert!(MapRequest::parse(t, &q(&[("size", "8192"), ("format", "exr")])).is_ok());
    }

    #[test]
    fn only_the_four_maps_are_map_targets() {
        assert!(Target::map("render").is_none());
        assert!(Target::map("metalness").is_none());
        for n in ["albedo", "height", "roughness", "normal"] {
            assert_eq!(Target::map(n).unwrap().name(), n);
        }
    }
}
