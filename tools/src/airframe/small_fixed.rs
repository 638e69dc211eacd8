//! Small fixed-wing UAS (class `uas-fixed`, ScanEagle type): a round fuselage with a blunt nose,
//! a tapered swept wing through the rear fuselage, a vertical fin on each wing tip, a pusher
//! propeller at the tail, no landing gear (catapult launch, hook recovery).
//!
//! Rules (estimates, `docs/airframes.md`):
//! * propeller: diameter 0.48·√S (the piston-single rule of [`super::layout`]), two blades at
//!   45° + k·180° from the upward direction, spinner (0.2·D long) pointing aft with its tip at
//!   x = −length; the fuselage ends at the spinner base;
//! * fuselage: elliptic sections (exponent 2) of the catalogue width and height, a blunt
//!   elliptic nose 0.7·width long, a tail cone over the last 30 % shrinking to the spinner base;
//! * wing: trapezoid of the catalogue span, area and quarter-chord sweep, taper 0.8, t/c 0.12,
//!   no dihedral, placed so that the tip trailing edge lies at x = −length (a swept tailless
//!   wing reaches as far aft as the propeller);
//! * wingtip fins: vertical, root chord = wing tip chord, taper 0.7 with a straight trailing
//!   edge, t/c 0.08, rising from the tip chord line so that the box from the fin tops down to
//!   the lowest point (propeller tip or fuselage) is `height_ft` high.

use super::catalog::{Entry, TailType, WingPosition};
use super::fuselage::Fuselage;
use super::layout::propeller_diameter_ft;
use super::propeller;
use super::shapes::{P3, Section, V3, panel};
use super::wing::{Planform, Trapezoid};
use super::{Airframe, Role};
use crate::mesh::Mesh;

/// Wing taper ratio (tip / root chord).
pub const WING_TAPER: f64 = 0.8;
/// Wing thickness ratio.
pub const WING_T_C: f64 = 0.12;
/// Fin taper ratio.
pub const FIN_TAPER: f64 = 0.7;
/// Fin thickness ratio.
pub const FIN_T_C: f64 = 0.08;

/// Where every part of a small fixed-wing UAS goes (ft, body frame).
#[derive(Debug, Clone)]
pub struct Layout {
    /// Fuselage (nose at x = 0, rear at the spinner base).
    pub fuselage: Fuselage,
    /// Wing trapezoid.
    pub wing: Trapezoid,
    /// Wing planform (root leading edge placed, z of the chord line).
    pub planform: Planform,
    /// Propeller diameter, ft.
    pub propeller_diameter_ft: f64,
    /// Propeller hub centre, ft.
    pub hub: P3,
    /// Fin height above the wing-tip chord line, ft (0 without fins).
    pub fin_height_ft: f64,
}

impl Layout {
    /// The layout of a `uas-fixed` entry (finite for any positive dimensions).
    pub fn new(e: &Entry) -> Self {
        let len = e.length_ft.value;
        let span = e.wingspan_ft.as_ref().map_or(0.5 * len, |s| s.value);
        let area = e.wing_area_ft2.as_ref().map_or(0.1 * span * span, |s| s.value);
        let (w, h) = (e.fuselage_width_ft.value, e.fuselage_height_ft.value);
        let d = propeller_diameter_ft(e, area);
        let spinner_len = (0.2 * d).min(0.25 * len);
        let x_rear = -len + spinner_len;
        let fuselage = Fuselage {
            x_front_ft: 0.0,
            x_rear_ft: x_rear,
            width_ft: w,
            height_ft: h,
            nose_ft: (0.7 * w).min(0.3 * len),
            tail_ft: 0.3 * (len - spinner_len),
            front_ratio: 0.0,
            end_ratio: (0.12 * d / (0.5 * w.min(h))).clamp(0.2, 1.0),
            upsweep: 0.5,
            nose_droop: 0.0,
            exponent: 2.0,
        };
        let wing = Trapezoid {
            span_ft: span,
            area_ft2: area,
            taper: WING_TAPER,
            sweep_c4_deg: e.wing_sweep_deg.as_ref().map_or(0.0, |s| s.value),
            dihedral_deg: 0.0,
            t_c: (WING_T_C, WING_T_C),
        };
        let cr = wing.root_chord_ft();
        let x_le_root = (-len + wing.le_shift_ft() + WING_TAPER * cr).min(-0.05 * len).max(-len + cr);
        let half_t = 0.5 * WING_T_C * cr;
        let z_wing = match e.wing_position.as_ref().map_or(WingPosition::Mid, |p| p.value) {
            WingPosition::High => -0.5 * h + half_t,
            WingPosition::Low => 0.5 * h - half_t,
            _ => 0.0,
        };
        let planform = wing.planform(x_le_root, z_wing);
        let hub = P3::new(-len + 0.6 * spinner_len, 0.0, 0.0);
        // Lowest point: the fuselage bottom or the lower propeller blade.
        let blade_bottom =
            propeller_blades(hub, d).iter().filter_map(Mesh::bounds_ft).map(|(_, hi)| hi.z).fold(0.5 * h, f64::max);
        let tip = planform.stations[1];
        let fins = e.tail_type.value == TailType::WingtipFins;
        let fin_height =
            if fins { (tip.z_ft - (blade_bottom - e.height_ft.value)).max(0.3 * tip.chord_ft) } else { 0.0 };
        Layout { fuselage, wing, planform, propeller_diameter_ft: d, hub, fin_height_ft: fin_height }
    }
}

/// The two pusher blades (handed −1, as for every pusher of the generator).
fn propeller_blades(hub: P3, d_ft: f64) -> Vec<Mesh> {
    propeller::blades(hub, d_ft, 2, -1.0, 0.0)
}

/// Builds a small fixed-wing UAS (no landing gear in either gear state).
pub(super) fn build(e: &Entry) -> Airframe {
    let mut af = Airframe { icao: e.icao.clone(), ..Default::default() };
    let lay = Layout::new(e);
    let len = e.length_ft.value;
    af.push("fuselage", Role::Other, lay.fuselage.mesh(20));
    af.push("wing", Role::Wing, lay.planform.mesh(8));
    if lay.fin_height_ft > 0.0 {
        let tip = lay.planform.stations[1];
        let ct = tip.chord_ft;
        // Outer face of the fin flush with the wing tip.
        let y = tip.y_ft - 0.5 * FIN_T_C * ct;
        for (side, s) in [("left", -1.0), ("right", 1.0)] {
            let root = Section { le: P3::new(tip.x_le_ft, s * y, tip.z_ft), chord_ft: ct, t_c: FIN_T_C };
            let top = Section {
                le: P3::new(tip.x_le_ft - (1.0 - FIN_TAPER) * ct, s * y, tip.z_ft - lay.fin_height_ft),
                chord_ft: FIN_TAPER * ct,
                t_c: FIN_T_C,
            };
            af.push(format!("fin_{side}"), Role::Other, panel(&[root, top], -V3::x(), V3::y(), 6));
        }
    }
    let d = lay.propeller_diameter_ft;
    af.push("spinner", Role::Other, propeller::spinner(P3::new(-len, 0.0, 0.0), -1.0, d));
    for (i, m) in propeller_blades(lay.hub, d).into_iter().enumerate() {
        af.push(format!("propeller_blade_{i}"), Role::Other, m);
    }
    af
}
