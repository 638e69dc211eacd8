//! Fast silhouette area: scan conversion into a coverage bitmap.
//!
//! The frame is the projected bounding box padded by one sample, with square samples of
//! side h = max(width, height) / (resolution_px · subsamples − 2). A sample (a point at a
//! sub-pixel centre) is covered when it lies inside any triangle (half-open spans, so shared
//! edges are counted once); triangles are ORed into one bit per sample, so overlap is never
//! counted twice. Area = covered fraction × frame area = covered samples × h².
//!
//! Error bound: [`super::bound::raster_error_bound`], a rigorous a-posteriori bound from the
//! candidate boundary edges (per-edge runs of cells whose signed errors are summed before
//! taking the absolute value, plus the cells at vertices and crossings); it holds for any
//! input, thin features included (derivation in `docs/area-tables.md`). The older
//! boundary-pair estimate (n_h + n_v)·h²/2 ≈ L·h/2 ([`Coverage::boundary_pairs`]) is kept for
//! comparison only: it is neither tight nor a bound for features thinner than a sample.

use super::{AreaEstimate, RasterSettings};

/// Rotation of the sampling grid against the image axes for area estimates: atan of the
/// golden ratio conjugate (≈ 31.7°), the "most irrational" slope. Aircraft silhouettes are
/// full of long edges parallel to the image axes (edge-on rotor blades and wings, struts);
/// on an aligned grid all rows of such an edge err the same way (error up to length × h/2),
/// on a grid at an irrational angle the per-row errors are equidistributed and cancel.
pub const GRID_ROTATION_RAD: f64 = 0.553_574_358_897_045_3;

/// A coverage bitmap of one view: `rows` × `words_per_row` 64-bit words, bit i of a row is
/// the sample at x = x0 + (i + ½)·h.
#[derive(Debug, Clone)]
pub struct Coverage {
    /// Sample columns.
    pub width: usize,
    /// Sample rows (row 0 at the bottom, y increasing up).
    pub height: usize,
    /// Sample spacing, ft.
    pub h_ft: f64,
    /// Frame origin (lower-left corner), ft, image coordinates.
    pub origin_ft: [f64; 2],
    words_per_row: usize,
    bits: Vec<u64>,
}

impl Coverage {
    /// Area of the union of triangles `tris` over projected points `pts` (ft), sampled on a
    /// grid rotated by [`GRID_ROTATION_RAD`] relative to the image axes.
    pub fn area(pts: &[[f64; 2]], tris: &[[u32; 3]], s: RasterSettings) -> AreaEstimate {
        let (sn, cs) = GRID_ROTATION_RAD.sin_cos();
        let rotated: Vec<[f64; 2]> = pts.iter().map(|p| [cs * p[0] - sn * p[1], sn * p[0] + cs * p[1]]).collect();
        Self::rasterize(&rotated, tris, s).estimate(&rotated, tris)
    }

    /// Rasterises triangles `tris` over projected points `pts` (ft), grid aligned with the
    /// image axes (what [`crate::build::render`] draws).
    pub fn rasterize(pts: &[[f64; 2]], tris: &[[u32; 3]], s: RasterSettings) -> Self {
        let n = (s.resolution_px.max(1) as usize * s.subsamples.max(1) as usize).max(8);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for t in tris {
            for &i in t {
                let p = pts[i as usize];
                for k in 0..2 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
        }
        let ext = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if ext.is_nan() || ext <= 0.0 {
            return Self { width: 0, height: 0, h_ft: 0.0, origin_ft: [0.0; 2], words_per_row: 0, bits: Vec::new() };
        }
        let h = ext / (n - 2) as f64;
        let origin = [lo[0] - h, lo[1] - h];
        let width = (((hi[0] - lo[0]) / h).ceil() as usize + 2).min(n);
        let height = (((hi[1] - lo[1]) / h).ceil() as usize + 2).min(n);
        Self::rasterize_in_frame(pts, tris, origin, h, width, height)
    }

    /// Rasterises into a given frame: lower-left corner `origin_ft`, sample spacing `h_ft`,
    /// `width` × `height` samples; geometry outside the frame is clipped.
    pub fn rasterize_in_frame(
        pts: &[[f64; 2]],
        tris: &[[u32; 3]],
        origin_ft: [f64; 2],
        h_ft: f64,
        width: usize,
        height: usize,
    ) -> Self {
        let words_per_row = width.div_ceil(64);
        let bits = vec![0; words_per_row * height];
        let mut cov = Self { width, height, h_ft, origin_ft, words_per_row, bits };
        let to_sample = |p: [f64; 2]| [(p[0] - origin_ft[0]) / h_ft, (p[1] - origin_ft[1]) / h_ft];
        for t in tris {
            let v = t.map(|i| to_sample(pts[i as usize]));
            cov.fill_triangle(v);
        }
        cov
    }

    /// Sets the samples whose centres (i + ½, j + ½) lie in the triangle (sample units).
    fn fill_triangle(&mut self, mut v: [[f64; 2]; 3]) {
        v.sort_by(|a, b| a[1].total_cmp(&b[1]));
        let [a, b, c] = v;
        if c[1] - a[1] <= 0.0 {
            return;
        }
        let j0 = ceil_index(a[1] - 0.5);
        let j1 = ceil_index(c[1] - 0.5).min(self.height);
        let x_at = |p: [f64; 2], q: [f64; 2], y: f64| p[0] + (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]);
        for j in j0..j1 {
            let y = j as f64 + 0.5;
            let xl = x_at(a, c, y);
            let xs = if y < b[1] { x_at(a, b, y) } else { x_at(b, c, y) };
            let (x0, x1) = if xl < xs { (xl, xs) } else { (xs, xl) };
            let i0 = ceil_index(x0 - 0.5);
            let i1 = ceil_index(x1 - 0.5).min(self.width);
            if i0 < i1 {
                self.fill_span(j, i0, i1);
            }
        }
    }

    fn fill_span(&mut self, j: usize, i0: usize, i1: usize) {
        let row = &mut self.bits[j * self.words_per_row..(j + 1) * self.words_per_row];
        let (w0, w1) = (i0 / 64, (i1 - 1) / 64);
        let lo_mask = !0u64 << (i0 % 64);
        let hi_mask = !0u64 >> (63 - (i1 - 1) % 64);
        if w0 == w1 {
            row[w0] |= lo_mask & hi_mask;
        } else {
            row[w0] |= lo_mask;
            for w in &mut row[w0 + 1..w1] {
                *w = !0;
            }
            row[w1] |= hi_mask;
        }
    }

    /// True when sample (i, j) is covered.
    pub fn get(&self, i: usize, j: usize) -> bool {
        i < self.width && j < self.height && self.bits[j * self.words_per_row + i / 64] >> (i % 64) & 1 == 1
    }

    /// Number of covered samples.
    pub fn covered(&self) -> u64 {
        self.bits.iter().map(|w| u64::from(w.count_ones())).sum()
    }

    /// Number of horizontally and vertically adjacent sample pairs that differ; × h²/2 it is
    /// the old heuristic error estimate ≈ boundary length × h/2 (not a bound).
    pub fn boundary_pairs(&self) -> u64 {
        let wpr = self.words_per_row;
        let mut n = 0u64;
        for j in 0..self.height {
            let row = &self.bits[j * wpr..(j + 1) * wpr];
            for (k, &w) in row.iter().enumerate() {
                // Horizontal: bit i vs bit i+1, carrying across words (padding bits are 0).
                let next_low = if k + 1 < wpr { row[k + 1] & 1 } else { 0 };
                n += u64::from((w ^ ((w >> 1) | (next_low << 63))).count_ones());
                if j + 1 < self.height {
                    n += u64::from((w ^ self.bits[(j + 1) * wpr + k]).count_ones());
                }
            }
        }
        n
    }

    /// Area = covered samples × h², with the rigorous bound of
    /// [`super::bound::raster_error_bound`] (ft²); `pts` and `tris` are those rasterised.
    pub fn estimate(&self, pts: &[[f64; 2]], tris: &[[u32; 3]]) -> AreaEstimate {
        let h2 = self.h_ft * self.h_ft;
        if self.width == 0 || self.height == 0 {
            return AreaEstimate { a_ft2: 0.0, bound_ft2: 0.0 };
        }
        let o = self.origin_ft;
        let s: Vec<[f64; 2]> = pts.iter().map(|p| [(p[0] - o[0]) / self.h_ft, (p[1] - o[1]) / self.h_ft]).collect();
        let bound = super::bound::raster_error_bound(&s, tris, self.width, self.height);
        AreaEstimate { a_ft2: self.covered() as f64 * h2, bound_ft2: bound * h2 }
    }
}

/// max(⌈x⌉, 0) as an index, without a libm call (x is a sample coordinate, |x| ≪ 2^52;
/// NaN → 0).
#[inline]
fn ceil_index(x: f64) -> usize {
    if x.is_nan() || x <= 0.0 {
        return 0;
    }
    let t = x as usize;
    if (t as f64) < x { t + 1 } else { t }
}

#[cfg(test)]
mod tests {
    use super::super::testmesh::{cuboid, sphere};
    use super::super::{Method, Prepared, projected_area};
    use super::*;

    #[test]
    fn square_and_triangle_areas() {
        let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let sq = [[0, 1, 2], [0, 2, 3]];
        let e = Coverage::rasterize(&pts, &sq, RasterSettings::default()).estimate(&pts, &sq);
        assert!((e.a_ft2 - 4.0).abs() <= e.bound_ft2 && (e.a_ft2 - 4.0).abs() < 4e-3, "{e:?}");
        // The same square twice: overlap is not double counted.
        let twice = [[0, 1, 2], [0, 2, 3], [1, 2, 3], [0, 1, 3]];
        let e2 = Coverage::rasterize(&pts, &twice, RasterSettings::default()).estimate(&pts, &twice);
        assert_eq!(e2.a_ft2, e.a_ft2);
        let tri = [[0.0, 0.0], [3.0, 0.3], [1.0, 2.0]];
        let a = 0.5 * (3.0 * 2.0 - 0.3 * 1.0);
        let s = RasterSettings { resolution_px: 256, subsamples: 4 };
        let e = Coverage::rasterize(&tri, &[[0, 1, 2]], s).estimate(&tri, &[[0, 1, 2]]);
        assert!((e.a_ft2 - a).abs() <= e.bound_ft2, "{e:?} vs {a}");
        assert!((e.a_ft2 - a).abs() < 1e-3 * a);
    }

    #[test]
    fn matches_exact_on_shapes() {
        let mut m = cuboid([0.0, 0.0, 0.0], [4.0, 4.0, 1.0]);
        m.append(&cuboid([2.0, 2.0, 0.0], [6.0, 6.0, 1.0]));
        m.append(&sphere(1.5, 24, 48));
        let m = Prepared::new(m);
        for (az, el) in [(0.0, 0.0), (30.0, 20.0), (0.0, 90.0), (250.0, -65.0)] {
            let ex = projected_area(&m, az, el, Method::Exact).a_ft2;
            let r = projected_area(&m, az, el, Method::default());
            assert!((r.a_ft2 - ex).abs() <= r.bound_ft2, "{az} {el}: {r:?} vs {ex}");
            assert!((r.a_ft2 / ex - 1.0).abs() < 1e-3, "{az} {el}: {r:?} vs {ex}");
        }
    }

    #[test]
    fn ceil_index_is_ceil_clamped() {
        for x in [-3.5, -0.0, 0.0, 1e-300, 0.5, 1.0, 1.0 + 1e-15, 2.999_999, 1e6 + 0.25, f64::NAN] {
            let want = if x > 0.0 { x.ceil() as usize } else { 0 };
            assert_eq!(ceil_index(x), want, "{x}");
        }
    }

    #[test]
    fn empty_and_flat_input() {
        let c = Coverage::rasterize(&[], &[], RasterSettings::default());
        assert_eq!(c.estimate(&[], &[]).a_ft2, 0.0);
        let pts = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]];
        assert_eq!(Coverage::rasterize(&pts, &[[0, 1, 2]], RasterSettings::default()).covered(), 0);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]
        /// The bound holds for random overlapping triangle soups (any orientation, thin
        /// slivers, shared and collinear edges), on the rotated grid and on an aligned grid,
        /// at coarse resolutions where the error is large.
        #[test]
        fn bound_covers_error_of_random_soups(
            raw in proptest::collection::vec(
                (0.0f64..10.0, 0.0f64..10.0, 0.0f64..10.0, 0.0f64..10.0, 0.0f64..10.0, 0.0f64..10.0), 1..12),
            px in 4u32..40,
            sliver in proptest::bool::ANY,
        ) {
            let mut pts = Vec::new();
            let mut tris = Vec::new();
            for (k, &(a, b, c, d, e, f)) in raw.iter().enumerate() {
                let k = 3 * k as u32;
                // Thin slivers: the third vertex close to the first edge.
                let third = if sliver && k % 2 == 0 { [(a + c) / 2.0 + 0.01 * e, (b + d) / 2.0 + 0.01 * f] } else { [e, f] };
                pts.extend([[a, b], [c, d], third]);
                tris.push([k, k + 1, k + 2]);
            }
            // Two triangles sharing an edge (a quad) with the first vertex reused.
            let n = pts.len() as u32;
            pts.extend([[1.0, 1.5], [7.3, 2.2]]);
            tris.push([0, n, n + 1]);
            let exact = crate::project::exact::union_area(&pts, &tris).a_ft2;
            let s = RasterSettings { resolution_px: px, subsamples: 2 };
            let rot = Coverage::area(&pts, &tris, s);
            proptest::prop_assert!((rot.a_ft2 - exact).abs() <= rot.bound_ft2 + 1e-6 * exact.max(1.0), "{rot:?} vs {exact}");
            let aligned = Coverage::rasterize(&pts, &tris, s).estimate(&pts, &tris);
            proptest::prop_assert!((aligned.a_ft2 - exact).abs() <= aligned.bound_ft2 + 1e-6 * exact.max(1.0), "{aligned:?} vs {exact}");
        }
    }
}
