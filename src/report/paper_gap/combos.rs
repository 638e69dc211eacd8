//! The combinations of factor levels (every parameter but R and β; so per encounter set), their
//! RR range at R ≥ 3 nmi against the paper's [0.004, 0.24], and the paper's four qualitative
//! findings under each:
//!
//! 1. RR falls with R: RR(largest R) < RR(smallest R) at each β; holds when it does at every β
//!    with both cells (point estimates).
//! 2. β matters more at small R: g(R) = RR(R, β_min) − RR(R, β_max); holds when g(smallest R)
//!    > g(largest R) (point estimates).
//! 3. Weighted dwell raises RR (Fig. 6), per scan reading of the combination's scan: the mean
//!    over the combination's (R, β) cells of RR(weighted) − RR(uniform) with its paired
//!    interval; holds when the mean is > 0 (the detail says whether the interval excludes 0).
//! 4. Rotorcraft below fixed-wing (Fig. 7), for a set with a rotorcraft: the mean over cells of
//!    RR(this set) − RR(fixed-wing set) with its independent interval; holds when < 0.

use super::super::figures::{num, sorted_values};
use super::comparisons::ROTOR_VS_FIXED;
use super::effects::{Cell, Effect, mean_of};
use super::levels::{ACQUISITION_DRAW, AREA_SOURCE, BETA, ENCOUNTER_SET, SCAN, Space, VISUAL_RANGE, role_of};
use super::replicates::Replicates;
use super::{PAPER_MIN_R_NMI, PAPER_RR, min_max};

/// Outcome of a finding under one combination.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The finding holds.
    Holds,
    /// It does not.
    Fails,
    /// The results cannot tell (the detail says why).
    NotTestable,
}

impl Status {
    /// `holds`, `fails`, `not testable`.
    pub fn word(self) -> &'static str {
        match self {
            Status::Holds => "holds",
            Status::Fails => "fails",
            Status::NotTestable => "not testable",
        }
    }
}

/// One verdict: optional label (the reading, or the fixed-wing set compared with), status, the
/// numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// Scan reading (finding 3) or reference set (finding 4).
    pub label: Option<String>,
    /// Outcome.
    pub status: Status,
    /// The numbers or the reason.
    pub detail: String,
}

fn verdict(status: Status, detail: impl Into<String>) -> Verdict {
    Verdict { label: None, status, detail: detail.into() }
}

/// How many of a combination's cells at R ≥ 3 nmi lie inside the paper's range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inside {
    /// Every cell.
    All,
    /// Some cells.
    Some,
    /// No cell.
    None,
    /// No cell at R ≥ 3 nmi with a defined RR.
    NotTestable,
}

/// One combination of levels.
#[derive(Debug, Clone, PartialEq)]
pub struct Combination {
    /// Its configurations (one per (R, β) cell).
    pub members: Vec<usize>,
    /// Encounter set.
    pub set: String,
    /// Its airframes, `c172 vs r22`, and role.
    pub airframes: String,
    /// Area source.
    pub area: String,
    /// Acquisition draw.
    pub draw: String,
    /// Scan level.
    pub scan: String,
    /// Other varying parameters, `fov=degas`.
    pub other: String,
    /// (cells at R ≥ 3 nmi with a defined RR, of which inside [0.004, 0.24]).
    pub cells_r3: (usize, usize),
    /// RR min and max over those cells.
    pub range_r3: Option<(f64, f64)>,
    /// Mean distance of those RRs to the paper's interval (0 inside; ∞ without cells).
    pub distance: f64,
    /// The four findings, each one or more verdicts.
    pub findings: [Vec<Verdict>; 4],
}

impl Combination {
    /// All / some / none of the cells inside.
    pub fn inside(&self) -> Inside {
        match self.cells_r3 {
            (0, _) => Inside::NotTestable,
            (n, k) if k == n => Inside::All,
            (_, 0) => Inside::None,
            _ => Inside::Some,
        }
    }
}

/// Distance of `rr` to [lo, hi].
pub fn distance_to_paper(rr: f64) -> f64 {
    (PAPER_RR.0 - rr).max(rr - PAPER_RR.1).max(0.0)
}

/// The finite RR of the configurations `members` at R ≥ [`PAPER_MIN_R_NMI`], the cells the
/// paper's range speaks of.
pub fn rr_at_paper_r(space: &Space<'_>, members: &[usize]) -> Vec<f64> {
    members
        .iter()
        .map(|&i| space.rows[i])
        .filter(|c| c.visual_range_nmi >= PAPER_MIN_R_NMI && c.rr.is_finite())
        .map(|c| c.rr)
        .collect()
}

/// The combinations of the results in order of first appearance, with their findings.
pub fn combinations(space: &Space<'_>, effects: &[Effect], reps: &Replicates) -> Vec<Combination> {
    let skip = [space.col(VISUAL_RANGE), space.col(BETA)];
    let mut groups: Vec<(Vec<&str>, Vec<usize>)> = Vec::new();
    for i in 0..space.rows.len() {
        let key = space.key(i, &skip);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, m)) => m.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    let others = space.other_varying();
    groups
        .into_iter()
        .map(|(_, members)| {
            let i0 = members[0];
            let v = |name: &str| space.value(i0, space.col(name)).to_string();
            let row = space.rows[i0];
            let r3 = rr_at_paper_r(space, &members);
            let inside = r3.iter().filter(|&&r| distance_to_paper(r) == 0.0).count();
            let range_r3 = min_max(r3.iter().copied());
            let distance = if r3.is_empty() {
                f64::INFINITY
            } else {
                r3.iter().map(|&r| distance_to_paper(r)).sum::<f64>() / r3.len() as f64
            };
            let other = others
                .iter()
                .map(|&k| format!("{}={}", space.names[k], space.value(i0, k)))
                .collect::<Vec<_>>()
                .join(", ");
            let findings = [
                vec![falls_with_r(space, &members)],
                vec![beta_matters_more_at_small_r(space, &members)],
                mean_findings(effects, reps, &members, true),
                mean_findings(effects, reps, &members, false),
            ];
            let findings = if !role_of(row).any_rotor() {
                let [a, b, c, _] = findings;
                [a, b, c, vec![verdict(Status::NotTestable, "the fixed-wing reference set")]]
            } else {
                findings
            };
            Combination {
                set: v(ENCOUNTER_SET),
                airframes: format!("{} vs {}, {}", row.ownship, row.intruder, role_of(row).label()),
                area: v(AREA_SOURCE),
                draw: v(ACQUISITION_DRAW),
                scan: v(SCAN),
                other,
                cells_r3: (r3.len(), inside),
                range_r3,
                distance,
                findings,
                members,
            }
        })
        .collect()
}

/// RR at (R, β) among `members` (finite only).
fn rr_at(space: &Space<'_>, members: &[usize], r: f64, b: f64) -> Option<f64> {
    members
        .iter()
        .map(|&i| space.rows[i])
        .find(|c| c.visual_range_nmi == r && c.beta_per_sr_s == b)
        .map(|c| c.rr)
        .filter(|x| x.is_finite())
}

fn grid(space: &Space<'_>, members: &[usize]) -> (Vec<f64>, Vec<f64>) {
    (
        sorted_values(members.iter().map(|&i| space.rows[i].visual_range_nmi)),
        sorted_values(members.iter().map(|&i| space.rows[i].beta_per_sr_s)),
    )
}

fn falls_with_r(space: &Space<'_>, members: &[usize]) -> Verdict {
    let (rs, betas) = grid(space, members);
    let (Some(&lo), Some(&hi)) = (rs.first(), rs.last()) else { return verdict(Status::NotTestable, "no cells") };
    if rs.len() < 2 {
        return verdict(Status::NotTestable, format!("one visual range (R {} nmi)", num(lo)));
    }
    let pairs: Vec<(f64, f64)> =
        betas.iter().filter_map(|&b| rr_at(space, members, lo, b).zip(rr_at(space, members, hi, b))).collect();
    if pairs.is_empty() {
        return verdict(Status::NotTestable, "no β with a defined RR at both the smallest and the largest R");
    }
    let falls = pairs.iter().filter(|(a, z)| z < a).count();
    let status = if falls == pairs.len() { Status::Holds } else { Status::Fails };
    verdict(status, format!("RR(R {}) < RR(R {}) at {falls} of {} β", num(hi), num(lo), pairs.len()))
}

fn beta_matters_more_at_small_r(space: &Space<'_>, members: &[usize]) -> Verdict {
    let (rs, betas) = grid(space, members);
    if rs.len() < 2 || betas.len() < 2 {
        return verdict(
            Status::NotTestable,
            format!("{} visual ranges, {} β (needs 2 of each)", rs.len(), betas.len()),
        );
    }
    let (r0, r1, b0, b1) = (rs[0], rs[rs.len() - 1], betas[0], betas[betas.len() - 1]);
    let gain = |r| rr_at(space, members, r, b0).zip(rr_at(space, members, r, b1)).map(|(a, z)| a - z);
    let (Some(g0), Some(g1)) = (gain(r0), gain(r1)) else {
        return verdict(Status::NotTestable, "an RR at the corners of the (R, β) grid is undefined");
    };
    let status = if g0 > g1 { Status::Holds } else { Status::Fails };
    let detail = format!("RR(β {}) − RR(β {}): {g0:.4} at R {} vs {g1:.4} at R {}", num(b0), num(b1), num(r0), num(r1));
    verdict(status, detail)
}

/// `Δ̄ [lo, hi], CI excludes 0`.
pub fn mean_text(value: f64, ci: Option<(f64, f64)>) -> String {
    match ci {
        Some((lo, hi)) => {
            let ex = if lo > 0.0 || hi < 0.0 { "excludes" } else { "includes" };
            format!("{value:+.4} [{lo:+.4}, {hi:+.4}], CI {ex} 0")
        }
        None => format!("{value:+.4} (no interval)"),
    }
}

/// Finding 3 (`scan` = true: the scan readings of the combination's scan, holds when Δ̄ > 0)
/// or 4 (the rotorcraft-vs-fixed-wing comparisons ending in this set, holds when Δ̄ < 0).
fn mean_findings(effects: &[Effect], reps: &Replicates, members: &[usize], scan: bool) -> Vec<Verdict> {
    let mut out = Vec::new();
    for e in effects {
        let c = &e.comparison;
        let relevant = if scan { c.reading.is_some() } else { c.factor == ROTOR_VS_FIXED };
        if !relevant {
            continue;
        }
        let cells: Vec<&Cell> = e
            .cells
            .iter()
            .filter(
                |x| if scan { members.contains(&x.from) || members.contains(&x.to) } else { members.contains(&x.to) },
            )
            .collect();
        if cells.is_empty() {
            continue;
        }
        let label = if scan { c.reading.map(|r| format!("{r} reading")) } else { Some(format!("vs {}", c.from)) };
        let Some(m) = mean_of(&cells, reps) else {
            out.push(Verdict { label, status: Status::NotTestable, detail: "every RR difference is undefined".into() });
            continue;
        };
        let holds = if scan { m.value > 0.0 } else { m.value < 0.0 };
        let what = if scan {
            format!("mean RR({}) − RR({})", c.to, c.from)
        } else {
            format!("mean RR(this) − RR({})", c.from)
        };
        let detail = format!("{what} over {} cells {}", m.cells, mean_text(m.value, m.ci));
        out.push(Verdict { label, status: if holds { Status::Holds } else { Status::Fails }, detail });
    }
    if out.is_empty() {
        let why = if scan {
            "no weighted/uniform pair of this scan's reading in the results"
        } else {
            "no fixed-wing-vs-fixed-wing set to compare with"
        };
        out.push(verdict(Status::NotTestable, why));
    }
    out
}
