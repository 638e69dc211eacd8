//! The DEGAS StopConditions (avoidance.md §1): a run ends at the first step outside the
//! 5 nmi / 5000 ft cylinder after the aircraft have been inside it once (latched).

use crate::dynamics::AircraftState;

/// StopConditions range, ft (5 nmi, DEGAS units).
pub const STOP_RANGE_FT: f64 = 5.0 * crate::units::degas::FT_PER_NMI;
/// StopConditions altitude difference, ft.
pub const STOP_DH_FT: f64 = 5000.0;

/// Whether the aircraft are inside the StopConditions cylinder: horizontal range
/// < [`STOP_RANGE_FT`] and |Δh| < [`STOP_DH_FT`].
#[inline]
pub(super) fn inside_stop_cylinder(s0: &AircraftState, s1: &AircraftState) -> bool {
    let (dn, de) = (s1.n_ft - s0.n_ft, s1.e_ft - s0.e_ft);
    dn * dn + de * de < STOP_RANGE_FT * STOP_RANGE_FT && (s1.h_ft - s0.h_ft).abs() < STOP_DH_FT
}

/// The latch of the stop rule.
#[derive(Debug, Clone, Default)]
pub(super) struct StopLatch {
    latched: bool,
}

impl StopLatch {
    /// Whether the run stops at a step whose cylinder flag is `inside`.
    #[inline]
    pub(super) fn stops_at(&mut self, inside: bool) -> bool {
        let stop = self.latched && !inside;
        self.latched |= inside;
        stop
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(n_ft: f64, e_ft: f64, h_ft: f64) -> AircraftState {
        AircraftState { n_ft, e_ft, h_ft, ..AircraftState::default() }
    }

    #[test]
    fn the_cylinder_is_open_at_5_nmi_and_5000_ft() {
        let o = at(0.0, 0.0, 1000.0);
        assert!(inside_stop_cylinder(&o, &at(STOP_RANGE_FT * 0.6, STOP_RANGE_FT * 0.79, 5999.0)));
        assert!(!inside_stop_cylinder(&o, &at(STOP_RANGE_FT, 0.0, 1000.0)));
        assert!(!inside_stop_cylinder(&o, &at(0.0, 0.0, 6000.0)));
        assert!(!inside_stop_cylinder(&o, &at(0.0, 0.0, -4000.0)));
        assert!(inside_stop_cylinder(&o, &at(0.0, -STOP_RANGE_FT + 1.0, -3999.0)));
    }

    #[test]
    fn a_run_stops_only_on_leaving_after_being_inside() {
        let mut l = StopLatch::default();
        let flags = [false, false, true, true, false, false];
        let stops: Vec<bool> = flags.iter().map(|&f| l.stops_at(f)).collect();
        assert_eq!(stops, [false, false, false, false, true, true]);
        let mut never = StopLatch::default();
        assert!((0..100).all(|_| !never.stops_at(false)));
    }
}
