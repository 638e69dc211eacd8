//! Outliers: the B-2 flying wing, the 747 upper deck and the V-22 tiltrotor.

use super::fixed_ctx::Ctx;
use super::fuselage::Fuselage;
use super::propeller;
use super::shapes::{P3, V3, loft, revolve, superellipse_ring};
use super::wing::{Planform, Station};
use super::{Airframe, Entry, Role};
use crate::mesh::Mesh;

/// Leading-edge sweep of the B-2 (dataset notes), deg.
const FLYING_WING_LE_SWEEP_DEG: f64 = 33.0;

/// Cranked flying-wing planform: straight 33° leading edge from the apex (x = 0) to the tips;
/// centre chord = length; tip chord 0.1·length; a double-W trailing edge with aft points at the
/// centreline and at 40 % of the semispan (both at x = −length) and two triangular notches of
/// equal depth between them and the tip, the depth chosen so that the area equals `area`.
pub fn flying_wing_planform(len: f64, span: f64, area: f64) -> Planform {
    let semi = 0.5 * span;
    let tan = FLYING_WING_LE_SWEEP_DEG.to_radians().tan();
    let y_a = 0.4 * semi;
    let y_n1 = 0.5 * y_a;
    let y_n2 = 0.5 * (y_a + semi);
    let c_t = 0.1 * len;
    let le = |y: f64| -y * tan;
    let te_a = -len;
    let te_tip = le(semi) - c_t;
    let straight_te = |y: f64| {
        if y <= y_a { -len } else { te_a + (te_tip - te_a) * (y - y_a) / (semi - y_a) }
    };
    let st = |y: f64, depth: f64, t_c: f64| {
        let chord = (le(y) - straight_te(y) - depth).max(0.05 * len);
        Station { y_ft: y, x_le_ft: le(y), chord_ft: chord, z_ft: 0.0, t_c }
    };
    let build = |d: f64| Planform {
        stations: vec![
            st(0.0, 0.0, 0.10),
            st(y_n1, d, 0.10),
            st(y_a, 0.0, 0.09),
            st(y_n2, d, 0.08),
            st(semi, 0.0, 0.08),
        ],
    };
    let full = build(0.0).area_ft2();
    // Each notch removes width·depth/2 per side: total removal = depth·semi.
    let mut p = build(((full - area) / semi).max(0.0));
    let now = p.area_ft2();
    if (now - area).abs() > 1e-9 {
        p.scale_chords(area / now);
    }
    p
}

/// Centre body of a flying wing: 60 % of the length, catalogue width and depth.
pub fn centre_body(e: &Entry, len: f64) -> Fuselage {
    let l = 0.6 * len;
    Fuselage {
        x_front_ft: -0.02 * len,
        x_rear_ft: -0.02 * len - l,
        width_ft: e.fuselage_width_ft.value,
        height_ft: e.fuselage_height_ft.value,
        nose_ft: 0.3 * l,
        tail_ft: 0.55 * l,
        front_ratio: 0.0,
        end_ratio: 0.2,
        upsweep: 0.5,
        nose_droop: 0.0,
        exponent: 2.0,
    }
}

/// Upper-deck hump over the forward fuselage (3 %–40 % of the length): the total height is the
/// catalogue fuselage height; the main fuselage is circular.
pub fn upper_deck(c: &Ctx) -> Mesh {
    let w = c.e.fuselage_width_ft.value;
    let h = c.e.fuselage_height_ft.value;
    let zc = -0.25 * w;
    let hh = (h - 0.75 * w).max(0.1 * w);
    let (x0, x1, x2, x3) = (-0.03 * c.len, -0.12 * c.len, -0.30 * c.len, -0.40 * c.len);
    let g = |x: f64| -> f64 {
        let s = if x > x1 {
            (x0 - x) / (x0 - x1)
        } else if x > x2 {
            1.0
        } else {
            (x - x3) / (x2 - x3)
        };
        let s = s.clamp(0.0, 1.0);
        0.15 + 0.85 * (s * s * (3.0 - 2.0 * s)).sqrt()
    };
    let rings: Vec<Vec<P3>> = (0..=16)
        .map(|i| {
            let x = x0 + (x3 - x0) * i as f64 / 16.0;
            let k = g(x);
            superellipse_ring(x, (0.0, zc), 0.38 * w * k, hh * k, 2.2, 16)
        })
        .collect();
    loft(&rings, None, None)
}

/// Tiltrotor in airplane mode: wingtip nacelles whose proprotor discs (diameter from the
/// catalogue) reach `overall_span_ft`; the first blade of each rotor points outboard.
pub(super) fn tiltrotor(c: &Ctx, af: &mut Airframe) {
    let d = c.e.rotor_diameter_ft.as_ref().map_or(0.3 * c.span, |d| d.value);
    let r = 0.5 * d;
    let y = 0.5 * c.e.expected_span_ft() - r;
    let tip = c.wing.at(0.5 * c.span);
    let d_n = 0.11 * c.span;
    let l_n = 0.3 * c.len;
    let front_x = tip.x_le_ft + 0.35 * l_n;
    let n = c.e.main_rotor_blades.as_ref().map_or(3, |b| b.value as usize);
    for (side, s) in [("left", -1.0), ("right", 1.0)] {
        let front = P3::new(front_x, s * y, tip.z_ft);
        af.push(
            format!("nacelle_{side}"),
            Role::Other,
            revolve(
                front,
                -V3::x(),
                &[(0.0, 0.3 * d_n), (0.15 * l_n, 0.5 * d_n), (0.8 * l_n, 0.5 * d_n), (l_n, 0.3 * d_n)],
                16,
            ),
        );
        let hub = P3::new(front_x + 0.03 * l_n, s * y, tip.z_ft);
        af.push(
            format!("spinner_{side}"),
            Role::Other,
            propeller::spinner(P3::new(front_x + 0.12 * l_n, s * y, tip.z_ft), 1.0, 2.5 * d_n),
        );
        for (k, m) in
            propeller::rotor_blades(hub, V3::x(), V3::new(0.0, s, 0.0), (0.08 * r, r), (0.14 * r, 0.07 * r), n)
                .into_iter()
                .enumerate()
        {
            af.push(format!("proprotor_{side}_blade_{k}"), Role::MainRotor, m);
        }
        af.rotor_hubs_ft.push(hub);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flying_wing_area_and_extent() {
        let p = flying_wing_planform(69.0, 172.0, 5140.0);
        assert!((p.area_ft2() - 5140.0).abs() < 1e-6);
        let (lo, hi) = p.mesh(8).bounds_ft().unwrap();
        assert!((hi.y - 86.0).abs() < 1e-9);
        assert!((hi.x - lo.x - 69.0).abs() < 1e-6, "{}", hi.x - lo.x);
    }
}
