//! The per-configuration result object of the reference `vectors.jsonl` (field names, units
//! and encodings of `reference/daidalus-v2.0.1/README.md`): one JSON object per evaluation.
//!
//! Units: bands in compass deg / kt / fpm / ft; resolutions likewise; recovery time s, sizes
//! nmi and ft; non-finite numbers as the strings `"NaN"`, `"Infinity"`, `"-Infinity"`.

use serde_json::{Map, Value, json};

use super::bands::{Band, FamilyBands};
use super::eval::Evaluation;
use super::guidance::{degas_codes, to_units};
use super::si;

/// A double as JSON: finite → number, otherwise the reference's strings.
pub fn num(x: f64) -> Value {
    if x.is_nan() {
        Value::from("NaN")
    } else if x == f64::INFINITY {
        Value::from("Infinity")
    } else if x == f64::NEG_INFINITY {
        Value::from("-Infinity")
    } else {
        Value::from(x)
    }
}

fn bands_json(b: &[Band], factor: f64) -> Value {
    Value::Array(to_units(b, factor).iter().map(|b| json!([num(b.lo), num(b.hi), b.region.as_str()])).collect())
}

fn recovery_json(f: &FamilyBands) -> Value {
    let r = &f.recovery;
    json!({
        "time_s": num(r.time_s),
        "nfactor": r.nfactor,
        "h_dist_nmi": num(r.h_dist_m / si::NMI),
        "v_dist_ft": num(r.v_dist_m / si::FT),
    })
}

/// Evaluates everything the reference records and returns the result object.
pub fn result_object(e: &Evaluation) -> Value {
    let hdir = e.hdir_bands();
    let hs = e.hs_bands();
    let vs = e.vs_bands();
    let alt = e.alt_bands();
    let own = e.ownship();
    let mut m = Map::new();
    m.insert("alert_level".into(), Value::from(e.alert_level()));
    m.insert("hdir_bands".into(), bands_json(&hdir.bands, si::DEG));
    m.insert("hs_bands".into(), bands_json(&hs.bands, si::KNOT));
    m.insert("vs_bands".into(), bands_json(&vs.bands, si::FPM));
    m.insert("alt_bands".into(), bands_json(&alt.bands, si::FT));
    m.insert("preferred_hdir_right".into(), Value::from(hdir.preferred_up));
    m.insert("preferred_hs_up".into(), Value::from(hs.preferred_up));
    m.insert("preferred_vs_up".into(), Value::from(vs.preferred_up));
    m.insert("preferred_alt_up".into(), Value::from(alt.preferred_up));
    m.insert(
        "resolution".into(),
        json!({
            "hdir_right_deg": num(hdir.resolution_up / si::DEG),
            "hdir_left_deg": num(hdir.resolution_down / si::DEG),
            "hs_up_kt": num(hs.resolution_up / si::KNOT),
            "hs_down_kt": num(hs.resolution_down / si::KNOT),
            "vs_up_fpm": num(vs.resolution_up / si::FPM),
            "vs_down_fpm": num(vs.resolution_down / si::FPM),
            "alt_up_ft": num(alt.resolution_up / si::FT),
            "alt_down_ft": num(alt.resolution_down / si::FT),
        }),
    );
    m.insert(
        "recovery".into(),
        json!({"hdir": recovery_json(&hdir), "hs": recovery_json(&hs), "vs": recovery_json(&vs), "alt": recovery_json(&alt)}),
    );
    let lc: Vec<Value> = e
        .level_conflicts()
        .iter()
        .enumerate()
        .map(|(i, c)| json!({"level": i + 1, "conflict": c.conflict(), "t_in_s": num(c.time_in), "t_out_s": num(c.time_out)}))
        .collect();
    m.insert("level_conflicts".into(), Value::Array(lc));
    let trk_deg = own.v.trk().rem_euclid(std::f64::consts::TAU) / si::DEG;
    let codes = degas_codes(&to_units(&hdir.bands, si::DEG), &to_units(&alt.bands, si::FT), trk_deg, own.s.z / si::FT);
    m.insert("degas_heading_codes".into(), Value::from(codes.heading.clone()));
    m.insert(
        "degas_alt_pairs".into(),
        Value::Array(codes.alt_pairs.iter().map(|(a, c)| json!([num(*a), c])).collect()),
    );
    Value::Object(m)
}
