//! The azimuth/elevation view grid (el-major, DEGAS layout).

use super::TableError;

/// A regular view grid with step `step_deg` (dividing 90°): az = 0, step, …, 360 (inclusive,
/// 360 repeats 0) and el = −90, …, 90; rows are el-major (outer el, inner az).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct AzElGrid {
    step_deg: u32,
}

impl Default for AzElGrid {
    /// The DEGAS grid: 15°, 25 az × 13 el = 325 rows.
    fn default() -> Self {
        Self { step_deg: 15 }
    }
}

impl AzElGrid {
    /// A grid with the given step in whole degrees; the step must divide 90.
    pub fn new(step_deg: u32) -> Result<Self, TableError> {
        if step_deg == 0 || 90 % step_deg != 0 {
            return Err(TableError::GridStep { step_deg: f64::from(step_deg) });
        }
        Ok(Self { step_deg })
    }

    /// Step, degrees.
    pub fn step_deg(&self) -> u32 {
        self.step_deg
    }

    /// Number of azimuth columns including the duplicate az = 360 (25 at 15°).
    pub fn n_az(&self) -> usize {
        (360 / self.step_deg) as usize + 1
    }

    /// Number of elevation rows (13 at 15°).
    pub fn n_el(&self) -> usize {
        (180 / self.step_deg) as usize + 1
    }

    /// Number of cells, n_az × n_el (325 at 15°).
    pub fn len(&self) -> usize {
        self.n_az() * self.n_el()
    }

    /// Always false: a grid has at least 5 × 3 cells.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Azimuth of column `i`, degrees.
    pub fn az_deg(&self, i: usize) -> f64 {
        (i as u32 * self.step_deg) as f64
    }

    /// Elevation of row `j`, degrees.
    pub fn el_deg(&self, j: usize) -> f64 {
        (j as i64 * i64::from(self.step_deg) - 90) as f64
    }

    /// Flat el-major index of (az column `i`, el row `j`): `n_az·j + i`.
    pub fn index(&self, i: usize, j: usize) -> usize {
        self.n_az() * j + i
    }

    /// All cells in file order as (az_deg, el_deg).
    pub fn cells(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        (0..self.n_el()).flat_map(move |j| (0..self.n_az()).map(move |i| (self.az_deg(i), self.el_deg(j))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degas_layout() {
        let g = AzElGrid::default();
        assert_eq!((g.n_az(), g.n_el(), g.len()), (25, 13, 325));
        // Zero-based row index = 25·(el + 90)/15 + az/15.
        assert_eq!(g.index(4, 6), 25 * 6 + 4);
        let cells: Vec<_> = g.cells().collect();
        assert_eq!(cells[0], (0.0, -90.0));
        assert_eq!(cells[24], (360.0, -90.0));
        assert_eq!(cells[25], (0.0, -75.0));
        assert_eq!(cells[324], (360.0, 90.0));
    }

    #[test]
    fn steps() {
        assert_eq!(AzElGrid::new(5).unwrap().len(), 73 * 37);
        assert_eq!(AzElGrid::new(1).unwrap().len(), 361 * 181);
        assert!(AzElGrid::new(7).is_err());
        assert!(AzElGrid::new(0).is_err());
    }
}
