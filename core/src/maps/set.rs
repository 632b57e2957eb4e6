//! The exported map set of a material at one resolution, and its file encodings.

use crate::render::{
    NormalConvention, encode_normal_map, export_height, export_normal_scale, height_to_normal,
};
use crate::{Material, Tensor, export};

/// Maps ready for export, at one resolution.
#[derive(Clone, Debug)]
pub struct MapSet {
    /// Side in pixels.
    pub size: usize,
    /// Height in [0, 1], flipped when H < 0 so that it agrees with the normal map.
    pub height: Vec<f32>,
    /// Linear albedo, 3 channels.
    pub albedo: Tensor<f32>,
    /// Roughness in [0, 1].
    pub roughness: Vec<f32>,
    /// Unit normals (x, y, z), OpenGL convention before encoding.
    pub normal: Tensor<f32>,
}

/// Which map, for encoders that take one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// Height.
    Height,
    /// Albedo (base colour).
    Albedo,
    /// Roughness.
    Roughness,
    /// Normal.
    Normal,
}

/// File formats a map can be encoded in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapFormat {
    /// 8-bit PNG (albedo in sRGB).
    Png,
    /// 16-bit PNG (albedo in sRGB).
    Png16,
    /// 32-bit float OpenEXR (albedo linear).
    Exr,
}

impl MapSet {
    /// Builds the set from the prior's 5 output maps and the material's height scale.
    pub fn new(material: &Material, maps: &Tensor<f32>) -> Self {
        let size = maps.h;
        let height = export_height(maps.plane(0), material.height_scale);
        let albedo = Tensor::from_vec(
            3,
            size,
            maps.w,
            maps.data[maps.plane_len()..4 * maps.plane_len()].to_vec(),
        );
        let normal = height_to_normal(&height, size, export_normal_scale(material.height_scale));
        Self {
            size,
            height,
            albedo,
            roughness: maps.plane(4).to_vec(),
            normal,
        }
    }

    /// Encodes one map.
    pub fn encode(
        &self,
        kind: MapKind,
        format: MapFormat,
        normals: NormalConvention,
    ) -> Result<Vec<u8>, export::ExportError> {
        let s = self.size;
        let srgb = || {
            let mut t = self.albedo.clone();
            t.data.iter_mut().for_each(|v| *v = export::srgb_encode(*v));
            t
        };
        match (kind, format) {
            (MapKind::Albedo, MapFormat::Png) => export::png_rgb8(&srgb()),
            (MapKind::Albedo, MapFormat::Png16) => export::png_rgb16(&srgb()),
            (MapKind::Albedo, MapFormat::Exr) => export::exr_rgb32(&self.albedo),
            (MapKind::Normal, MapFormat::Exr) => export::exr_rgb32(&self.normal_for(normals)),
            (MapKind::Normal, MapFormat::Png) => {
                export::png_rgb8(&encode_normal_map(&self.normal, normals))
            }
            (MapKind::Normal, MapFormat::Png16) => {
                export::png_rgb16(&encode_normal_map(&self.normal, normals))
            }
            (MapKind::Height | MapKind::Roughness, f) => {
                let plane = if kind == MapKind::Height {
                    &self.height
                } else {
                    &self.roughness
                };
                match f {
                    MapFormat::Png => export::png_gray8(plane, s, s),
                    MapFormat::Png16 => export::png_gray16(plane, s, s),
                    MapFormat::Exr => export::exr_gray32(plane, s, s),
                }
            }
        }
    }

    /// The preview strip: `photo | re-render | albedo | normal | roughness | height`, with
    /// albedo in sRGB and normals encoded in `normals`; `photo` and `render` must be
    /// `3 × size × size`.
    pub fn preview(
        &self,
        photo: &Tensor<f32>,
        render: &Tensor<f32>,
        normals: NormalConvention,
    ) -> Tensor<f32> {
        let mut albedo = self.albedo.clone();
        albedo
            .data
            .iter_mut()
            .for_each(|v| *v = export::srgb_encode(*v));
        let r = self.size;
        let gray = |p: &[f32]| Tensor::from_vec(1, r, r, p.to_vec());
        let panels = [
            photo.clone(),
            render.clone(),
            albedo,
            encode_normal_map(&self.normal, normals),
            gray(&self.roughness),
            gray(&self.height),
        ];
        export::side_by_side(&panels, 4)
    }

    /// Raw normal vectors in the asked convention (DirectX flips y), for float exports.
    fn normal_for(&self, conv: NormalConvention) -> Tensor<f32> {
        let mut n = self.normal.clone();
        if conv == NormalConvention::DirectX {
            n.plane_mut(1).iter_mut().for_each(|v| *v = -*v);
        }
        n
    }
}
