//! Fast, accurate atan2 for the per-step angles (the look is the hot path of the closed loop).

use crate::math::{Real, Vec3};
use crate::units::DEG_PER_RAD;

/// Coefficients c_k of atan t ≈ t·Σ c_k t^{2k} on [0, 1], fitted for minimal maximum error
/// (|error| ≤ 2.3e-11 rad).
const ATAN_COEFFS: [Real; 12] = [
    0.999_999_999_430_218,
    -0.333_333_270_406_666_5,
    0.199_997_935_383_431_47,
    -0.142_825_513_687_298_23,
    0.110_836_709_440_477_67,
    -0.089_411_177_435_647_89,
    0.071_430_726_772_492_24,
    -0.052_514_521_042_010_924,
    0.032_232_523_629_784_92,
    -0.014_721_183_944_867_905,
    0.004_293_632_647_028_154,
    -0.000_587_697_411_603_116_9,
];

/// atan2(y, x) in rad, (−π, π], max error 2.3e-11 rad (1.3e-9°) against `f64::atan2` for
/// finite input (−0 treated as +0). atan of min/max ∈ [0, 1] by a degree-23 odd polynomial
/// evaluated in Estrin form (short dependency chains), then octant symmetry. About twice as
/// fast as libm's atan2; the error is far below anything the 15° area grid or the FOV limits
/// resolve.
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    let (ax, ay) = (x.abs(), y.abs());
    let (mn, mx) = if ax < ay { (ax, ay) } else { (ay, ax) };
    let t = if mx == 0.0 { 0.0 } else { mn / mx };
    let c = &ATAN_COEFFS;
    let x1 = t * t;
    let x2 = x1 * x1;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let q0 = (c[0] + c[1] * x1) + (c[2] + c[3] * x1) * x2;
    let q1 = (c[4] + c[5] * x1) + (c[6] + c[7] * x1) * x2;
    let q2 = (c[8] + c[9] * x1) + (c[10] + c[11] * x1) * x2;
    let mut a = t * ((q0 + q1 * x4) + q2 * x8);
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
        assert!(worst < 2.5e-11, "{worst:e}");
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (0.0, 0.0)] {
            assert!((atan2(y, x) - f64::atan2(y, x)).abs() < 2.5e-11, "({y}, {x})");
        }
        let (az, el) = az_el_deg(&Vec3::new(0.0, -1.0, -1.0));
        assert!((az - 270.0).abs() < 2e-9 && (el - 45.0).abs() < 2e-9);
    }
}
