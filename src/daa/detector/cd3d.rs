//! CD3D / CDCylinder (avoidance.md §6.1): a cylinder of radius D and half-height H.

use super::primitives::{delta, theta_d, theta_h};
use crate::daa::almost::almost_equals;
use crate::daa::vect::Vect3;

/// Inside the cylinder now (strict).
pub fn violation(d: f64, h: f64, s: Vect3, _v: Vect3) -> bool {
    s.h().sqv() < d * d && s.z.abs() < h
}

/// Loss interval [max(Θ_D(−1), Θ_H(−1)), min(Θ_D(+1), Θ_H(+1))] ∩ [b, t]; `lo > hi` if empty.
pub fn interval(d: f64, h: f64, s: Vect3, v: Vect3, b: f64, t: f64) -> (f64, f64) {
    clip(span(d, h, s, v), b, t)
}

/// The unclipped loss interval of the line (max(Θ_D(−1), Θ_H(−1)), min(Θ_D(+1), Θ_H(+1))),
/// independent of the window; `None` when the line never enters the cylinder.
fn span(d: f64, h: f64, s: Vect3, v: Vect3) -> Option<(f64, f64)> {
    let (sh, vh) = (s.h(), v.h());
    let vz_zero = almost_equals(v.z, 0.0);
    let (hin, hout) = if almost_equals(vh.x, 0.0) && almost_equals(vh.y, 0.0) {
        if sh.sqv() < d * d { (f64::NEG_INFINITY, f64::INFINITY) } else { return None }
    } else if delta(sh, vh, d) > 0.0 {
        (theta_d(sh, vh, -1.0, d), theta_d(sh, vh, 1.0, d))
    } else {
        return None;
    };
    let (zin, zout) = if vz_zero {
        if s.z.abs() < h { (f64::NEG_INFINITY, f64::INFINITY) } else { return None }
    } else {
        (theta_h(s.z, v.z, -1.0, h), theta_h(s.z, v.z, 1.0, h))
    };
    Some((hin.max(zin), hout.min(zout)))
}

/// [`span`] clipped to the window [b, t] as [`interval`] returns it.
fn clip(span: Option<(f64, f64)>, b: f64, t: f64) -> (f64, f64) {
    let Some((lo, hi)) = span else { return (t, b) };
    let lo = lo.max(b);
    let hi = hi.min(t);
    if lo > hi { (t, b) } else { (lo, hi) }
}
