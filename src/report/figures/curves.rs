//! P(acquisition) vs time to nominal CPA and the HMD/VMD scatter of NMACs.

use super::{ConfigurationRow, EncounterRow, Grid, ResultsDir, Writer, find, num, slug};
use crate::metrics::{NMAC_HORIZONTAL_FT, NMAC_VERTICAL_FT};
use crate::report::plot::{Chart, Figure, LegendCorner, Marker, PlotError, XyChart, XySeries};

/// Weighted P(the ownship pilot acquired the intruder at least τ s before nominal CPA), for
/// each τ: Σ wᵢ·[acquiredᵢ ∧ (nom_tca_s − own_t_acq_s)ᵢ ≥ τ] / Σ wᵢ (encounters with a
/// non-finite weight are skipped). Returns (τ s, P) pairs.
pub fn acquisition_curve(rows: &[EncounterRow], taus_s: &[f64]) -> Vec<(f64, f64)> {
    let valid: Vec<&EncounterRow> = rows.iter().filter(|r| r.weight.is_finite() && r.weight >= 0.0).collect();
    let total: f64 = valid.iter().map(|r| r.weight).sum();
    let mut lead: Vec<(f64, f64)> = valid
        .iter()
        .filter(|r| r.own_acquired)
        .map(|r| (r.nom_tca_s - r.own_t_acq_s, r.weight))
        .filter(|(t, _)| t.is_finite())
        .collect();
    lead.sort_by(|x, y| x.0.total_cmp(&y.0));
    taus_s
        .iter()
        .map(|&tau| {
            let acquired: f64 = lead.iter().filter(|(t, _)| *t >= tau).map(|(_, w)| w).sum();
            (tau, if total > 0.0 { acquired / total } else { f64::NAN })
        })
        .collect()
}

/// The middle of a sorted list (the fixed value of the other axis): R = 3 nmi when present.
pub(super) fn fixed_value(values: &[f64], preferred: Option<f64>) -> Option<f64> {
    if let Some(p) = preferred.filter(|p| values.contains(p)) {
        return Some(p);
    }
    values.get(values.len().saturating_sub(1) / 2).copied()
}

/// The (R, β) the per-set figures hold fixed: R = 3 nmi (the VFR minimum) and β = 8500 when
/// swept, else the middle values.
fn fixed_point(grid: &Grid) -> Option<(f64, f64)> {
    Some((fixed_value(&grid.rs, Some(3.0))?, fixed_value(&grid.betas, Some(8500.0))?))
}

pub(super) fn acquisition_figure(
    w: &mut Writer,
    results: &ResultsDir,
    set: &str,
    scan: &str,
    rows: &[&ConfigurationRow],
) -> Result<(), PlotError> {
    let grid = Grid::of(rows);
    let Some((r_fix, b_fix)) = fixed_point(&grid) else {
        return Ok(());
    };
    let mut panels = Vec::new();
    let mut wanted: Vec<(&ConfigurationRow, String, usize, bool)> = Vec::new();
    for (k, r) in grid.rs.iter().enumerate() {
        if let Some(c) = find(rows, *r, b_fix) {
            wanted.push((c, format!("R = {} nmi", num(*r)), k, true));
        }
    }
    for (k, b) in grid.betas.iter().enumerate() {
        if let Some(c) = find(rows, r_fix, *b) {
            wanted.push((c, format!("β = {}", num(*b)), k, false));
        }
    }
    let mut t_max: f64 = 10.0;
    let mut curves: Vec<(String, Vec<EncounterRow>, usize)> = Vec::new();
    let mut n_r = 0;
    for (c, label, color, per_r) in wanted {
        match results.encounters(&c.config_id) {
            Ok(e) => {
                for r in e.iter().filter(|r| r.own_acquired) {
                    let lead = r.nom_tca_s - r.own_t_acq_s;
                    if lead.is_finite() {
                        t_max = t_max.max(lead.min(300.0));
                    }
                }
                curves.push((label, e, color));
                n_r += usize::from(per_r);
            }
            Err(e) => w.set.notes.push(format!("P(acquisition) curve for {} skipped: {e}", c.config_id)),
        }
    }
    if curves.is_empty() {
        return Ok(());
    }
    let t_end = (t_max / 10.0).ceil() * 10.0;
    let taus: Vec<f64> = (0..=(t_end as usize)).map(|t| t as f64).collect();
    let series_of = |cs: &[(String, Vec<EncounterRow>, usize)]| -> Vec<XySeries> {
        cs.iter().map(|(l, e, c)| XySeries::line(l.clone(), acquisition_curve(e, &taus), *c)).collect()
    };
    let y_label = "P(ownship pilot acquired ≥ τ before CPA)".to_string();
    let x_label = "time to nominal CPA τ (s)".to_string();
    for (title, cs) in [
        (format!("per visual range, β = {}", num(b_fix)), &curves[..n_r]),
        (format!("per β (sr⁻¹ s⁻¹), R = {} nmi", num(r_fix)), &curves[n_r..]),
    ] {
        if cs.is_empty() {
            continue;
        }
        panels.push(Chart::Xy(XyChart {
            title,
            x_label: x_label.clone(),
            y_label: y_label.clone(),
            series: series_of(cs),
            x_range: Some((0.0, t_end)),
            y_range: Some((0.0, 1.0)),
            legend: LegendCorner::UpperRight,
        }));
    }
    let title = format!("P(visual acquisition) vs time to CPA: {set} encounters, {scan} scan");
    let cols = panels.len();
    let figure = Figure { title: title.clone(), panels, cols, size_px: (1500, 620) };
    let caption = format!(
        "Weighted fraction of {set} encounters in which the ownship pilot acquired the intruder at least τ s \
         before the nominal closest point of approach; left: per R at β = {}, right: per β at R = {} nmi.",
        num(b_fix),
        num(r_fix)
    );
    w.write(format!("fig-pacq-{}", slug(set)), title, caption, figure)
}

pub(super) fn scatter_figure(
    w: &mut Writer,
    results: &ResultsDir,
    set: &str,
    scan: &str,
    rows: &[&ConfigurationRow],
) -> Result<(), PlotError> {
    let grid = Grid::of(rows);
    let Some((r_fix, b_fix)) = fixed_point(&grid) else {
        return Ok(());
    };
    let Some(c) = find(rows, r_fix, b_fix) else { return Ok(()) };
    let enc = match results.encounters(&c.config_id) {
        Ok(e) => e,
        Err(e) => {
            w.set.notes.push(format!("NMAC scatter for {set} skipped: {e}"));
            return Ok(());
        }
    };
    let nominal: Vec<(f64, f64)> =
        enc.iter().filter(|r| r.nom_nmac).map(|r| (r.nom_hmd_ft, r.nom_vmd_ft.abs())).collect();
    let mitigated: Vec<(f64, f64)> =
        enc.iter().filter(|r| r.mit_nmac).map(|r| (r.mit_hmd_ft, r.mit_vmd_ft.abs())).collect();
    let (h, v) = (NMAC_HORIZONTAL_FT, NMAC_VERTICAL_FT);
    let chart = XyChart {
        title: format!("{set}, {scan} scan, R = {} nmi, β = {}", num(r_fix), num(b_fix)),
        x_label: "horizontal miss distance HMD (ft)".into(),
        y_label: "vertical miss distance |VMD| (ft)".into(),
        series: vec![
            XySeries::reference("NMAC boundary", vec![(h, 0.0), (h, v), (0.0, v)]),
            XySeries::scatter(format!("nominal NMACs ({})", nominal.len()), nominal, Marker::Circle, 0),
            XySeries::scatter(format!("mitigated NMACs ({})", mitigated.len()), mitigated, Marker::Cross, 1),
        ],
        x_range: Some((0.0, h * 1.3)),
        y_range: Some((0.0, v * 1.5)),
        legend: LegendCorner::UpperRight,
    };
    let title = format!("Miss distances of NMACs: {set} encounters");
    let caption = format!(
        "HMD and |VMD| at the closest approach of the nominal NMACs (nominal run) and of the mitigated NMACs \
         (see-and-avoid run) for {}; NMAC = HMD < {} ft and |VMD| < {} ft.",
        c.config_id,
        num(h),
        num(v)
    );
    let figure = Figure { title: String::new(), panels: vec![Chart::Xy(chart)], cols: 1, size_px: (900, 640) };
    w.write(format!("fig-nmac-scatter-{}", slug(set)), title, caption, figure)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn enc(w: f64, acquired: bool, lead_s: f64) -> EncounterRow {
        EncounterRow {
            weight: w,
            own_acquired: acquired,
            nom_tca_s: 100.0,
            own_t_acq_s: 100.0 - lead_s,
            ..Default::default()
        }
    }

    #[test]
    fn acquisition_curve_is_a_weighted_upper_tail() {
        let rows = [enc(1.0, true, 30.0), enc(3.0, true, 10.0), enc(4.0, false, f64::NAN), enc(f64::NAN, true, 50.0)];
        let c = acquisition_curve(&rows, &[0.0, 10.0, 20.0, 30.0, 31.0]);
        let p: Vec<f64> = c.iter().map(|x| x.1).collect();
        assert_eq!(p, vec![0.5, 0.5, 0.125, 0.125, 0.0]);
    }

    #[test]
    fn fixed_values_prefer_the_study_values() {
        assert_eq!(fixed_value(&[2.0, 3.0, 4.0, 5.0], Some(3.0)), Some(3.0));
        assert_eq!(fixed_value(&[4250.0, 12500.0, 17000.0], Some(8500.0)), Some(12500.0));
        assert_eq!(fixed_value(&[], None), None);
    }
}
