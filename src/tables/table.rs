//! One aircraft type's projected-area table.

use super::{AzElGrid, TableError};

/// Rounds an area to 0.001 ft², the precision of our CSV files, so that the CSV and the
/// binary pack hold exactly the same numbers.
pub fn quantize_area_ft2(a_ft2: f64) -> f64 {
    (a_ft2 * 1000.0).round() / 1000.0
}

/// Silhouette areas of one aircraft type, ft², on an [`AzElGrid`] (el-major).
///
/// Invariants, checked by [`AreaTable::new`] (spec V7): one value per cell, all finite and
/// > 0, and the az = 360 column equal to az = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaTable {
    grid: AzElGrid,
    a_ft2: Vec<f64>,
}

impl AreaTable {
    /// A table from el-major values in ft².
    pub fn new(grid: AzElGrid, a_ft2: Vec<f64>) -> Result<Self, TableError> {
        if a_ft2.len() != grid.len() {
            return Err(TableError::ValueCount { found: a_ft2.len(), expected: grid.len() });
        }
        for &a in &a_ft2 {
            if !a.is_finite() {
                return Err(TableError::NonFinite { value: a });
            }
            if a <= 0.0 {
                return Err(TableError::NonPositiveArea { value: a });
            }
        }
        let last = grid.n_az() - 1;
        for j in 0..grid.n_el() {
            let (a0, a360) = (a_ft2[grid.index(0, j)], a_ft2[grid.index(last, j)]);
            if a0 != a360 {
                return Err(TableError::SeamMismatch { el_deg: grid.el_deg(j), a0, a360 });
            }
        }
        Ok(Self { grid, a_ft2 })
    }

    /// The grid.
    pub fn grid(&self) -> AzElGrid {
        self.grid
    }

    /// Area at (az column `i`, el row `j`), ft².
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.a_ft2[self.grid.index(i, j)]
    }

    /// All values, el-major, ft².
    pub fn values_ft2(&self) -> &[f64] {
        &self.a_ft2
    }

    /// Antipodal-symmetry deviation (spec V7): the mean over cells of
    /// |A(az, el) − A(az + 180, −el)| / max(A(az, el), A(az + 180, −el)). Orthographic
    /// silhouettes give 0; the DEGAS tables have median 0.07 % and worst 0.97 % (aest).
    /// Loaders warn above 1 %.
    pub fn antipodal_deviation(&self) -> f64 {
        let g = self.grid;
        let n = g.n_az() - 1; // distinct azimuths
        let half = n / 2;
        let mut sum = 0.0;
        for j in 0..g.n_el() {
            for i in 0..n {
                let a = self.at(i, j);
                let b = self.at((i + half) % n, g.n_el() - 1 - j);
                sum += (a - b).abs() / a.max(b);
            }
        }
        sum / (n * g.n_el()) as f64
    }

    /// Mean of the el = +90 and el = −90 rows (distinct azimuths): the top/bottom area, ft².
    pub fn top_mean_ft2(&self) -> f64 {
        let g = self.grid;
        let n = g.n_az() - 1;
        let rows = [0, g.n_el() - 1];
        rows.iter().flat_map(|&j| (0..n).map(move |i| (i, j))).map(|(i, j)| self.at(i, j)).sum::<f64>() / (2 * n) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_values() {
        let g = AzElGrid::default();
        assert!(matches!(AreaTable::new(g, vec![1.0; 3]), Err(TableError::ValueCount { .. })));
        let mut v = vec![1.0; g.len()];
        v[5] = -2.0;
        assert!(matches!(AreaTable::new(g, v.clone()), Err(TableError::NonPositiveArea { .. })));
        v[5] = f64::NAN;
        assert!(matches!(AreaTable::new(g, v.clone()), Err(TableError::NonFinite { .. })));
        v[5] = 1.0;
        v[24] = 2.0;
        assert!(matches!(AreaTable::new(g, v), Err(TableError::SeamMismatch { .. })));
    }

    #[test]
    fn symmetric_table_has_zero_deviation() {
        let g = AzElGrid::default();
        let v: Vec<f64> =
            g.cells().map(|(az, el)| 100.0 + 50.0 * el.abs() / 90.0 + (2.0 * az.to_radians()).cos().abs()).collect();
        let t = AreaTable::new(g, v).unwrap();
        assert!(t.antipodal_deviation() < 1e-12);
        let mean_cos = (0..24).map(|i| (2.0 * (15.0 * i as f64).to_radians()).cos().abs()).sum::<f64>() / 24.0;
        assert!((t.top_mean_ft2() - 150.0 - mean_cos).abs() < 1e-9);
    }

    #[test]
    fn quantize_matches_csv_precision() {
        assert_eq!(quantize_area_ft2(254.37249), 254.372);
        assert_eq!(quantize_area_ft2(254.3725), "254.373".parse::<f64>().unwrap());
    }
}
