//! Bilinear area lookup on an az/el table: periodic azimuth, clamped elevation, pole rows
//! (spec `visual-acquisition.md` §3.2 "Interpolation (Reference)").

use crate::math::dispatch::{self, Kernel};
use crate::math::{Real, Vec3};
use crate::tables::AreaTable;

/// 2^52: x + 2^52 − 2^52 rounds x ∈ [0, 2^52) to the nearest integer exactly.
const TWO_52: Real = 4_503_599_627_370_496.0;

/// ⌊x⌋ for x ∈ [0, 2^52) (equal to `x as usize` there), branch free.
#[inline(always)]
fn floor_small(x: Real) -> Real {
    let t = (x + TWO_52) - TWO_52;
    t - Real::from(u8::from(t > x))
}

/// [`AreaLookup::areas_ft2`] as a dispatchable kernel.
struct Areas<'a> {
    lookup: &'a AreaLookup,
    az_deg: &'a [Real],
    el_deg: &'a [Real],
    out: &'a mut [Real],
}

impl Kernel for Areas<'_> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.lookup.areas_ft2_inline(self.az_deg, self.el_deg, self.out);
    }
}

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

    /// [`AreaLookup::area_ft2`] of every (az, el) pair (deg) into `out`, ft², bit-identical
    /// (the batched looks' last stage, [`super::batch`]). The cell indices and weights of all
    /// pairs are computed in one branch-free loop (floor by the 2^52 rounding trick, exact for
    /// the in-range u, v); azimuths outside [0, 360) and NaN take the scalar path.
    ///
    /// Runs at the instruction-set level of [`crate::math::dispatch`] (AVX2/AVX-512 when
    /// detected; `SEEBESEEN_SIMD=off` forces the baseline), with identical results.
    ///
    /// # Panics
    /// When the slices differ in length.
    pub fn areas_ft2(&self, az_deg: &[Real], el_deg: &[Real], out: &mut [Real]) {
        dispatch::run(Areas { lookup: self, az_deg, el_deg, out });
    }

    /// The body of [`Self::areas_ft2`], inlined into the caller (whose dispatch sets the
    /// instruction set, as in [`super::batch`]).
    #[inline(always)]
    pub(crate) fn areas_ft2_inline(&self, az_deg: &[Real], el_deg: &[Real], out: &mut [Real]) {
        assert!(az_deg.len() == out.len() && el_deg.len() == out.len(), "areas_ft2: slice lengths differ");
        const M: usize = 64;
        for ((az, el), out) in az_deg.chunks(M).zip(el_deg.chunks(M)).zip(out.chunks_mut(M)) {
            let n = out.len();
            let (mut cell, mut fu, mut fv) = ([0.0; M], [0.0; M], [0.0; M]);
            if !self.cell_weights(az, el, &mut cell[..n], &mut fu[..n], &mut fv[..n]) {
                for ((a, az), el) in out.iter_mut().zip(az).zip(el) {
                    *a = self.area_ft2(*az, *el);
                }
                continue;
            }
            let mut c = [[0.0; 4]; M];
            for (c, k) in c.iter_mut().zip(&cell[..n]) {
                // The index is an exact small integer in the low mantissa bits of k + 2^52.
                let i = ((k + TWO_52).to_bits() & 0xFFFF_FFFF) as usize;
                *c = self.cells.get(i).copied().unwrap_or([Real::NAN; 4]);
            }
            for k in 0..n {
                let a_lo = c[k][0] + fu[k] * (c[k][1] - c[k][0]);
                let a_hi = c[k][2] + fu[k] * (c[k][3] - c[k][2]);
                out[k] = a_lo + fv[k] * (a_hi - a_lo);
            }
        }
    }

    /// Cell index (as an exact float) and bilinear weights of each pair, as [`Self::area_ft2`]
    /// computes them; false when a pair needs the scalar path (az outside [0, 360), NaN).
    #[inline(always)]
    fn cell_weights(&self, az: &[Real], el: &[Real], cell: &mut [Real], fu: &mut [Real], fv: &mut [Real]) -> bool {
        let n = cell.len();
        let (az, el, fu, fv) = (&az[..n], &el[..n], &mut fu[..n], &mut fv[..n]);
        let (n_az, last_i) = (self.n_az_real, self.n_az_real - 1.0);
        let (last_v, last_j) = (self.last_v, self.last_v - 1.0);
        let mut ok = true;
        for k in 0..n {
            let u = az[k] * self.inv_step_per_deg;
            ok &= (0.0..n_az).contains(&u) & !el[k].is_nan();
            let i = floor_small(u).min(last_i);
            let v = ((el[k] + 90.0) * self.inv_step_per_deg).clamp(0.0, last_v);
            let j = floor_small(v).min(last_j);
            (fu[k], fv[k]) = (u - i, v - j);
            cell[k] = j * n_az + i;
        }
        ok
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
    use crate::math::dispatch::Simd;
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

        /// The slice lookup equals the scalar one bit for bit (wrap, clamp, poles, NaN).
        #[test]
        fn slice_lookup_equals_scalar(v in prop::collection::vec((-1000.0f64..1000.0, -120.0f64..120.0), 0..150)) {
            let l = AreaLookup::new(&rough(), PoleRows::RowMean);
            let (mut az, mut el): (Vec<f64>, Vec<f64>) = v.into_iter().unzip();
            az.extend([0.0, 360.0, -0.0, 359.999_999_999_999_94, -1e-300, f64::NAN, 15.0]);
            el.extend([90.0, -90.0, 89.999_999_999, -90.0, 0.0, 0.0, f64::NAN]);
            // Every instantiation this CPU runs, then the dispatched call.
            for simd in Simd::available().map(Some).chain([None]) {
                let mut out = vec![0.0; az.len()];
                match simd {
                    Some(simd) => dispatch::run_with(simd, Areas { lookup: &l, az_deg: &az, el_deg: &el, out: &mut out }),
                    None => l.areas_ft2(&az, &el, &mut out),
                }
                for k in 0..az.len() {
                    let want = l.area_ft2(az[k], el[k]);
                    prop_assert!(out[k].to_bits() == want.to_bits() || (out[k].is_nan() && want.is_nan()), "{:?}", simd);
                }
            }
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
