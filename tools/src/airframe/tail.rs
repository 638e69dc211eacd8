//! Tail surfaces per `tail_type`, sized by tail-area ratios (S_h/S, S_v/S of the family rules)
//! and placed so that no trailing edge lies aft of the overall length. Also winglets.
//!
//! Fin: mean chord S_v/h with h from the height budget, taper and leading-edge sweep from the
//! rules, root chord ≤ 0.3·length. Tailplane: span √(AR_h·S_h) (≤ 0.45 wing span).

use super::catalog::{EngineType, TailType};
use super::fixed_ctx::Ctx;
use super::layout::Family;
use super::shapes::{P3, Section, V3, panel};
use super::wing::Trapezoid;
use crate::mesh::Mesh;

/// A two-section lifting surface (chord along −x).
fn surface(root_le: P3, tip_le: P3, chords: (f64, f64), t_c: f64) -> Mesh {
    let span_dir = (tip_le - root_le).normalize();
    let mut thick = span_dir.cross(&(-V3::x()));
    if thick.norm() < 1e-9 {
        thick = V3::z();
    }
    let s = [Section { le: root_le, chord_ft: chords.0, t_c }, Section { le: tip_le, chord_ft: chords.1, t_c }];
    panel(&s, -V3::x(), thick.normalize(), 6)
}

/// A fin and the geometry of its tip.
struct Fin {
    mesh: Mesh,
    tip_le: P3,
    tip_chord: f64,
    root_le: P3,
    root_chord: f64,
}

/// Where and how big a fin is (body frame, ft; see [`fin`]).
struct FinSpec {
    y0: f64,
    z_root: f64,
    h: f64,
    area: f64,
    up: f64,
    cant_deg: f64,
    x_le_pref: Option<f64>,
}

/// Fin of area `area` rising `h` from `(y0, z_root)` (upward when `up` > 0), canted by
/// `cant_deg` (tip outward for y0 ≥ 0). The leading edge prefers `x_le_pref` but moves forward
/// until both trailing edges lie at or forward of `x_min`.
fn fin(c: &Ctx, spec: FinSpec) -> Fin {
    let FinSpec { y0, z_root, h, area, up, cant_deg, x_le_pref } = spec;
    let r = &c.r;
    let h = h.max(0.3);
    let taper = if c.e.tail_type.value == TailType::T { 0.8 } else { r.taper_v };
    let cr = (2.0 * area / h / (1.0 + taper)).min(0.3 * c.len);
    let ct = taper * cr;
    let shift = h * r.sweep_v_deg.to_radians().tan();
    let x_min = -c.len + if matches!(c.fam, Family::Transport | Family::BizJet) { 0.01 * c.len } else { 0.0 };
    let x_le_min = x_min + cr.max(shift + ct);
    let x_le = x_le_pref.map_or(x_le_min, |p| p.max(x_le_min));
    let side = if y0 < 0.0 { -1.0 } else { 1.0 };
    let root_le = P3::new(x_le, y0, z_root);
    let tip_le = P3::new(x_le - shift, y0 + side * h * cant_deg.to_radians().tan(), z_root - up * h);
    let s = [Section { le: root_le, chord_ft: cr, t_c: 0.1 }, Section { le: tip_le, chord_ft: ct, t_c: 0.1 }];
    let cant = cant_deg.to_radians() * side;
    let thick = V3::new(0.0, cant.cos(), cant.sin() * up);
    Fin { mesh: panel(&s, -V3::x(), thick, 6), tip_le, tip_chord: ct, root_le, root_chord: cr }
}

/// Tailplane trapezoid of the rules, its root LE as far aft as the length allows or at `pref`.
fn tailplane(c: &Ctx, pref: Option<f64>, z: f64, dihedral_deg: f64) -> (Mesh, Trapezoid, f64) {
    let r = &c.r;
    let area = r.sh_over_s * c.area;
    let span = (r.ar_h * area).sqrt().min(0.45 * c.span);
    let cr = 2.0 * area / (span * (1.0 + r.taper_h));
    let sweep_c4 = (r.sweep_h_deg.to_radians().tan() - (1.0 - r.taper_h) * cr / (2.0 * span)).atan().to_degrees();
    let t = Trapezoid {
        span_ft: span,
        area_ft2: area,
        taper: r.taper_h,
        sweep_c4_deg: sweep_c4,
        dihedral_deg,
        t_c: (0.1, 0.09),
    };
    let x_min =
        -c.len + if matches!(c.fam, Family::Transport | Family::BizJet) { 0.015 * c.len } else { 0.005 * c.len };
    let x_le_min = x_min + cr.max(t.le_shift_ft() + r.taper_h * cr);
    let x_le = pref.map_or(x_le_min, |p| p.max(x_le_min));
    (t.planform(x_le, z).mesh(6), t, x_le)
}

/// All tail parts; `z_fin_top` is the fin-tip height from the height budget.
pub(super) fn tails(c: &Ctx, z_fin_top: f64) -> Vec<(String, Mesh)> {
    let mut out = Vec::new();
    let e = c.e;
    let sv = c.r.sv_over_s * c.area;
    let x_tail = -0.9 * c.len;
    let top_at = |x: f64| c.fus.section(x).top_z();
    let z_root = top_at(x_tail) + 0.25 * c.fus.section(x_tail).hh_ft;
    match e.tail_type.value {
        // Wingtip fins belong to the small fixed-wing UAS builder (the catalogue allows them
        // only for class uas-fixed).
        TailType::None | TailType::WingtipFins => {}
        TailType::Conventional | TailType::T | TailType::Cruciform => {
            let f = fin(
                c,
                FinSpec { y0: 0.0, z_root, h: z_root - z_fin_top, area: sv, up: 1.0, cant_deg: 0.0, x_le_pref: None },
            );
            let hz = match e.tail_type.value {
                TailType::T => (z_fin_top + 0.04 * f.tip_chord, f.tip_le.x),
                TailType::Cruciform => {
                    let k = 0.45;
                    (z_root - k * (z_root - z_fin_top), f.root_le.x + k * (f.tip_le.x - f.root_le.x))
                }
                _ => (c.fus.section(-0.95 * c.len).zc_ft, f.root_le.x - 0.2 * f.root_chord),
            };
            let dihedral =
                if e.tail_type.value == TailType::Conventional && c.fam == Family::Transport { 6.0 } else { 0.0 };
            let pref = (e.tail_type.value != TailType::Conventional).then_some(hz.1);
            let (m, _, _) = tailplane(c, pref, hz.0, dihedral);
            out.push(("fin".to_string(), f.mesh));
            out.push(("tailplane".to_string(), m));
        }
        TailType::Twin if c.fam == Family::Fighter => {
            let x = -0.88 * c.len;
            let sec = c.fus.section(x);
            let zr = sec.top_z() + 0.3 * sec.hh_ft;
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                let f = fin(
                    c,
                    FinSpec {
                        y0: s * 0.3 * e.fuselage_width_ft.value,
                        z_root: zr,
                        h: zr - z_fin_top,
                        area: 0.5 * sv,
                        up: 1.0,
                        cant_deg: 20.0,
                        x_le_pref: None,
                    },
                );
                out.push((format!("fin_{side}"), f.mesh));
            }
            let (m, _, _) = tailplane(c, None, sec.zc_ft, 0.0);
            out.push(("tailplane".to_string(), m));
        }
        TailType::Twin
            if e.engine_placement.value == super::catalog::EnginePlacement::Wing
                && e.engine_type.value == EngineType::Jet =>
        {
            // Fins on the mid-wing nacelles (SR-71).
            let y = 0.42 * 0.5 * c.span;
            let st = c.wing.at(y);
            let zr = st.z_ft;
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                let f = fin(
                    c,
                    FinSpec {
                        y0: s * y,
                        z_root: zr,
                        h: zr - z_fin_top,
                        area: 0.5 * sv,
                        up: 1.0,
                        cant_deg: -15.0,
                        x_le_pref: None,
                    },
                );
                out.push((format!("fin_{side}"), f.mesh));
            }
        }
        TailType::Twin => {
            let zh = c.fus.section(-0.95 * c.len).zc_ft - 0.3 * c.fus.section(-0.95 * c.len).hh_ft;
            let (m, t, x_le) = tailplane(c, None, zh, 0.0);
            out.push(("tailplane".to_string(), m));
            let p = t.planform(x_le, zh);
            let tip = p.stations[1];
            let zr = zh + 0.25 * (zh - z_fin_top);
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                let f = fin(
                    c,
                    FinSpec {
                        y0: s * 0.97 * tip.y_ft,
                        z_root: zr,
                        h: zr - z_fin_top,
                        area: 0.55 * sv,
                        up: 1.0,
                        cant_deg: 0.0,
                        x_le_pref: Some(tip.x_le_ft + 0.1 * tip.chord_ft),
                    },
                );
                out.push((format!("fin_{side}"), f.mesh));
            }
        }
        TailType::V => {
            let inverted = e.has_inverted_tail();
            let gamma = if inverted {
                45f64
            } else if e.engine_type.value == EngineType::Jet {
                50.0
            } else {
                33.0
            }
            .to_radians();
            let area_panel = 0.5 * (c.r.sh_over_s + c.r.sv_over_s) * c.area;
            let sec = c.fus.section(x_tail);
            let (zr, s_len) = if inverted {
                (sec.zc_ft, (3.0 * area_panel).sqrt())
            } else {
                let zr = sec.top_z() + 0.3 * sec.hh_ft;
                // Tip height minus the tip half-thickness (5 % of the tip chord, normal to the panel).
                let mut s_len = ((zr - z_fin_top) / gamma.sin()).max(0.5);
                for _ in 0..3 {
                    let ct = 0.6 * (2.0 * area_panel / s_len / 1.6).min(0.3 * c.len);
                    s_len = ((zr - z_fin_top - 0.06 * ct * gamma.cos()) / gamma.sin()).max(0.5);
                }
                (zr, s_len)
            };
            let taper = 0.6;
            let cr = (2.0 * area_panel / s_len / (1.0 + taper)).min(0.3 * c.len);
            let shift = s_len * 30f64.to_radians().tan();
            let x_le = -c.len + cr.max(shift + taper * cr);
            let up = if inverted { -1.0 } else { 1.0 };
            for (side, s) in [("left", -1.0), ("right", 1.0)] {
                let root = P3::new(x_le, 0.0, zr);
                let tip = P3::new(x_le - shift, s * s_len * gamma.cos(), zr - up * s_len * gamma.sin());
                out.push((format!("v_tail_{side}"), surface(root, tip, (cr, taper * cr), 0.1)));
            }
            if inverted {
                let zb = sec.bottom_z() - 0.2 * sec.hh_ft;
                let f = fin(
                    c,
                    FinSpec {
                        y0: 0.0,
                        z_root: zb,
                        h: 0.4 * e.fuselage_height_ft.value,
                        area: 0.03 * c.area,
                        up: -1.0,
                        cant_deg: 0.0,
                        x_le_pref: None,
                    },
                );
                out.push(("ventral_fin".to_string(), f.mesh));
            }
        }
    }
    out
}

/// Winglets from the wing tips out to the winglet span `span_w_ft`, rising 0.065·span (≤ 8 ft).
pub(super) fn winglets(c: &Ctx, span_w_ft: f64) -> Vec<(&'static str, Mesh)> {
    let tip = c.wing.at(0.5 * c.span);
    let dy = 0.5 * (span_w_ft - c.span);
    let h = (0.065 * c.span).min(8.0);
    [("left", -1.0), ("right", 1.0)]
        .into_iter()
        .map(|(side, s)| {
            let root = P3::new(tip.x_le_ft, s * tip.y_ft, tip.z_ft);
            let top = P3::new(tip.x_le_ft - 0.6 * tip.chord_ft, s * (tip.y_ft + dy), tip.z_ft - h);
            (side, surface(root, top, (tip.chord_ft, 0.35 * tip.chord_ft), 0.08))
        })
        .collect()
}
