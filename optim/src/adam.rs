//! Adam (Kingma & Ba), exactly as PyTorch's default `torch.optim.Adam` computes it:
//! `m ← β₁m + (1−β₁)g`, `v ← β₂v + (1−β₂)g²`, `p ← p − lr·m̂/(√v̂ + ε)` with the bias
//! corrections `m̂ = m/(1−β₁ᵗ)`, `v̂ = v/(1−β₂ᵗ)`.

use serde::{Deserialize, Serialize};

/// Hyper-parameters; the defaults are SPEC.md's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdamConfig {
    /// Learning rate.
    pub lr: f64,
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Denominator guard.
    pub eps: f64,
}

impl Default for AdamConfig {
    fn default() -> Self {
        Self {
            lr: 0.005,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        }
    }
}

/// Adam's state: the moments and the step count. Serialisable so a capture can resume.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Adam {
    /// Hyper-parameters.
    pub config: AdamConfig,
    /// First moments.
    pub m: Vec<f32>,
    /// Second moments.
    pub v: Vec<f32>,
    /// Steps taken.
    pub step: u64,
}

impl Adam {
    /// Fresh state for `n` parameters.
    pub fn new(n: usize, config: AdamConfig) -> Self {
        Self {
            config,
            m: vec![0.0; n],
            v: vec![0.0; n],
            step: 0,
        }
    }

    /// Applies one update to `params` given their gradient.
    pub fn update(&mut self, params: &mut [f32], grad: &[f32]) {
        self.step += 1;
        let c = self.config;
        let t = self.step as i32;
        let bc1 = 1.0 - c.beta1.powi(t);
        let bc2 = 1.0 - c.beta2.powi(t);
        for ((p, g), (m, v)) in params
            .iter_mut()
            .zip(grad)
            .zip(self.m.iter_mut().zip(self.v.iter_mut()))
        {
            let g = *g as f64;
            let m1 = c.beta1 * *m as f64 + (1.0 - c.beta1) * g;
            let v1 = c.beta2 * *v as f64 + (1.0 - c.beta2) * g * g;
            *m = m1 as f32;
            *v = v1 as f32;
            let denom = (v1 / bc2).sqrt() + c.eps;
            *p = (*p as f64 - c.lr * (m1 / bc1) / denom) as f32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_step_moves_each_parameter_by_the_learning_rate_against_its_gradient_sign() {
        let mut adam = Adam::new(3, AdamConfig::default());
        let mut p = vec![1.0f32, 1.0, 1.0];
        adam.update(&mut p, &[2.0, -0.5, 0.0]);
        assert!((p[0] - 0.995).abs() < 1e-6);
        assert!((p[1] - 1.005).abs() < 1e-6);
        assert_eq!(p[2], 1.0);
    }

    #[test]
    fn minimises_a_quadratic() {
        let mut adam = Adam::new(
            2,
            AdamConfig {
                lr: 0.05,
                ..AdamConfig::default()
            },
        );
        let mut p = vec![3.0f32, -2.0];
        for _ in 0..2000 {
            let g = [2.0 * (p[0] - 1.0), 2.0 * (p[1] + 0.5)];
            adam.update(&mut p, &g);
        }
        assert!(
            (p[0] - 1.0).abs() < 1e-2 && (p[1] + 0.5).abs() < 1e-2,
            "{p:?}"
        );
    }
}
