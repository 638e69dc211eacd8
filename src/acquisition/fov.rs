//! Cockpit field of view and crew search intensities (spec `visual-acquisition.md` §1.3):
//! the limits themselves ([`FieldOfView`], one range rule per angle) and how experiments and
//! flags name them ([`Fov`]: a preset or four custom angles).

use std::fmt;
use std::str::FromStr;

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

    /// Largest left or right limit, deg.
    pub const MAX_SIDE_DEG: Real = 180.0;
    /// Largest up or down limit, deg.
    pub const MAX_VERTICAL_DEG: Real = 90.0;

    /// Whether `deg` is a valid limit with maximum `max_deg`: in [0, max] (NaN never).
    pub fn limit_ok(deg: Real, max_deg: Real) -> bool {
        (0.0..=max_deg).contains(&deg)
    }

    /// Checks the limits are within range.
    pub fn validate(&self) -> Result<(), AcquisitionError> {
        for (field, v, max) in [
            ("fov.left_deg", self.left_deg, Self::MAX_SIDE_DEG),
            ("fov.right_deg", self.right_deg, Self::MAX_SIDE_DEG),
            ("fov.up_deg", self.up_deg, Self::MAX_VERTICAL_DEG),
            ("fov.down_deg", self.down_deg, Self::MAX_VERTICAL_DEG),
        ] {
            if !Self::limit_ok(v, max) {
                let expected =
                    if max == Self::MAX_SIDE_DEG { "a limit in [0, 180] deg" } else { "a limit in [0, 90] deg" };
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

/// How experiments (`fov = "study"`) and flags (`--fov 120,80,15,17`) name a field of view:
/// a preset, or four custom limits `LEFT,RIGHT,UP,DOWN` in degrees. Both spellings parse with
/// [`FromStr`] and print back with [`Display`](fmt::Display) as written (numbers as Rust `{}`
/// of f64).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Fov {
    /// The study's: left 120°, right 80°, up 15°, down 17° (default).
    #[default]
    Study,
    /// The DEGAS class defaults: left 110°, right 90°, up 35°, down 20°.
    Degas,
    /// No limit at all.
    Unlimited,
    /// Custom limits (validated).
    Custom(FieldOfView),
}

/// What `LEFT,RIGHT,UP,DOWN` means, as messages say it after "expected".
const FOV_EXPECTED: &str = "study, degas, unlimited or four numbers LEFT,RIGHT,UP,DOWN in degrees (left and right \
                            0–180, up and down 0–90), e.g. 120,80,15,17";

/// A field of view that does not parse (every message names the text and what is expected).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FovError {
    /// Not a preset name (and no comma-separated values).
    #[error("`{found}` (expected one of {FOV_EXPECTED})")]
    Unknown {
        /// The text.
        found: String,
    },
    /// Neither a preset nor four values.
    #[error("`{found}`: {count} values (expected {FOV_EXPECTED})")]
    Count {
        /// The text.
        found: String,
        /// Comma-separated values found.
        count: usize,
    },
    /// A value that is not a number.
    #[error("`{found}`: {name} {value:?} is not a number (expected {FOV_EXPECTED})")]
    NotANumber {
        /// The text.
        found: String,
        /// LEFT, RIGHT, UP or DOWN.
        name: &'static str,
        /// The value.
        value: String,
    },
    /// A limit out of range.
    #[error("`{found}`: {name} {value} is outside 0–{max}° (expected {FOV_EXPECTED})")]
    OutOfRange {
        /// The text.
        found: String,
        /// LEFT, RIGHT, UP or DOWN.
        name: &'static str,
        /// The value.
        value: Real,
        /// Its maximum, deg.
        max: Real,
    },
}

impl Fov {
    /// The preset names.
    pub const PRESETS: &'static [&'static str] = &["study", "degas", "unlimited"];

    /// The limits.
    pub fn field_of_view(self) -> FieldOfView {
        match self {
            Fov::Study => FieldOfView::default(),
            Fov::Degas => FieldOfView::DEGAS,
            Fov::Unlimited => FieldOfView::UNLIMITED,
            Fov::Custom(f) => f,
        }
    }

    /// The text of a configuration id: the preset name, or the four limits joined by `-`.
    pub fn slug(self) -> String {
        match self {
            Fov::Custom(f) => format!("{}-{}-{}-{}", f.left_deg, f.right_deg, f.up_deg, f.down_deg),
            p => p.to_string(),
        }
    }
}

impl FromStr for Fov {
    type Err = FovError;

    fn from_str(text: &str) -> Result<Self, FovError> {
        match text {
            "study" => return Ok(Fov::Study),
            "degas" => return Ok(Fov::Degas),
            "unlimited" => return Ok(Fov::Unlimited),
            _ => {}
        }
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        if parts.len() == 1 {
            return Err(FovError::Unknown { found: text.to_string() });
        }
        let [l, r, u, d] = parts[..] else {
            return Err(FovError::Count { found: text.to_string(), count: parts.len() });
        };
        let limit = |name: &'static str, v: &str, max: Real| -> Result<Real, FovError> {
            let x: Real =
                v.parse().map_err(|_| FovError::NotANumber { found: text.to_string(), name, value: v.to_string() })?;
            if FieldOfView::limit_ok(x, max) {
                Ok(x)
            } else {
                Err(FovError::OutOfRange { found: text.to_string(), name, value: x, max })
            }
        };
        Ok(Fov::Custom(FieldOfView {
            left_deg: limit("LEFT", l, FieldOfView::MAX_SIDE_DEG)?,
            right_deg: limit("RIGHT", r, FieldOfView::MAX_SIDE_DEG)?,
            up_deg: limit("UP", u, FieldOfView::MAX_VERTICAL_DEG)?,
            down_deg: limit("DOWN", d, FieldOfView::MAX_VERTICAL_DEG)?,
        }))
    }
}

impl fmt::Display for Fov {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fov::Study => f.write_str("study"),
            Fov::Degas => f.write_str("degas"),
            Fov::Unlimited => f.write_str("unlimited"),
            Fov::Custom(v) => write!(f, "{},{},{},{}", v.left_deg, v.right_deg, v.up_deg, v.down_deg),
        }
    }
}

impl serde::Serialize for Fov {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Fov {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = <std::borrow::Cow<'de, str> as serde::Deserialize>::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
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

    #[test]
    fn presets_and_custom_limits_parse_to_one_type_and_print_back() {
        for text in ["study", "degas", "unlimited", "120,80,15,17", "90.5,0,90,0"] {
            let fov: Fov = text.parse().unwrap();
            assert_eq!(fov.to_string(), text);
        }
        let custom: Fov = "120,80,15,17".parse().unwrap();
        assert_eq!(custom.field_of_view(), Fov::Study.field_of_view());
        assert_eq!(custom.slug(), "120-80-15-17");
        assert_eq!("degas".parse::<Fov>().unwrap().field_of_view(), FieldOfView::DEGAS);
        let e = |t: &str| t.parse::<Fov>().unwrap_err().to_string();
        assert!(e("120,80,15").starts_with("`120,80,15`: 3 values (expected study, degas, unlimited or four"));
        assert!(e("wide").starts_with("`wide` (expected one of study, degas, unlimited or four numbers"));
        assert!(e("120,80,15,x").starts_with("`120,80,15,x`: DOWN \"x\" is not a number"));
        assert!(e("200,80,15,17").starts_with("`200,80,15,17`: LEFT 200 is outside 0–180°"));
        assert!(e("120,80,NaN,17").contains("UP NaN is outside 0–90°"));
    }
}
