//! Where a capture or a map synthesis runs: the one device choice that the CLI's `--device`,
//! the worker's `SWATCH_DEVICE` and the GPU crate's adapter selection all take.

use std::fmt;
use std::str::FromStr;

/// Where the work runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Device {
    /// A real GPU when there is one (never a software adapter such as lavapipe), else the CPU.
    #[default]
    Auto,
    /// The CPU engine.
    Cpu,
    /// The GPU engine; an error when no real GPU adapter is there.
    Gpu,
}

impl Device {
    /// Every choice, in the order `--help` lists them.
    pub const ALL: [Device; 3] = [Device::Auto, Device::Cpu, Device::Gpu];

    /// The name used on command lines and in configuration.
    pub fn as_str(self) -> &'static str {
        match self {
            Device::Auto => "auto",
            Device::Cpu => "cpu",
            Device::Gpu => "gpu",
        }
    }
}

impl fmt::Display for Device {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A device name that is not `auto`, `cpu` or `gpu`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown device {0:?}: expected auto, cpu or gpu")]
pub struct DeviceParseError(pub String);

impl FromStr for Device {
    type Err = DeviceParseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let name = s.trim().to_ascii_lowercase();
        Self::ALL
            .into_iter()
            .find(|d| d.as_str() == name)
            .ok_or_else(|| DeviceParseError(s.chars().take(32).collect()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_both_ways_and_junk_is_refused() {
        for d in Device::ALL {
            assert_eq!(d.as_str().parse::<Device>(), Ok(d));
        }
        assert_eq!(" GPU ".parse::<Device>(), Ok(Device::Gpu));
        assert!("cuda".parse::<Device>().is_err());
        assert_eq!(Device::default(), Device::Auto);
    }
}
