//! Azimuth/elevation forms of a body-frame direction with the branch-free atan2 (the look is the
//! hot path of the closed loop).

use crate::math::{Real, Vec3, fast_trig};
use crate::units::DEG_PER_RAD;

/// atan2(y, x) in rad, (−π, π]: [`crate::math::fast_trig::atan2`] (≤ 2 ulp from libm for
/// finite input, exact at the quadrant boundaries and diagonals).
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    fast_trig::atan2(y, x)
}

/// (az, el) in degrees of a body-frame direction: az = atan2(b_y, b_x) in [0, 360) clockwise
/// from the nose, el = atan2(−b_z, √(b_x² + b_y²)) in [−90, 90], positive up (§3.2).
#[inline]
pub fn az_el_deg(b: &Vec3) -> (Real, Real) {
    (az_of_bearing(atan2(b.y, b.x) * DEG_PER_RAD), atan2(-b.z, (b.x * b.x + b.y * b.y).sqrt()) * DEG_PER_RAD)
}

/// A bearing in degrees, [−180, 180], as an azimuth in [0, 360): negative bearings + 360, and
/// a tiny negative bearing that rounds to 360 maps to 0 (branch-free selects).
#[inline(always)]
pub fn az_of_bearing(bearing_deg: Real) -> Real {
    let az = bearing_deg + 360.0 * Real::from(u8::from(bearing_deg < 0.0));
    az * Real::from(u8::from(az < 360.0))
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
        assert!(worst < 1e-15, "{worst:e}");
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (0.0, 0.0)] {
            assert_eq!(atan2(y, x), f64::atan2(y, x), "({y}, {x})");
        }
        let (az, el) = az_el_deg(&Vec3::new(0.0, -1.0, -1.0));
        assert!((az - 270.0).abs() < 1e-12 && (el - 45.0).abs() < 1e-12);
        assert_eq!(az_of_bearing(-1e-15), 0.0);
        assert_eq!(az_of_bearing(-90.0), 270.0);
        assert_eq!(az_of_bearing(180.0), 180.0);
    }
}
