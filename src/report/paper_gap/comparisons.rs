//! The comparisons of the section: each factor switch (from its default level to an
//! alternative) and the Fig. 7 comparison (each rotorcraft set against the fixed-wing set), as
//! pairs of configurations that differ only in the switched parameters.
//!
//! - `acquisition_draw`: `per-step` → each other draw; `area_source`: `seebeseen` → each other
//!   source (when the default level is absent, the first level present is the baseline);
//! - scan, per reading of [`READINGS`]: its uniform level → its weighted level;
//! - pairing: the rotorcraft-vs-rotorcraft set → the fixed-wing-ownship-vs-rotorcraft set
//!   (matched on everything but the set and its airframes);
//! - rotorcraft vs fixed-wing (a finding, not a factor): the fixed-wing-vs-fixed-wing set →
//!   each set with a rotorcraft.
//!
//! Configurations of one set fly the same encounters (paired bootstrap); configurations of two
//! sets are independent samples.

use super::levels::{
    ACQUISITION_DRAW, AREA_SOURCE, DEFAULT_AREA, DEFAULT_DRAW, ENCOUNTER_SET, READINGS, SCAN, Space, role_of,
};
use std::collections::HashMap;

/// One comparison: Δ = RR(`to`) − RR(`from`) per matched pair of configurations.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Factor name (`acquisition_draw`, `area_source`, `scan (expected-value reading)`,
    /// `pairing`, `rotorcraft vs fixed-wing`).
    pub factor: String,
    /// Baseline level.
    pub from: String,
    /// Alternative level.
    pub to: String,
    /// The two configurations of a pair fly the same encounters.
    pub paired: bool,
    /// A model switch (a candidate for "explains the gap"); `false` for the Fig. 7 comparison.
    pub is_factor: bool,
    /// The scan reading, for scan factors.
    pub reading: Option<&'static str>,
    /// (baseline configuration, alternative configuration) indices into the [`Space`].
    pub pairs: Vec<(usize, usize)>,
}

/// Pairs (i, j) with `from(i)`, `to(j)` and equal values outside the columns `skip`.
fn match_pairs(
    space: &Space<'_>,
    skip: &[usize],
    from: impl Fn(usize) -> bool,
    to: impl Fn(usize) -> bool,
) -> Vec<(usize, usize)> {
    let n = space.rows.len();
    let mut by_key: HashMap<Vec<&str>, Vec<usize>> = HashMap::new();
    for j in (0..n).filter(|&j| to(j)) {
        by_key.entry(space.key(j, skip)).or_default().push(j);
    }
    let mut out = Vec::new();
    for i in (0..n).filter(|&i| from(i)) {
        if let Some(js) = by_key.get(&space.key(i, skip)) {
            out.extend(js.iter().filter(|&&j| j != i).map(|&j| (i, j)));
        }
    }
    out
}

/// A factor the results cannot measure.
#[derive(Debug, Clone, PartialEq)]
pub struct Absent {
    /// Factor name (as [`Comparison::factor`]).
    pub factor: String,
    /// Why: the levels missing.
    pub reason: String,
}

impl std::fmt::Display for Absent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.factor, self.reason)
    }
}

fn absent(factor: impl Into<String>, reason: impl Into<String>) -> Absent {
    Absent { factor: factor.into(), reason: reason.into() }
}

/// The comparisons present in the results, and the factors that are absent.
pub fn comparisons(space: &Space<'_>) -> (Vec<Comparison>, Vec<Absent>) {
    let (mut out, mut absent) = (Vec::new(), Vec::new());
    for (name, default) in [(ACQUISITION_DRAW, DEFAULT_DRAW), (AREA_SOURCE, DEFAULT_AREA)] {
        let col = space.col(name);
        let levels = space.levels(col);
        if levels.len() < 2 {
            absent.push(self::absent(name, format!("one level ({})", levels.join(", "))));
            continue;
        }
        let base = if levels.iter().any(|l| l == default) { default.to_string() } else { levels[0].clone() };
        for alt in levels.iter().filter(|l| **l != base) {
            let pairs = match_pairs(space, &[col], |i| space.value(i, col) == base, |j| space.value(j, col) == alt);
            let (paired, is_factor, reading) = (true, true, None);
            out.push(Comparison {
                factor: name.into(),
                from: base.clone(),
                to: alt.clone(),
                paired,
                is_factor,
                reading,
                pairs,
            });
        }
    }
    let scan = space.col(SCAN);
    let scans = space.levels(scan);
    for r in READINGS {
        let factor = format!("scan ({} reading)", r.name);
        if !(scans.iter().any(|s| s == r.uniform) && scans.iter().any(|s| s == r.weighted)) {
            absent.push(self::absent(factor, format!("needs scans {} and {}", r.uniform, r.weighted)));
            continue;
        }
        let pairs =
            match_pairs(space, &[scan], |i| space.value(i, scan) == r.uniform, |j| space.value(j, scan) == r.weighted);
        let (from, to) = (r.uniform.to_string(), r.weighted.to_string());
        out.push(Comparison { factor, from, to, paired: true, is_factor: true, reading: Some(r.name), pairs });
    }
    // Sets by role, from their airframe columns (docs/report.md, "Against the paper").
    let set_col = space.col(ENCOUNTER_SET);
    let skip = [set_col, space.col("ownship"), space.col("intruder")];
    let sets = space.levels(set_col);
    let role = |set: &str| {
        let roles: Vec<_> =
            (0..space.rows.len()).filter(|&i| space.value(i, set_col) == set).map(|i| role_of(space.rows[i])).collect();
        roles.iter().all(|r| *r == roles[0]).then(|| roles[0])
    };
    let roles: Vec<(String, Option<super::levels::SetRole>)> = sets.iter().map(|s| (s.clone(), role(s))).collect();
    let with = |f: &dyn Fn(&super::levels::SetRole) -> bool| -> Vec<String> {
        roles.iter().filter(|(_, r)| r.as_ref().is_some_and(f)).map(|(s, _)| s.clone()).collect()
    };
    let rr = with(&|r| r.own_rotor && r.int_rotor);
    let fr = with(&|r| !r.own_rotor && r.int_rotor);
    let fw = with(&|r| r.fixed_wing());
    let rotor = with(&|r| r.any_rotor());
    let mut set_pairs = |factor: &str, is_factor: bool, from: &[String], to: &[String]| {
        for a in from {
            for b in to.iter().filter(|b| *b != a) {
                let pairs =
                    match_pairs(space, &skip, |i| space.value(i, set_col) == a, |j| space.value(j, set_col) == b);
                let (from, to) = (a.clone(), b.clone());
                out.push(Comparison {
                    factor: factor.into(),
                    from,
                    to,
                    paired: false,
                    is_factor,
                    reading: None,
                    pairs,
                });
            }
        }
    };
    if rr.is_empty() || fr.is_empty() {
        let why = "needs a rotorcraft-vs-rotorcraft set and a fixed-wing-ownship-vs-rotorcraft-intruder set";
        absent.push(self::absent("pairing", why));
    } else {
        set_pairs("pairing", true, &rr, &fr);
    }
    if !fw.is_empty() && !rotor.is_empty() {
        set_pairs(ROTOR_VS_FIXED, false, &fw, &rotor);
    }
    for (s, r) in &roles {
        if r.is_none() {
            absent
                .push(self::absent(format!("set {s}"), "its configurations mix airframe roles: in no set comparison"));
        }
    }
    (out, absent)
}

/// Factor name of the Fig. 7 comparison.
pub const ROTOR_VS_FIXED: &str = "rotorcraft vs fixed-wing";
