//! Multirotor UAS (class `uas-rotor`): a quadcopter in an X — central body, four arms, a motor
//! pod at the end of each arm, the rotor blades on top of the pods, and legs (or skids).
//!
//! The catalogue gives what manufacturers publish: the unfolded box L × W × H without
//! propellers, the diagonal wheelbase D (motor axis to the diagonally opposite motor axis),
//! the rotor diameter D_p and blade count n, and the central body L_b × W_b × H_b. Rules
//! (estimates, `docs/airframes.md`):
//!
//! * hubs at (±x_m, ±y_m) from the centre with x_m = L/2 − o, y_m = W/2 − o and
//!   x_m² + y_m² = (D/2)²: the motor pods (radius o) make the box, so
//!   o = [(a + b) − √((a + b)² − 2(a² + b² − r²))]/2 with a = L/2, b = W/2, r = D/2;
//! * pods: cylinders of radius o, 0.8·o high, standing on the arm ends; arms: beams 0.7·o wide
//!   and 0.5·o thick from the body centre to the hubs, centred 0.2·H_b above the body axis;
//! * body: superellipse loft (exponent 3) L_b × W_b × H_b centred between the hubs, rounded
//!   over 30 % of its length at each end;
//! * rotors: n blades per rotor from 0.08·R to R (R = D_p/2), chord 0.09·D_p at the root to
//!   0.045·D_p at the tip, t/c 0.1, pitch 8° ([`super::propeller::rotor_blades`]), resting on
//!   the pod top; the first blade perpendicular to its arm (so blades never lie over the arms
//!   or the body in the top view), left and right rotors mirrored. Blades at one azimuth,
//!   never discs, as for every other rotor and propeller of the generator;
//! * legs: cylinders of radius r_l = 0.3·o under the arms (hidden by the arm in the top view),
//!   at 0.8 of the hub distance (`fixed`) or at 0.45 with a foot tube of radius r_l joining
//!   the front and rear leg of each side, 1.4 × the legs' spacing long (`skids`); moved out
//!   along the arm until they clear the body by 1.5·r_l in the front and side views, and never
//!   under a pod; they reach the ground line, `height_ft` below the highest point (body or
//!   pod top).
//!
//! Origin: x = 0 at the front of the box (front pods or body), the rotor centre at x = −L/2,
//! z = 0 on the body axis.

use super::catalog::{Entry, LandingGear};
use super::fuselage::Fuselage;
use super::propeller::rotor_blades;
use super::shapes::{P3, V3, beam, cylinder};
use super::{Airframe, Role};

/// Blade pitch of [`rotor_blades`]: chord direction (axis × radial)·0.99 + axis·0.14, rad.
pub fn blade_pitch_rad() -> f64 {
    0.14f64.atan2(0.99)
}

/// Rotor order and sides: (name, +1 front / −1 rear, +1 right / −1 left).
pub const ROTORS: [(&str, f64, f64); 4] = [("fl", 1.0, -1.0), ("fr", 1.0, 1.0), ("rl", -1.0, -1.0), ("rr", -1.0, 1.0)];

/// Where every part of a multirotor goes (ft, body frame).
#[derive(Debug, Clone)]
pub struct Layout {
    /// Box length L (front pods or body to the rear), ft.
    pub length_ft: f64,
    /// x of the rotor centre (the body centre), ft: −L/2.
    pub x_centre_ft: f64,
    /// |x| of the hubs from the centre, ft.
    pub hub_x_ft: f64,
    /// |y| of the hubs, ft.
    pub hub_y_ft: f64,
    /// Motor-pod radius o, ft.
    pub pod_radius_ft: f64,
    /// Motor-pod height, ft.
    pub pod_height_ft: f64,
    /// Arm width (horizontal) and thickness (vertical), ft.
    pub arm_ft: (f64, f64),
    /// z of the arm axis, ft.
    pub z_arm_ft: f64,
    /// z of the blade plane (hub), ft.
    pub z_hub_ft: f64,
    /// z of the ground line (bottom of the legs), ft.
    pub z_ground_ft: f64,
    /// Rotor radius R, ft.
    pub rotor_radius_ft: f64,
    /// Blades per rotor.
    pub blades: usize,
    /// Blade radii (root, tip), ft.
    pub blade_radii_ft: (f64, f64),
    /// Blade chords (root, tip), ft.
    pub blade_chords_ft: (f64, f64),
    /// Leg radius, ft.
    pub leg_radius_ft: f64,
    /// Leg position as a fraction of the hub distance along the arm.
    pub leg_station: f64,
    /// Foot tubes joining the legs of each side (`skids`).
    pub skids: bool,
    /// Central body.
    pub body: Fuselage,
}

/// Motor-pod radius o that puts the pods' outer edges on the box: the smaller root of
/// (a − o)² + (b − o)² = r², ft. Falls back to min(a, b)/4 when there is none (a wheelbase
/// that does not fit the box; the catalogue rejects it).
pub fn pod_radius_ft(half_length_ft: f64, half_width_ft: f64, half_wheelbase_ft: f64) -> f64 {
    let (a, b, r) = (half_length_ft, half_width_ft, half_wheelbase_ft);
    let disc = (a + b).powi(2) - 2.0 * (a * a + b * b - r * r);
    let o = 0.5 * ((a + b) - disc.max(0.0).sqrt());
    let limit = 0.5 * a.min(b);
    if disc >= 0.0 && o > 0.0 && o < limit { o } else { 0.5 * limit }
}

impl Layout {
    /// The layout of a `uas-rotor` entry (finite for any positive dimensions).
    pub fn new(e: &Entry) -> Self {
        let l = e.length_ft.value;
        let w = e.overall_span_ft.as_ref().map_or(0.8 * l, |s| s.value);
        let h = e.height_ft.value;
        let d = e.diagonal_wheelbase_ft.as_ref().map_or(l.hypot(w) * 0.9, |d| d.value);
        let o = pod_radius_ft(0.5 * l, 0.5 * w, 0.5 * d);
        let (hub_x, hub_y) = ((0.5 * l - o).max(0.1 * l), (0.5 * w - o).max(0.1 * w));
        let lb = e.fuselage_length_ft.as_ref().map_or(0.6 * l, |f| f.value);
        let (wb, hb) = (e.fuselage_width_ft.value, e.fuselage_height_ft.value);
        let length = l.max(lb);
        let x_centre = -0.5 * length;
        let body = Fuselage {
            x_front_ft: x_centre + 0.5 * lb,
            x_rear_ft: x_centre - 0.5 * lb,
            width_ft: wb,
            height_ft: hb,
            nose_ft: 0.3 * lb,
            tail_ft: 0.3 * lb,
            front_ratio: 0.4,
            end_ratio: 0.5,
            upsweep: 0.5,
            nose_droop: 0.0,
            exponent: 3.0,
        };
        let arm = (0.7 * o, 0.5 * o);
        let z_arm = -0.2 * hb;
        let pod_height = 0.8 * o;
        let z_pod_top = z_arm + 0.5 * arm.1 - pod_height;
        let dp = e.rotor_diameter_ft.as_ref().map_or(0.6 * d, |r| r.value);
        let r = 0.5 * dp;
        let chords = (0.09 * dp, 0.045 * dp);
        // The blade's lower face rests on the pod top.
        let z_hub = z_pod_top - 0.5 * 0.1 * chords.0;
        let z_top = z_pod_top.min(-0.5 * hb);
        let skids = e.landing_gear.value == LandingGear::Skids;
        // Legs clear of the body (front and side views) and of the pods.
        let (r_leg, r_hub) = (0.3 * o, hub_x.hypot(hub_y));
        let clear = ((0.5 * wb + 1.5 * r_leg) / hub_y).max((0.5 * lb + 1.5 * r_leg) / hub_x);
        let leg_station = clear.max(if skids { 0.45 } else { 0.8 }).min(1.0 - (o + 1.5 * r_leg) / r_hub);
        Layout {
            length_ft: length,
            x_centre_ft: x_centre,
            hub_x_ft: hub_x,
            hub_y_ft: hub_y,
            pod_radius_ft: o,
            pod_height_ft: pod_height,
            arm_ft: arm,
            z_arm_ft: z_arm,
            z_hub_ft: z_hub,
            z_ground_ft: (z_top + h).max(z_arm + 0.5 * arm.1 + 0.3 * o),
            rotor_radius_ft: r,
            blades: e.main_rotor_blades.as_ref().map_or(2, |b| b.value as usize).max(2),
            blade_radii_ft: (0.08 * r, r),
            blade_chords_ft: chords,
            leg_radius_ft: r_leg,
            leg_station,
            skids,
            body,
        }
    }

    /// Hub centre of rotor (front, right) = (±1, ±1), ft.
    pub fn hub(&self, front: f64, right: f64) -> P3 {
        P3::new(self.x_centre_ft + front * self.hub_x_ft, right * self.hub_y_ft, self.z_hub_ft)
    }

    /// Direction of the first blade of a rotor: horizontal, perpendicular to its arm, mirrored
    /// between left and right.
    pub fn first_blade_dir(&self, front: f64, right: f64) -> V3 {
        let arm = V3::new(front * self.hub_x_ft, self.hub_y_ft, 0.0).normalize();
        V3::new(-arm.y, right * arm.x, 0.0)
    }
}

/// Builds a multirotor airframe (the gear state does not matter: legs are fixed).
pub(super) fn build(e: &Entry) -> Airframe {
    let mut af = Airframe { icao: e.icao.clone(), ..Default::default() };
    let lay = Layout::new(e);
    let o = lay.pod_radius_ft;
    af.push("body", Role::Other, lay.body.mesh(20));
    let centre = P3::new(lay.x_centre_ft, 0.0, lay.z_arm_ft);
    for (name, front, right) in ROTORS {
        let hub = lay.hub(front, right);
        let arm_end = P3::new(hub.x, hub.y, lay.z_arm_ft);
        let across = V3::new(-(arm_end.y - centre.y), arm_end.x - centre.x, 0.0);
        af.push(format!("arm_{name}"), Role::Other, beam(centre, arm_end, lay.arm_ft.0, lay.arm_ft.1, across));
        let pod_bottom = P3::new(hub.x, hub.y, lay.z_arm_ft + 0.5 * lay.arm_ft.1);
        let pod_top = P3::new(hub.x, hub.y, pod_bottom.z - lay.pod_height_ft);
        af.push(format!("motor_{name}"), Role::Other, cylinder(pod_bottom, pod_top, o, 16));
        let first = lay.first_blade_dir(front, right);
        for (k, m) in rotor_blades(hub, -V3::z(), first, lay.blade_radii_ft, lay.blade_chords_ft, lay.blades)
            .into_iter()
            .enumerate()
        {
            af.push(format!("rotor_{name}_blade_{k}"), Role::MainRotor, m);
        }
        af.rotor_hubs_ft.push(hub);
        let s = lay.leg_station;
        let foot_r = if lay.skids { lay.leg_radius_ft } else { 0.0 };
        let leg_top = P3::new(lay.x_centre_ft + s * front * lay.hub_x_ft, s * right * lay.hub_y_ft, lay.z_arm_ft);
        let leg_bottom = P3::new(leg_top.x, leg_top.y, lay.z_ground_ft - foot_r);
        af.push(format!("leg_{name}"), Role::Other, cylinder(leg_top, leg_bottom, lay.leg_radius_ft, 10));
    }
    if lay.skids {
        let r = lay.leg_radius_ft;
        let half = 1.4 * lay.leg_station * lay.hub_x_ft;
        for (side, right) in [("left", -1.0), ("right", 1.0)] {
            let y = right * lay.leg_station * lay.hub_y_ft;
            let z = lay.z_ground_ft - r;
            let (a, b) = (P3::new(lay.x_centre_ft + half, y, z), P3::new(lay.x_centre_ft - half, y, z));
            af.push(format!("skid_{side}"), Role::Other, cylinder(a, b, r, 10));
        }
    }
    af
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pod_radius_solves_the_box() {
        // DJI Mavic 3: 347.5 × 283 mm, wheelbase 380.1 mm → o ≈ 24.2 mm.
        let o = pod_radius_ft(173.75, 141.5, 190.05);
        assert!((o - 24.22).abs() < 0.01, "{o}");
        assert!(((173.75f64 - o).hypot(141.5 - o) - 190.05).abs() < 1e-9);
        // No root (wheelbase longer than the box diagonal): the fallback.
        assert_eq!(pod_radius_ft(10.0, 8.0, 20.0), 2.0);
    }
}
