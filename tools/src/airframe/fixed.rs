//! Fixed-wing assembly: fuselage, wing, engines, tails, gear, and the height budget.
//!
//! Height budget: the ground line lies a rule-of-thumb clearance below the fuselage (and below
//! every nacelle or propeller tip); the fin top is then `height_ft` (or `tail_height_ft`) above
//! the ground. Types without a fin (flying wing, inverted V) take the ground `height_ft` below
//! their top instead.

use super::catalog::{EngineInstallation, EnginePlacement, Entry, TailType, WingPosition};
use super::fixed_ctx::Ctx;
use super::fuselage::Fuselage;
use super::layout::{Family, family, propeller_diameter_ft, rules};
use super::shapes::P3;
use super::wing::Trapezoid;
use super::{Airframe, GearState, Role, gear, nacelle, propeller, special, tail};
use crate::mesh::Mesh;

fn fuselage_for(e: &Entry, fam: Family, len: f64, x_front: f64, nose_prop: bool) -> Fuselage {
    let w = e.fuselage_width_ft.value;
    let h = if e.has_upper_deck() { w * 1.02 } else { e.fuselage_height_ft.value };
    let flen = x_front + len;
    let high = e.wing_position.as_ref().is_some_and(|p| p.value == WingPosition::High);
    let (nose, tail, end, up, exp, droop) = match fam {
        Family::GaSingle => (0.17 * flen, 0.52 * flen, 0.10, 0.85, 2.6, 0.0),
        Family::LightTwin => (0.15 * flen, 0.45 * flen, 0.10, 0.8, 2.4, 0.2),
        Family::Turboprop => ((0.13 * flen).min(1.6 * w), 0.38 * flen, 0.10, 0.8, 2.2, 0.25),
        Family::BizJet => ((0.15 * flen).min(1.8 * w), 0.35 * flen, 0.12, 0.75, 2.0, 0.25),
        Family::Transport => ((0.12 * flen).min(1.7 * w), (0.3 * flen).min(3.2 * w), 0.10, 0.8, 2.0, 0.25),
        Family::Fighter => (0.3 * flen, 0.12 * flen, 0.5, 0.5, 2.2, 0.0),
    };
    let up = if high && matches!(fam, Family::Transport | Family::Turboprop) { 0.95 } else { up };
    Fuselage {
        x_front_ft: x_front,
        x_rear_ft: -len,
        width_ft: w,
        height_ft: h,
        nose_ft: nose,
        tail_ft: tail,
        front_ratio: if nose_prop { 0.45 } else { 0.0 },
        end_ratio: end,
        upsweep: up,
        nose_droop: if nose_prop { 0.0 } else { droop },
        exponent: exp,
    }
}

fn dihedral_deg(e: &Entry, fam: Family, span: f64) -> f64 {
    let pos = e.wing_position.as_ref().map_or(WingPosition::Mid, |p| p.value);
    match (pos, fam) {
        (_, Family::Fighter) => 0.0,
        (WingPosition::High, Family::Transport | Family::BizJet) if span > 80.0 => -3.0,
        (WingPosition::High, _) => 1.5,
        (WingPosition::Low, _) => 5.0,
        _ => 2.0,
    }
}

/// Builds a fixed-wing airframe.
pub(super) fn build(e: &Entry, gear_state: GearState) -> Airframe {
    let mut af = Airframe { icao: e.icao.clone(), ..Default::default() };
    let fam = family(e);
    let r = rules(fam);
    let len = e.length_ft.value;
    let span = e.wingspan_ft.as_ref().map_or(1.0, |s| s.value);
    let area = e.wing_area_ft2.as_ref().map_or(1.0, |s| s.value);
    let placement = e.engine_placement.value;
    let nose_prop = placement == EnginePlacement::Nose;
    let d_prop = propeller_diameter_ft(e, area);
    let spinner = 0.2 * d_prop;
    // The spinner sits ahead of the nose; capped so that a propeller sized from an outsized
    // wing can never push the fuselage front behind its rear (a negative fuselage length).
    let x_front = if nose_prop { -(0.5 * spinner).min(0.25 * len) } else { 0.0 };
    let fus = fuselage_for(e, fam, len, x_front, nose_prop);

    // Wing.
    let taper = if e.is_delta() {
        0.1
    } else if e.is_tiltrotor() {
        1.0
    } else {
        r.taper
    };
    let sweep = e.wing_sweep_deg.as_ref().map_or(0.0, |s| s.value);
    let trap = Trapezoid {
        span_ft: span,
        area_ft2: area,
        taper,
        sweep_c4_deg: sweep,
        dihedral_deg: dihedral_deg(e, fam, span),
        t_c: r.t_c,
    };
    let (mac, _) = trap.mac_ft();
    let x_ac = -r.x_ac_frac * len;
    let cr = trap.root_chord_ft();
    let x_le_root = trap.root_le_for_ac(x_ac).min(-0.03 * len).max(-0.97 * len + cr);
    let half_t = 0.5 * r.t_c.0 * cr;
    let hh = 0.5 * fus.height_ft;
    let z_w = match e.wing_position.as_ref().map_or(WingPosition::Mid, |p| p.value) {
        WingPosition::High => -hh + half_t,
        WingPosition::Low => hh - half_t,
        _ => 0.0,
    };
    let wing =
        if e.is_flying_wing() { special::flying_wing_planform(len, span, area) } else { trap.planform(x_le_root, z_w) };
    let mut c = Ctx { e, fam, r, len, span, area, fus, wing, x_ac, mac, z_ground: 0.0 };

    if e.is_flying_wing() {
        c.fus = special::centre_body(e, len);
    }
    af.push("fuselage", Role::Other, c.fus.mesh(20));
    if e.has_upper_deck() {
        af.push("upper_deck", Role::Other, special::upper_deck(&c));
    }
    af.push("wing", Role::Wing, c.wing.mesh(8));
    if let Some(w) = &e.wingspan_with_winglets_ft
        && w.value > span + 0.5
    {
        for (side, m) in tail::winglets(&c, w.value) {
            af.push(format!("winglet_{side}"), Role::Other, m);
        }
    }
    if e.has_tip_tanks() {
        for (side, m) in nacelle::tip_tanks(&c) {
            af.push(format!("tip_tank_{side}"), Role::Other, m);
        }
    }
    if e.has_wing_struts() {
        for (side, m) in gear::wing_struts(&c) {
            af.push(format!("wing_strut_{side}"), Role::Other, m);
        }
    }
    if nose_prop {
        af.push("spinner", Role::Other, propeller::spinner(P3::new(0.0, 0.0, 0.0), 1.0, d_prop));
        for (i, m) in propeller::blades(P3::new(-0.6 * spinner, 0.0, 0.0), d_prop, propeller::blade_count(e), 1.0, 0.0)
            .into_iter()
            .enumerate()
        {
            af.push(format!("propeller_blade_{i}"), Role::Other, m);
        }
    }
    if e.is_tiltrotor() {
        special::tiltrotor(&c, &mut af);
    } else {
        nacelle::engines(&c, &mut af);
    }
    if let Some(d) = &e.rotodome_diameter_ft {
        let (dome, pylon) = nacelle::rotodome(&c, d.value);
        af.push("rotodome", Role::Other, dome);
        af.push("rotodome_pylon", Role::Other, pylon);
    }

    if placement == EnginePlacement::FuselageRear && e.installation() == Some(EngineInstallation::PusherPropeller) {
        // Pusher propeller at the tail end, spinner pointing aft.
        af.push("spinner", Role::Other, propeller::spinner(P3::new(-len, 0.0, 0.0), -1.0, d_prop));
        let hub = P3::new(-len + 0.6 * spinner, 0.0, 0.0);
        for (i, m) in propeller::blades(hub, d_prop, 2, -1.0, 0.0).into_iter().enumerate() {
            af.push(format!("propeller_blade_{i}"), Role::Other, m);
        }
    }

    // Ground line.
    let w = e.fuselage_width_ft.value;
    let high = e.wing_position.as_ref().is_some_and(|p| p.value == WingPosition::High);
    let clearance = match fam {
        Family::Fighter => 0.45 * fus.height_ft + 0.5,
        _ if high => 0.22 * w + 0.8,
        _ => 0.3 * w + 0.8,
    };
    let (top, bottom) = z_extent(&af);
    let no_fin = matches!(e.tail_type.value, TailType::None) || e.has_inverted_tail();
    c.z_ground = if no_fin { top + e.height_ft.value } else { (hh + clearance).max(bottom + 0.3 + 0.1 * clearance) };
    let tail_height = e.tail_height_ft.as_ref().map_or(e.height_ft.value, |t| t.value);
    let z_fin_top = c.z_ground - tail_height;
    for (name, m) in tail::tails(&c, z_fin_top) {
        af.push(name, Role::Other, m);
    }
    let show_gear = gear_state == GearState::Extended || e.landing_gear.value == super::catalog::LandingGear::Fixed;
    if show_gear {
        for (name, m) in gear::wheels(&c) {
            af.push(name, Role::Other, m);
        }
    }
    af
}

/// (min z, max z) over all parts, ft.
pub(super) fn z_extent(af: &Airframe) -> (f64, f64) {
    let mut m = Mesh::default();
    for p in &af.parts {
        m.append(&p.mesh);
    }
    m.bounds_ft().map_or((0.0, 0.0), |(lo, hi)| (lo.z, hi.z))
}
