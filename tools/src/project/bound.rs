//! Rigorous a-posteriori error bound of the raster area (derivation in `docs/area-tables.md`,
//! "Raster error bound").
//!
//! Work in sample units: sample (i, j) owns the unit cell [i, i+1) × [j, j+1) and is covered
//! when its centre c = (i + ½, j + ½) lies in the silhouette S (the union of the projected
//! triangles). The estimate is Σ χ_S(c) and the truth Σ |cell ∩ S|, so the error is
//! Σ e(cell) with e = χ_S(c) − |cell ∩ S| ∈ (−1, 1).
//!
//! 1. **Candidate edges.** Orient every non-degenerate triangle counter-clockwise. A
//!    directed segment p→q whose reverse q→p also occurs has triangles on both sides, so its
//!    relative interior is interior to S; every other edge is a *candidate*. ∂S lies in the
//!    union of the candidate edges (closed segments).
//! 2. **Cells.** Each candidate edge marks the cells its closed segment touches (dilated by
//!    [`EPS`]); cells holding an edge end are marked twice. A cell no candidate touches lies
//!    wholly in S or wholly outside it: e = 0. A cell touched by exactly one candidate e, no
//!    end of it, and whose centre is not within [`EPS`] of e's line, is *simple*: ∂S in the
//!    cell lies on that one chord, so S ∩ cell is ∅, the cell, or one of the two sides, and
//!    e(cell) ∈ {0, +e_H, −e_H} with e_H = χ_H(c) − |cell ∩ H|, H the left half-plane of e.
//! 3. **Runs.** Along e, consecutive simple cells share a piece of chord that no other
//!    candidate comes near, so S makes the same choice in all of them: the error of a run of
//!    simple cells is s · Σ e_H with s ∈ {−1, 0, 1}. On a grid at an irrational angle to the
//!    edge, Σ e_H over a run stays O(1) instead of growing with the run length.
//! 4. **Other cells** (two or more candidates, an edge end, or the centre on a line): the
//!    convex region R = cell ∩ (centre's side of every touching candidate's line) contains the
//!    centre and meets no candidate, so it lies in one face of the cell's arrangement; S
//!    contains all of R or none of it and |e| ≤ 1 − |R|.
//!
//! Bound = Σ_runs |Σ_run e_H| + Σ_other cells (1 − |R|), times h². It holds for any input,
//! including thin features the samples miss entirely.

/// Dilation of edge-to-cell tests and centre-on-line tolerance, sample units (the largest
/// coordinate is ≈ 2048 samples, so rounding is ≈ 1e-12).
pub const EPS: f64 = 1e-6;

/// Bound on |raster area − silhouette area| in sample² units for the triangles `tris` over
/// points `s` given in sample units of a `width` × `height` frame.
pub fn raster_error_bound(s: &[[f64; 2]], tris: &[[u32; 3]], width: usize, height: usize) -> f64 {
    if width == 0 || height == 0 {
        return 0.0;
    }
    SCRATCH.with(|scratch| {
        let mut scratch = scratch.borrow_mut();
        let Scratch { count, poly, next } = &mut *scratch;
        // A cleared per-thread grid (reset below by walking the same cells again): no
        // multi-megabyte allocation and page faults per view.
        if count.len() < width * height {
            count.clear();
            count.resize(width * height, 0);
        }
        let edges = candidate_edges(s, tris);
        let total = bound_with_grid(&edges, width, height, count, poly, next);
        let frame = Frame { width, height };
        for &(p, q) in &edges {
            frame.walk(p, q, |_, _, k| count[k] = 0);
            for end in [p, q] {
                frame.cells_near(end, |k| count[k] = 0);
            }
        }
        total
    })
}

/// Per-thread scratch: the cell counts and two clip buffers.
#[derive(Default)]
struct Scratch {
    count: Vec<u8>,
    poly: Vec<[f64; 2]>,
    next: Vec<[f64; 2]>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

fn bound_with_grid(
    edges: &[([f64; 2], [f64; 2])],
    width: usize,
    height: usize,
    count: &mut [u8],
    poly: &mut Vec<[f64; 2]>,
    next: &mut Vec<[f64; 2]>,
) -> f64 {
    let frame = Frame { width, height };
    for &(p, q) in edges {
        frame.walk(p, q, |_, _, k| count[k] = count[k].saturating_add(1));
        for end in [p, q] {
            frame.cells_near(end, |k| count[k] = count[k].saturating_add(2));
        }
    }
    let mut total = 0.0;
    let mut other: Vec<(usize, u32)> = Vec::new();
    for (e, &(p, q)) in edges.iter().enumerate() {
        let line = Line::new(p, q);
        let mut run = 0.0f64;
        frame.walk(p, q, |i, j, k| {
            let (i, j) = (i as f64, j as f64);
            let centre = [i + 0.5, j + 0.5];
            if count[k] == 1 && line.distance(centre) > EPS {
                let inside = f64::from(u8::from(line.side(centre) > 0.0));
                run += inside - line.left_area_of_cell(centre);
            } else {
                total += run.abs();
                run = 0.0;
                other.push((k, e as u32));
            }
        });
        total += run.abs();
    }
    other.sort_unstable();
    let mut lines: Vec<(Line, f64)> = Vec::new();
    for group in other.chunk_by(|a, b| a.0 == b.0) {
        let k = group[0].0;
        let (i, j) = ((k % width) as f64, (k / width) as f64);
        let centre = [i + 0.5, j + 0.5];
        lines.clear();
        let mut on_line = false;
        for &(_, e) in group {
            let (p, q) = edges[e as usize];
            let line = Line::new(p, q);
            on_line |= line.distance(centre) <= EPS;
            lines.push((line, line.side(centre).signum()));
        }
        total += if on_line { 1.0 } else { (1.0 - clip_area(cell(i, j), &lines, poly, next)).max(0.0) };
    }
    total
}

/// Candidate boundary edges (see the module doc), each once, as (p, q) in sample units.
fn candidate_edges(s: &[[f64; 2]], tris: &[[u32; 3]]) -> Vec<([f64; 2], [f64; 2])> {
    let key = |p: [f64; 2]| [(p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits()];
    let mut directed: Vec<([f64; 2], [f64; 2])> = Vec::with_capacity(3 * tris.len());
    for t in tris {
        let [a, b, c] = t.map(|i| s[i as usize]);
        let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        let ccw = if cross > 0.0 {
            [a, b, c]
        } else if cross < 0.0 {
            [a, c, b]
        } else {
            continue;
        };
        for k in 0..3 {
            directed.push((ccw[k], ccw[(k + 1) % 3]));
        }
    }
    // Sorted directed keys (dedup), then keep the segments whose reverse is absent.
    let mut keyed: Vec<(Key, usize)> = directed.iter().enumerate().map(|(k, &(p, q))| ((key(p), key(q)), k)).collect();
    keyed.sort_unstable_by_key(|a| a.0);
    keyed.dedup_by(|a, b| a.0 == b.0);
    let has = |k: &Key| keyed.binary_search_by(|x| x.0.cmp(k)).is_ok();
    keyed.iter().filter(|((p, q), _)| !has(&(*q, *p))).map(|&(_, k)| directed[k]).collect()
}

/// A directed segment by the bits of its end points.
type Key = ([u64; 2], [u64; 2]);

/// The sample frame: cell (i, j) has index j · width + i.
struct Frame {
    width: usize,
    height: usize,
}

impl Frame {
    /// ⌊v⌋ clamped to 0..n (truncation is the floor for v ≥ 0; NaN → 0).
    fn clamp(v: f64, n: usize) -> usize {
        if v <= 0.0 { 0 } else { (v as usize).min(n - 1) }
    }

    /// Calls `f(i, j, index)` for every cell the closed segment p→q touches (dilated by
    /// [`EPS`]), in order along the segment: rows from p's end to q's, and within a row along x.
    fn walk(&self, p: [f64; 2], q: [f64; 2], mut f: impl FnMut(usize, usize, usize)) {
        let (ylo, yhi) = (p[1].min(q[1]), p[1].max(q[1]));
        let x_at = |y: f64| {
            if q[1] == p[1] { p[0] } else { p[0] + (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]) }
        };
        let j0 = Self::clamp(ylo - EPS, self.height);
        let j1 = Self::clamp(yhi + EPS, self.height);
        let up = q[1] >= p[1];
        let right = q[0] >= p[0];
        for jj in 0..=(j1 - j0) {
            let j = if up { j0 + jj } else { j1 - jj };
            let (xa, xb) = if q[1] == p[1] {
                (p[0].min(q[0]), p[0].max(q[0]))
            } else {
                let (ya, yb) = ((j as f64).clamp(ylo, yhi), (j as f64 + 1.0).clamp(ylo, yhi));
                let (u, v) = (x_at(ya), x_at(yb));
                (u.min(v), u.max(v))
            };
            let i0 = Self::clamp(xa - EPS, self.width);
            let i1 = Self::clamp(xb + EPS, self.width);
            for ii in 0..=(i1 - i0) {
                let i = if right { i0 + ii } else { i1 - ii };
                f(i, j, j * self.width + i);
            }
        }
    }

    /// Calls `f` for every cell within [`EPS`] (per axis) of point p.
    fn cells_near(&self, p: [f64; 2], mut f: impl FnMut(usize)) {
        let (i0, i1) = (Self::clamp(p[0] - EPS, self.width), Self::clamp(p[0] + EPS, self.width));
        let (j0, j1) = (Self::clamp(p[1] - EPS, self.height), Self::clamp(p[1] + EPS, self.height));
        for j in j0..=j1 {
            for i in i0..=i1 {
                f(j * self.width + i);
            }
        }
    }
}

/// The line through p and q: side(x) = cross(q − p, x − p) (> 0 on the left).
#[derive(Debug, Clone, Copy)]
struct Line {
    p: [f64; 2],
    d: [f64; 2],
    inv_len: f64,
}

impl Line {
    fn new(p: [f64; 2], q: [f64; 2]) -> Self {
        let d = [q[0] - p[0], q[1] - p[1]];
        let len = d[0].hypot(d[1]);
        Self { p, d, inv_len: if len > 0.0 { 1.0 / len } else { 0.0 } }
    }

    fn side(&self, x: [f64; 2]) -> f64 {
        self.d[0] * (x[1] - self.p[1]) - self.d[1] * (x[0] - self.p[0])
    }

    /// Area of the unit cell centred at `c` on the left of the line (side ≥ 0), closed form:
    /// side = u + a·X + b·Y over X, Y ∈ [−½, ½] with u = side(c), so the area is the CDF at
    /// u of the sum of two uniforms of widths A = max(|a|, |b|) and B = min(|a|, |b|)
    /// (a trapezoidal density).
    fn left_area_of_cell(&self, c: [f64; 2]) -> f64 {
        let u = self.side(c);
        let (a, b) = (self.d[1].abs(), self.d[0].abs());
        let (big, small) = (a.max(b), a.min(b));
        if big == 0.0 {
            return if u >= 0.0 { 1.0 } else { 0.0 };
        }
        if small <= 1e-12 * big {
            return (0.5 + u / big).clamp(0.0, 1.0);
        }
        let (outer, inner) = ((big + small) / 2.0, (big - small) / 2.0);
        if u <= -outer {
            0.0
        } else if u <= -inner {
            (u + outer).powi(2) / (2.0 * big * small)
        } else if u <= inner {
            0.5 + u / big
        } else if u < outer {
            1.0 - (outer - u).powi(2) / (2.0 * big * small)
        } else {
            1.0
        }
    }

    /// Distance of x from the line (0 for a degenerate segment, so it is never "simple").
    fn distance(&self, x: [f64; 2]) -> f64 {
        self.side(x).abs() * self.inv_len
    }
}

fn cell(i: f64, j: f64) -> [[f64; 2]; 4] {
    [[i, j], [i + 1.0, j], [i + 1.0, j + 1.0], [i, j + 1.0]]
}

/// Area of the convex polygon `square` clipped to {x : sign · line.side(x) ≥ 0} for every
/// (line, sign) in `cuts` (Sutherland–Hodgman; `poly` and `next` are scratch buffers).
fn clip_area(square: [[f64; 2]; 4], cuts: &[(Line, f64)], poly: &mut Vec<[f64; 2]>, next: &mut Vec<[f64; 2]>) -> f64 {
    poly.clear();
    poly.extend_from_slice(&square);
    for &(line, sign) in cuts {
        next.clear();
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let (sa, sb) = (sign * line.side(a), sign * line.side(b));
            if sa >= 0.0 {
                next.push(a);
            }
            if (sa >= 0.0) != (sb >= 0.0) {
                let t = sa / (sa - sb);
                next.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
        }
        std::mem::swap(poly, next);
        if poly.len() < 3 {
            return 0.0;
        }
    }
    let mut twice = 0.0;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        twice += a[0] * b[1] - a[1] * b[0];
    }
    (twice / 2.0).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clip_area(square: [[f64; 2]; 4], cuts: &[(Line, f64)]) -> f64 {
        super::clip_area(square, cuts, &mut Vec::new(), &mut Vec::new())
    }

    #[test]
    fn clip_half_square() {
        let l = Line::new([0.0, 0.0], [1.0, 1.0]);
        assert!((clip_area(cell(0.0, 0.0), &[(l, 1.0)]) - 0.5).abs() < 1e-15);
        assert!((clip_area(cell(0.0, 0.0), &[(l, -1.0)]) - 0.5).abs() < 1e-15);
        let v = Line::new([0.25, -3.0], [0.25, 5.0]);
        assert!((clip_area(cell(0.0, 0.0), &[(v, 1.0)]) - 0.25).abs() < 1e-15);
        // x ≤ 0.25 and y ≥ x: the strip minus a triangle.
        assert!((clip_area(cell(0.0, 0.0), &[(v, 1.0), (l, 1.0)]) - (0.25 - 0.25 * 0.25 / 2.0)).abs() < 1e-15);
    }

    #[test]
    fn closed_form_half_cell_area_matches_clipping() {
        let mut x = 0.123_456_789f64;
        let mut next = || {
            x = (x * 9301.0 + 0.492_71).fract();
            x
        };
        for k in 0..2000 {
            let p = [4.0 * next(), 4.0 * next()];
            let q = if k % 7 == 0 { [p[0], p[1] + 1.0] } else { [4.0 * next(), 4.0 * next()] };
            let l = Line::new(p, q);
            let (i, j) = ((k % 3) as f64, (k % 4) as f64);
            let want = clip_area(cell(i, j), &[(l, 1.0)]);
            let got = l.left_area_of_cell([i + 0.5, j + 0.5]);
            assert!((got - want).abs() < 1e-12, "{p:?} {q:?} cell ({i}, {j}): {got} vs {want}");
        }
    }

    #[test]
    fn shared_edges_are_not_candidates() {
        // A square as two triangles (one clockwise): only the 4 outer sides remain.
        let s = [[1.0, 1.0], [5.0, 1.0], [5.0, 5.0], [1.0, 5.0]];
        assert_eq!(candidate_edges(&s, &[[0, 1, 2], [0, 3, 2]]).len(), 4);
        // A degenerate triangle adds nothing.
        assert_eq!(candidate_edges(&s, &[[0, 1, 2], [0, 2, 3], [0, 0, 1]]).len(), 4);
    }

    #[test]
    fn walk_visits_each_touched_cell_once_in_order() {
        let f = Frame { width: 10, height: 10 };
        let mut cells = Vec::new();
        f.walk([0.5, 0.5], [3.5, 1.5], |i, j, k| {
            assert_eq!(k, 10 * j + i);
            cells.push(k)
        });
        // Row 0: x 0.5..2 → cells 0, 1, 2; row 1: x 2..3.5 → cells 1 (the corner (2, 1) is
        // on its closed boundary), 2, 3.
        assert_eq!(cells, vec![0, 1, 2, 11, 12, 13]);
        let mut back = Vec::new();
        f.walk([3.5, 1.5], [0.5, 0.5], |_, _, k| back.push(k));
        back.reverse();
        assert_eq!(back, cells);
    }

    #[test]
    fn aligned_edge_errs_coherently_and_the_bound_sees_it() {
        // Square [0.3, 8]² on an aligned grid, h = 1: the left and bottom sides err the same
        // way in every row/column (no cancellation). Samples 0..=7 per axis are covered: 64
        // against 7.7² = 59.29, error 4.71. Bound by hand: left and bottom runs (6 simple
        // cells × 0.3 each) 3.6; right and top sides lie on cell borders (e_H = 0); corner
        // cells (0, 0) 1 − 0.7² = 0.51 and (0, 7), (0, 8), (7, 0), (8, 0) 0.3 each → 5.31.
        let s = [[0.3, 0.3], [8.0, 0.3], [8.0, 8.0], [0.3, 8.0]];
        let tris = [[0, 1, 2], [0, 2, 3]];
        let raster = super::super::raster::Coverage::rasterize_in_frame(&s, &tris, [0.0, 0.0], 1.0, 10, 10);
        assert_eq!(raster.covered(), 64);
        let b = raster_error_bound(&s, &tris, 10, 10);
        assert!((b - 5.31).abs() < 1e-9, "{b}");
        assert!(b >= 64.0 - 7.7 * 7.7);
    }
}
