//! Landing gear (wheels on struts, skids) and wing struts.
//!
//! Rules (estimates): wheel radius 0.27·clearance + 0.2 ft (≥ 0.4 ft), width 0.45·radius;
//! mains behind the MAC quarter point by 0.3·MAC (tricycle) or ahead by 0.4·MAC (tailwheel),
//! track max(0.22·span, 1.2·fuselage width) ≤ 0.35·span; nose wheel at 12 % of the length;
//! transports get two wheels per leg.

use super::catalog::{GearLayout, WingPosition};
use super::fixed_ctx::Ctx;
use super::layout::Family;
use super::shapes::{P3, V3, beam, cylinder};
use crate::mesh::Mesh;

/// A wheel (axle along y) centred at `axle`.
pub fn wheel(axle: P3, r_ft: f64, w_ft: f64) -> Mesh {
    cylinder(P3::new(axle.x, axle.y - 0.5 * w_ft, axle.z), P3::new(axle.x, axle.y + 0.5 * w_ft, axle.z), r_ft, 14)
}

/// A leg: strut from `attach` to the axle, and `n` wheels side by side on the ground line.
pub fn leg(name: &str, attach: P3, axle_xy: (f64, f64), z_ground: f64, r_w: f64, n: usize) -> Vec<(String, Mesh)> {
    let w = 0.45 * r_w;
    let axle = P3::new(axle_xy.0, axle_xy.1, z_ground - r_w);
    let mut out = vec![(format!("{name}_strut"), beam(attach, axle, 0.35 * r_w, 0.25 * r_w, V3::x()))];
    for k in 0..n {
        let dy = (k as f64 - 0.5 * (n as f64 - 1.0)) * 1.15 * w;
        out.push((format!("{name}_wheel_{k}"), wheel(P3::new(axle.x, axle.y + dy, axle.z), r_w, w)));
    }
    out
}

/// Wheel legs of a fixed-wing type down to `c.z_ground`.
pub(super) fn wheels(c: &Ctx) -> Vec<(String, Mesh)> {
    let hh = 0.5 * c.fus.height_ft;
    let clearance = (c.z_ground - hh).max(0.5);
    let r_w = (0.27 * clearance + 0.2).max(0.4).min(0.45 * clearance.max(0.9));
    let n_main = if c.fam == Family::Transport { 2 } else { 1 };
    let track = (0.22 * c.span).max(1.2 * c.e.fuselage_width_ft.value).min(0.35 * c.span);
    let low = c.e.wing_position.as_ref().is_some_and(|p| p.value == WingPosition::Low);
    let mut out = Vec::new();
    let layout = c.e.gear_layout();
    let x_main = match layout {
        GearLayout::Tailwheel => c.x_ac + 0.4 * c.mac,
        _ => c.x_ac - 0.3 * c.mac,
    };
    if layout == GearLayout::Bicycle {
        for (name, x) in [("main_front", -0.3 * c.len), ("main_rear", -0.6 * c.len)] {
            let s = c.fus.section(x);
            out.extend(leg(name, P3::new(x, 0.0, s.bottom_z() - 0.2 * s.hh_ft), (x, 0.0), c.z_ground, r_w, 2));
        }
        return out;
    }
    for (side, s) in [("left", -1.0), ("right", 1.0)] {
        let y = s * 0.5 * track;
        let attach = if low {
            let st = c.wing.at(y);
            P3::new(x_main, y, st.z_ft)
        } else {
            let sec = c.fus.section(x_main);
            P3::new(x_main, s * 0.8 * sec.hw_ft, sec.bottom_z() - 0.2 * sec.hh_ft)
        };
        out.extend(leg(&format!("main_{side}"), attach, (x_main, y), c.z_ground, r_w, n_main));
    }
    let (name, x_aux, r_aux) = match layout {
        GearLayout::Tailwheel => ("tail", -0.92 * c.len, 0.45 * r_w),
        _ => ("nose", -0.12 * c.len, 0.8 * r_w),
    };
    let sec = c.fus.section(x_aux);
    let n_aux = if c.fam == Family::Transport { 2 } else { 1 };
    out.extend(leg(name, P3::new(x_aux, 0.0, sec.zc_ft), (x_aux, 0.0), c.z_ground, r_aux, n_aux));
    out
}

/// Wing struts of a braced high wing: from the lower fuselage side to 55 % of the semispan.
pub(super) fn wing_struts(c: &Ctx) -> Vec<(&'static str, Mesh)> {
    let root = c.wing.stations[0];
    let x0 = root.x_le_ft - 0.3 * root.chord_ft;
    let sec = c.fus.section(x0);
    let y1 = 0.55 * 0.5 * c.span;
    let st = c.wing.at(y1);
    let w = 0.012 * c.span;
    [("left", -1.0), ("right", 1.0)]
        .into_iter()
        .map(|(side, s)| {
            let a = P3::new(x0, s * 0.9 * sec.hw_ft, sec.zc_ft + 0.6 * sec.hh_ft);
            let b = P3::new(st.x_le_ft - 0.3 * st.chord_ft, s * y1, st.z_ft + 0.3 * st.t_c * st.chord_ft);
            (side, beam(a, b, w, 0.35 * w, V3::x()))
        })
        .collect()
}
