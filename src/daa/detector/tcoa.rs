//! Vertical well-clear volume WCV_TCOA (avoidance.md §6.1), used by every WCV detector.

use super::WcvTable;
use super::primitives::theta_h;
use crate::daa::almost::almost_equals;

/// Vertical predicate: |s_z| ≤ ZTHR, or closing with time to co-altitude −s_z/v_z ≤ TCOA.
pub fn vertical_wcv(t: &WcvTable, sz: f64, vz: f64) -> bool {
    sz.abs() <= t.zthr_m || (vz != 0.0 && sz * vz <= 0.0 && -sz / vz <= t.tcoa_s)
}

/// Vertical loss interval within `[b, tt]` (s); `lo > hi` when empty.
pub fn vertical_interval(t: &WcvTable, b: f64, tt: f64, sz: f64, vz: f64) -> (f64, f64) {
    if almost_equals(vz, 0.0) {
        return if sz.abs() <= t.zthr_m { (b, tt) } else { (tt, b) };
    }
    let act_h = t.zthr_m.max(vz.abs() * t.tcoa_s);
    let tentry = theta_h(sz, vz, -1.0, act_h);
    let texit = theta_h(sz, vz, 1.0, t.zthr_m);
    if tt < tentry || texit < b {
        return (tt, b);
    }
    (b.max(tentry), tt.min(texit))
}
