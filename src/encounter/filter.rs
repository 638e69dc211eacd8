//! The altitude and speed filters of the pairing (spec `encounters.md` §3.7 item 4): the limits
//! of one aircraft ([`AircraftFilter`]) and where they apply ([`FilterMode`]). Used by the
//! pairing's post-geometry checks and by the pre-flight screen ([`super::screen`]).

use crate::dynamics::AircraftState;
use crate::math::Real;
use crate::units::encounter::KT_PER_FTPS;

/// Where the altitude/speed filters apply (§3.7 item 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FilterMode {
    /// At every 10 Hz sample of both aircraft.
    #[default]
    WholeEncounter,
    /// At the sample of the actual closest approach only.
    AtCpa,
    /// No filter.
    Off,
}

/// Altitude and speed limits of one aircraft; `None` = no limit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AircraftFilter {
    /// [min, max] height, ft AGL.
    pub alt_ft: [Option<Real>; 2],
    /// [min, max] speed along the flight path, kt.
    pub speed_kt: [Option<Real>; 2],
}

impl AircraftFilter {
    /// True when `s` is within both limits (inclusive; speed in kt with [`KT_PER_FTPS`]).
    pub(super) fn pass(&self, s: &AircraftState) -> bool {
        let kt = s.v_ftps * KT_PER_FTPS;
        let within = |x: Real, r: &[Option<Real>; 2]| r[0].is_none_or(|lo| x >= lo) && r[1].is_none_or(|hi| x <= hi);
        within(s.h_ft, &self.alt_ft) && within(kt, &self.speed_kt)
    }
}
