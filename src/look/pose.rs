//! An aircraft's position, velocity and attitude as the look geometry needs them.

use crate::math::{Attitude, AttitudeTrig, Mat3, Real, Vec3, ned_from_neh};

/// A non-finite aircraft state component (spec: never a silent NaN).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("non-finite aircraft state: {field} = {value} (expected a finite number)")]
pub struct StateError {
    /// The component (`pos_ned_ft.x`, `psi_rad`, …).
    pub field: &'static str,
    /// Its value.
    pub value: Real,
}

/// One aircraft's position (NED ft), velocity (NED ft/s) and 3-2-1 attitude (rad), checked
/// finite, **without** the rotation matrix: the cheap endpoint state of a step, from which
/// only the pose a look needs (the step midpoint, [`Pose::midpoint_of`]) builds its DCM.
/// `Default`: at rest at the origin, level, heading north.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    pos_ned_ft: Vec3,
    vel_ned_ftps: Vec3,
    att: Attitude,
}

/// The first non-finite component (the cold path of [`Kinematics::ned`]).
#[cold]
#[inline(never)]
fn non_finite_field(pos_ned_ft: Vec3, vel_ned_ftps: Vec3, att: Attitude) -> StateError {
    let fields: [(&'static str, Real); 9] = [
        ("pos_ned_ft.n", pos_ned_ft.x),
        ("pos_ned_ft.e", pos_ned_ft.y),
        ("pos_ned_ft.d", pos_ned_ft.z),
        ("vel_ned_ftps.n", vel_ned_ftps.x),
        ("vel_ned_ftps.e", vel_ned_ftps.y),
        ("vel_ned_ftps.d", vel_ned_ftps.z),
        ("psi_rad", att.psi_rad),
        ("theta_rad", att.theta_rad),
        ("phi_rad", att.phi_rad),
    ];
    let (field, value) = fields.into_iter().find(|(_, v)| !v.is_finite()).unwrap_or(("pose", Real::NAN));
    StateError { field, value }
}

impl Kinematics {
    /// From NED position (ft), NED velocity (ft/s) and attitude (rad). Errors on any
    /// non-finite component (as [`Pose::ned`]).
    #[inline(always)]
    pub fn ned(pos_ned_ft: Vec3, vel_ned_ftps: Vec3, att: Attitude) -> Result<Self, StateError> {
        // Fast path: x·0 is 0 exactly for every finite x and NaN otherwise.
        let zero = (pos_ned_ft * 0.0 + vel_ned_ftps * 0.0).sum() + (att.psi_rad + att.theta_rad + att.phi_rad) * 0.0;
        if zero == 0.0 {
            return Ok(Self { pos_ned_ft, vel_ned_ftps, att });
        }
        Err(non_finite_field(pos_ned_ft, vel_ned_ftps, att))
    }

    /// From a DEGAS state (`n_ft, e_ft, h_ft`, h up) and its rates (`Ndot, Edot, hdot`, ft/s):
    /// NED = (n, e, −h), velocity (Ṅ, Ė, −ḣ).
    pub fn degas_enu(
        n_ft: Real,
        e_ft: Real,
        h_ft: Real,
        n_dot_ftps: Real,
        e_dot_ftps: Real,
        h_dot_ftps: Real,
        att: Attitude,
    ) -> Result<Self, StateError> {
        Self::ned(ned_from_neh(n_ft, e_ft, h_ft), ned_from_neh(n_dot_ftps, e_dot_ftps, h_dot_ftps), att)
    }

    /// The pose (with its rotation) at this state.
    pub fn pose(&self) -> Pose {
        Pose { pos_ned_ft: self.pos_ned_ft, vel_ned_ftps: self.vel_ned_ftps, att: self.att, trig: self.att.trig() }
    }
}

/// One aircraft at one instant: NED position (ft), NED velocity (ft/s) and 3-2-1 attitude
/// (rad), with the sines and cosines of the attitude computed once on construction.
///
/// Build one per aircraft per step and use it both as observer and as target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pos_ned_ft: Vec3,
    vel_ned_ftps: Vec3,
    att: Attitude,
    trig: AttitudeTrig,
}

impl Pose {
    /// A pose from NED position (ft), NED velocity (ft/s) and attitude (ψ, θ, φ in rad).
    /// Errors on any non-finite component.
    pub fn ned(pos_ned_ft: Vec3, vel_ned_ftps: Vec3, att: Attitude) -> Result<Self, StateError> {
        Kinematics::ned(pos_ned_ft, vel_ned_ftps, att).map(|k| k.pose())
    }

    /// A pose from a DEGAS `AircraftState` (`n_ft, e_ft, h_ft`, h up) and `AircraftStateRate`
    /// (`Ndot_ftps, Edot_ftps, hdot_ftps`): NED = (n, e, −h), velocity (Ṅ, Ė, −ḣ).
    pub fn degas_enu(
        n_ft: Real,
        e_ft: Real,
        h_ft: Real,
        n_dot_ftps: Real,
        e_dot_ftps: Real,
        h_dot_ftps: Real,
        att: Attitude,
    ) -> Result<Self, StateError> {
        Kinematics::degas_enu(n_ft, e_ft, h_ft, n_dot_ftps, e_dot_ftps, h_dot_ftps, att).map(|k| k.pose())
    }

    /// A stationary pose (zero velocity).
    pub fn at(pos_ned_ft: Vec3, att: Attitude) -> Result<Self, StateError> {
        Self::ned(pos_ned_ft, Vec3::zeros(), att)
    }

    /// Position, NED ft.
    pub fn pos_ned_ft(&self) -> Vec3 {
        self.pos_ned_ft
    }

    /// Velocity, NED ft/s.
    pub fn vel_ned_ftps(&self) -> Vec3 {
        self.vel_ned_ftps
    }

    /// Attitude, rad.
    pub fn attitude(&self) -> Attitude {
        self.att
    }

    /// NED → body direction-cosine matrix `R1(φ)·R2(θ)·R3(ψ)`.
    pub fn ned_to_body(&self) -> Mat3 {
        self.trig.matrix()
    }

    /// A NED vector in this aircraft's body frame, `R1(φ)·R2(θ)·R3(ψ)·v` (three plane
    /// rotations, [`AttitudeTrig::ned_to_body`]).
    #[inline]
    pub fn to_body(&self, v_ned: &Vec3) -> Vec3 {
        self.trig.ned_to_body(v_ned)
    }

    /// The pose halfway between `a` and `b` (for the midpoint rule): positions and velocities
    /// averaged, angles averaged along the shorter arc (heading and bank wrap at ±π).
    pub fn midpoint(a: &Pose, b: &Pose) -> Pose {
        Self::midpoint_of(&a.kinematics(), &b.kinematics())
    }

    /// [`Pose::midpoint`] of two rotation-free states (one DCM instead of three).
    pub fn midpoint_of(a: &Kinematics, b: &Kinematics) -> Pose {
        Kinematics::midpoint(a, b).pose()
    }

    /// Position, velocity and attitude without the rotation.
    pub fn kinematics(&self) -> Kinematics {
        Kinematics { pos_ned_ft: self.pos_ned_ft, vel_ned_ftps: self.vel_ned_ftps, att: self.att }
    }
}

impl Kinematics {
    /// The state halfway between `a` and `b` (midpoint rule), without the rotation: positions
    /// and velocities averaged, angles averaged along the shorter arc (heading and bank wrap at
    /// ±π). [`Pose::midpoint_of`] is this plus its sines and cosines.
    #[inline]
    pub fn midpoint(a: &Kinematics, b: &Kinematics) -> Kinematics {
        // Halfway along the shorter arc; the wrap (an fmod) only when the step crosses ±π.
        let mid_angle = |x: Real, y: Real| {
            let d = y - x;
            x + 0.5 * if d.abs() <= std::f64::consts::PI { d } else { crate::math::wrap_rad_pi(d) }
        };
        let att = Attitude::new(
            mid_angle(a.att.psi_rad, b.att.psi_rad),
            0.5 * (a.att.theta_rad + b.att.theta_rad),
            mid_angle(a.att.phi_rad, b.att.phi_rad),
        );
        Kinematics {
            pos_ned_ft: 0.5 * (a.pos_ned_ft + b.pos_ned_ft),
            vel_ned_ftps: 0.5 * (a.vel_ned_ftps + b.vel_ned_ftps),
            att,
        }
    }

    /// Position, NED ft.
    pub fn pos_ned_ft(&self) -> Vec3 {
        self.pos_ned_ft
    }

    /// Velocity, NED ft/s.
    pub fn vel_ned_ftps(&self) -> Vec3 {
        self.vel_ned_ftps
    }

    /// Attitude, rad.
    pub fn attitude(&self) -> Attitude {
        self.att
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_non_finite() {
        let e = Pose::ned(Vec3::new(0.0, f64::NAN, 0.0), Vec3::zeros(), Attitude::default()).unwrap_err();
        assert_eq!(e.to_string(), "non-finite aircraft state: pos_ned_ft.e = NaN (expected a finite number)");
        let e = Pose::at(Vec3::zeros(), Attitude::new(0.0, 0.0, f64::INFINITY)).unwrap_err();
        assert_eq!(e.field, "phi_rad");
    }

    #[test]
    fn degas_enu_flips_vertical() {
        let p = Pose::degas_enu(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, Attitude::default()).unwrap();
        assert_eq!(p.pos_ned_ft(), Vec3::new(1.0, 2.0, -3.0));
        assert_eq!(p.vel_ned_ftps(), Vec3::new(4.0, 5.0, -6.0));
    }

    #[test]
    fn midpoint_wraps_heading() {
        let a = Pose::at(Vec3::zeros(), Attitude::new(3.1, 0.0, 0.0)).unwrap();
        let b = Pose::at(Vec3::new(2.0, 0.0, 0.0), Attitude::new(-3.1, 0.2, 0.0)).unwrap();
        let m = Pose::midpoint(&a, &b);
        assert!((m.attitude().psi_rad.cos() + 1.0).abs() < 1e-12);
        assert_eq!(m.pos_ned_ft(), Vec3::new(1.0, 0.0, 0.0));
        assert!((m.attitude().theta_rad - 0.1).abs() < 1e-15);
        assert_eq!(Pose::midpoint_of(&a.kinematics(), &b.kinematics()), m);
        assert_eq!(a.kinematics().pose(), a);
        let e = Kinematics::ned(Vec3::zeros(), Vec3::new(f64::NAN, 0.0, 0.0), Attitude::default()).unwrap_err();
        assert_eq!(e.field, "vel_ned_ftps.n");
    }
}
