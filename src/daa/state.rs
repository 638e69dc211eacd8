//! Aircraft state input (avoidance.md §2.1, §6): position and ground velocity in the local
//! East-North-Up frame, given in DAIDALUS user units and held in SI.

use super::si;
use super::vect::Vect3;

/// One aircraft's state as given to DAIDALUS: `sx_nmi` East, `sy_nmi` North, `sz_ft` altitude,
/// `vx_kt` East and `vy_kt` North ground velocity, `vz_fpm` vertical speed (positive up).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UserState {
    /// East position, nmi.
    pub sx_nmi: f64,
    /// North position, nmi.
    pub sy_nmi: f64,
    /// Altitude, ft.
    pub sz_ft: f64,
    /// East ground velocity, kt.
    pub vx_kt: f64,
    /// North ground velocity, kt.
    pub vy_kt: f64,
    /// Vertical speed, ft/min (positive up).
    pub vz_fpm: f64,
}

/// A non-finite input value (the field name is the user-unit name, e.g. `vx_kt`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("field {field}: value {value} is not finite (expected a finite number)")]
pub struct NonFiniteState {
    /// Offending field.
    pub field: &'static str,
    /// Its value.
    pub value: f64,
}

impl UserState {
    /// Checks that every value is finite.
    pub fn validate(&self) -> Result<(), NonFiniteState> {
        for (field, value) in [
            ("sx_nmi", self.sx_nmi),
            ("sy_nmi", self.sy_nmi),
            ("sz_ft", self.sz_ft),
            ("vx_kt", self.vx_kt),
            ("vy_kt", self.vy_kt),
            ("vz_fpm", self.vz_fpm),
        ] {
            if !value.is_finite() {
                return Err(NonFiniteState { field, value });
            }
        }
        Ok(())
    }
}

/// An aircraft state in SI: position `s` (m) and velocity `v` (m/s), East-North-Up.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrafficState {
    /// Position, m.
    pub s: Vect3,
    /// Velocity, m/s.
    pub v: Vect3,
}

impl TrafficState {
    /// Converts from user units with the DAIDALUS factors ([`si`]).
    pub fn from_user(u: &UserState) -> Self {
        Self {
            s: Vect3::new(u.sx_nmi * si::NMI, u.sy_nmi * si::NMI, u.sz_ft * si::FT),
            v: Vect3::new(u.vx_kt * si::KNOT, u.vy_kt * si::KNOT, u.vz_fpm * si::FPM),
        }
    }

    /// Relative state of `self` (ownship) with respect to `intruder`: `s = s_own − s_int`,
    /// `v = v_own − v_int` (avoidance.md §6 notation).
    pub fn relative_to(&self, intruder: &TrafficState) -> (Vect3, Vect3) {
        (self.s - intruder.s, self.v - intruder.v)
    }

    /// This state projected linearly `t` seconds ahead.
    pub fn linear(&self, t: f64) -> Self {
        Self { s: self.s.linear(self.v, t), v: self.v }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converts_with_daidalus_factors() {
        let u = UserState { sx_nmi: 1.0, sy_nmi: 0.0, sz_ft: 1000.0, vx_kt: 3600.0, vy_kt: 0.0, vz_fpm: 60.0 };
        let t = TrafficState::from_user(&u);
        assert_eq!(t.s.x, 1852.0);
        assert!((t.s.z - 304.8).abs() < 1e-12);
        assert!((t.v.x - 1852.0).abs() < 1e-9);
        assert!((t.v.z - 0.3048).abs() < 1e-15);
        assert!(UserState { vz_fpm: f64::NAN, ..u }.validate().is_err());
    }
}
