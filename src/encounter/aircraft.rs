//! One sampled aircraft before pairing ([`AircraftSample`]: initial state + 1 Hz control
//! script) and the model each role is drawn from ([`AircraftModel`]: a model file through
//! [`BayesSampler`] or the built-in [`SyntheticModel`]).

use rand::Rng;

use super::bayes::BayesSampler;
use super::synthetic::SyntheticModel;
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

/// The model one role (ownship or intruder) is drawn from.
#[derive(Debug, Clone)]
pub enum AircraftModel {
    /// An MIT LL Bayesian-network model file.
    Bayes(Box<BayesSampler>),
    /// The built-in synthetic model.
    Synthetic(SyntheticModel),
}

impl AircraftModel {
    /// One aircraft for `duration_s` seconds.
    pub fn sample(&self, rng: &mut Stream, duration_s: u32) -> Result<AircraftSample, SampleError> {
        match self {
            Self::Bayes(b) => b.sample(rng, duration_s),
            Self::Synthetic(s) => s.sample(rng, duration_s),
        }
    }

    /// One aircraft, or `Ok(None)` when its initial height (ft) and speed (ft/s) fail `accept`
    /// (checked before the rest of the aircraft is drawn).
    pub fn sample_if(
        &self,
        rng: &mut Stream,
        duration_s: u32,
        accept: &dyn Fn(Real, Real) -> bool,
    ) -> Result<Option<AircraftSample>, SampleError> {
        match self {
            Self::Bayes(b) => b.sample_if(rng, duration_s, accept),
            Self::Synthetic(s) => {
                let a = s.sample(rng, duration_s)?;
                Ok(accept(a.initial.h_ft, a.initial.v_ftps).then_some(a))
            }
        }
    }

    /// True for the synthetic model.
    pub fn is_synthetic(&self) -> bool {
        matches!(self, Self::Synthetic(_))
    }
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
