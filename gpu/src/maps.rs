//! Feature maps split into channel parts, so that no storage binding exceeds the adapter's
//! limit (128 MiB on lavapipe: a 64-channel 1024² f32 map already needs two parts).

use crate::ops::mul;
use crate::{GpuArray, GpuContext, GpuError};

/// The largest part this crate makes, in bytes, on `ctx`: the adapter's binding limit,
/// capped so that every value index of a part fits the shaders' 32-bit arithmetic.
pub(crate) fn part_limit(ctx: &GpuContext, cap: Option<u64>) -> u64 {
    let limit = ctx.max_binding_bytes().min(u32::MAX as u64 & !3);
    cap.map_or(limit, |c| c.min(limit))
}

/// Channels per part for `c` planes of `plane` values with parts of at most `limit` bytes.
pub fn channels_per_part(c: usize, plane: usize, limit: u64) -> Result<usize, GpuError> {
    let bytes = (plane.max(1) as u64).saturating_mul(4);
    let fit = (limit / bytes) as usize;
    if fit == 0 {
        return Err(GpuError::TooLarge { bytes, limit });
    }
    Ok(c.clamp(1, fit))
}

/// One part of a [`GpuMaps`]: channels `c0 .. c0 + cn` in `array`.
#[derive(Debug, Clone, Copy)]
pub struct Part<'a> {
    /// First channel of the map held by this part.
    pub c0: usize,
    /// Channels held.
    pub cn: usize,
    /// The buffer (it may be longer than `cn` planes).
    pub array: &'a GpuArray,
}

/// A `c × h × w` channel-major map on the device, stored as parts of `per` whole channels
/// (the last part may hold fewer), one buffer each.
#[derive(Debug, Clone)]
pub struct GpuMaps {
    c: usize,
    h: usize,
    w: usize,
    per: usize,
    parts: Vec<GpuArray>,
}

impl GpuMaps {
    /// Zeros in parts of at most `limit` bytes (see [`GpuContext::max_binding_bytes`]).
    pub fn new(
        ctx: &GpuContext,
        c: usize,
        h: usize,
        w: usize,
        limit: u64,
    ) -> Result<Self, GpuError> {
        let plane = mul(h, w, "map plane")?;
        let per = channels_per_part(c, plane, limit)?;
        Self::with_per(ctx, c, h, w, per)
    }

    /// Zeros in parts of `per` channels.
    pub fn with_per(
        ctx: &GpuContext,
        c: usize,
        h: usize,
        w: usize,
        per: usize,
    ) -> Result<Self, GpuError> {
        let shape = Shape::new(c, h, w, per)?;
        let parts = (0..shape.count())
            .map(|g| ctx.zeros(shape.part_len(g)))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            c,
            h,
            w,
            per,
            parts,
        })
    }

    /// One part holding all of `array` as `c × h × w` (it must hold at least that much).
    pub fn from_array(array: GpuArray, c: usize, h: usize, w: usize) -> Result<Self, GpuError> {
        Self::view(c, h, w, c.max(1), std::slice::from_ref(&array))
    }

    /// A map over existing buffers: part `g` lives in `buffers[g]`, which must be long enough.
    pub(crate) fn view(
        c: usize,
        h: usize,
        w: usize,
        per: usize,
        buffers: &[GpuArray],
    ) -> Result<Self, GpuError> {
        let shape = Shape::new(c, h, w, per)?;
        if buffers.len() < shape.count() {
            return Err(GpuError::Shape(format!(
                "{c}×{h}×{w} in parts of {per} channels needs {} buffers, got {}",
                shape.count(),
                buffers.len()
            )));
        }
        for (g, b) in buffers.iter().take(shape.count()).enumerate() {
            crate::ops::need(b, shape.part_len(g), "map part")?;
        }
        Ok(Self {
            c,
            h,
            w,
            per: shape.per,
            parts: buffers[..shape.count()].to_vec(),
        })
    }

    /// Channels.
    pub fn channels(&self) -> usize {
        self.c
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.h
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.w
    }

    /// Values per channel plane.
    pub fn plane(&self) -> usize {
        self.h * self.w
    }

    /// Channels per part (the last part may hold fewer).
    pub fn per(&self) -> usize {
        self.per
    }

    /// Number of parts.
    pub fn part_count(&self) -> usize {
        self.parts.len()
    }

    /// Part `g`, or `None` past the last part.
    pub fn part(&self, g: usize) -> Option<Part<'_>> {
        let array = self.parts.get(g)?;
        let c0 = g * self.per;
        Some(Part {
            c0,
            cn: self.per.min(self.c - c0),
            array,
        })
    }

    /// Every part in order.
    pub fn parts(&self) -> impl Iterator<Item = Part<'_>> {
        (0..self.parts.len()).filter_map(|g| self.part(g))
    }

    /// True when `other` has the same shape and the same parts layout.
    pub fn same_layout(&self, other: &GpuMaps) -> bool {
        (self.c, self.h, self.w, self.per) == (other.c, other.h, other.w, other.per)
    }

    /// Reads the whole map back, channel-major (waits for submitted work).
    pub fn read(&self, ctx: &GpuContext) -> Result<Vec<f32>, GpuError> {
        let mut out = Vec::with_capacity(self.c * self.plane());
        for part in self.parts() {
            let v = ctx.read(part.array)?;
            out.extend_from_slice(&v[..part.cn * self.plane()]);
        }
        Ok(out)
    }

    /// Writes the whole map from channel-major `data` (`c·h·w` values).
    pub fn write(&self, ctx: &GpuContext, data: &[f32]) -> Result<(), GpuError> {
        let n = self.c * self.plane();
        if data.len() != n {
            return Err(GpuError::Shape(format!(
                "writing {} values into a map of {n}",
                data.len()
            )));
        }
        for part in self.parts() {
            let at = part.c0 * self.plane();
            ctx.write(part.array, &data[at..at + part.cn * self.plane()])?;
        }
        Ok(())
    }
}

/// The part layout of a map, without buffers.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shape {
    c: usize,
    plane: usize,
    per: usize,
}

impl Shape {
    pub(crate) fn new(c: usize, h: usize, w: usize, per: usize) -> Result<Self, GpuError> {
        if c == 0 || h == 0 || w == 0 || per == 0 {
            return Err(GpuError::Shape(format!(
                "empty map {c}×{h}×{w} (parts of {per})"
            )));
        }
        let plane = mul(h, w, "map plane")?;
        // A part never holds more channels than the map.
        let per = per.min(c);
        mul(plane, per, "map part")?;
        Ok(Self { c, plane, per })
    }

    pub(crate) fn count(&self) -> usize {
        self.c.div_ceil(self.per)
    }

    pub(crate) fn part_len(&self, g: usize) -> usize {
        self.per.min(self.c - g * self.per) * self.plane
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_hold_as_many_whole_channels_as_the_limit_allows() {
        // 64 channels of 1024² f32 planes (4 MiB each) under 128 MiB: 32 per part.
        assert_eq!(channels_per_part(64, 1 << 20, 128 << 20).ok(), Some(32));
        assert_eq!(channels_per_part(3, 16, 1 << 20).ok(), Some(3));
        assert!(matches!(
            channels_per_part(1, 1 << 20, 1 << 20),
            Err(GpuError::TooLarge { .. })
        ));
    }

    #[test]
    fn the_last_part_holds_the_remaining_channels() {
        let s = Shape::new(10, 2, 3, 4).expect("valid");
        assert_eq!(s.count(), 3);
        assert_eq!(
            (0..3).map(|g| s.part_len(g)).collect::<Vec<_>>(),
            [24, 24, 12]
        );
        assert!(Shape::new(0, 2, 3, 4).is_err());
    }
}
