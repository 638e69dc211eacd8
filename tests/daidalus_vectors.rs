//! DAIDALUS v2.0.1 reference vectors (`reference/daidalus-v2.0.1/vectors.jsonl`, avoidance.md
//! §7.1): alert levels, band families, DEGAS codes, level conflicts and the stand-alone WCV_TAUMOD
//! detector, for both shipped configurations. Prints match rates per field.

use std::collections::BTreeMap;

use seebeseen::daa::bands::{Band, FamilyBands};
use seebeseen::daa::detector::{Detector, WcvKind, WcvTable, dcpa, tcpa};
use seebeseen::daa::guidance::degas_codes;
use seebeseen::daa::{Config, Evaluation, Region, TrafficState, UserState, conf_file, si};
use serde_json::Value;

use crate::util::reference;

fn num(v: &Value) -> f64 {
    match v {
        Value::Number(n) => n.as_f64().unwrap(),
        Value::String(s) => match s.as_str() {
            "NaN" => f64::NAN,
            "Infinity" => f64::INFINITY,
            "-Infinity" => f64::NEG_INFINITY,
            _ => panic!("bad number {s}"),
        },
        _ => panic!("not a number: {v}"),
    }
}

fn user(v: &Value) -> UserState {
    UserState {
        sx_nmi: num(&v["sx_nmi"]),
        sy_nmi: num(&v["sy_nmi"]),
        sz_ft: num(&v["sz_ft"]),
        vx_kt: num(&v["vx_kt"]),
        vy_kt: num(&v["vy_kt"]),
        vz_fpm: num(&v["vz_fpm"]),
    }
}

fn same(a: f64, b: f64, tol: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b || (a - b).abs() <= tol * b.abs().max(1.0)
}

/// Outcome of comparing a band list: identical shape and endpoints, same shape only, or different.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Cmp {
    Equal,
    ShapeOnly,
    Different,
}

fn cmp_bands(ours: &[Band], factor: f64, refb: &Value, tol: f64) -> Cmp {
    let r = refb.as_array().unwrap();
    if r.len() != ours.len() {
        return Cmp::Different;
    }
    let mut ends = true;
    for (o, x) in ours.iter().zip(r) {
        let x = x.as_array().unwrap();
        if o.region != Region::parse(x[2].as_str().unwrap()).unwrap() {
            return Cmp::Different;
        }
        ends &= same(o.lo / factor, num(&x[0]), tol) && same(o.hi / factor, num(&x[1]), tol);
    }
    if ends { Cmp::Equal } else { Cmp::ShapeOnly }
}

#[derive(Default)]
struct Tally {
    ok: BTreeMap<&'static str, (usize, usize, Vec<i64>)>,
}

impl Tally {
    fn add(&mut self, field: &'static str, ok: bool, id: i64) {
        let e = self.ok.entry(field).or_default();
        e.1 += 1;
        if ok {
            e.0 += 1;
        } else if e.2.len() < 5 {
            e.2.push(id);
        }
    }
    fn rate(&self, field: &str) -> f64 {
        let e = &self.ok[field];
        e.0 as f64 / e.1 as f64
    }
    fn print(&self, name: &str) {
        for (f, (ok, n, ex)) in &self.ok {
            println!("{name:>14} {f:<22} {ok:>6}/{n:<6} {:>8.4} %  examples {ex:?}", 100.0 * *ok as f64 / *n as f64);
        }
    }
}

fn family(
    t: &mut Tally,
    key: &'static str,
    shape_key: &'static str,
    fb: &FamilyBands,
    factor: f64,
    r: &Value,
    id: i64,
) {
    let c = cmp_bands(&fb.bands, factor, r, 1e-9);
    t.add(shape_key, c != Cmp::Different, id);
    t.add(key, c == Cmp::Equal, id);
}

fn check_config(rec: &Value, cfg: &Config, key: &str, t: &mut Tally, cells: &mut (usize, usize), degas: bool) {
    let id = rec["id"].as_i64().unwrap();
    let own_u = user(&rec["own"]);
    let own = TrafficState::from_user(&own_u);
    let intr = TrafficState::from_user(&user(&rec["intruder"]));
    let r = &rec[key];
    let e = Evaluation::new(cfg, 1, own, intr).unwrap();
    t.add("alert_level", e.alert_level() as i64 == r["alert_level"].as_i64().unwrap(), id);
    let lc = e.level_conflicts();
    let lc_ok = r["level_conflicts"].as_array().unwrap().iter().zip(&lc).all(|(x, c)| {
        x["conflict"].as_bool().unwrap() == c.conflict()
            && same(c.time_in, num(&x["t_in_s"]), 1e-9)
            && same(c.time_out, num(&x["t_out_s"]), 1e-9)
    });
    t.add("level_conflicts", lc_ok, id);
    let hdir = e.hdir_bands();
    family(t, "hdir_bands", "hdir_shape", &hdir, si::DEG, &r["hdir_bands"], id);
    let alt = e.alt_bands();
    family(t, "alt_bands", "alt_shape", &alt, si::FT, &r["alt_bands"], id);
    if degas {
        let hd: Vec<Band> = seebeseen::daa::guidance::to_units(&hdir.bands, si::DEG);
        let al: Vec<Band> = seebeseen::daa::guidance::to_units(&alt.bands, si::FT);
        let trk = own_u.vx_kt.atan2(own_u.vy_kt).to_degrees().rem_euclid(360.0);
        let codes = degas_codes(&hd, &al, trk, own_u.sz_ft);
        let rh: Vec<i64> = r["degas_heading_codes"].as_array().unwrap().iter().map(|x| x.as_i64().unwrap()).collect();
        let n_ok = codes.heading.iter().zip(&rh).filter(|(a, b)| i64::from(**a) == **b).count();
        cells.0 += n_ok;
        cells.1 += rh.len();
        t.add("degas_heading_codes", n_ok == rh.len(), id);
        let ra = r["degas_alt_pairs"].as_array().unwrap();
        let alt_ok = ra.iter().zip(&codes.alt_pairs).all(|(x, p)| {
            let x = x.as_array().unwrap();
            num(&x[0]) == p.0 && x[1].as_i64().unwrap() == i64::from(p.1)
        });
        t.add("degas_alt_pairs", alt_ok, id);
    }
    let hs = e.hs_bands();
    family(t, "hs_bands", "hs_shape", &hs, si::KNOT, &r["hs_bands"], id);
    let vs = e.vs_bands();
    family(t, "vs_bands", "vs_shape", &vs, si::FPM, &r["vs_bands"], id);
    let rec_ok = |fb: &FamilyBands, x: &Value| {
        same(fb.recovery.time_s, num(&x["time_s"]), 1e-9) && fb.recovery.nfactor == x["nfactor"].as_i64().unwrap()
    };
    let rr = &r["recovery"];
    t.add("recovery_hdir", rec_ok(&hdir, &rr["hdir"]), id);
    t.add("recovery_alt", rec_ok(&alt, &rr["alt"]), id);
    t.add("recovery_hs", rec_ok(&hs, &rr["hs"]), id);
    t.add("recovery_vs", rec_ok(&vs, &rr["vs"]), id);
    let res = &r["resolution"];
    let res_ok = |fb: &FamilyBands, up: &str, down: &str, f: f64| {
        same(fb.resolution_up / f, num(&res[up]), 1e-9) && same(fb.resolution_down / f, num(&res[down]), 1e-9)
    };
    t.add("resolution_hdir", res_ok(&hdir, "hdir_right_deg", "hdir_left_deg", si::DEG), id);
    t.add("resolution_alt", res_ok(&alt, "alt_up_ft", "alt_down_ft", si::FT), id);
    t.add("preferred_hdir", hdir.preferred_up == r["preferred_hdir_right"].as_bool().unwrap(), id);
    t.add("preferred_alt", alt.preferred_up == r["preferred_alt_up"].as_bool().unwrap(), id);
}

fn check_wcv(rec: &Value, t: &mut Tally) {
    let id = rec["id"].as_i64().unwrap();
    let own = TrafficState::from_user(&user(&rec["own"]));
    let intr = TrafficState::from_user(&user(&rec["intruder"]));
    let w = &rec["wcv_taumod_do365a_corrective"];
    let table = WcvTable { dthr_m: 0.66 * si::NMI, zthr_m: 450.0 * si::FT, tthr_s: 35.0, tcoa_s: 0.0 };
    let det = Detector::Wcv(WcvKind::Taumod, table);
    let (s, v) = own.relative_to(&intr);
    t.add("wcv_violation", det.violation(s, v) == w["violation"].as_bool().unwrap(), id);
    let cd = det.conflict_detection(s, v, 0.0, 180.0);
    let ok = cd.conflict() == w["conflict"].as_bool().unwrap()
        && (!cd.conflict()
            || (same(cd.time_in, num(&w["t_in_s"]), 1e-9) && same(cd.time_out, num(&w["t_out_s"]), 1e-9)));
    t.add("wcv_interval", ok, id);
    let tc = tcpa(s.h(), v.h()).max(0.0);
    t.add("wcv_tcpa", same(tc, num(&w["tcpa_s"]), 1e-9), id);
    let dc = s.h().linear(v.h(), tc).norm() / si::NMI;
    t.add(
        "wcv_dcpa",
        same(dc, num(&w["dcpa_nmi"]), 1e-9) || same(dcpa(s.h(), v.h()) / si::NMI, num(&w["dcpa_nmi"]), 1e-9),
        id,
    );
    let tm = seebeseen::daa::detector::taumod(table.dthr_m, s.h(), v.h());
    t.add("wcv_taumod", same(tm, num(&w["taumod_s"]), 1e-9), id);
}

#[test]
fn daidalus_v201_vectors_match() {
    let Some(dir) = reference::path("daidalus-v2.0.1") else { return };
    let text = std::fs::read_to_string(dir.join("vectors.jsonl")).unwrap();
    let noncoop = conf_file::read(&dir.join("DEGAS_noncoop.conf")).unwrap();
    let do365 = conf_file::read(&dir.join("DO_365A_no_SUM.conf")).unwrap();
    let limit: usize = std::env::var("DAA_VECTORS_LIMIT").ok().and_then(|s| s.parse().ok()).unwrap_or(usize::MAX);
    let (mut a, mut b, mut w) = (Tally::default(), Tally::default(), Tally::default());
    let mut cells = (0, 0);
    let mut dummy = (0, 0);
    for line in text.lines().take(limit) {
        let rec: Value = serde_json::from_str(line).unwrap();
        check_config(&rec, &noncoop, "degas_noncoop", &mut a, &mut cells, true);
        check_config(&rec, &do365, "do365a_no_sum", &mut b, &mut dummy, false);
        check_wcv(&rec, &mut w);
    }
    a.print("degas_noncoop");
    b.print("do365a_no_sum");
    w.print("wcv_taumod");
    let cell_rate = cells.0 as f64 / cells.1 as f64;
    println!("degas heading cells {}/{} = {:.5} %", cells.0, cells.1, 100.0 * cell_rate);
    // The match-rate thresholds (docs/daa.md, "Validation").
    assert!(a.rate("alert_level") >= 0.999 && b.rate("alert_level") >= 0.999);
    assert!(a.rate("degas_heading_codes") >= 0.99 && cell_rate >= 0.999);
    assert!(a.rate("degas_alt_pairs") >= 0.99);
    // Regression guards a little below the measured rates (docs/daa.md lists them).
    for t in [&a, &b] {
        assert!(t.rate("level_conflicts") >= 0.999);
        for f in ["hdir_bands", "hs_bands", "vs_bands", "recovery_hdir", "recovery_hs", "recovery_vs"] {
            assert!(t.rate(f) >= 0.999, "{f}");
        }
        assert!(t.rate("alt_bands") >= 0.999 && t.rate("recovery_alt") >= 0.998);
        assert!(t.rate("preferred_hdir") >= 0.999 && t.rate("resolution_hdir") >= 0.999);
        assert!(t.rate("preferred_alt") >= 0.999 && t.rate("resolution_alt") >= 0.999);
    }
    assert!(w.rate("wcv_interval") >= 0.999 && w.rate("wcv_violation") >= 0.999);
}
