//! The pilot model's two modes as experiments and flags name them (`stochastic`,
//! `deterministic`); their spellings (`FromStr`, `Display`, serde) are given with the other
//! closed-loop choices in `sim::config`.

use super::PilotParams;

/// The pilot model's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PilotMode {
    /// R6.1 stochastic delays, updates and magnitudes (the study; default).
    #[default]
    Stochastic,
    /// R6.1 deterministic mode (`noBufferMode`).
    Deterministic,
}

impl PilotMode {
    /// The pilot parameters of this mode.
    pub fn params(self) -> PilotParams {
        match self {
            PilotMode::Stochastic => PilotParams::stochastic(),
            PilotMode::Deterministic => PilotParams::deterministic(true),
        }
    }
}
