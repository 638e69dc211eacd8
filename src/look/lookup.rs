//! Bilinear area lookup on an az/el table: periodic azimuth, clamped elevation, pole rows
//! (spec `visual-acquisition.md` §3.2 "Interpolation (Reference)").

use crate::math::{Real, Vec3};
use crate::tables::AreaTable;

/// How the degenerate el = ±90° rows are used.
///
/// At el = ±90° the azimuth is undefined, so a silhouette table should be constant along
/// those rows; the DEGAS tables are not (§3.4(b): spread > 1 % in 98 of 177 tables, from
/// image clipping). `RowMean` (default) replaces each pole row by its mean over the distinct
/// azimuths, so the lookup is continuous through the pole; `AsTabulated` interpolates the
/// rows as stored (bit-compatible with the table cells).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PoleRows {
    /// Each pole row replaced by its mean over the distinct azimuths (default).
    #[default]
    RowMean,
    /// Pole rows used as tabulated.
    AsTabulated,
}

/// A table prepared for fast bilinear lookup: one entry per grid cell holding its four corner
/// values `[a(el_j, az_i), a(el_j, az_i+1), a(el_j+1, az_i), a(el_j+1, az_i+1)]`, el-major, the
/// az = 360 column included, so a lookup is one index check and one 32-byte load and no index
/// ever wraps.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaLookup {
    cells: Box<[[Real; 4]]>,
    /// Distinct azimuth columns (24 on the 15° grid).
    n_az: usize,
    /// Elevation rows (13 on the 15° grid).
    n_el: usize,
    /// `n_az` and `n_el − 1` as reals (the lookups' bounds, converted once; small integers,
    /// so `− 1.0` on them is exact).
    n_az_real: Real,
    last_v: Real,
    inv_step_per_deg: Real,
    head_on_ft2: Real,
}

impl AreaLookup {
    /// Prepares `table` with the given pole treatment.
    pub fn new(table: &AreaTable, poles: PoleRows) -> Self {
        let g = table.grid();
        let stride = g.n_az();
        let n_az = stride - 1;
        let mut a = table.values_ft2().to_vec();
        if poles == PoleRows::RowMean {
            for j in [0, g.n_el() - 1] {
                let row = &mut a[j * stride..(j + 1) * stride];
                let mean = row[..n_az].iter().sum::<Real>() / n_az as Real;
                row.fill(mean);
            }
        }
        let cells = (0..g.n_el() - 1)
            .flat_map(|j| (0..n_az).map(move |i| (j, i)))
            .map(|(j, i)| {
                let k = j * stride + i;
                [a[k], a[k + 1], a[k + stride], a[k + stride + 1]]
            })
            .collect();
        Self {
            cells,
            n_az,
            n_el: g.n_el(),
            n_az_real: n_az as Real,
            last_v: (g.n_el() - 1) as Real,
            inv_step_per_deg: 1.0 / Real::from(g.step_deg()),
            head_on_ft2: table.at(0, g.n_el() / 2),
        }
    }

    /// Area seen from view azimuth `az_deg` (any finite value; periodic with 360°) and
    /// elevation `el_deg` (clamped to [−90, 90]), ft². Bilinear between the four surrounding
    /// grid values, so the result lies within their range. Angles in the target body frame
    /// (see [`super::Look`]). Non-finite angles give NaN (states are checked upstream).
    #[inline]
    pub fn area_ft2(&self, az_deg: Real, el_deg: Real) -> Real {
        let n = self.n_az_real;
        let mut u = az_deg * self.inv_step_per_deg;
        if !(0.0..n).contains(&u) {
            u = u.rem_euclid(n);
        }
        // u, v ≥ 0 (or NaN, which casts to 0): signed casts give the same indices and are
        // cheaper than unsigned ones.
        let i = (u as i64).min(self.n_az as i64 - 1);
        let fu = u - i as Real;
        let v = ((el_deg + 90.0) * self.inv_step_per_deg).clamp(0.0, self.last_v);
        let j = (v as i64).min(self.n_el as i64 - 2);
        let fv = v - j as Real;
        let (i, j) = (i as usize, j as usize);
        let c = &self.cells[j * self.n_az + i];
        let a_lo = c[0] + fu * (c[1] - c[0]);
        let a_hi = c[2] + fu * (c[3] - c[2]);
        a_lo + fv * (a_hi - a_lo)
    }

    /// Area seen along `los_body`, the direction from the target to the viewer in the
    /// target's body frame (any length), ft².
    #[inline]
    pub fn area_ft2_body(&self, los_body: &Vec3) -> Real {
        let (az, el) = super::angles::az_el_deg(los_body);
        self.area_ft2(az, el)
    }

    /// The head-on value A(0, 0) as tabulated, ft² (CLI `--target`).
    pub fn head_on_ft2(&self) -> Real {
        self.head_on_ft2
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::AzElGrid;
    use proptest::prelude::*;

    fn table(f: impl Fn(f64, f64) -> f64) -> AreaTable {
        let g = AzElGrid::default();
        AreaTable::new(g, g.cells().map(|(az, el)| f(az % 360.0, el)).collect()).unwrap()
    }

    /// A deterministic "rough" table with no symmetry.
    fn rough() -> AreaTable {
        table(|az, el| 100.0 + ((az * 7.0 + el * 13.0) % 97.0) + if el.abs() == 90.0 { az / 15.0 } else { 0.0 })
    }

    #[test]
    fn grid_points_and_cell_centre() {
        let t = rough();
        let l = AreaLookup::new(&t, PoleRows::AsTabulated);
        for (j, el) in [(1usize, -75.0), (6, 0.0), (11, 75.0), (0, -90.0), (12, 90.0)] {
            for i in 0..24 {
                assert_eq!(l.area_ft2(15.0 * i as f64, el), t.at(i, j));
            }
        }
        let mean4 = (t.at(0, 6) + t.at(1, 6) + t.at(0, 7) + t.at(1, 7)) / 4.0;
        assert!((l.area_ft2(7.5, 7.5) - mean4).abs() < 1e-12);
        // Wrap: 352.5 sits between az 345 and the az 360 (= 0) column.
        let m = (t.at(23, 6) + t.at(0, 6)) / 2.0;
        assert!((l.area_ft2(352.5, 0.0) - m).abs() < 1e-12);
        assert!((l.area_ft2(-7.5, 0.0) - m).abs() < 1e-12);
        // Clamped elevation.
        assert_eq!(l.area_ft2(30.0, 120.0), t.at(2, 12));
        assert_eq!(l.area_ft2(30.0, -100.0), t.at(2, 0));
    }

    #[test]
    fn row_mean_poles_are_constant() {
        let t = rough();
        let l = AreaLookup::new(&t, PoleRows::RowMean);
        let mean: f64 = (0..24).map(|i| t.at(i, 12)).sum::<f64>() / 24.0;
        for az in [0.0, 13.0, 200.0, 359.9] {
            assert!((l.area_ft2(az, 90.0) - mean).abs() < 1e-9);
        }
        assert_eq!(l.head_on_ft2(), t.at(0, 6));
    }

    /// The previous implementation (flat el-major array, two 2-value slices per lookup),
    /// kept as the oracle of the cell-corner layout.
    fn flat_reference(t: &AreaTable, az_deg: f64, el_deg: f64) -> f64 {
        let g = t.grid();
        let (stride, n_az, n_el) = (g.n_az(), g.n_az() - 1, g.n_el());
        let a = t.values_ft2();
        let inv = 1.0 / f64::from(g.step_deg());
        let mut u = az_deg * inv;
        if !(0.0..n_az as f64).contains(&u) {
            u = u.rem_euclid(n_az as f64);
        }
        let i = (u as usize).min(n_az - 1);
        let fu = u - i as f64;
        let v = ((el_deg + 90.0) * inv).clamp(0.0, (n_el - 1) as f64);
        let j = (v as usize).min(n_el - 2);
        let fv = v - j as f64;
        let k = j * stride + i;
        let a_lo = a[k] + fu * (a[k + 1] - a[k]);
        let a_hi = a[k + stride] + fu * (a[k + stride + 1] - a[k + stride]);
        a_lo + fv * (a_hi - a_lo)
    }

    proptest! {
        /// The cell-corner layout gives bit-identical results to the flat layout.
        #[test]
        fn cell_layout_equals_flat_layout(az in -1000.0f64..1000.0, el in -120.0f64..120.0) {
            let t = rough();
            let l = AreaLookup::new(&t, PoleRows::AsTabulated);
            prop_assert_eq!(l.area_ft2(az, el), flat_reference(&t, az, el));
        }

        #[test]
        fn periodic_in_azimuth(az in -720.0f64..720.0, el in -90.0f64..90.0, k in -3i32..4) {
            let l = AreaLookup::new(&rough(), PoleRows::RowMean);
            let a = l.area_ft2(az, el);
            let b = l.area_ft2(az + 360.0 * f64::from(k), el);
            prop_assert!((a - b).abs() <= 1e-9 * a, "{} vs {}", a, b);
        }

        #[test]
        fn within_cell_bounds(az in 0.0f64..360.0, el in -90.0f64..90.0) {
            let t = rough();
            let l = AreaLookup::new(&t, PoleRows::AsTabulated);
            let i = ((az / 15.0) as usize).min(23);
            let j = (((el + 90.0) / 15.0) as usize).min(11);
            let c = [t.at(i, j), t.at(i + 1, j), t.at(i, j + 1), t.at(i + 1, j + 1)];
            let (lo, hi) = c.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
            let a = l.area_ft2(az, el);
            prop_assert!(a >= lo - 1e-9 && a <= hi + 1e-9, "{} not in [{}, {}]", a, lo, hi);
        }

        #[test]
        fn symmetric_tables_give_symmetric_results(az in -400.0f64..400.0, el in -90.0f64..90.0) {
            // Left/right symmetric: A(az, el) = A(360 − az, el).
            let lr = AreaLookup::new(&table(|az, el| 100.0 + (az.to_radians().cos() * 40.0) + el * 0.3 + (az.to_radians().sin().abs() * 25.0)), PoleRows::RowMean);
            prop_assert!((lr.area_ft2(az, el) - lr.area_ft2(-az, el)).abs() < 1e-9);
            // Antipodal: A(az, el) = A(az + 180, −el) (orthographic silhouettes).
            let f = |az: f64, el: f64| 150.0 + 60.0 * el.to_radians().sin().powi(2) + 30.0 * (2.0 * az.to_radians()).cos() * el.to_radians().cos() + 5.0 * az.to_radians().sin() * el.to_radians().sin();
            let ap = AreaLookup::new(&table(f), PoleRows::RowMean);
            prop_assert!((ap.area_ft2(az, el) - ap.area_ft2(az + 180.0, -el)).abs() < 1e-9);
        }
    }
}
