//! WCV_TAUMOD horizontal volume (avoidance.md §6.1): τmod = (DTHR² − |s|²)/(s·v).

use super::WcvTable;
use super::primitives::{dcpa, delta, theta_d};
use crate::daa::almost::almost_equals;
use crate::daa::vect::Vect2;

/// τmod in s for s·v < 0, else −1 (raw: negative inside DTHR).
pub fn taumod(dthr: f64, s: Vect2, v: Vect2) -> f64 {
    let sdotv = s.dot(v);
    if sdotv < 0.0 { (dthr * dthr - s.sqv()) / sdotv } else { -1.0 }
}

/// Horizontal predicate: |s| ≤ DTHR, or dcpa ≤ DTHR and 0 ≤ τmod ≤ TTHR.
pub fn horizontal_wcv(t: &WcvTable, s: Vect2, v: Vect2) -> bool {
    if s.norm() <= t.dthr_m {
        return true;
    }
    if dcpa(s, v) <= t.dthr_m {
        let tv = taumod(t.dthr_m, s, v);
        return 0.0 <= tv && tv <= t.tthr_s;
    }
    false
}

/// Horizontal loss interval over `[0, tt]`; `lo > hi` when empty.
pub fn horizontal_interval(t: &WcvTable, tt: f64, s: Vect2, v: Vect2) -> (f64, f64) {
    let sqs = s.sqv();
    let sqd = t.dthr_m * t.dthr_m;
    let a = v.sqv();
    if almost_equals(a, 0.0) && sqs <= sqd {
        return (0.0, tt);
    }
    if sqs <= sqd {
        return (0.0, tt.min(theta_d(s, v, 1.0, t.dthr_m)));
    }
    let sdotv = s.dot(v);
    let b = 2.0 * sdotv + t.tthr_s * a;
    let c = sqs + t.tthr_s * sdotv - sqd;
    let disc = b * b - 4.0 * a * c;
    if sdotv >= 0.0 || disc < 0.0 {
        return (tt, 0.0);
    }
    let tin = (-b - disc.sqrt()) / (2.0 * a);
    if delta(s, v, t.dthr_m) >= 0.0 && tin <= tt {
        (tin.max(0.0), tt.min(theta_d(s, v, 1.0, t.dthr_m)))
    } else {
        (tt, 0.0)
    }
}
