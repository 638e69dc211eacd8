//! Rotorcraft: cabin pod, tail boom, fin and stabiliser, main-rotor blades on a mast, tail
//! rotor (or fenestron, NOTAR, tandem rotors), skids or wheels, stub wings.
//!
//! Layout rules (estimates): the rear-most point (tail-rotor tip or boom end) and the front of
//! the main-rotor disc are `length_ft` apart (rotors turning), so the hub sits
//! `length − R` ahead of the rear; tail rotor diameter 0.18·D; blade chord σ·π·R/n with
//! solidity σ = 0.035 (2 blades), 0.05 (3), 0.075 + 0.01·(n − 4) (4+); the rotor-head top is
//! `height_ft` above the ground; skid clearance 0.25·cabin height, wheels 0.3.

use super::catalog::{AntiTorque, GearLayout, LandingGear, TailType};
use super::fuselage::Fuselage;
use super::gear::leg;
use super::propeller::rotor_blades;
use super::shapes::{P3, Section, V3, beam, cylinder, panel, revolve};
use super::wing::Trapezoid;
use super::{Airframe, Entry, GearState, Role};
use crate::mesh::Mesh;

fn solidity(n: usize) -> f64 {
    match n {
        0..=2 => 0.035,
        3 => 0.05,
        _ => 0.075 + 0.01 * (n as f64 - 4.0),
    }
}

fn tail_rotor_blades(icao: &str) -> usize {
    match icao {
        "h60" | "h53s" | "h64" | "mi28" => 4,
        "as32" => 5,
        "mi24" | "mi2" => 3,
        _ => 2,
    }
}

/// Vertical surface (thickness along y) from root LE `le` rising `h` with chords `c`.
fn vertical(le: P3, h: f64, c: (f64, f64), sweep_deg: f64) -> Mesh {
    let tip = P3::new(le.x - h * sweep_deg.to_radians().tan(), le.y, le.z - h);
    panel(
        &[Section { le, chord_ft: c.0, t_c: 0.12 }, Section { le: tip, chord_ft: c.1, t_c: 0.12 }],
        -V3::x(),
        V3::y(),
        6,
    )
}

/// Main rotor: mast from `mast_base` up to the head top `z_head`, hub, and `n` blades, the first
/// pointing along `first`.
fn main_rotor(af: &mut Airframe, tag: &str, mast_base: P3, z_head: f64, r: f64, n: usize, first: V3) {
    let hub = P3::new(mast_base.x, mast_base.y, z_head + 0.03 * r);
    af.push(format!("mast{tag}"), Role::Other, cylinder(mast_base, hub, 0.025 * r, 10));
    af.push(
        format!("rotor_head{tag}"),
        Role::Other,
        cylinder(P3::new(hub.x, hub.y, z_head + 0.06 * r), P3::new(hub.x, hub.y, z_head), 0.06 * r, 12),
    );
    let chord = solidity(n) * std::f64::consts::PI * r / n as f64;
    for (k, m) in rotor_blades(hub, -V3::z(), first, (0.08 * r, r), (chord, chord), n).into_iter().enumerate() {
        af.push(format!("main_rotor{tag}_blade_{k}"), Role::MainRotor, m);
    }
    af.rotor_hubs_ft.push(hub);
}

/// Builds a rotorcraft airframe.
pub(super) fn build(e: &Entry, gear_state: GearState) -> Airframe {
    let mut af = Airframe { icao: e.icao.clone(), ..Default::default() };
    let len = e.length_ft.value;
    let lf = e.fuselage_length_ft.as_ref().map_or(0.82 * len, |f| f.value);
    let d = e.rotor_diameter_ft.as_ref().map_or(0.8 * len, |d| d.value);
    let r = 0.5 * d;
    let n = e.main_rotor_blades.as_ref().map_or(2, |b| b.value as usize);
    let w = e.fuselage_width_ft.value;
    let hc = e.fuselage_height_ft.value;
    let skids = e.landing_gear.value == LandingGear::Skids;
    let z_ground = 0.5 * hc + if skids { 0.25 } else { 0.3 } * hc;
    let z_head = z_ground - e.height_ft.value;
    let anti = e.anti_torque();

    if anti == AntiTorque::Tandem {
        tandem(e, &mut af, len, lf, r, n, z_head);
        add_gear(e, &mut af, gear_state, lf, -0.5 * lf, z_ground);
        return af;
    }

    // Cabin pod and boom.
    let cabin_len = 0.5 * lf;
    let cabin = Fuselage {
        x_front_ft: 0.0,
        x_rear_ft: -cabin_len,
        width_ft: w,
        height_ft: hc,
        nose_ft: 0.3 * cabin_len,
        tail_ft: 0.45 * cabin_len,
        front_ratio: 0.0,
        end_ratio: 0.35,
        upsweep: 0.9,
        nose_droop: 0.1,
        exponent: 2.4,
    };
    af.push("cabin", Role::Other, cabin.mesh(18));
    let rb = 0.09 * hc + 0.15;
    let z_boom = cabin.section(-cabin_len).top_z() + 1.2 * rb;
    let x_boom0 = -0.8 * cabin_len;
    let boom_len = lf + x_boom0;
    af.push(
        "tail_boom",
        Role::Other,
        revolve(
            P3::new(x_boom0, 0.0, z_boom),
            -V3::x(),
            &[(0.0, rb), (0.7 * boom_len, 0.8 * rb), (boom_len, 0.6 * rb)],
            12,
        ),
    );

    // Fin, stabiliser, anti-torque device.
    let fenestron = anti == AntiTorque::Fenestron;
    let h_fin = (if fenestron { 0.16 } else { 0.13 } * d).min(z_boom - z_head - 0.2);
    let rf = 0.09 * d;
    let c_fin = if fenestron { (0.12 * lf).max(2.3 * rf) } else { 0.07 * lf };
    let fin_le = P3::new(-lf + c_fin + 0.1 * h_fin, 0.0, z_boom + 0.3 * h_fin);
    af.push("fin", Role::Other, vertical(fin_le, 1.3 * h_fin, (c_fin, 0.7 * c_fin), 5.0));
    let stab = Trapezoid {
        span_ft: 0.22 * d,
        area_ft2: 0.22 * d * 0.045 * lf,
        taper: 0.8,
        sweep_c4_deg: 0.0,
        dihedral_deg: 0.0,
        t_c: (0.12, 0.12),
    };
    let (x_stab, z_stab) =
        if e.tail_type.value == TailType::T { (fin_le.x - 0.1 * h_fin, z_boom - h_fin) } else { (-0.8 * lf, z_boom) };
    let stab_p = stab.planform(x_stab, z_stab);
    af.push("stabiliser", Role::Other, stab_p.mesh(6));
    if e.tail_type.value == TailType::Twin {
        let tip = stab_p.stations[1];
        for (side, s) in [("left", -1.0), ("right", 1.0)] {
            let le = P3::new(tip.x_le_ft, s * tip.y_ft, z_stab + 0.3 * h_fin);
            af.push(
                format!("endplate_{side}"),
                Role::Other,
                vertical(le, 0.8 * h_fin, (tip.chord_ft, 0.8 * tip.chord_ft), 10.0),
            );
        }
    }
    let mut x_rear = -lf;
    match anti {
        AntiTorque::TailRotor => {
            let r_tr = 0.09 * d;
            let hub =
                P3::new(-lf + 0.6 * r_tr, -(rb + 0.12 * c_fin + 0.3), (z_boom - 0.5 * h_fin).max(z_head + r_tr + 0.2));
            let nb = tail_rotor_blades(&e.icao);
            let chord = (0.12 * r_tr).max(0.25);
            for (k, m) in
                rotor_blades(hub, V3::y(), -V3::x(), (0.12 * r_tr, r_tr), (chord, chord), nb).into_iter().enumerate()
            {
                af.push(format!("tail_rotor_blade_{k}"), Role::Other, m);
            }
            x_rear = x_rear.min(hub.x - r_tr);
        }
        AntiTorque::Fenestron => {
            let xc = -lf + 1.05 * rf;
            af.push(
                "fenestron",
                Role::Other,
                cylinder(
                    P3::new(xc, -0.25 * rf, z_boom - 0.4 * h_fin),
                    P3::new(xc, 0.25 * rf, z_boom - 0.4 * h_fin),
                    rf,
                    20,
                ),
            );
        }
        AntiTorque::Notar | AntiTorque::Tandem => {}
    }

    // Main rotor: front of the disc `len` ahead of the rear-most point.
    let x_hub = (x_rear + len - r).clamp(-0.8 * lf, 0.0);
    let base = P3::new(x_hub, 0.0, cabin.section(x_hub).top_z() + 0.2);
    af.push(
        "mast_fairing",
        Role::Other,
        beam(
            P3::new(x_hub, 0.0, base.z + 0.1 * hc),
            P3::new(x_hub, 0.0, base.z - 0.12 * hc),
            0.3 * cabin_len,
            0.5 * w,
            V3::x(),
        ),
    );
    main_rotor(&mut af, "", base, z_head, r, n, V3::x());

    if let Some(sw) = &e.stub_wing_span_ft {
        let t = Trapezoid {
            span_ft: sw.value,
            area_ft2: 0.2 * sw.value * sw.value,
            taper: 0.8,
            sweep_c4_deg: 0.0,
            dihedral_deg: 0.0,
            t_c: (0.15, 0.15),
        };
        af.push("stub_wing", Role::Other, t.planform(x_hub + 0.1 * sw.value, 0.2 * hc).mesh(6));
    }
    add_gear(e, &mut af, gear_state, lf, x_hub, z_ground);
    af
}

fn tandem(e: &Entry, af: &mut Airframe, len: f64, lf: f64, r: f64, n: usize, z_head: f64) {
    let w = e.fuselage_width_ft.value;
    let hc = e.fuselage_height_ft.value;
    let body = Fuselage {
        x_front_ft: 0.0,
        x_rear_ft: -lf,
        width_ft: w,
        height_ft: hc,
        nose_ft: 0.12 * lf,
        tail_ft: 0.12 * lf,
        front_ratio: 0.0,
        end_ratio: 0.55,
        upsweep: 0.9,
        nose_droop: 0.1,
        exponent: 3.0,
    };
    af.push("cabin", Role::Other, body.mesh(20));
    let sep = len - 2.0 * r;
    let x_front = -0.5 * (lf - sep);
    let x_rear = x_front - sep;
    let top = body.section(x_rear).top_z();
    let pylon_h = (top - z_head) * 0.75;
    af.push(
        "rear_pylon",
        Role::Other,
        beam(P3::new(x_rear, 0.0, top + 0.5), P3::new(x_rear, 0.0, top - pylon_h), 0.22 * lf, 0.45 * w, V3::x()),
    );
    let z_front_head = z_head + 0.1 * e.height_ft.value;
    let ftop = body.section(x_front).top_z();
    af.push(
        "front_pylon",
        Role::Other,
        beam(
            P3::new(x_front, 0.0, ftop + 0.5),
            P3::new(x_front, 0.0, z_front_head + 0.5),
            0.12 * lf,
            0.35 * w,
            V3::x(),
        ),
    );
    main_rotor(af, "_front", P3::new(x_front, 0.0, ftop), z_front_head, r, n, V3::x());
    main_rotor(af, "_rear", P3::new(x_rear, 0.0, top - pylon_h), z_head, r, n, -V3::x());
    for (side, s) in [("left", -1.0), ("right", 1.0)] {
        let front = P3::new(x_rear + 0.12 * lf, s * (0.5 * w + 1.2), (top - 0.5 * pylon_h).max(z_head + 2.0));
        af.push(
            format!("engine_pod_{side}"),
            Role::Other,
            revolve(front, -V3::x(), &[(0.0, 1.0), (0.1 * lf, 1.5), (0.2 * lf, 1.3), (0.24 * lf, 0.0)], 12),
        );
    }
}

fn add_gear(e: &Entry, af: &mut Airframe, gear_state: GearState, lf: f64, x_hub: f64, z_ground: f64) {
    let w = e.fuselage_width_ft.value;
    let hc = e.fuselage_height_ft.value;
    let bottom = 0.5 * hc;
    match e.landing_gear.value {
        // No gear: UAS classes only (the catalogue rejects it for rotorcraft).
        LandingGear::None => {}
        LandingGear::Skids => {
            let rs = 0.03 * hc + 0.08;
            let y = 0.5 * w + 0.6;
            let (x0, x1) = (x_hub + 0.3 * lf, x_hub - 0.28 * lf);
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                af.push(
                    format!("skid_{side}"),
                    Role::Other,
                    cylinder(P3::new(x0, s * y, z_ground - rs), P3::new(x1, s * y, z_ground - rs), rs, 8),
                );
                for (k, dx) in [0.18, -0.15].into_iter().enumerate() {
                    let x = x_hub + dx * lf;
                    let a = P3::new(x, s * 0.3 * w, bottom - 0.1 * hc);
                    let b = P3::new(x, s * y, z_ground - rs);
                    af.push(format!("skid_{side}_cross_{k}"), Role::Other, beam(a, b, 2.5 * rs, 2.0 * rs, V3::x()));
                }
            }
        }
        LandingGear::Fixed | LandingGear::Retractable => {
            if e.landing_gear.value == LandingGear::Retractable && gear_state == GearState::Flight {
                return;
            }
            let clearance = z_ground - bottom;
            let r_w = (0.45 * clearance).clamp(0.4, 2.0);
            let track = 1.1 * w;
            let (x_main, x_aux, name) = match e.gear_layout() {
                GearLayout::Tailwheel => (x_hub + 0.12 * lf, -0.85 * lf, "tail"),
                _ => (x_hub - 0.1 * lf, -0.12 * lf, "nose"),
            };
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                let attach = P3::new(x_main, s * 0.35 * w, bottom - 0.1 * hc);
                for (nm, m) in leg(&format!("main_{side}"), attach, (x_main, s * 0.5 * track), z_ground, r_w, 1) {
                    af.push(nm, Role::Other, m);
                }
            }
            let attach = P3::new(x_aux, 0.0, if name == "tail" { bottom - 0.4 * hc } else { bottom - 0.1 * hc });
            for (nm, m) in leg(name, attach, (x_aux, 0.0), z_ground, 0.6 * r_w, 1) {
                af.push(nm, Role::Other, m);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solidity_rule() {
        assert_eq!(solidity(2), 0.035);
        assert!((solidity(7) - 0.105).abs() < 1e-12);
    }
}
