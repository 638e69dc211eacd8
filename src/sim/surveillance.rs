//! What the closed loop's DAIDALUS step sees of one aircraft (spec `avoidance.md` §1 step 1):
//! its state and the state-rate velocity ([`super::daa_tick`]).

use crate::dynamics::{AircraftState, StateRates};

/// Surveillance of one aircraft at step n: position y(n) and the state-rate velocity
/// f(y(n−1)) = (pos(n) − pos(n−1))/dt (§1 step 1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Surveillance {
    /// State at step n.
    pub state: AircraftState,
    /// State rates reported with it (velocity components used).
    pub rates: StateRates,
}
