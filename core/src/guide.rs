//! Guide maps of an edit (the paper's eq. 4; issue 10): a user image that a fine-tune pulls one
//! material map toward through `λe · mean|T_G(map) − T_G(guide)|`.
//!
//! The texture descriptor T_G takes RGB images, so a map is shown to it as one: the albedo's
//! three linear channels as they are, roughness or height replicated to three. The guide is
//! decoded like a photo (same formats and bounds) and brought to the same space: an albedo
//! guide is an sRGB picture of the albedo (as our albedo PNGs are) and is linearised; a
//! roughness or height guide is read as its luminance, as our gray PNGs store those maps.

use std::fmt;
use std::str::FromStr;

use crate::export::srgb_decode;
use crate::image_io::{ImageIoError, load_photo};
use crate::limits;
use crate::{Real, Tensor};

/// Weight λe of each guide's Gram term (SPEC.md, the paper's §3.4).
pub const GUIDE_WEIGHT: f64 = 100.0;

/// A map a guide can steer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum GuideMap {
    /// The albedo (linear RGB, map channels 1–3).
    Albedo,
    /// The roughness (map channel 4).
    Roughness,
    /// The height (map channel 0).
    Height,
}

impl GuideMap {
    /// Every guidable map, in the API's order.
    pub const ALL: [GuideMap; 3] = [GuideMap::Albedo, GuideMap::Roughness, GuideMap::Height];

    /// `albedo`, `roughness` or `height`.
    pub fn name(self) -> &'static str {
        match self {
            GuideMap::Albedo => "albedo",
            GuideMap::Roughness => "roughness",
            GuideMap::Height => "height",
        }
    }

    /// The first map channel it covers and whether it is a gray (one-channel) map.
    pub fn channels(self) -> (usize, bool) {
        match self {
            GuideMap::Albedo => (1, false),
            GuideMap::Roughness => (4, true),
            GuideMap::Height => (0, true),
        }
    }
}

impl fmt::Display for GuideMap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A guide map name that is none of [`GuideMap::ALL`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown guide map `{0}` (known: albedo, roughness, height)")]
pub struct UnknownGuideMap(pub String);

impl FromStr for GuideMap {
    type Err = UnknownGuideMap;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        GuideMap::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownGuideMap(s.to_owned()))
    }
}

/// A guide decoded for a fine-tune at `res`: the `3 × res × res` image T_G compares the map
/// with.
#[derive(Clone, Debug, PartialEq)]
pub struct Guide {
    /// The map it steers.
    pub map: GuideMap,
    /// The guide in the map's space, as [`map_image`] shows the map.
    pub image: Tensor<f32>,
}

impl Guide {
    /// Decodes a guide file like a photo (formats, file and pixel bounds; centre-cropped and
    /// resampled to `res`) and brings it to `map`'s space.
    pub fn decode(map: GuideMap, bytes: &[u8], res: u32) -> Result<Self, ImageIoError> {
        let mut image = load_photo(bytes, res, &limits::photo_limits())?;
        match map {
            GuideMap::Albedo => image.data.iter_mut().for_each(|v| *v = srgb_decode(*v)),
            GuideMap::Roughness | GuideMap::Height => {
                let n = image.plane_len();
                for i in 0..n {
                    let y = 0.2126 * image.data[i]
                        + 0.7152 * image.data[n + i]
                        + 0.0722 * image.data[2 * n + i];
                    for c in 0..3 {
                        image.data[c * n + i] = y;
                    }
                }
            }
        }
        Ok(Self { map, image })
    }
}

/// The map `map` of `maps` (`5 × h × w`, the prior's output) as a `3 × h × w` image.
pub fn map_image<T: Real>(maps: &Tensor<T>, map: GuideMap) -> Tensor<T> {
    let (first, gray) = map.channels();
    let n = maps.plane_len();
    let mut out = Tensor::zeros(3, maps.h, maps.w);
    for c in 0..3 {
        let src = if gray { first } else { first + c };
        out.data[c * n..(c + 1) * n].copy_from_slice(maps.plane(src));
    }
    out
}

/// Adds the gradient `d_image` of [`map_image`]'s output to `d_maps` (its adjoint).
pub fn map_image_backward<T: Real>(d_image: &Tensor<T>, map: GuideMap, d_maps: &mut Tensor<T>) {
    let (first, gray) = map.channels();
    let n = d_maps.plane_len();
    for c in 0..3 {
        let dst = if gray { first } else { first + c };
        let (src, plane) = (&d_image.data[c * n..(c + 1) * n], d_maps.plane_mut(dst));
        plane.iter_mut().zip(src).for_each(|(d, s)| *d += *s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export;

    #[test]
    fn names_round_trip_and_unknown_ones_are_refused() {
        for m in GuideMap::ALL {
            assert_eq!(m.name().parse::<GuideMap>().unwrap(), m);
        }
        assert!("normal".parse::<GuideMap>().is_err());
    }

    #[test]
    fn map_image_backward_is_the_adjoint_of_map_image() {
        let (h, w) = (4, 3);
        let maps = Tensor::from_vec(5, h, w, (0..5 * h * w).map(|i| i as f64 * 0.1).collect());
        let g = Tensor::from_vec(3, h, w, (0..3 * h * w).map(|i| (i as f64).sin()).collect());
        for m in GuideMap::ALL {
            // <map_image(x), g> == <x, map_image_backward(g)> for every x.
            let mut d = Tensor::zeros(5, h, w);
            map_image_backward(&g, m, &mut d);
            let lhs: f64 = map_image(&maps, m)
                .data
                .iter()
                .zip(&g.data)
                .map(|(a, b)| a * b)
                .sum();
            let rhs: f64 = maps.data.iter().zip(&d.data).map(|(a, b)| a * b).sum();
            assert!((lhs - rhs).abs() < 1e-9, "{m}: {lhs} vs {rhs}");
        }
        let a = map_image(&maps, GuideMap::Albedo);
        assert_eq!(a.plane(0), maps.plane(1));
        assert_eq!(a.plane(2), maps.plane(3));
        let r = map_image(&maps, GuideMap::Roughness);
        assert!((0..3).all(|c| r.plane(c) == maps.plane(4)));
    }

    #[test]
    fn an_albedo_guide_is_linearised_and_a_gray_one_read_as_luminance() {
        let mut t = Tensor::zeros(3, 64, 64);
        let n = t.plane_len();
        t.data[..n].fill(0.8);
        t.data[n..2 * n].fill(0.4);
        t.data[2 * n..].fill(0.2);
        let png = export::png_rgb16(&t).unwrap();
        let a = Guide::decode(GuideMap::Albedo, &png, 64).unwrap();
        assert!((a.image.data[0] - srgb_decode(0.8)).abs() < 1e-3);
        assert!((a.image.data[2 * n] - srgb_decode(0.2)).abs() < 1e-3);
        let r = Guide::decode(GuideMap::Roughness, &png, 64).unwrap();
        let y = 0.2126 * 0.8 + 0.7152 * 0.4 + 0.0722 * 0.2;
        assert!((0..3).all(|c| (r.image.data[c * n] - y).abs() < 1e-3));
        assert!(matches!(
            Guide::decode(GuideMap::Height, b"not an image", 64),
            Err(ImageIoError::NotAnImage | ImageIoError::Unsupported(_))
        ));
    }
}
