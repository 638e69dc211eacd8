//! WCV_TEP horizontal volume (avoidance.md §6.1): the time variable is the time of entry
//! into the DTHR circle.

use super::WcvTable;
use super::primitives::{delta, theta_d};
use crate::daa::vect::Vect2;

/// Time of entry Θ_D(−1) when closing and Δ ≥ 0, else −1 (s).
pub fn tep(d: f64, s: Vect2, v: Vect2) -> f64 {
    if s.dot(v) < 0.0 && delta(s, v, d) >= 0.0 { theta_d(s, v, -1.0, d) } else { -1.0 }
}

/// Horizontal predicate: |s| ≤ DTHR, or 0 ≤ tep ≤ TTHR.
pub fn horizontal_wcv(t: &WcvTable, s: Vect2, v: Vect2) -> bool {
    if s.norm() <= t.dthr_m {
        return true;
    }
    let tv = tep(t.dthr_m, s, v);
    0.0 <= tv && tv <= t.tthr_s
}

/// Horizontal loss interval over `[0, tt]`; `lo > hi` when empty.
pub fn horizontal_interval(t: &WcvTable, tt: f64, s: Vect2, v: Vect2) -> (f64, f64) {
    let d = t.dthr_m;
    if s.sqv() <= d * d {
        return (0.0, tt.min(theta_d(s, v, 1.0, d)));
    }
    let te = tep(d, s, v);
    if te < 0.0 {
        return (tt, 0.0);
    }
    ((te - t.tthr_s).max(0.0), tt.min(theta_d(s, v, 1.0, d)))
}
