//! Comparing our tables with DEGAS-format tables: per-cell ratios, principal views,
//! correlation.

use std::fmt::Write as _;
use std::path::Path;

use seebeseen::tables::AreaTable;

use super::tables::{BuildError, read_csv};

/// Our table against theirs on their grid (ours must have a step dividing theirs).
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Type designator.
    pub icao: String,
    /// Distinct cells compared (az = 360 excluded).
    pub cells: usize,
    /// Median of ours / theirs over cells.
    pub ratio_median: f64,
    /// Geometric mean of ours / theirs.
    pub ratio_geomean: f64,
    /// Smallest ratio.
    pub ratio_min: f64,
    /// Largest ratio.
    pub ratio_max: f64,
    /// Pearson correlation of the cell values.
    pub correlation: f64,
    /// Front (0, 0), ours and theirs, ft².
    pub front_ft2: (f64, f64),
    /// Side (90, 0), ours and theirs, ft².
    pub side_ft2: (f64, f64),
    /// Top/bottom mean (el = ±90 rows), ours and theirs, ft².
    pub top_ft2: (f64, f64),
}

/// Value of `t` at (az_deg, el_deg), which must be a node of its grid.
fn at_deg(t: &AreaTable, az_deg: f64, el_deg: f64) -> Option<f64> {
    let s = f64::from(t.grid().step_deg());
    let (i, j) = (az_deg / s, (el_deg + 90.0) / s);
    (i.fract() == 0.0 && j.fract() == 0.0).then(|| t.at(i as usize, j as usize))
}

/// Compares `ours` with `theirs` cell by cell on `theirs`' grid.
pub fn compare_tables(icao: &str, ours: &AreaTable, theirs: &AreaTable) -> Result<Comparison, String> {
    let (go, gt) = (ours.grid(), theirs.grid());
    if gt.step_deg() % go.step_deg() != 0 {
        return Err(format!(
            "{icao}: our grid step {} deg does not divide theirs ({} deg)",
            go.step_deg(),
            gt.step_deg()
        ));
    }
    let mut pairs = Vec::new();
    for j in 0..gt.n_el() {
        for i in 0..gt.n_az() - 1 {
            let (az, el) = (gt.az_deg(i), gt.el_deg(j));
            let o = at_deg(ours, az, el).ok_or_else(|| format!("{icao}: ({az}, {el}) not on our grid"))?;
            pairs.push((o, theirs.at(i, j)));
        }
    }
    let mut ratios: Vec<f64> = pairs.iter().map(|(o, t)| o / t).collect();
    ratios.sort_by(f64::total_cmp);
    let n = ratios.len() as f64;
    let median = if ratios.len() % 2 == 1 {
        ratios[ratios.len() / 2]
    } else {
        0.5 * (ratios[ratios.len() / 2 - 1] + ratios[ratios.len() / 2])
    };
    let geomean = (ratios.iter().map(|r| r.ln()).sum::<f64>() / n).exp();
    let (mo, mt) = (pairs.iter().map(|p| p.0).sum::<f64>() / n, pairs.iter().map(|p| p.1).sum::<f64>() / n);
    let cov: f64 = pairs.iter().map(|(o, t)| (o - mo) * (t - mt)).sum();
    let vo: f64 = pairs.iter().map(|(o, _)| (o - mo).powi(2)).sum();
    let vt: f64 = pairs.iter().map(|(_, t)| (t - mt).powi(2)).sum();
    let both = |az, el| (at_deg(ours, az, el).unwrap_or(f64::NAN), at_deg(theirs, az, el).unwrap_or(f64::NAN));
    Ok(Comparison {
        icao: icao.to_string(),
        cells: ratios.len(),
        ratio_median: median,
        ratio_geomean: geomean,
        ratio_min: ratios[0],
        ratio_max: ratios[ratios.len() - 1],
        correlation: cov / (vo * vt).sqrt(),
        front_ft2: both(0.0, 0.0),
        side_ft2: both(90.0, 0.0),
        top_ft2: (ours.top_mean_ft2(), theirs.top_mean_ft2()),
    })
}

/// Compares every `<icao>.csv` present in both directories (or two files), sorted by name.
pub fn compare_paths(ours: &Path, theirs: &Path) -> Result<Vec<Comparison>, BuildError> {
    let names: Vec<(String, std::path::PathBuf, std::path::PathBuf)> = if ours.is_dir() {
        let mut v = Vec::new();
        let rd = std::fs::read_dir(ours).map_err(|error| BuildError::Io { path: ours.into(), error })?;
        for e in rd.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "csv")
                && let Some(stem) = p.file_stem().and_then(|s| s.to_str())
            {
                let t = if theirs.is_dir() { theirs.join(format!("{stem}.csv")) } else { theirs.to_path_buf() };
                if t.exists() {
                    v.push((stem.to_string(), p.clone(), t));
                }
            }
        }
        v.sort();
        v
    } else {
        let stem = ours.file_stem().and_then(|s| s.to_str()).unwrap_or("table").to_string();
        let t = if theirs.is_dir() { theirs.join(format!("{stem}.csv")) } else { theirs.to_path_buf() };
        vec![(stem, ours.to_path_buf(), t)]
    };
    if names.is_empty() {
        return Err(BuildError::NoMeshes(format!("no common tables in {} and {}", ours.display(), theirs.display())));
    }
    names
        .iter()
        .map(|(icao, o, t)| {
            let (o, t) = (read_csv(o)?, read_csv(t)?);
            compare_tables(icao, &o, &t).map_err(|message| BuildError::Incomparable { path: o_path(icao), message })
        })
        .collect()
}

fn o_path(icao: &str) -> std::path::PathBuf {
    format!("{icao}.csv").into()
}

/// A text report: one line per type, then medians over types.
pub fn format_report(cmp: &[Comparison]) -> String {
    let mut s = String::from(
        "type   cells ratio_med ratio_gm  ratio_min ratio_max  corr   front(ours/theirs)   side(ours/theirs)    top(ours/theirs)\n",
    );
    for c in cmp {
        let _ = writeln!(
            s,
            "{:<6} {:>5} {:>9.3} {:>8.3} {:>10.3} {:>9.3} {:>6.3} {:>9.1}/{:<9.1} {:>9.1}/{:<9.1} {:>9.1}/{:<9.1}",
            c.icao,
            c.cells,
            c.ratio_median,
            c.ratio_geomean,
            c.ratio_min,
            c.ratio_max,
            c.correlation,
            c.front_ft2.0,
            c.front_ft2.1,
            c.side_ft2.0,
            c.side_ft2.1,
            c.top_ft2.0,
            c.top_ft2.1
        );
    }
    if cmp.len() > 1 {
        let med = |f: &dyn Fn(&Comparison) -> f64| {
            let mut v: Vec<f64> = cmp.iter().map(f).collect();
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let _ = writeln!(
            s,
            "median over {} types: ratio_med {:.3}, corr {:.3}, front {:.3}, side {:.3}, top {:.3} (ours/theirs)",
            cmp.len(),
            med(&|c| c.ratio_median),
            med(&|c| c.correlation),
            med(&|c| c.front_ft2.0 / c.front_ft2.1),
            med(&|c| c.side_ft2.0 / c.side_ft2.1),
            med(&|c| c.top_ft2.0 / c.top_ft2.1),
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use seebeseen::tables::AzElGrid;

    #[test]
    fn ratios_and_resampling() {
        let g15 = AzElGrid::default();
        let g5 = AzElGrid::new(5).unwrap();
        let f = |(az, el): (f64, f64)| 100.0 + el.abs() + (az.to_radians()).sin().abs() * 10.0;
        let theirs = AreaTable::new(g15, g15.cells().map(f).collect()).unwrap();
        let ours = AreaTable::new(g5, g5.cells().map(|c| 2.0 * f(c)).collect()).unwrap();
        let c = compare_tables("t", &ours, &theirs).unwrap();
        assert_eq!(c.cells, 24 * 13);
        assert!((c.ratio_median - 2.0).abs() < 1e-12 && (c.ratio_geomean - 2.0).abs() < 1e-12);
        assert!((c.correlation - 1.0).abs() < 1e-12);
        assert_eq!(c.front_ft2, (200.0, 100.0));
        assert!(compare_tables("t", &theirs, &ours).is_err());
        assert!(format_report(&[c]).contains("2.000"));
    }
}
