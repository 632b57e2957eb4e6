//! Export presets: which normal convention the maps are written in, and whether the glTF packs
//! ambient occlusion with roughness into one ORM texture.

use std::fmt;
use std::str::FromStr;

use crate::render::NormalConvention;

use super::ExportRequestError;

/// Who the export is for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum Preset {
    /// glTF viewers, three.js, Blender, Unity: OpenGL normals (+Y green).
    #[default]
    Gltf,
    /// Unreal Engine: DirectX normals (−Y green) in the zip; the glTF still uses OpenGL ones.
    Unreal,
    /// glTF with a packed occlusion/roughness/metallic texture.
    Orm,
}

impl Preset {
    /// Every preset, in the API's order.
    pub const ALL: [Preset; 3] = [Preset::Gltf, Preset::Unreal, Preset::Orm];

    /// `gltf`, `unreal` or `orm`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Gltf => "gltf",
            Preset::Unreal => "unreal",
            Preset::Orm => "orm",
        }
    }

    /// What the preset is for, in plain words (shown to users and written to the manifest).
    pub fn label(self) -> &'static str {
        match self {
            Preset::Gltf => "glTF / three.js / Blender / Unity (OpenGL normals, +Y green)",
            Preset::Unreal => "Unreal Engine (DirectX normals, -Y green)",
            Preset::Orm => {
                "glTF with a packed ORM texture (R ambient occlusion from height, G roughness, \
                 B metallic 0; OpenGL normals)"
            }
        }
    }

    /// The convention of the preset's own normal map (the zip's `normal` map). glTF and
    /// MaterialX documents always take OpenGL normals, whatever the preset.
    pub fn normal_convention(self) -> NormalConvention {
        match self {
            Preset::Unreal => NormalConvention::DirectX,
            Preset::Gltf | Preset::Orm => NormalConvention::OpenGl,
        }
    }

    /// Whether the glTF's metallic-roughness texture carries ambient occlusion in R and also
    /// serves as its occlusion texture.
    pub fn packs_orm(self) -> bool {
        self == Preset::Orm
    }
}

impl FromStr for Preset {
    type Err = ExportRequestError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| ExportRequestError::Preset(super::shown(s)))
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_the_default_is_gltf() {
        for p in Preset::ALL {
            assert_eq!(p.name().parse::<Preset>().unwrap(), p);
            assert_eq!(p.to_string(), p.name());
        }
        assert_eq!(Preset::default(), Preset::Gltf);
        for bad in ["", "GLTF", "ue5", "orm "] {
            assert!(
                matches!(bad.parse::<Preset>(), Err(ExportRequestError::Preset(_))),
                "{bad:?}"
            );
        }
    }

    #[test]
    fn only_unreal_uses_directx_normals_and_only_orm_packs_occlusion() {
        assert_eq!(Preset::Gltf.normal_convention(), NormalConvention::OpenGl);
        assert_eq!(
            Preset::Unreal.normal_convention(),
            NormalConvention::DirectX
        );
        assert_eq!(Preset::Orm.normal_convention(), NormalConvention::OpenGl);
        assert!(Preset::Orm.packs_orm());
        assert!(!Preset::Gltf.packs_orm() && !Preset::Unreal.packs_orm());
    }

    #[test]
    fn labels_say_which_way_green_points() {
        assert!(Preset::Gltf.label().contains("+Y green"));
        assert!(Preset::Unreal.label().contains("-Y green"));
        assert!(Preset::Orm.label().contains("R ambient occlusion"));
    }
}
