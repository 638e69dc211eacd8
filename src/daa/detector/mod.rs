//! Conflict detectors (avoidance.md §6.1): well-clear volumes WCV_TAUMOD, WCV_TCPA, WCV_TEP
//! (horizontal part) combined with the vertical WCV_TCOA volume, and the CD3D cylinder.
//!
//! All functions take the relative state `s = s_own − s_int`, `v = v_own − v_int` in SI
//! (m, m/s; x East, y North, z up) and times in s.

mod cd3d;
mod primitives;
mod taumod;
mod tcoa;
mod tcpa;
mod tep;

pub use primitives::{dcpa, delta, tcpa, theta_d, theta_h};
pub use taumod::taumod;

use super::almost::almost_equals;
use super::vect::Vect3;

/// Well-clear thresholds of a WCV detector (a DAIDALUS `WCVTable`), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WcvTable {
    /// Horizontal distance threshold DTHR, m.
    pub dthr_m: f64,
    /// Vertical distance threshold ZTHR, m.
    pub zthr_m: f64,
    /// Horizontal time threshold TTHR, s.
    pub tthr_s: f64,
    /// Vertical time threshold TCOA, s.
    pub tcoa_s: f64,
}

/// Which horizontal time variable a WCV detector uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WcvKind {
    /// Modified tau τmod = (DTHR² − |s|²)/(s·v) (WCV_TAUMOD).
    Taumod,
    /// Time to horizontal closest approach (WCV_TCPA).
    Tcpa,
    /// Time to entry into the DTHR circle (WCV_TEP).
    Tep,
}

/// A conflict detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Detector {
    /// A well-clear volume of the given kind.
    Wcv(WcvKind, WcvTable),
    /// A cylinder of radius `d_m` and half-height `h_m` (CD3D / CDCylinder).
    Cylinder {
        /// Radius, m.
        d_m: f64,
        /// Half-height, m.
        h_m: f64,
    },
}

/// A loss interval `[time_in, time_out]` (s); empty is `(+∞, −∞)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConflictData {
    /// Time of entry, s.
    pub time_in: f64,
    /// Time of exit, s.
    pub time_out: f64,
}

impl ConflictData {
    /// No loss.
    pub const EMPTY: Self = Self { time_in: f64::INFINITY, time_out: f64::NEG_INFINITY };

    /// A loss exists: `time_in < time_out` and not almost equal.
    pub fn conflict(&self) -> bool {
        self.time_in < self.time_out && !almost_equals(self.time_in, self.time_out)
    }

    /// A loss that starts now or before `t_s`.
    pub fn conflict_before(&self, t_s: f64) -> bool {
        self.conflict() && (self.time_in == 0.0 || self.time_in < t_s)
    }

    fn from_interval(lo: f64, hi: f64) -> Self {
        if lo > hi { Self::EMPTY } else { Self { time_in: lo, time_out: hi } }
    }
}

impl Detector {
    /// True when the relative state violates the volume now.
    pub fn violation(&self, s: Vect3, v: Vect3) -> bool {
        match self {
            Detector::Wcv(kind, t) => horizontal_wcv(*kind, t, s, v) && tcoa::vertical_wcv(t, s.z, v.z),
            Detector::Cylinder { d_m, h_m } => cd3d::violation(*d_m, *h_m, s, v),
        }
    }

    /// Loss interval within `[b_s, t_s]` of the linear relative trajectory (§6.1).
    pub fn conflict_detection(&self, s: Vect3, v: Vect3, b_s: f64, t_s: f64) -> ConflictData {
        match self {
            Detector::Wcv(kind, t) => wcv_interval(*kind, t, s, v, b_s, t_s),
            Detector::Cylinder { d_m, h_m } => {
                let (lo, hi) = cd3d::interval(*d_m, *h_m, s, v, b_s, t_s);
                ConflictData::from_interval(lo, hi)
            }
        }
    }

    /// False only when no state with this horizontal relative motion can lose separation in
    /// `[0, t_s]` whatever the vertical motion (a sound filter for altitude and vertical-speed
    /// maneuvers, which keep the horizontal path).
    pub fn horizontal_loss_possible(&self, s: Vect3, v: Vect3, t_s: f64) -> bool {
        match self {
            Detector::Wcv(kind, t) => {
                let (lo, hi) = horizontal_interval(*kind, t, t_s, s, v);
                lo <= hi
            }
            Detector::Cylinder { d_m, .. } => {
                let flat = Vect3::new(s.x, s.y, 0.0);
                let (lo, hi) = cd3d::interval(*d_m, 1.0, flat, Vect3::new(v.x, v.y, 0.0), 0.0, t_s);
                lo <= hi
            }
        }
    }

    /// False only when no state with this vertical relative motion can lose separation in
    /// `[0, t_s]` whatever the horizontal motion (a sound filter for direction and speed
    /// maneuvers, which keep the vertical path).
    pub fn vertical_loss_possible(&self, s: Vect3, v: Vect3, t_s: f64) -> bool {
        match self {
            Detector::Wcv(_, t) => {
                let (lo, hi) = tcoa::vertical_interval(t, 0.0, t_s, s.z, v.z);
                lo <= hi
            }
            Detector::Cylinder { h_m, .. } => {
                let (lo, hi) =
                    cd3d::interval(1.0, *h_m, Vect3::new(0.0, 0.0, s.z), Vect3::new(0.0, 0.0, v.z), 0.0, t_s);
                lo <= hi
            }
        }
    }

    /// True when a loss occurs within `[b_s, t_s]`; when `b_s ≈ t_s` the violation at `b_s`.
    pub fn conflict(&self, s: Vect3, v: Vect3, b_s: f64, t_s: f64) -> bool {
        if almost_equals(b_s, t_s) {
            return self.violation(s.linear(v, b_s), v);
        }
        self.conflict_detection(s, v, b_s, t_s).conflict()
    }
}

fn horizontal_wcv(kind: WcvKind, t: &WcvTable, s: Vect3, v: Vect3) -> bool {
    match kind {
        WcvKind::Taumod => taumod::horizontal_wcv(t, s.h(), v.h()),
        WcvKind::Tcpa => tcpa::horizontal_wcv(t, s.h(), v.h()),
        WcvKind::Tep => tep::horizontal_wcv(t, s.h(), v.h()),
    }
}

fn horizontal_interval(kind: WcvKind, t: &WcvTable, dur: f64, s: Vect3, v: Vect3) -> (f64, f64) {
    match kind {
        WcvKind::Taumod => taumod::horizontal_interval(t, dur, s.h(), v.h()),
        WcvKind::Tcpa => tcpa::horizontal_interval(t, dur, s.h(), v.h()),
        WcvKind::Tep => tep::horizontal_interval(t, dur, s.h(), v.h()),
    }
}

/// 3-D combination (WCV_tvar): vertical interval first, then the horizontal interval of the
/// state at its start, shifted back (§6.1).
fn wcv_interval(kind: WcvKind, t: &WcvTable, s: Vect3, v: Vect3, b: f64, tt: f64) -> ConflictData {
    let (tl, tu) = tcoa::vertical_interval(t, b, tt, s.z, v.z);
    if tl > tu {
        return ConflictData::EMPTY;
    }
    let step = s.linear(v, tl);
    if almost_equals(tl, tu) {
        return if horizontal_wcv(kind, t, step, v) {
            ConflictData { time_in: tl, time_out: tu }
        } else {
            ConflictData::EMPTY
        };
    }
    let (hl, hu) = horizontal_interval(kind, t, tu - tl, step, v);
    if hl > hu {
        return ConflictData::EMPTY;
    }
    ConflictData { time_in: hl + tl, time_out: hu + tl }
}
