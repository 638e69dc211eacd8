//! WCV_TCPA horizontal volume (avoidance.md §6.1): the time variable is tcpa.

use super::WcvTable;
use super::primitives::{dcpa, delta, tcpa, theta_d};
use crate::daa::vect::Vect2;

/// Horizontal predicate: |s| ≤ DTHR, or dcpa ≤ DTHR and 0 ≤ tcpa ≤ TTHR.
pub fn horizontal_wcv(t: &WcvTable, s: Vect2, v: Vect2) -> bool {
    if s.norm() <= t.dthr_m {
        return true;
    }
    if dcpa(s, v) <= t.dthr_m {
        let tv = tcpa(s, v);
        return 0.0 <= tv && tv <= t.tthr_s;
    }
    false
}

/// Horizontal loss interval over `[0, tt]`; `lo > hi` when empty.
pub fn horizontal_interval(t: &WcvTable, tt: f64, s: Vect2, v: Vect2) -> (f64, f64) {
    let d = t.dthr_m;
    if s.sqv() <= d * d {
        return (0.0, tt.min(theta_d(s, v, 1.0, d)));
    }
    if s.dot(v) > 0.0 || dcpa(s, v) > d {
        return (tt, 0.0);
    }
    let tc = tcpa(s, v);
    if delta(s, v, d) < 0.0 {
        ((tc - t.tthr_s).max(0.0), tt.min(tc))
    } else {
        let tin = theta_d(s, v, -1.0, d).min(tc - t.tthr_s).max(0.0);
        (tin, tt.min(theta_d(s, v, 1.0, d)))
    }
}
