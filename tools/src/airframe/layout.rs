//! Design rules: proportions that the catalogue does not give, by airframe family.
//!
//! All values are estimates from common aircraft-design practice (tail-area ratios, taper,
//! thickness, wing position along the fuselage); `docs/airframes.md` lists them.

use super::catalog::{EngineInstallation, EngineType, Entry};

/// Airframe family: selects the proportion rules.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Single-engine light aircraft (piston or turboprop in the nose).
    GaSingle,
    /// Piston twins.
    LightTwin,
    /// Multi-engine turboprops (and the tiltrotor).
    Turboprop,
    /// Jets spanning less than 80 ft.
    BizJet,
    /// Jets spanning 80 ft or more.
    Transport,
    /// Jets with internal engines spanning less than 70 ft.
    Fighter,
}

/// Proportions of one family.
#[derive(Debug, Clone, Copy)]
pub struct Rules {
    /// Horizontal-tail area / wing area.
    pub sh_over_s: f64,
    /// Vertical-tail area / wing area (all fins together).
    pub sv_over_s: f64,
    /// Horizontal-tail aspect ratio.
    pub ar_h: f64,
    /// Horizontal-tail taper ratio.
    pub taper_h: f64,
    /// Horizontal-tail leading-edge sweep, deg.
    pub sweep_h_deg: f64,
    /// Fin taper ratio.
    pub taper_v: f64,
    /// Fin leading-edge sweep, deg.
    pub sweep_v_deg: f64,
    /// Wing taper ratio (tip / root chord).
    pub taper: f64,
    /// Wing thickness ratio at root and tip.
    pub t_c: (f64, f64),
    /// Wing mean-aerodynamic-chord quarter point, fraction of length from the nose.
    pub x_ac_frac: f64,
}

/// Family of an entry.
pub fn family(e: &Entry) -> Family {
    let span = e.wingspan_ft.as_ref().map_or(0.0, |s| s.value);
    match e.engine_type.value {
        EngineType::Jet if e.installation() == Some(EngineInstallation::Internal) && span < 70.0 => Family::Fighter,
        EngineType::Jet if span >= 80.0 => Family::Transport,
        EngineType::Jet => Family::BizJet,
        EngineType::Turboprop | EngineType::Turboshaft if e.num_engines.value >= 2 => Family::Turboprop,
        EngineType::Piston if e.num_engines.value >= 2 => Family::LightTwin,
        _ => Family::GaSingle,
    }
}

/// Proportion rules of a family.
pub fn rules(f: Family) -> Rules {
    match f {
        Family::GaSingle => Rules {
            sh_over_s: 0.20,
            sv_over_s: 0.11,
            ar_h: 4.0,
            taper_h: 0.7,
            sweep_h_deg: 3.0,
            taper_v: 0.55,
            sweep_v_deg: 30.0,
            taper: 0.7,
            t_c: (0.15, 0.12),
            x_ac_frac: 0.36,
        },
        Family::LightTwin => Rules {
            sh_over_s: 0.22,
            sv_over_s: 0.14,
            ar_h: 4.0,
            taper_h: 0.7,
            sweep_h_deg: 3.0,
            taper_v: 0.55,
            sweep_v_deg: 35.0,
            taper: 0.6,
            t_c: (0.15, 0.12),
            x_ac_frac: 0.40,
        },
        Family::Turboprop => Rules {
            sh_over_s: 0.22,
            sv_over_s: 0.17,
            ar_h: 4.5,
            taper_h: 0.6,
            sweep_h_deg: 8.0,
            taper_v: 0.55,
            sweep_v_deg: 35.0,
            taper: 0.5,
            t_c: (0.17, 0.12),
            x_ac_frac: 0.43,
        },
        Family::BizJet => Rules {
            sh_over_s: 0.25,
            sv_over_s: 0.18,
            ar_h: 4.0,
            taper_h: 0.5,
            sweep_h_deg: 30.0,
            taper_v: 0.6,
            sweep_v_deg: 40.0,
            taper: 0.4,
            t_c: (0.13, 0.10),
            x_ac_frac: 0.52,
        },
        Family::Transport => Rules {
            sh_over_s: 0.26,
            sv_over_s: 0.20,
            ar_h: 4.5,
            taper_h: 0.35,
            sweep_h_deg: 33.0,
            taper_v: 0.35,
            sweep_v_deg: 38.0,
            taper: 0.27,
            t_c: (0.14, 0.10),
            x_ac_frac: 0.45,
        },
        Family::Fighter => Rules {
            sh_over_s: 0.20,
            sv_over_s: 0.12,
            ar_h: 2.5,
            taper_h: 0.35,
            sweep_h_deg: 45.0,
            taper_v: 0.35,
            sweep_v_deg: 45.0,
            taper: 0.25,
            t_c: (0.05, 0.04),
            x_ac_frac: 0.56,
        },
    }
}

/// Jet types with long low-bypass nacelles (first-generation turbofans and turbojets).
pub const LOW_BYPASS: &[&str] =
    &["b703", "k35e", "b52", "c141", "b721", "b722", "b731", "b732", "dc91", "dc93", "dc95", "vc10"];

/// Jet nacelle diameter and length, ft: d = k·√(S/n) with k = 0.26 (high bypass) or 0.19 (low
/// bypass); length 1.8·d or 3.0·d.
pub fn jet_nacelle_ft(e: &Entry, wing_area_ft2: f64) -> (f64, f64) {
    let n = e.num_engines.value.max(1) as f64;
    let low = LOW_BYPASS.contains(&e.icao.as_str());
    let d = if low { 0.19 } else { 0.26 } * (wing_area_ft2 / n).sqrt();
    (d, if low { 3.0 * d } else { 1.8 * d })
}

/// Propeller diameter, ft: piston single 0.48·√S, piston multi 0.65·√(S/n) (≤ 11.5 ft),
/// turboprop single 0.53·√S, turboprop multi 0.75·√(S/n).
pub fn propeller_diameter_ft(e: &Entry, wing_area_ft2: f64) -> f64 {
    let n = e.num_engines.value.max(1) as f64;
    match (e.engine_type.value, n > 1.0) {
        (EngineType::Piston, false) => 0.48 * wing_area_ft2.sqrt(),
        (EngineType::Piston, true) => (0.65 * (wing_area_ft2 / n).sqrt()).min(11.5),
        (_, false) => 0.53 * wing_area_ft2.sqrt(),
        (_, true) => 0.75 * (wing_area_ft2 / n).sqrt(),
    }
}

/// Propeller blade count (estimate by type; published counts where well known).
pub fn propeller_blades(e: &Entry) -> usize {
    match e.icao.as_str() {
        "dh8d" | "at72" | "d328" => 6,
        "sh33" => 5,
        "c208" | "e110" | "e121" | "dc3" | "sw4" | "pa46" | "be60" | "pa31" => 3,
        _ => match e.engine_type.value {
            EngineType::Piston => 2,
            _ => 4,
        },
    }
}
