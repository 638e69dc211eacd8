//! The small-UAS validation (docs/area-tables.md, "Small uncrewed aircraft"): the principal
//! views of a `uas-rotor` or `uas-fixed` table against closed-form estimates from the
//! catalogue dimensions, part by part.
//!
//! Each estimate sums the projected areas of the parts, with the layout rules of
//! [`crate::airframe::multirotor`] and [`crate::airframe::small_fixed`] applied to the
//! catalogue figures and closed forms of the primitives instead of the mesh:
//! * box of edges a, b, c along â, b̂, ĉ seen along v: b·c·|â·v| + a·c·|b̂·v| + a·b·|ĉ·v| (arms;
//!   blades with their mean chord and thickness);
//! * cylinder of radius r and length h: π·r² end-on, 2·r·h side-on (pods, legs, skids);
//! * superellipse section |y/a|^p + |z/b|^p ≤ 1: 4·∫₀^a b·(1 − (y/a)^p)^{1/p} dy (body front);
//! * loft top and side: ∫ 2·half-width dx and ∫ 2·half-height dx over its sections;
//! * wing: top view S (the catalogue area), front view t/c·S (NACA maximum thickness).
//!
//! Parts that line up in a principal view count once (front and rear rotors, arms, pods and
//! legs in the front view; left and right in the side view); parts behind the body count
//! outside it; the remaining small overlaps (blade pairs with opposite pitch, blade roots behind
//! the body, the swept wing seen from the side) are neglected. The estimate is therefore a
//! little high and the tessellated mesh a little low (20-point rings, 16-gon pods): the table
//! must lie within [`TOLERANCE`] of it.

use std::fmt::Write as _;

use nalgebra::Vector3;
use seebeseen::tables::AreaTable;

use crate::airframe::catalog::Entry;
use crate::airframe::fuselage::Fuselage;
use crate::airframe::multirotor::{self, ROTORS};
use crate::airframe::small_fixed::{self, FIN_T_C, FIN_TAPER, WING_T_C};

type V3 = Vector3<f64>;

/// Allowed deviation of a principal view from its estimate: (below, above) as fractions.
/// Below: the neglected overlaps and the tessellation (20-point rings lose ≈ 1.6 % of a
/// section); above: the straight-line approximations where an arm leaves the body outline
/// and where a blade root leaves its pod (each well under 1 % of a view), the raster error
/// (≤ 0.3 %) and the 0.001 ft² rounding.
pub const TOLERANCE: (f64, f64) = (0.06, 0.02);

/// One principal view: our table against the estimate from the catalogue.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewCheck {
    /// `front`, `side` or `top`.
    pub view: &'static str,
    /// Our table's area, ft² (top: mean of the el = ±90 rows).
    pub ours_ft2: f64,
    /// Closed-form estimate from the catalogue dimensions, ft².
    pub expected_ft2: f64,
}

impl ViewCheck {
    /// ours / expected.
    pub fn ratio(&self) -> f64 {
        self.ours_ft2 / self.expected_ft2
    }
    /// Within [`TOLERANCE`].
    pub fn passes(&self) -> bool {
        let r = self.ratio();
        r >= 1.0 - TOLERANCE.0 && r <= 1.0 + TOLERANCE.1
    }
}

/// The three principal views of one type.
#[derive(Debug, Clone, PartialEq)]
pub struct UasValidation {
    /// Type designator.
    pub icao: String,
    /// Front (az 0, el 0), right side (az 90, el 0), top (el ±90).
    pub views: [ViewCheck; 3],
}

impl UasValidation {
    /// Every view within tolerance.
    pub fn passes(&self) -> bool {
        self.views.iter().all(ViewCheck::passes)
    }
}

/// Closed-form (front, side, top) areas of a small-UAS entry, ft²; `None` for other classes.
pub fn principal_estimates_ft2(e: &Entry) -> Option<[f64; 3]> {
    if e.is_multirotor() {
        Some(multirotor_estimates(e))
    } else if e.is_small_fixed_wing() {
        Some(small_fixed_estimates(e))
    } else {
        None
    }
}

/// Validates a small-UAS table against its catalogue entry; `None` for other classes.
pub fn validate_uas(e: &Entry, ours: &AreaTable) -> Option<UasValidation> {
    let [front, side, top] = principal_estimates_ft2(e)?;
    let g = ours.grid();
    let s = g.step_deg() as usize;
    let (j0, i90) = (90 / s, 90 / s);
    let check = |view, ours_ft2, expected_ft2| ViewCheck { view, ours_ft2, expected_ft2 };
    Some(UasValidation {
        icao: e.icao.clone(),
        views: [
            check("front", ours.at(0, j0), front),
            check("side", ours.at(i90, j0), side),
            check("top", ours.top_mean_ft2(), top),
        ],
    })
}

/// Text report of a validation.
pub fn format_uas_validation(v: &UasValidation) -> String {
    let mut s = String::from("view    ours_ft2  estimate_ft2  ours/estimate\n");
    for c in &v.views {
        let mark = if c.passes() { "" } else { "  OUTSIDE" };
        let _ = writeln!(s, "{:5} {:>10.3} {:>13.3} {:>14.3}{mark}", c.view, c.ours_ft2, c.expected_ft2, c.ratio());
    }
    let _ = writeln!(
        s,
        "{}: {} the band [{:.2}, {:.2}] × estimate (closed forms of the parts from the catalogue dimensions)",
        v.icao,
        if v.passes() { "every principal view within" } else { "a principal view OUTSIDE" },
        1.0 - TOLERANCE.0,
        1.0 + TOLERANCE.1
    );
    s
}

/// Projected area of a box (edges `dims` along the orthonormal `axes`) seen along `v`.
fn box_area(axes: [V3; 3], dims: [f64; 3], v: V3) -> f64 {
    let [a, b, c] = dims;
    b * c * axes[0].dot(&v).abs() + a * c * axes[1].dot(&v).abs() + a * b * axes[2].dot(&v).abs()
}

/// A blade from radius `from_ft` to the tip, chords interpolated linearly over `radii`, as a
/// box of its mean chord and thickness, seen along `v`.
fn blade_area(radial: V3, chord_dir: V3, radii: (f64, f64), chords: (f64, f64), t_c: f64, from_ft: f64, v: V3) -> f64 {
    let r = radial.normalize();
    let c = (chord_dir - r * chord_dir.dot(&r)).normalize();
    let a = from_ft.clamp(radii.0, radii.1);
    let chord_at = |x: f64| chords.0 + (chords.1 - chords.0) * (x - radii.0) / (radii.1 - radii.0);
    let mean = 0.5 * (chord_at(a) + chords.1);
    box_area([r, c, r.cross(&c)], [radii.1 - a, mean, t_c * mean], v)
}

/// Area of the superellipse |y/a|^p + |z/b|^p ≤ 1 (midpoint rule, 4000 strips).
fn superellipse_area(a: f64, b: f64, p: f64) -> f64 {
    let n = 4000;
    let h = a / n as f64;
    4.0 * (0..n).map(|k| b * (1.0 - ((k as f64 + 0.5) / n as f64).powf(p)).powf(1.0 / p) * h).sum::<f64>()
}

/// (∫ 2·half-width dx, ∫ 2·half-height dx) of a loft, ft² (midpoint rule, 4000 strips).
fn loft_top_side(f: &Fuselage) -> (f64, f64) {
    let n = 4000;
    let h = (f.x_front_ft - f.x_rear_ft) / n as f64;
    (0..n).fold((0.0, 0.0), |(t, s), k| {
        let sec = f.section(f.x_rear_ft + (k as f64 + 0.5) * h);
        (t + 2.0 * sec.hw_ft * h, s + 2.0 * sec.hh_ft * h)
    })
}

/// Area of the regular n-gon of circumradius r.
fn polygon_area(n: usize, r: f64) -> f64 {
    0.5 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin()
}

fn multirotor_estimates(e: &Entry) -> [f64; 3] {
    let lay = multirotor::Layout::new(e);
    let (xm, ym, o) = (lay.hub_x_ft, lay.hub_y_ft, lay.pod_radius_ft);
    let (wa, ta) = lay.arm_ft;
    let (wb, hb) = (lay.body.width_ft, lay.body.height_ft);
    let lb = lay.body.x_front_ft - lay.body.x_rear_ft;
    let r_hub = xm.hypot(ym);
    let (body_top, body_side) = loft_top_side(&lay.body);
    let body_front = superellipse_area(0.5 * wb, 0.5 * hb, lay.body.exponent);
    // Where each arm leaves the body outline in the top view, along the arm from the centre.
    let exit = |front: f64| {
        let n = 4000;
        (0..=n)
            .map(|k| r_hub * k as f64 / n as f64)
            .find(|&s| s * ym / r_hub >= lay.body.section(lay.x_centre_ft + front * s * xm / r_hub).hw_ft)
            .unwrap_or(r_hub)
    };
    let arms_top: f64 = [1.0, -1.0].iter().map(|&f| 2.0 * (r_hub - exit(f) - o).max(0.0) * wa).sum();
    let arms_front = 2.0 * ta * (ym - o - 0.5 * wb).max(0.0);
    let arms_side = 2.0 * ta * (xm - o - 0.5 * lb).max(0.0);
    let pods_top = 4.0 * polygon_area(16, o);
    let pods_elevation = 2.0 * 2.0 * o * lay.pod_height_ft;
    let foot = if lay.skids { lay.leg_radius_ft } else { 0.0 };
    let leg_len = (lay.z_ground_ft - foot) - (lay.z_arm_ft + 0.5 * ta);
    let legs_elevation = 2.0 * 2.0 * lay.leg_radius_ft * leg_len;
    let (mut feet_front, mut feet_side, mut feet_top) = (0.0, 0.0, 0.0);
    if lay.skids {
        let (rf, rl) = (foot, lay.leg_radius_ft);
        let len = 2.0 * 1.4 * lay.leg_station * xm;
        let sin_arm = ym / r_hub;
        feet_front = 2.0 * 0.5 * std::f64::consts::PI * rf * rf;
        feet_side = len * 2.0 * rf - 2.0 * 2.0 * rl * rf;
        feet_top = 2.0 * (len * 2.0 * rf - 2.0 * wa * 2.0 * rf / sin_arm);
    }
    let axis = -V3::z();
    let (mut blades_front, mut blades_side, mut blades_top) = (0.0, 0.0, 0.0);
    for (_, front, right) in ROTORS {
        let first = lay.first_blade_dir(front, right);
        for k in 0..lay.blades {
            let a = std::f64::consts::TAU * k as f64 / lay.blades as f64;
            let radial = first * a.cos() + axis.cross(&first) * a.sin();
            let chord = axis.cross(&radial) * 0.99 + axis * 0.14;
            let area =
                |from: f64, v: V3| blade_area(radial, chord, lay.blade_radii_ft, lay.blade_chords_ft, 0.1, from, v);
            blades_top += area(o, V3::z());
            if front > 0.0 {
                blades_front += area(0.0, V3::x());
            }
            if right > 0.0 {
                blades_side += area(0.0, V3::y());
            }
        }
    }
    [
        body_front + arms_front + pods_elevation + legs_elevation + feet_front + blades_front,
        body_side + arms_side + pods_elevation + legs_elevation + feet_side + blades_side,
        body_top + arms_top + pods_top + feet_top + blades_top,
    ]
}

fn small_fixed_estimates(e: &Entry) -> [f64; 3] {
    let lay = small_fixed::Layout::new(e);
    let f = &lay.fuselage;
    let (w, h) = (f.width_ft, f.height_ft);
    let s = lay.wing.area_ft2;
    let cr = lay.wing.root_chord_ft();
    let ct = lay.planform.stations[1].chord_ft;
    let (fus_top, fus_side) = loft_top_side(f);
    let fus_front = superellipse_area(0.5 * w, 0.5 * h, f.exponent);
    // Spinner (propeller::spinner): profile (0, 0), (0.35 L, 0.75 r), (0.75 L, 0.97 r), (L, r)
    // with L = 0.2·D, r = 0.12·D; seen side-on, 2·∫r dx.
    let d = lay.propeller_diameter_ft;
    let (sl, sr) = (0.2 * d, 0.12 * d);
    let spinner_elevation = 2.0 * sl * sr * (0.35 * 0.375 + 0.4 * 0.86 + 0.25 * 0.985);
    // The two blades of propeller::blades: φ_k = −(45° + 180°·k), pitch 25°, chords 0.08·D to
    // 0.05·D from 0.096·D to D/2, t/c 0.12.
    let pitch = 25f64.to_radians();
    let blade = |k: usize, from: f64, v: V3| -> f64 {
        let phi = -(45.0 + 180.0 * k as f64).to_radians();
        let radial = V3::new(0.0, phi.sin(), -phi.cos());
        let chord = V3::x().cross(&radial) * pitch.cos() + V3::x() * pitch.sin();
        blade_area(radial, chord, (0.096 * d, 0.5 * d), (0.08 * d, 0.05 * d), 0.12, from, v)
    };
    let blades = |from: f64, v: V3| blade(0, from, v) + blade(1, from, v);
    let fin_planform = lay.fin_height_ft * 0.5 * (1.0 + FIN_TAPER) * ct;
    // Front: the wing outside the fuselage edge-on, both fins edge-on, the blades outside the
    // fuselage section (the spinner hides behind it).
    let front = fus_front + WING_T_C * (s - cr * w) + 2.0 * FIN_T_C * fin_planform + blades(0.5 * w, V3::x());
    // Side: the fins (one behind the other) cover the upper half of the fuselage over their
    // chord, the upper half of the spinner and the upper blade (k = 0, 45° up).
    let tip_le = lay.planform.stations[1].x_le_ft;
    let n = 2000;
    let dx = (tip_le - f.x_rear_ft).max(0.0) / n as f64;
    let fus_behind_fin: f64 = (0..n).map(|k| f.section(f.x_rear_ft + (k as f64 + 0.5) * dx).hh_ft * dx).sum();
    let behind_fin =
        if lay.fin_height_ft > 0.0 { fus_behind_fin + 0.5 * spinner_elevation + blade(0, sr, V3::y()) } else { 0.0 };
    let side = fus_side + spinner_elevation + fin_planform + blades(sr, V3::y()) - behind_fin;
    let top = s + fus_top - cr * w + spinner_elevation + blades(sr, V3::z());
    [front, side, top]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_forms() {
        // Unit cube seen along a body diagonal: √3.
        let d = V3::new(1.0, 1.0, 1.0).normalize();
        assert!((box_area([V3::x(), V3::y(), V3::z()], [1.0, 1.0, 1.0], d) - 3f64.sqrt()).abs() < 1e-12);
        // Ellipse (p = 2): π·a·b; p → large: the rectangle 4·a·b.
        assert!((superellipse_area(2.0, 1.0, 2.0) - 2.0 * std::f64::consts::PI).abs() < 1e-4);
        assert!((superellipse_area(2.0, 1.0, 60.0) / 8.0 - 1.0).abs() < 0.02);
        assert!((polygon_area(4, 1.0) - 2.0).abs() < 1e-12);
    }
}
