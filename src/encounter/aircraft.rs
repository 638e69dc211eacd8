//! The model each role is drawn from ([`AircraftModel`]: a model file through
//! [`BayesSampler`], the built-in [`SyntheticModel`] or the built-in [`DroneModel`]); what it
//! draws is an [`AircraftSample`].

use super::bayes::BayesSampler;
use super::drone::DroneModel;
use super::sample::{AircraftSample, SampleError};
use super::synthetic::SyntheticModel;
use crate::math::Real;
use crate::rng::Stream;

/// The model one role (ownship or intruder) is drawn from.
#[derive(Debug, Clone)]
pub enum AircraftModel {
    /// An MIT LL Bayesian-network model file.
    Bayes(Box<BayesSampler>),
    /// The built-in synthetic model.
    Synthetic(SyntheticModel),
    /// The built-in drone trajectory model.
    Drone(DroneModel),
}

impl AircraftModel {
    /// One aircraft for `duration_s` seconds.
    pub fn sample(&self, rng: &mut Stream, duration_s: u32) -> Result<AircraftSample, SampleError> {
        match self {
            Self::Bayes(b) => b.sample(rng, duration_s),
            Self::Synthetic(s) => s.sample(rng, duration_s),
            Self::Drone(d) => d.sample(rng, duration_s),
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
            Self::Drone(d) => d.sample_if(rng, duration_s, accept),
        }
    }

    /// True for the synthetic model.
    pub fn is_synthetic(&self) -> bool {
        matches!(self, Self::Synthetic(_))
    }

    /// True for the drone model.
    pub fn is_drone(&self) -> bool {
        matches!(self, Self::Drone(_))
    }
}
