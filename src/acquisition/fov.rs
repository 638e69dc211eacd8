//! Cockpit field of view and crew search intensities (spec `visual-acquisition.md` §1.3).

use super::AcquisitionError;
use crate::math::Real;

/// The left-seat pilot's field of view in the observer's body frame; the right seat is its
/// mirror image. All limits are non-negative magnitudes, degrees, bounds inclusive:
/// in view iff −left ≤ bearing ≤ right and −down ≤ elevation ≤ up.
///
/// Study defaults (arXiv:2307.05502): left 120, right 80, up 15, down 17. DEGAS: left 110,
/// right 90, up 35, down 20 (`fovl` −110, `fovr` +90, `fovu` 35, `fovd` −20).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FieldOfView {
    /// Left limit, deg in [0, 180] (bearing −left).
    pub left_deg: Real,
    /// Right limit, deg in [0, 180].
    pub right_deg: Real,
    /// Upper limit, deg in [0, 90].
    pub up_deg: Real,
    /// Lower limit, deg in [0, 90] (elevation −down).
    pub down_deg: Real,
}

impl Default for FieldOfView {
    /// The study's field of view: left 120°, right 80°, up 15°, down 17°.
    fn default() -> Self {
        Self { left_deg: 120.0, right_deg: 80.0, up_deg: 15.0, down_deg: 17.0 }
    }
}

impl FieldOfView {
    /// The DEGAS class defaults (left 110°, right 90°, up 35°, down 20°).
    pub const DEGAS: Self = Self { left_deg: 110.0, right_deg: 90.0, up_deg: 35.0, down_deg: 20.0 };
    /// No limit at all (ATC-151: every direction visible).
    pub const UNLIMITED: Self = Self { left_deg: 180.0, right_deg: 180.0, up_deg: 90.0, down_deg: 90.0 };

    /// Checks the limits are within range.
    pub fn validate(&self) -> Result<(), AcquisitionError> {
        for (field, v, max) in [
            ("fov.left_deg", self.left_deg, 180.0),
            ("fov.right_deg", self.right_deg, 180.0),
            ("fov.up_deg", self.up_deg, 90.0),
            ("fov.down_deg", self.down_deg, 90.0),
        ] {
            if !(0.0..=max).contains(&v) {
                let expected = if max == 180.0 { "a limit in [0, 180] deg" } else { "a limit in [0, 90] deg" };
                return Err(AcquisitionError::OutOfRange { field, value: v, expected });
            }
        }
        Ok(())
    }

    /// Whether the target at (`bearing_deg`, `elevation_deg`) is in the left seat's view.
    #[inline]
    pub fn left_seat_sees(&self, bearing_deg: Real, elevation_deg: Real) -> bool {
        self.elevation_ok(elevation_deg) && bearing_deg >= -self.left_deg && bearing_deg <= self.right_deg
    }

    /// Whether the target is in the right seat's (mirrored) view: −right ≤ bearing ≤ left.
    #[inline]
    pub fn right_seat_sees(&self, bearing_deg: Real, elevation_deg: Real) -> bool {
        self.elevation_ok(elevation_deg) && bearing_deg >= -self.right_deg && bearing_deg <= self.left_deg
    }

    #[inline]
    fn elevation_ok(&self, elevation_deg: Real) -> bool {
        elevation_deg >= -self.down_deg && elevation_deg <= self.up_deg
    }
}

/// Search intensities of the two seats (ATC-151 Module 4): 0 = nobody searching, 1 = normal
/// search, 0.5 = half-hearted, > 1 = additional crew. Real-valued, not booleans (DEGAS Q11).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Crew {
    /// Left-seat intensity PL ≥ 0. Default 1.
    pub pl: Real,
    /// Right-seat intensity PR ≥ 0. Default 0 (DEGAS default: one pilot searching).
    pub pr: Real,
}

impl Default for Crew {
    fn default() -> Self {
        Self { pl: 1.0, pr: 0.0 }
    }
}

impl Crew {
    /// Both seats searching normally (PL = PR = 1).
    pub const BOTH: Self = Self { pl: 1.0, pr: 1.0 };

    /// Checks PL, PR are finite and ≥ 0.
    pub fn validate(&self) -> Result<(), AcquisitionError> {
        for (field, v) in [("crew.pl", self.pl), ("crew.pr", self.pr)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(AcquisitionError::OutOfRange { field, value: v, expected: "a finite intensity ≥ 0" });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_2_4_vectors_in_body_frame() {
        // §2.4 with the DEGAS limits; bearings here are body-frame (ownship heading north,
        // level, they coincide with DEGAS's compass bearings).
        let f = FieldOfView::DEGAS;
        let in_view = |b: f64, e: f64, crew: Crew| {
            (crew.pl > 0.0 && f.left_seat_sees(b, e)) || (crew.pr > 0.0 && f.right_seat_sees(b, e))
        };
        let left = Crew::default();
        assert!(in_view(-100.0, 0.0, left));
        assert!(!in_view(95.0, 0.0, left));
        assert!(!in_view(0.0, 36.0, left));
        assert!(in_view(0.0, -20.0, left)); // inclusive
        assert!(!in_view(-115.0, 0.0, Crew::BOTH)); // right seat covers [−90, 110]
        assert!(in_view(100.0, 0.0, Crew::BOTH));
        assert!(f.right_seat_sees(110.0, 0.0) && !f.right_seat_sees(110.1, 0.0));
    }

    #[test]
    fn study_defaults_and_validation() {
        let f = FieldOfView::default();
        assert!(f.left_seat_sees(-120.0, 15.0) && f.left_seat_sees(80.0, -17.0));
        assert!(!f.left_seat_sees(80.01, 0.0) && !f.left_seat_sees(0.0, 15.01) && !f.left_seat_sees(0.0, -17.01));
        assert!(f.validate().is_ok());
        let e = FieldOfView { up_deg: 95.0, ..f }.validate().unwrap_err().to_string();
        assert_eq!(e, "fov.up_deg = 95 is out of range (expected a limit in [0, 90] deg)");
        assert!(FieldOfView { left_deg: -1.0, ..f }.validate().is_err());
        assert!(FieldOfView { right_deg: f64::NAN, ..f }.validate().is_err());
        assert!(Crew { pl: -0.5, pr: 0.0 }.validate().is_err());
        assert!(Crew { pl: 0.5, pr: 2.0 }.validate().is_ok());
    }
}
