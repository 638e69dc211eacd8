//! Horizontal and vertical primitives of avoidance.md §6 (SI units, relative state).

use crate::daa::almost::root2b;
use crate::daa::vect::Vect2;

/// Δ(s, v, D) = D²|v|² − (s × v)², m⁴/s²; ≥ 0 iff the line s + t·v meets the D circle.
pub fn delta(s: Vect2, v: Vect2, d: f64) -> f64 {
    d * d * v.sqv() - s.det(v).powi(2)
}

/// Θ_D(s, v, ε, D): time (s) at which |s + t·v| = D; ε = −1 entry, +1 exit; NaN when none.
pub fn theta_d(s: Vect2, v: Vect2, eps: f64, d: f64) -> f64 {
    root2b(v.sqv(), s.dot(v), s.sqv() - d * d, eps)
}

/// Θ_H(s_z, v_z, ε, H) = (ε·sign(v_z)·H − s_z)/v_z, s (sign(0) = +1).
pub fn theta_h(sz: f64, vz: f64, eps: f64, h: f64) -> f64 {
    let sign = if vz >= 0.0 { 1.0 } else { -1.0 };
    (eps * sign * h - sz) / vz
}

/// Horizontal time of closest approach −s·v/|v|², s (0 when v = 0).
pub fn tcpa(s: Vect2, v: Vect2) -> f64 {
    let a = v.sqv();
    if a == 0.0 { 0.0 } else { -s.dot(v) / a }
}

/// Horizontal distance at closest approach |s + tcpa·v|, m.
pub fn dcpa(s: Vect2, v: Vect2) -> f64 {
    s.linear(v, tcpa(s, v)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_closed_forms() {
        let s = Vect2 { x: 0.0, y: 1000.0 };
        let v = Vect2 { x: 0.0, y: -10.0 };
        assert_eq!(tcpa(s, v), 100.0);
        assert_eq!(dcpa(s, v), 0.0);
        assert!((theta_d(s, v, -1.0, 200.0) - 80.0).abs() < 1e-12);
        assert!((theta_d(s, v, 1.0, 200.0) - 120.0).abs() < 1e-12);
        assert_eq!(delta(s, v, 200.0), 200.0 * 200.0 * 100.0);
        assert_eq!(theta_h(-100.0, 2.0, -1.0, 50.0), 25.0);
    }
}
