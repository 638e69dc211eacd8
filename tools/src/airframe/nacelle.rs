//! Engine nacelles and pods per `engine_placement`, tip tanks and the rotodome.
//!
//! Rules (estimates): under-wing jet pods at 34 % of the semispan (twins) or 40 % and 70 %
//! (four engines), hung ahead of the leading edge on a pylon; rear-fuselage pods beside the
//! fuselage ending at 80 % of the length; propeller nacelles at
//! max(fuselage half-width + propeller radius + 0.6 ft, 30 % semispan), the propeller 0.5 chord
//! ahead of the leading edge; jet nacelle size from [`super::layout::jet_nacelle_ft`].

use super::catalog::{EngineInstallation, EnginePlacement, EngineType, WingPosition};
use super::fixed_ctx::Ctx;
use super::layout::{jet_nacelle_ft, propeller_diameter_ft};
use super::shapes::{P3, V3, beam, cylinder, revolve};
use super::{Airframe, Role, propeller};
use crate::mesh::Mesh;

/// Jet pod with its front at `front`, axis −x: diameter `d`, length `l`.
fn jet_pod(front: P3, d: f64, l: f64) -> Mesh {
    revolve(
        front,
        -V3::x(),
        &[(0.0, 0.44 * d), (0.12 * l, 0.5 * d), (0.6 * l, 0.48 * d), (0.92 * l, 0.33 * d), (l, 0.24 * d)],
        16,
    )
}

/// Streamlined body (pointed tail) with its front at `front`, axis −x.
fn body(front: P3, r: f64, l: f64, blunt: f64) -> Mesh {
    revolve(front, -V3::x(), &[(0.0, blunt * r), (0.1 * l, 0.85 * r), (0.3 * l, r), (0.6 * l, r), (l, 0.0)], 14)
}

fn mirrored(y: f64) -> [(&'static str, f64); 2] {
    [("left", -y), ("right", y)]
}

/// Adds the engine parts of a fixed-wing type.
pub(super) fn engines(c: &Ctx, af: &mut Airframe) {
    let e = c.e;
    let semi = 0.5 * c.span;
    let n = e.num_engines.value as usize;
    let install = e.installation();
    if install == Some(EngineInstallation::Internal) || install == Some(EngineInstallation::PusherPropeller) {
        return;
    }
    let (d, l) = jet_nacelle_ft(e, c.area);
    let w = e.fuselage_width_ft.value;
    match e.engine_placement.value {
        // Arms: multirotor motors, built by `multirotor` (catalogue: class uas-rotor only).
        EnginePlacement::Nose | EnginePlacement::None | EnginePlacement::Arms => {}
        EnginePlacement::Wing if e.engine_type.value == EngineType::Jet => {
            // Mid-wing nacelles running through the wing (SR-71 style).
            let y = 0.42 * semi;
            let st = c.wing.at(y);
            let lj = (3.5 * d).min(0.45 * c.len);
            for (side, yy) in mirrored(y) {
                let front = P3::new(st.x_le_ft + 0.45 * lj - 0.5 * st.chord_ft, yy, st.z_ft);
                af.push(format!("nacelle_{side}"), Role::Other, jet_pod(front, d, lj));
            }
        }
        EnginePlacement::Wing => {
            let dp = propeller_diameter_ft(e, c.area);
            let ys: Vec<f64> = match n {
                1 => vec![],
                2 | 3 => vec![(0.5 * w + 0.5 * dp + 0.6).max(0.3 * semi)],
                _ => {
                    let y1 = (0.5 * w + 0.5 * dp + 0.8).max(0.28 * semi);
                    vec![y1, y1 + dp + 1.5]
                }
            };
            let high = e.wing_position.as_ref().is_some_and(|p| p.value == WingPosition::High);
            let r_n = if e.engine_type.value == EngineType::Piston { 0.17 } else { 0.2 } * dp;
            for (i, y) in ys.into_iter().enumerate() {
                let st = c.wing.at(y);
                let x_p = st.x_le_ft + 0.5 * st.chord_ft.min(dp);
                let l_n = (x_p - (st.x_le_ft - 1.1 * st.chord_ft)).max(3.0 * r_n);
                let z = st.z_ft + if high { 0.4 } else { 0.2 } * r_n;
                for (side, yy) in mirrored(y) {
                    let handed = if yy < 0.0 { -1.0 } else { 1.0 };
                    af.push(
                        format!("nacelle_{side}_{i}"),
                        Role::Other,
                        body(P3::new(x_p - 0.1 * dp, yy, z), r_n, l_n, 0.6),
                    );
                    af.push(
                        format!("spinner_{side}_{i}"),
                        Role::Other,
                        propeller::spinner(P3::new(x_p + 0.1 * dp, yy, z), 1.0, dp),
                    );
                    let hub = P3::new(x_p - 0.02 * dp, yy, z);
                    for (k, m) in
                        propeller::blades(hub, dp, propeller::blade_count(e), handed, 0.0).into_iter().enumerate()
                    {
                        af.push(format!("propeller_{side}_{i}_blade_{k}"), Role::Other, m);
                    }
                }
            }
        }
        EnginePlacement::UnderwingPods | EnginePlacement::UnderwingPodsTail => {
            let twin_pods = n == 8;
            let fracs: &[f64] = match n {
                2 | 3 => &[0.34],
                _ => &[0.40, 0.70],
            };
            for (i, f) in fracs.iter().enumerate() {
                let y = f * semi;
                let st = c.wing.at(y);
                let front_x = st.x_le_ft + 0.55 * l;
                let zc = st.z_ft + 0.25 * st.t_c * st.chord_ft + 0.55 * d;
                for (side, yy) in mirrored(y) {
                    let offsets: &[f64] = if twin_pods { &[-0.52, 0.52] } else { &[0.0] };
                    for (k, o) in offsets.iter().enumerate() {
                        let front = P3::new(front_x, yy + o * d, zc);
                        af.push(format!("nacelle_{side}_{i}_{k}"), Role::Other, jet_pod(front, d, l));
                    }
                    let a = P3::new(front_x - 0.6 * l, yy, zc - 0.3 * d);
                    let b = P3::new(st.x_le_ft - 0.3 * st.chord_ft, yy, st.z_ft);
                    af.push(format!("pylon_{side}_{i}"), Role::Other, beam(a, b, 0.5 * l, 0.1 * d, V3::x()));
                }
            }
            if e.engine_placement.value == EnginePlacement::UnderwingPodsTail {
                tail_engine(c, af, d, l, false);
            }
        }
        EnginePlacement::FuselageRear | EnginePlacement::FuselageRearTail | EnginePlacement::Tail => {
            let upper = install == Some(EngineInstallation::UpperRearPods);
            let dorsal = install == Some(EngineInstallation::DorsalPod);
            let low = super::layout::LOW_BYPASS.contains(&e.icao.as_str());
            let ratio = if low { 0.19 } else { 0.25 };
            let side_n = if e.engine_placement.value == EnginePlacement::FuselageRearTail { n - 1 } else { n };
            let d = ratio * (c.area / n as f64).sqrt();
            let l = if low { 3.0 } else { 2.2 } * d;
            let x_rear = -0.80 * c.len;
            let sec = c.fus.section(x_rear + 0.5 * l);
            if dorsal {
                let dd = 0.9 * sec.hw_ft * 2.0;
                let ld = 0.3 * c.len;
                let front = P3::new(-0.85 * c.len + ld, 0.0, sec.top_z() - 0.3 * dd);
                af.push("nacelle_dorsal", Role::Other, jet_pod(front, dd, ld));
            } else if e.engine_placement.value != EnginePlacement::Tail {
                let per_side = (side_n / 2).max(1);
                for (side, s) in [("left", -1.0), ("right", 1.0)] {
                    for k in 0..per_side {
                        let y = s * (sec.hw_ft + 0.65 * d + k as f64 * 1.05 * d);
                        let z = if upper { sec.top_z() - 0.2 * d } else { sec.zc_ft - 0.25 * sec.hh_ft };
                        let front = P3::new(x_rear + l, y, z);
                        af.push(format!("nacelle_{side}_{k}"), Role::Other, jet_pod(front, d, l));
                    }
                    let a = P3::new(x_rear + 0.5 * l, s * 0.5 * sec.hw_ft, sec.zc_ft - 0.2 * sec.hh_ft);
                    let b = P3::new(
                        x_rear + 0.5 * l,
                        s * (sec.hw_ft + 0.65 * d),
                        if upper { sec.top_z() - 0.2 * d } else { sec.zc_ft - 0.25 * sec.hh_ft },
                    );
                    af.push(format!("pylon_{side}"), Role::Other, beam(a, b, 0.5 * l, 0.15 * d, V3::x()));
                }
            }
            if matches!(e.engine_placement.value, EnginePlacement::FuselageRearTail | EnginePlacement::Tail) {
                tail_engine(c, af, d, l, true);
            }
        }
    }
}

/// Centre engine: a nacelle in the fin base (DC-10, MD-11) or an S-duct intake fairing on top of
/// the rear fuselage (727, Falcon 50/900).
fn tail_engine(c: &Ctx, af: &mut Airframe, d: f64, l: f64, s_duct: bool) {
    let x_mid = -0.9 * c.len;
    let sec = c.fus.section(x_mid);
    if s_duct {
        let di = 0.75 * d;
        let li = 0.14 * c.len;
        let front = P3::new(x_mid + 0.15 * c.len + li, 0.0, sec.top_z() - 0.1 * di);
        af.push("intake_centre", Role::Other, body(front, 0.5 * di, li, 0.8));
    } else {
        let lt = 1.3 * l;
        let front = P3::new(x_mid + 0.5 * lt, 0.0, sec.top_z() - 0.45 * d);
        af.push("nacelle_centre", Role::Other, jet_pod(front, d, lt));
    }
}

/// Wingtip tanks: bodies of revolution whose outer edge is at the wing tip.
pub(super) fn tip_tanks(c: &Ctx) -> Vec<(&'static str, Mesh)> {
    let semi = 0.5 * c.span;
    let tip = c.wing.at(semi);
    let r = (0.18 * c.wing.stations[0].chord_ft).max(0.8);
    let l = 2.4 * tip.chord_ft.max(4.0 * r);
    mirrored(semi - r)
        .into_iter()
        .map(|(side, y)| (side, body(P3::new(tip.x_le_ft + 0.35 * l, y, tip.z_ft), r, l, 0.0)))
        .collect()
}

/// Rotodome above the fuselage at 55 % of the length: a disc of the given diameter, thickness
/// 0.12·D, on a pylon; its top at or below the fin top is set by the caller's height budget, so
/// it sits 0.28·D above the fuselage top.
pub(super) fn rotodome(c: &Ctx, d_ft: f64) -> (Mesh, Mesh) {
    let x = -0.55 * c.len;
    let sec = c.fus.section(x);
    let z_mid = sec.top_z() - 0.28 * d_ft;
    let t = 0.12 * d_ft;
    let dome = cylinder(P3::new(x, 0.0, z_mid + 0.5 * t), P3::new(x, 0.0, z_mid - 0.5 * t), 0.5 * d_ft, 32);
    let pylon = beam(P3::new(x, 0.0, sec.top_z() + 0.3), P3::new(x, 0.0, z_mid), 0.3 * d_ft, 0.06 * d_ft, V3::x());
    (dome, pylon)
}
