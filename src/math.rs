//! Linear algebra and attitude conventions: the only file that names the math crate.
//!
//! Frames (spec `visual-acquisition.md` §3.2, `avoidance.md` §4):
//! * **NED**: x north, y east, z down, positions in ft.
//! * **body**: x toward the nose, y toward the right wing, z down (through the floor).
//! * Attitude is the 3-2-1 Euler sequence heading ψ, pitch θ, bank φ, all in rad;
//!   `b = R1(φ)·R2(θ)·R3(ψ)·v_ned`.
//! * DEGAS states are ENU-like `(n_ft, e_ft, h_ft)` with h up: NED = (n, e, −h).
//!
//! [`fast_trig`] holds the branch-free `sin_cos`/`atan2` of the per-step geometry, `lanes`
//! (crate-internal) the bit-identical lane (batched) sin/cos and rotation of the closed loop's
//! looks, [`dispatch`] the run-time choice of their instruction set (portable, AVX2, AVX-512;
//! the only module with `unsafe`).

pub mod dispatch;
pub mod fast_trig;
pub(crate) mod lanes;

/// Scalar type of the whole simulator.
pub type Real = f64;
/// 3-vector in ft, ft/s or unitless, frame given by the variable name (`_ned`, `_body`).
pub type Vec3 = nalgebra::Vector3<Real>;
/// 3×3 matrix (direction-cosine matrices).
pub type Mat3 = nalgebra::Matrix3<Real>;

/// Aircraft attitude as 3-2-1 Euler angles, rad.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Attitude {
    /// Heading ψ, rad, clockwise from north.
    pub psi_rad: Real,
    /// Pitch θ, rad, nose up positive.
    pub theta_rad: Real,
    /// Bank φ, rad, right wing down positive.
    pub phi_rad: Real,
}

impl Attitude {
    /// Attitude from heading, pitch and bank in rad.
    pub const fn new(psi_rad: Real, theta_rad: Real, phi_rad: Real) -> Self {
        Self { psi_rad, theta_rad, phi_rad }
    }

    /// Sines and cosines of ψ, θ, φ ([`fast_trig::sin_cos`], ≤ 2e-16 from libm).
    #[inline]
    pub fn trig(&self) -> AttitudeTrig {
        let (sps, cps) = fast_trig::sin_cos(self.psi_rad);
        let (sth, cth) = fast_trig::sin_cos(self.theta_rad);
        let (sph, cph) = fast_trig::sin_cos(self.phi_rad);
        AttitudeTrig { sps, cps, sth, cth, sph, cph }
    }

    /// Direction-cosine matrix NED → body, `R1(φ)·R2(θ)·R3(ψ)`.
    #[inline]
    pub fn ned_to_body(&self) -> Mat3 {
        self.trig().matrix()
    }

    /// Direction-cosine matrix body → NED (transpose of [`Attitude::ned_to_body`]).
    pub fn body_to_ned(&self) -> Mat3 {
        self.ned_to_body().transpose()
    }
}

/// The sines and cosines of an [`Attitude`] (sψ, cψ, sθ, cθ, sφ, cφ): what rotating vectors
/// needs, without building the matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeTrig {
    sps: Real,
    cps: Real,
    sth: Real,
    cth: Real,
    sph: Real,
    cph: Real,
}

impl AttitudeTrig {
    /// `R1(φ)·R2(θ)·R3(ψ)·v` as three plane rotations (12 multiplications; the same vector as
    /// the matrix product up to rounding). Use it when each attitude rotates one vector.
    #[inline]
    pub fn ned_to_body(&self, v: &Vec3) -> Vec3 {
        let x1 = self.cps * v.x + self.sps * v.y;
        let y1 = self.cps * v.y - self.sps * v.x;
        let x2 = self.cth * x1 - self.sth * v.z;
        let z2 = self.sth * x1 + self.cth * v.z;
        Vec3::new(x2, self.cph * y1 + self.sph * z2, self.cph * z2 - self.sph * y1)
    }

    /// The direction-cosine matrix NED → body.
    #[inline]
    pub fn matrix(&self) -> Mat3 {
        let AttitudeTrig { sps, cps, sth, cth, sph, cph } = *self;
        Mat3::new(
            cth * cps,
            cth * sps,
            -sth,
            sph * sth * cps - cph * sps,
            sph * sth * sps + cph * cps,
            sph * cth,
            cph * sth * cps + sph * sps,
            cph * sth * sps - sph * cps,
            cph * cth,
        )
    }
}

/// Converts a DEGAS ENU-style position `(n_ft, e_ft, h_ft)` (h up) to NED ft.
pub fn ned_from_neh(n_ft: Real, e_ft: Real, h_ft: Real) -> Vec3 {
    Vec3::new(n_ft, e_ft, -h_ft)
}

/// Azimuth and elevation of a direction given in a body frame, degrees (libm `atan2`; the
/// offline tools use this one, the per-step geometry uses `look::angles`).
///
/// `az = atan2(b_y, b_x)` in [0, 360), clockwise from the nose toward the right wing;
/// `el = atan2(−b_z, √(b_x² + b_y²))` in [−90, 90], positive above the wing plane.
pub fn az_el_deg(b: &Vec3) -> (Real, Real) {
    let az = wrap_deg_360(b.y.atan2(b.x).to_degrees());
    let el = (-b.z).atan2(b.x.hypot(b.y)).to_degrees();
    (az, el)
}

/// Wraps an angle in degrees into [0, 360).
pub fn wrap_deg_360(a_deg: Real) -> Real {
    let w = a_deg.rem_euclid(360.0);
    // rem_euclid can round up to exactly 360 for tiny negative inputs.
    if w >= 360.0 { 0.0 } else { w }
}

/// Wraps an angle in degrees into (−180, 180].
pub fn wrap_deg_180(a_deg: Real) -> Real {
    let w = wrap_deg_360(a_deg);
    if w > 180.0 { w - 360.0 } else { w }
}

/// Wraps an angle in rad into [0, 2π).
pub fn wrap_rad_2pi(a_rad: Real) -> Real {
    let tau = std::f64::consts::TAU;
    let w = a_rad.rem_euclid(tau);
    if w >= tau { 0.0 } else { w }
}

/// Wraps an angle in rad into (−π, π].
pub fn wrap_rad_pi(a_rad: Real) -> Real {
    let w = wrap_rad_2pi(a_rad);
    if w > std::f64::consts::PI { w - std::f64::consts::TAU } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_3_2_body_frame_vector() {
        // visual-acquisition.md §3.2: ℓ = (3000, 3000, −2000) ft, target ψ 45°, θ 5°, φ −20°.
        let att = Attitude::new(45f64.to_radians(), 5f64.to_radians(), (-20f64).to_radians());
        let b = att.ned_to_body() * Vec3::new(3000.0, 3000.0, -2000.0);
        let (az, el) = az_el_deg(&b);
        assert!((az - 7.187).abs() < 5e-4, "az {az}");
        assert!((el - 18.970).abs() < 5e-4, "el {el}");
    }

    #[test]
    fn heading_90_level_sees_north_at_270() {
        let att = Attitude::new(90f64.to_radians(), 0.0, 0.0);
        let (az, el) = az_el_deg(&(att.ned_to_body() * Vec3::new(6076.0, 0.0, -1000.0)));
        assert!((az - 270.0).abs() < 1e-9);
        assert!((el - 9.346).abs() < 1e-3);
    }

    #[test]
    fn plane_rotations_equal_the_matrix() {
        for (i, v) in [Vec3::new(3000.0, 3000.0, -2000.0), Vec3::new(-1.0, 0.2, 7.0)].iter().enumerate() {
            let att = Attitude::new(1.0 + i as f64, -0.3, 0.7 - 2.0 * i as f64);
            let t = att.trig();
            assert!((t.ned_to_body(v) - t.matrix() * v).norm() < 1e-12 * v.norm());
        }
        let t = Attitude::default().trig();
        assert_eq!(t.ned_to_body(&Vec3::new(1.0, 2.0, 3.0)), Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(t.matrix(), Mat3::identity());
    }

    #[test]
    fn dcm_is_orthonormal() {
        let m = Attitude::new(1.0, -0.3, 0.7).ned_to_body();
        assert!((m * m.transpose() - Mat3::identity()).norm() < 1e-12);
    }

    #[test]
    fn wraps() {
        assert_eq!(wrap_deg_360(-30.0), 330.0);
        assert_eq!(wrap_deg_360(720.0), 0.0);
        assert_eq!(wrap_deg_360(-1e-18), 0.0);
        assert_eq!(wrap_deg_180(190.0), -170.0);
        assert_eq!(wrap_deg_180(180.0), 180.0);
        assert!((wrap_rad_pi(3.5 * std::f64::consts::PI) + 0.5 * std::f64::consts::PI).abs() < 1e-12);
    }
}
