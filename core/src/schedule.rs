//! The schedules a capture can ask for, by name: the API, the CLI and the job payloads
//! share them; the optimiser (`swatch_optim::capture::Schedule`) turns one into levels.

use serde::{Deserialize, Serialize};

/// The schedules a capture can ask for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScheduleKind {
    /// The paper's: every iteration at R0, SPEC.md's learning rate, no early stop.
    Paper,
    /// The paper's levels, stopping on a plateau of the smoothed loss.
    Plateau,
    /// Coarse to fine: a quarter of the iterations at R0/4 and at R0/2 (at most 300 and 400;
    /// where they are valid resolutions), then a fifth at R0 (at short budgets up to 200, from what the coarse levels
    /// left), ending earlier on a plateau. The default: the paper's quality in about a third of its
    /// time.
    #[default]
    Pyramid,
}

impl ScheduleKind {
    /// Every kind, in the order the CLI lists them.
    pub const ALL: [ScheduleKind; 3] = [Self::Paper, Self::Plateau, Self::Pyramid];

    /// The kind's name (`paper`, `plateau`, `pyramid`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::Plateau => "plateau",
            Self::Pyramid => "pyramid",
        }
    }

    /// The kind named `s`.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s.trim())
    }
}

/// A schedule name that is none of [`ScheduleKind::ALL`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown schedule {0:?} (paper, plateau or pyramid)")]
pub struct UnknownSchedule(pub String);

impl std::str::FromStr for ScheduleKind {
    type Err = UnknownSchedule;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::parse(s).ok_or_else(|| UnknownSchedule(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back() {
        for k in ScheduleKind::ALL {
            assert_eq!(ScheduleKind::parse(k.name()), Some(k));
        }
        assert_eq!(ScheduleKind::parse("fast"), None);
        assert!("fast".parse::<ScheduleKind>().is_err());
        assert_eq!("pyramid".parse(), Ok(ScheduleKind::Pyramid));
        assert_eq!(ScheduleKind::default(), ScheduleKind::Pyramid);
    }
}
