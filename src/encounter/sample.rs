//! One sampled aircraft before pairing ([`AircraftSample`]: initial state + 1 Hz control
//! script), why sampling can fail ([`SampleError`]) and the open-interval uniform draw every
//! model uses ([`u01_open`]). Kept apart from the models ([`super::aircraft`]) so that the
//! models and pairing depend on it, not on each other.

use rand::Rng;

use crate::dynamics::{AircraftState, ControlScript, ScriptRow};
use crate::math::Real;
use crate::rng::Stream;

/// Why an aircraft could not be sampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// The model does not fit the sampler (labels, presets, layers).
    #[error("{0}")]
    Model(String),
    /// The redraw loop (zero columns, vertical rate ≥ airspeed) did not terminate.
    #[error("no valid aircraft sample after {0} redraws (zero count columns or vertical rate ≥ airspeed)")]
    TooManyRedraws(usize),
}

/// An aircraft as drawn from a model, before pairing: start at N = E = 0, heading 0 (§1.7).
#[derive(Debug, Clone, PartialEq)]
pub struct AircraftSample {
    /// Initial state (n = e = 0, ψ = 0; θ = asin(ḣ/V), φ = atan(V·ψ̇/g)).
    pub initial: AircraftState,
    /// Initial longitudinal acceleration, ft/s².
    pub a_ftpss: Real,
    /// 1 Hz control script `[t_s, dh_ftps, dpsi_radps, dv_ftps2]`.
    pub script: ControlScript,
}

impl AircraftSample {
    /// From speed (ft/s), height (ft), pitch and bank (rad), acceleration and rows.
    pub fn new(
        v_ftps: Real,
        h_ft: Real,
        pitch_rad: Real,
        bank_rad: Real,
        a_ftpss: Real,
        rows: Vec<[Real; 4]>,
    ) -> Result<Self, SampleError> {
        let rows = rows
            .into_iter()
            .map(|r| ScriptRow { t_s: r[0], dh_ftps: r[1], dpsi_radps: r[2], dv_ftps2: r[3] })
            .collect();
        let script = ControlScript::new(rows).map_err(|e| SampleError::Model(format!("generated script: {e}")))?;
        let initial =
            AircraftState { v_ftps, h_ft, theta_rad: pitch_rad, phi_rad: bank_rad, ..AircraftState::default() };
        Ok(Self { initial, a_ftpss, script })
    }
}

/// U ∈ (0, 1) with 53 random bits (never 0 or 1), as MATLAB's `rand`.
pub fn u01_open(rng: &mut Stream) -> Real {
    ((rng.random::<u64>() >> 11) as Real + 0.5) * (1.0 / (1u64 << 53) as Real)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn open_unit_interval() {
        let mut rng = stream(0, 0, Purpose("test/u01"));
        assert!((0..10_000).map(|_| u01_open(&mut rng)).all(|u| u > 0.0 && u < 1.0));
    }
}
