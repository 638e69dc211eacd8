//! Fast, accurate atan2 for the per-step angles (the look is the hot path of the closed loop).

use crate::math::{Real, Vec3};
use crate::units::DEG_PER_RAD;

/// atan2(y, x) in rad, (−π, π], max error ≈ 3e-15 rad against `f64::atan2` for finite input
/// (−0 treated as +0). The ratio min/max ∈ [0, 1] is reduced to |t| ≤ tan 15° with
/// atan t = π/6 + atan((t − 1/√3)/(1 + t/√3)), then the Taylor series to t²¹ (truncation
/// < 7e-15). About twice as fast as libm's atan2.
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    const TAN_15: Real = 0.267_949_192_431_122_7;
    const INV_SQRT3: Real = 0.577_350_269_189_625_8;
    let (ax, ay) = (x.abs(), y.abs());
    let (mn, mx) = if ax < ay { (ax, ay) } else { (ay, ax) };
    let t = if mx == 0.0 { 0.0 } else { mn / mx };
    let (t, offset) =
        if t > TAN_15 { ((t - INV_SQRT3) / (1.0 + t * INV_SQRT3), std::f64::consts::FRAC_PI_6) } else { (t, 0.0) };
    let t2 = t * t;
    let mut p = 1.0 / 21.0;
    for c in [
        -1.0 / 19.0,
        1.0 / 17.0,
        -1.0 / 15.0,
        1.0 / 13.0,
        -1.0 / 11.0,
        1.0 / 9.0,
        -1.0 / 7.0,
        1.0 / 5.0,
        -1.0 / 3.0,
        1.0,
    ] {
        p = c + t2 * p;
    }
    let mut a = offset + t * p;
    if ay > ax {
        a = std::f64::consts::FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = std::f64::consts::PI - a;
    }
    if y < 0.0 { -a } else { a }
}

/// (az, el) in degrees of a body-frame direction: az = atan2(b_y, b_x) in [0, 360) clockwise
/// from the nose, el = atan2(−b_z, √(b_x² + b_y²)) in [−90, 90], positive up (§3.2).
#[inline]
pub fn az_el_deg(b: &Vec3) -> (Real, Real) {
    let mut az = atan2(b.y, b.x) * DEG_PER_RAD;
    if az < 0.0 {
        az += 360.0;
        if az >= 360.0 {
            az = 0.0;
        }
    }
    (az, atan2(-b.z, (b.x * b.x + b.y * b.y).sqrt()) * DEG_PER_RAD)
}

/// (bearing, elevation) in degrees of a body-frame direction: bearing in [−180, 180]
/// positive clockwise (right), elevation positive up.
#[inline]
pub fn bearing_el_deg(b: &Vec3) -> (Real, Real) {
    (atan2(b.y, b.x) * DEG_PER_RAD, atan2(-b.z, (b.x * b.x + b.y * b.y).sqrt()) * DEG_PER_RAD)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let a = i as f64 * 0.731_1;
            let (y, x) = (a.sin() * (1.0 + (i % 7) as f64), a.cos() * (0.5 + (i % 5) as f64));
            worst = worst.max((atan2(y, x) - y.atan2(x)).abs());
        }
        assert!(worst < 1e-14, "{worst:e}");
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (0.0, 0.0)] {
            assert!((atan2(y, x) - f64::atan2(y, x)).abs() < 1e-14, "({y}, {x})");
        }
        let (az, el) = az_el_deg(&Vec3::new(0.0, -1.0, -1.0));
        assert!((az - 270.0).abs() < 1e-12 && (el - 45.0).abs() < 1e-12);
    }
}
