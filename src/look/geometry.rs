//! The geometry of one look: range, closure, the viewer direction in the target's body frame
//! (for the area lookup) and the target's bearing/elevation in the observer's body frame (for
//! the field of view and the scan). Spec `visual-acquisition.md` §1.3, §3.2.

use super::Pose;
use super::angles::{az_el_deg, az_of_bearing, bearing_el_deg};
use crate::math::Real;

/// What an observer sees of a target at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Look {
    /// Slant (3-D) range between the aircraft, ft.
    pub range_ft: Real,
    /// Closure rate −dr/dt, ft/s (positive when closing; 0 at zero range).
    pub closure_ftps: Real,
    /// Azimuth of the observer in the **target's** body frame, deg in [0, 360): `atan2(b_y,
    /// b_x)` of ℓ = p_obs − p_tgt rotated into the target body frame, clockwise from the nose
    /// toward the right wing. The table lookup azimuth.
    pub view_az_deg: Real,
    /// Elevation of the observer in the target's body frame, deg in [−90, 90], positive when
    /// the observer is above the target's wing plane (sees its top). The table lookup
    /// elevation.
    pub view_el_deg: Real,
    /// Bearing of the target in the **observer's** body frame, deg in [−180, 180], positive
    /// clockwise from the nose (right). The FOV and scan bearing.
    pub bearing_deg: Real,
    /// Elevation of the target in the observer's body frame, deg in [−90, 90], positive up
    /// (above the observer's wing plane).
    pub elevation_deg: Real,
}

impl Look {
    /// The look from `observer` at `target`.
    ///
    /// ℓ = p_obs − p_tgt (NED ft); b_tgt = C_tgt·ℓ and b_obs = −C_obs·ℓ with C the NED → body
    /// rotations (three plane rotations each, [`Pose::to_body`]); az/el = atan2 forms of §3.2.
    /// At zero range all angles are 0.
    #[inline]
    pub fn between(observer: &Pose, target: &Pose) -> Self {
        let d = target.pos_ned_ft() - observer.pos_ned_ft(); // observer → target
        let r2 = d.norm_squared();
        let range_ft = r2.sqrt();
        let b_t = target.to_body(&(-d));
        let b_o = observer.to_body(&d);
        let closure_ftps =
            if range_ft > 0.0 { -d.dot(&(target.vel_ned_ftps() - observer.vel_ned_ftps())) / range_ft } else { 0.0 };
        let (view_az_deg, view_el_deg) = az_el_deg(&b_t);
        let (bearing_deg, elevation_deg) = bearing_el_deg(&b_o);
        Self { range_ft, closure_ftps, view_az_deg, view_el_deg, bearing_deg, elevation_deg }
    }

    /// Both looks of a pair at once: (`a` watching `b`, `b` watching `a`).
    ///
    /// The direction of `b` in `a`'s body frame is both `a`'s bearing/elevation of `b` and
    /// the view direction for the lookup of `a`'s table, so two rotations and two angle pairs
    /// serve both observers (half the work of two [`Look::between`] calls; same numbers).
    #[inline]
    pub fn pair(a: &Pose, b: &Pose) -> (Self, Self) {
        let d = b.pos_ned_ft() - a.pos_ned_ft(); // a → b
        let range_ft = d.norm_squared().sqrt();
        let in_a = a.to_body(&d); // b seen from a
        let in_b = b.to_body(&(-d)); // a seen from b
        let closure_ftps = if range_ft > 0.0 { -d.dot(&(b.vel_ned_ftps() - a.vel_ned_ftps())) / range_ft } else { 0.0 };
        let (bearing_a, el_a) = bearing_el_deg(&in_a);
        let (bearing_b, el_b) = bearing_el_deg(&in_b);
        let az = az_of_bearing;
        (
            Self {
                range_ft,
                closure_ftps,
                view_az_deg: az(bearing_b),
                view_el_deg: el_b,
                bearing_deg: bearing_a,
                elevation_deg: el_a,
            },
            Self {
                range_ft,
                closure_ftps,
                view_az_deg: az(bearing_a),
                view_el_deg: el_a,
                bearing_deg: bearing_b,
                elevation_deg: el_b,
            },
        )
    }

    /// A straight head-on look at range `range_ft` closing at `closure_ftps`: both aircraft
    /// level and nose to nose (view (0, 0), bearing 0, elevation 0).
    pub fn head_on(range_ft: Real, closure_ftps: Real) -> Self {
        Self { range_ft, closure_ftps, ..Self::default() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Attitude, Vec3};

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    #[test]
    fn spec_3_2_view_angles() {
        // Target heading 90° level at the origin; observer 6076 ft north, 1000 ft above.
        let tgt = Pose::at(Vec3::zeros(), Attitude::new(deg(90.0), 0.0, 0.0)).unwrap();
        let obs = Pose::at(Vec3::new(6076.0, 0.0, -1000.0), Attitude::default()).unwrap();
        let l = Look::between(&obs, &tgt);
        assert!((l.view_az_deg - 270.0).abs() < 1e-8);
        assert!((l.view_el_deg - 9.346).abs() < 5e-4, "{}", l.view_el_deg);
        // Observer heading north sees the target dead astern and below.
        assert!((l.bearing_deg.abs() - 180.0).abs() < 1e-8);
        assert!((l.elevation_deg + 9.346).abs() < 5e-4);
        assert!((l.range_ft - (6076f64.powi(2) + 1e6).sqrt()).abs() < 1e-8);
        // Same, target rolled +30° (right wing down): the viewer on the left is now below.
        let tgt = Pose::at(Vec3::zeros(), Attitude::new(deg(90.0), 0.0, deg(30.0))).unwrap();
        let l = Look::between(&obs, &tgt);
        assert!((l.view_az_deg - 270.0).abs() < 1e-8);
        assert!((l.view_el_deg + 20.654).abs() < 5e-4, "{}", l.view_el_deg);
        // ℓ = (3000, 3000, −2000) ft; target ψ 45°, θ 5°, φ −20°.
        let tgt = Pose::at(Vec3::zeros(), Attitude::new(deg(45.0), deg(5.0), deg(-20.0))).unwrap();
        let obs = Pose::at(Vec3::new(3000.0, 3000.0, -2000.0), Attitude::default()).unwrap();
        let l = Look::between(&obs, &tgt);
        assert!((l.view_az_deg - 7.187).abs() < 5e-4, "{}", l.view_az_deg);
        assert!((l.view_el_deg - 18.970).abs() < 5e-4, "{}", l.view_el_deg);
        // Pitched target, viewer to the east: side view.
        let tgt = Pose::at(Vec3::zeros(), Attitude::new(0.0, deg(10.0), 0.0)).unwrap();
        let obs = Pose::at(Vec3::new(0.0, 6076.0, 0.0), Attitude::default()).unwrap();
        let l = Look::between(&obs, &tgt);
        assert!((l.view_az_deg - 90.0).abs() < 1e-8 && l.view_el_deg.abs() < 1e-8);
        assert!((l.bearing_deg + 90.0).abs() < 1e-8);
    }

    #[test]
    fn pair_equals_two_single_looks() {
        let a = Pose::ned(Vec3::new(10.0, -300.0, -900.0), Vec3::new(200.0, 10.0, 1.0), Attitude::new(0.3, 0.1, -0.4))
            .unwrap();
        let b = Pose::ned(
            Vec3::new(5000.0, 2000.0, -1500.0),
            Vec3::new(-150.0, 30.0, -2.0),
            Attitude::new(-2.0, -0.05, 0.6),
        )
        .unwrap();
        let (ab, ba) = Look::pair(&a, &b);
        for (got, want) in [(ab, Look::between(&a, &b)), (ba, Look::between(&b, &a))] {
            for (x, y) in [
                (got.range_ft, want.range_ft),
                (got.closure_ftps, want.closure_ftps),
                (got.view_az_deg, want.view_az_deg),
                (got.view_el_deg, want.view_el_deg),
                (got.bearing_deg, want.bearing_deg),
                (got.elevation_deg, want.elevation_deg),
            ] {
                assert_eq!(x, y, "{got:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn closure_and_bearing_in_observer_frame() {
        // Observer heading east, banked; target 1 nmi ahead closing head-on at 300 ft/s.
        let obs = Pose::ned(Vec3::zeros(), Vec3::new(0.0, 200.0, 0.0), Attitude::new(deg(90.0), 0.0, 0.0)).unwrap();
        let tgt =
            Pose::ned(Vec3::new(0.0, 6076.0, 0.0), Vec3::new(0.0, -100.0, 0.0), Attitude::new(deg(270.0), 0.0, 0.0))
                .unwrap();
        let l = Look::between(&obs, &tgt);
        assert!(l.bearing_deg.abs() < 1e-8 && l.elevation_deg.abs() < 1e-8);
        assert!((l.closure_ftps - 300.0).abs() < 1e-8);
        assert!(l.view_az_deg.abs() < 1e-8 || (l.view_az_deg - 360.0).abs() < 1e-8);
        // Target 30° right, 10° up in the observer frame.
        let obs = Pose::at(Vec3::zeros(), Attitude::new(deg(90.0), 0.0, 0.0)).unwrap();
        let dir = Vec3::new(-deg(30.0).sin() * deg(10.0).cos(), deg(30.0).cos() * deg(10.0).cos(), -deg(10.0).sin());
        let tgt = Pose::at(dir * 5000.0, Attitude::default()).unwrap();
        let l = Look::between(&obs, &tgt);
        assert!((l.bearing_deg - 30.0).abs() < 1e-8, "{}", l.bearing_deg);
        assert!((l.elevation_deg - 10.0).abs() < 1e-8);
        let zero = Look::between(&obs, &obs);
        assert_eq!(Look::pair(&obs, &obs).0, zero);
        assert_eq!((zero.range_ft, zero.closure_ftps), (0.0, 0.0));
    }
}
