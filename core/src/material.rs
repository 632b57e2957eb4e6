//! A captured material: the prior's architecture and weights, the optimised scalars, and the
//! input patterns. This is what a blob holds.

use crate::patterns::PatternSpec;

/// The prior's shape. Weight count follows from it (see [`crate::prior::Layout`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Architecture {
    /// Number of input maps N.
    pub inputs: u16,
    /// Internal channels (16 in the paper).
    pub channels: u16,
    /// Depth-wise kernel size (5 in the paper; odd).
    pub kernel: u16,
}

impl Architecture {
    /// Output channels of the prior: height, albedo RGB, roughness.
    pub const OUTPUTS: usize = 5;
    /// Which output channel is roughness (the last).
    pub const ROUGHNESS_OUTPUT: usize = 4;

    /// Number of f32 weights: P1 (N→C), C1 (depth-wise k×k), P2 (C→C), C2, P3 (C→5), each with bias.
    pub fn param_count(&self) -> usize {
        let (n, c, k) = (
            self.inputs as usize,
            self.channels as usize,
            self.kernel as usize,
        );
        let o = Self::OUTPUTS;
        (n * c + c) + (c * k * k + c) + (c * c + c) + (c * k * k + c) + (c * o + o)
    }
}

impl Default for Architecture {
    fn default() -> Self {
        Self {
            inputs: 5,
            channels: 16,
            kernel: 5,
        }
    }
}

/// A fitted material, independent of any resolution.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The prior's shape.
    pub arch: Architecture,
    /// Resolution R0 the weights were optimised at.
    pub r0: u32,
    /// The prior's weights, in [`crate::prior::Layout`] order.
    pub weights: Vec<f32>,
    /// Height scale H.
    pub height_scale: f32,
    /// Light scale S.
    pub light_scale: f32,
    /// Specular level F0 (Schlick's reflectance at normal incidence), within
    /// [`crate::render::SPECULAR_RANGE`]; SPEC.md's is [`crate::render::DEFAULT_SPECULAR`].
    pub specular: f32,
    /// One spec per input map, in input order.
    pub patterns: Vec<PatternSpec>,
    /// The photo's detail law above R0, which maps rendered above R0 continue to (`None`:
    /// they continue the maps' own spectrum; a photo no larger than R0 has none).
    pub detail: Option<crate::maps::DetailLaw>,
}

impl Material {
    /// Renders `maps` (this material's, synthesised at any size) under the capture's flash with
    /// the material's own scalars.
    pub fn render(&self, maps: &crate::Tensor<f32>) -> crate::Tensor<f32> {
        crate::render::render(maps, self.height_scale, self.light_scale, self.specular)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_architecture_has_the_papers_1285_weights() {
        assert_eq!(
            Architecture::default().param_count(),
            96 + 416 + 272 + 416 + 85
        );
    }
}
