//! Batched looks: many independent look geometries computed together, bit-identical to the
//! scalar [`Look::pair`], [`super::angles::az_el_deg`] and [`AreaLookup::area_ft2`] (spec
//! `visual-acquisition.md` §1.3, §3.2).
//!
//! One look is a single ~300-cycle dependency chain (sin/cos → rotation → √ → division →
//! atan2 polynomial → bilinear) whose iterations are too long for the out-of-order core to
//! overlap. Here the looks go in chunks of up to [`CHUNK`]; each stage runs over the whole
//! chunk before the next ([`crate::math::lanes`]: all sines/cosines of the chunk in one loop,
//! then all rotations, then all atan2), so the compiler packs the lanes into vector registers
//! and the core overlaps the independent chains. Each public function runs its whole loop nest
//! at the level [`crate::math::dispatch`] selects: two lanes (SSE2, portable), four (AVX2) or
//! eight (AVX-512), with the same bits (`SEEBESEEN_SIMD=off` forces the portable code).
//!
//! * [`view_areas`] — target attitudes and lines of sight ℓ = p_obs − p_tgt (NED ft) → view
//!   (az, el) in the target's body frame and the table area (the issue-3 "lookup including
//!   the attitude transform").
//! * [`step_pair_looks`] — the closed loop's looks: both observers at every step's midpoint
//!   poses, from the step states, equal to `Look::pair(&Pose::midpoint_of(..), ..)` per step.

use super::angles::az_of_bearing;
use super::{AreaLookup, Kinematics, Look, Pose};
use crate::math::dispatch::{self, Kernel, Simd};
use crate::math::{Attitude, Real, Vec3, fast_trig, lanes};
use crate::units::DEG_PER_RAD;

/// Looks per chunk (measured on SSE2: 16–64 about equal, 4 and 8 slower; on AVX-512 64 is
/// 10 % faster than 32; docs/acquisition.md).
pub const CHUNK: usize = 64;
/// Largest chunk [`view_areas_chunked`] accepts.
pub const MAX_CHUNK: usize = 64;

/// A target's view direction (target body frame) and its projected area.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ViewArea {
    /// Azimuth of the viewer in the target's body frame, deg in [0, 360) (as [`Look::view_az_deg`]).
    pub view_az_deg: Real,
    /// Elevation of the viewer in the target's body frame, deg in [−90, 90].
    pub view_el_deg: Real,
    /// Projected area of the target seen from there, ft² ([`AreaLookup::area_ft2`]).
    pub a_ft2: Real,
}

/// Scratch arrays of one chunk (structure of arrays, on the stack).
struct Scratch {
    /// Angles [ψ…, θ…, φ…] of up to two aircraft per look, rad.
    ang: [Real; 6 * MAX_CHUNK],
    sin: [Real; 6 * MAX_CHUNK],
    cos: [Real; 6 * MAX_CHUNK],
    /// NED vectors, component-major.
    ned: [[Real; MAX_CHUNK]; 3],
    /// Body-frame vectors of up to two observers per look, component-major.
    body: [[Real; 2 * MAX_CHUNK]; 3],
    /// atan2 arguments and results: [bearings…, elevations…].
    ys: [Real; 4 * MAX_CHUNK],
    xs: [Real; 4 * MAX_CHUNK],
    at: [Real; 4 * MAX_CHUNK],
}

impl Scratch {
    fn new() -> Self {
        Self {
            ang: [0.0; 6 * MAX_CHUNK],
            sin: [0.0; 6 * MAX_CHUNK],
            cos: [0.0; 6 * MAX_CHUNK],
            ned: [[0.0; MAX_CHUNK]; 3],
            body: [[0.0; 2 * MAX_CHUNK]; 3],
            ys: [0.0; 4 * MAX_CHUNK],
            xs: [0.0; 4 * MAX_CHUNK],
            at: [0.0; 4 * MAX_CHUNK],
        }
    }

    /// Stores the attitudes' angles as [ψ…, θ…, φ…] at `ang[3·o·n ..]` (o = 0, 1: first or
    /// second aircraft of the chunk's `n` looks).
    #[inline(always)]
    fn put_angles(&mut self, o: usize, att: impl Iterator<Item = Attitude>, n: usize) {
        let base = 3 * o * n;
        for (k, a) in att.enumerate() {
            self.ang[base + k] = a.psi_rad;
            self.ang[base + n + k] = a.theta_rad;
            self.ang[base + 2 * n + k] = a.phi_rad;
        }
    }

    /// The `m` sin/cos of `ang[..m]`.
    #[inline(always)]
    fn sin_cos(&mut self, m: usize) {
        lanes::sin_cos_inline(&self.ang[..m], &mut self.sin[..m], &mut self.cos[..m]);
    }

    /// body[o·n .. o·n + n] = rotation of aircraft o (angles at `3·o·n`) applied to `ned[..n]`.
    #[inline(always)]
    fn rotate(&mut self, o: usize, n: usize) {
        let t = 3 * o * n..3 * (o + 1) * n;
        let [bx, by, bz] = &mut self.body;
        let out = [&mut bx[o * n..(o + 1) * n], &mut by[o * n..(o + 1) * n], &mut bz[o * n..(o + 1) * n]];
        let v = [&self.ned[0][..n], &self.ned[1][..n], &self.ned[2][..n]];
        lanes::ned_to_body_inline(&self.sin[t.clone()], &self.cos[t], v, out);
    }

    /// (bearing, elevation) in deg of `body[..m]` into `at[..m]` (bearing) and `at[m..2m]`
    /// (elevation), each bit-identical to [`super::angles::bearing_el_deg`].
    #[inline(always)]
    fn bearing_el(&mut self, m: usize) {
        let [bx, by, bz] = &self.body;
        let (bx, by, bz) = (&bx[..m], &by[..m], &bz[..m]);
        let (ys, xs) = (&mut self.ys[..2 * m], &mut self.xs[..2 * m]);
        for k in 0..m {
            ys[k] = by[k];
            xs[k] = bx[k];
            ys[m + k] = -bz[k];
            xs[m + k] = (bx[k] * bx[k] + by[k] * by[k]).sqrt();
        }
        let at = &mut self.at[..2 * m];
        for ((a, y), x) in at.iter_mut().zip(&*ys).zip(&*xs) {
            *a = fast_trig::atan2(*y, *x) * DEG_PER_RAD;
        }
    }
}

/// Views and areas of many targets: `att[k]` the target's attitude (rad), `los_ned_ft[k]` the
/// line of sight ℓ = p_obs − p_tgt (NED ft, any length) → `out[k]`, bit-identical to
/// `lookup.area_ft2_body(&att[k].trig().ned_to_body(&los_ned_ft[k]))` and its (az, el).
///
/// # Panics
/// When the three slices differ in length (a caller's bug, as `copy_from_slice`).
pub fn view_areas(lookup: &AreaLookup, att: &[Attitude], los_ned_ft: &[Vec3], out: &mut [ViewArea]) {
    view_areas_chunked(lookup, att, los_ned_ft, out, CHUNK);
}

/// [`view_areas`] in chunks of `chunk` looks (1 ≤ chunk ≤ [`MAX_CHUNK`]; the benchmarks
/// compare chunk sizes).
///
/// # Panics
/// When the slices differ in length or `chunk` is out of range.
pub fn view_areas_chunked(
    lookup: &AreaLookup,
    att: &[Attitude],
    los_ned_ft: &[Vec3],
    out: &mut [ViewArea],
    chunk: usize,
) {
    view_areas_with(dispatch::selected(), lookup, att, los_ned_ft, out, chunk);
}

/// [`view_areas_chunked`] at instruction-set level `simd` (portably when the CPU lacks it),
/// for benchmarks and comparisons; every level gives the same bits.
///
/// # Panics
/// As [`view_areas_chunked`].
pub fn view_areas_with(
    simd: Simd,
    lookup: &AreaLookup,
    att: &[Attitude],
    los_ned_ft: &[Vec3],
    out: &mut [ViewArea],
    chunk: usize,
) {
    dispatch::run_with(simd, ViewAreas { lookup, att, los_ned_ft, out, chunk });
}

/// [`view_areas_with`] as a dispatchable kernel.
struct ViewAreas<'a> {
    lookup: &'a AreaLookup,
    att: &'a [Attitude],
    los_ned_ft: &'a [Vec3],
    out: &'a mut [ViewArea],
    chunk: usize,
}

impl Kernel for ViewAreas<'_> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        let ViewAreas { lookup, att, los_ned_ft, out, chunk } = self;
        view_areas_inline(lookup, att, los_ned_ft, out, chunk);
    }
}

#[inline(always)]
fn view_areas_inline(lookup: &AreaLookup, att: &[Attitude], los_ned_ft: &[Vec3], out: &mut [ViewArea], chunk: usize) {
    assert!(att.len() == los_ned_ft.len() && att.len() == out.len(), "view_areas: slice lengths differ");
    assert!((1..=MAX_CHUNK).contains(&chunk), "view_areas: chunk {chunk} not in 1..={MAX_CHUNK}");
    let mut s = Scratch::new();
    for ((a, l), o) in att.chunks(chunk).zip(los_ned_ft.chunks(chunk)).zip(out.chunks_mut(chunk)) {
        let n = a.len();
        s.put_angles(0, a.iter().copied(), n);
        s.sin_cos(3 * n);
        for (k, l) in l.iter().enumerate() {
            (s.ned[0][k], s.ned[1][k], s.ned[2][k]) = (l.x, l.y, l.z);
        }
        s.rotate(0, n);
        s.bearing_el(n);
        let (mut az, mut a) = ([0.0; MAX_CHUNK], [0.0; MAX_CHUNK]);
        for (az, b) in az[..n].iter_mut().zip(&s.at[..n]) {
            *az = az_of_bearing(*b);
        }
        lookup.areas_ft2_inline(&az[..n], &s.at[n..2 * n], &mut a[..n]);
        for (k, o) in o.iter_mut().enumerate() {
            *o = ViewArea { view_az_deg: az[k], view_el_deg: s.at[n + k], a_ft2: a[k] };
        }
    }
}

/// [`Look::pair`] of each pose pair given as rotation-free states (`a[k]` watching `b[k]` and
/// back) into `out[k]`, bit-identical to `Look::pair(&a[k].pose(), &b[k].pose())`.
#[inline(always)]
fn pair_chunk(s: &mut Scratch, a: &[Kinematics], b: &[Kinematics], out: &mut Vec<[Option<Look>; 2]>) {
    let n = a.len();
    s.put_angles(0, a.iter().map(|k| k.attitude()), n);
    s.put_angles(1, b.iter().map(|k| k.attitude()), n);
    s.sin_cos(6 * n);
    let mut range_ft = [0.0; MAX_CHUNK];
    let mut closure_ftps = [0.0; MAX_CHUNK];
    for (k, (a, b)) in a.iter().zip(b).enumerate() {
        let d = b.pos_ned_ft() - a.pos_ned_ft(); // a → b
        (s.ned[0][k], s.ned[1][k], s.ned[2][k]) = (d.x, d.y, d.z);
        let w = b.vel_ned_ftps() - a.vel_ned_ftps();
        let r = (d.x * d.x + d.y * d.y + d.z * d.z).sqrt();
        let q = -(d.x * w.x + d.y * w.y + d.z * w.z) / r;
        (range_ft[k], closure_ftps[k]) = (r, if r > 0.0 { q } else { 0.0 });
    }
    s.rotate(0, n); // b seen from a: body[..n]
    for c in &mut s.ned {
        for v in &mut c[..n] {
            *v = -*v;
        }
    }
    s.rotate(1, n); // a seen from b: body[n..2n]
    s.bearing_el(2 * n);
    let m = 2 * n;
    out.extend((0..n).map(|k| {
        let (bearing_a, el_a, bearing_b, el_b) = (s.at[k], s.at[m + k], s.at[n + k], s.at[m + n + k]);
        let (range_ft, closure_ftps) = (range_ft[k], closure_ftps[k]);
        [
            Some(Look {
                range_ft,
                closure_ftps,
                view_az_deg: az_of_bearing(bearing_b),
                view_el_deg: el_b,
                bearing_deg: bearing_a,
                elevation_deg: el_a,
            }),
            Some(Look {
                range_ft,
                closure_ftps,
                view_az_deg: az_of_bearing(bearing_a),
                view_el_deg: el_a,
                bearing_deg: bearing_b,
                elevation_deg: el_b,
            }),
        ]
    }));
}

/// The scalar look of one step interval: both midpoint poses, then [`Look::pair`]; `None`
/// when a state is missing (non-finite).
fn step_pair_scalar(before: &[Option<Kinematics>; 2], after: &[Option<Kinematics>; 2]) -> [Option<Look>; 2] {
    match (before, after) {
        ([Some(a0), Some(b0)], [Some(a1), Some(b1)]) => {
            let (ab, ba) = Look::pair(&Pose::midpoint_of(a0, a1), &Pose::midpoint_of(b0, b1));
            [Some(ab), Some(ba)]
        }
        _ => [None, None],
    }
}

/// Both observers' looks over every step interval: for m = 1 … len − 1 appends
/// `[ownship at intruder, intruder at ownship]` over (m − 1, m] at the midpoint poses
/// ([`Kinematics::midpoint`]), `[None, None]` where a state is missing. Bit-identical to
/// `Look::pair(&Pose::midpoint_of(..), &Pose::midpoint_of(..))` per step; [`CHUNK`] steps
/// at a time, at the instruction-set level of [`crate::math::dispatch`].
pub fn step_pair_looks(steps: &[[Option<Kinematics>; 2]], out: &mut Vec<[Option<Look>; 2]>) {
    step_pair_looks_with(dispatch::selected(), steps, out);
}

/// [`step_pair_looks`] at instruction-set level `simd` (portably when the CPU lacks it), for
/// benchmarks and comparisons; every level gives the same bits.
pub fn step_pair_looks_with(simd: Simd, steps: &[[Option<Kinematics>; 2]], out: &mut Vec<[Option<Look>; 2]>) {
    with_pair_scratch(|scratch| {
        dispatch::run_with(simd, PairLooks { len: steps.len(), state_at: |n: usize| steps[n], out, scratch });
    });
}

/// Runs `f` with the thread's [`PairScratch`] (about 40 KB): short calls (the closed loop's
/// blocks of ten steps) would otherwise spend more on clearing a fresh one than on the looks.
/// Taken outside the dispatched kernel, whose body must not be a closure of another function
/// (it would not be compiled at the kernel's instruction-set level).
fn with_pair_scratch<R>(f: impl FnOnce(&mut PairScratch) -> R) -> R {
    PAIR_SCRATCH.with_borrow_mut(|scratch| f(scratch.get_or_insert_with(Default::default)))
}

/// [`step_pair_looks`] of the `len` states `state_at(0) … state_at(len − 1)`, each built once
/// when the loop reaches it (no slice of states in memory).
pub fn step_pair_looks_by(
    len: usize,
    state_at: impl Fn(usize) -> [Option<Kinematics>; 2],
    out: &mut Vec<[Option<Look>; 2]>,
) {
    with_pair_scratch(|scratch| dispatch::run_with(dispatch::selected(), PairLooks { len, state_at, out, scratch }));
}

/// [`step_pair_looks_by`] as a dispatchable kernel.
struct PairLooks<'a, F> {
    len: usize,
    state_at: F,
    out: &'a mut Vec<[Option<Look>; 2]>,
    scratch: &'a mut PairScratch,
}

impl<F: Fn(usize) -> [Option<Kinematics>; 2]> Kernel for PairLooks<'_, F> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        step_pair_looks_inline(self.len, self.state_at, self.out, self.scratch);
    }
}

/// The scratch of [`step_pair_looks_inline`] (one per thread, [`with_pair_scratch`]).
struct PairScratch {
    s: Scratch,
    own: [Kinematics; CHUNK],
    intr: [Kinematics; CHUNK],
    /// The states of the chunk's steps m − 1 … end − 1 (the first one carried over).
    at: [[Option<Kinematics>; 2]; CHUNK + 1],
}

impl Default for PairScratch {
    fn default() -> Self {
        Self {
            s: Scratch::new(),
            own: [Kinematics::default(); CHUNK],
            intr: [Kinematics::default(); CHUNK],
            at: [[None; 2]; CHUNK + 1],
        }
    }
}

thread_local! {
    static PAIR_SCRATCH: std::cell::RefCell<Option<Box<PairScratch>>> = const { std::cell::RefCell::new(None) };
}

#[inline(always)]
fn step_pair_looks_inline(
    len: usize,
    state_at: impl Fn(usize) -> [Option<Kinematics>; 2],
    out: &mut Vec<[Option<Look>; 2]>,
    scratch: &mut PairScratch,
) {
    if len < 2 {
        return;
    }
    out.reserve(len - 1);
    let PairScratch { s, own, intr, at } = scratch;
    at[0] = state_at(0);
    let mut m = 1;
    while m < len {
        let end = (m + CHUNK).min(len);
        let n = end - m;
        let mut complete = true;
        for k in 0..n {
            at[k + 1] = state_at(m + k);
            match (&at[k], &at[k + 1]) {
                ([Some(a0), Some(b0)], [Some(a1), Some(b1)]) => {
                    (own[k], intr[k]) = (Kinematics::midpoint(a0, a1), Kinematics::midpoint(b0, b1));
                }
                _ => complete = false,
            }
        }
        if complete {
            pair_chunk(s, &own[..n], &intr[..n], out);
        } else {
            out.extend((0..n).map(|k| step_pair_scalar(&at[k], &at[k + 1])));
        }
        at[0] = at[n];
        m = end;
    }
}

#[cfg(test)]
mod tests {
    use super::super::angles;
    use super::*;
    use crate::tables::{AreaTable, AzElGrid};
    use proptest::prelude::*;

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    fn same_look(a: &Look, b: &Look) -> bool {
        [
            (a.range_ft, b.range_ft),
            (a.closure_ftps, b.closure_ftps),
            (a.view_az_deg, b.view_az_deg),
            (a.view_el_deg, b.view_el_deg),
            (a.bearing_deg, b.bearing_deg),
            (a.elevation_deg, b.elevation_deg),
        ]
        .iter()
        .all(|&(x, y)| same(x, y))
    }

    fn lookup() -> AreaLookup {
        let g = AzElGrid::default();
        let t =
            AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (((az % 360.0) * 7.0 + el * 13.0) % 97.0)).collect())
                .unwrap();
        AreaLookup::new(&t, PoleRows::RowMean)
    }
    use super::super::PoleRows;

    fn kin(p: (f64, f64, f64), v: (f64, f64, f64), a: (f64, f64, f64)) -> Kinematics {
        Kinematics::ned(Vec3::new(p.0, p.1, p.2), Vec3::new(v.0, v.1, v.2), Attitude::new(a.0, a.1, a.2)).unwrap()
    }

    #[test]
    fn spec_3_2_vector_and_edges() {
        // ℓ = (3000, 3000, −2000) ft, target ψ 45°, θ 5°, φ −20° → az 7.187°, el 18.970° (§3.2);
        // straight above / below (el = ±90), dead astern (az wrap), zero line of sight.
        let l = lookup();
        let d = f64::to_radians;
        let att = vec![
            Attitude::new(d(45.0), d(5.0), d(-20.0)),
            Attitude::default(),
            Attitude::default(),
            Attitude::new(d(90.0), 0.0, 0.0),
            Attitude::default(),
        ];
        let los = vec![
            Vec3::new(3000.0, 3000.0, -2000.0),
            Vec3::new(0.0, 0.0, -500.0),
            Vec3::new(0.0, 0.0, 500.0),
            Vec3::new(6076.0, -1e-13, -1000.0),
            Vec3::zeros(),
        ];
        for simd in Simd::available() {
            let mut out = vec![ViewArea::default(); 5];
            view_areas_with(simd, &l, &att, &los, &mut out, CHUNK);
            for k in 0..5 {
                let b = att[k].trig().ned_to_body(&los[k]);
                let (az, el) = angles::az_el_deg(&b);
                assert!(same(out[k].view_az_deg, az) && same(out[k].view_el_deg, el), "{simd:?} {k}");
                assert!(same(out[k].a_ft2, l.area_ft2_body(&b)), "{simd:?} {k}");
            }
        }
        let mut out = vec![ViewArea::default(); 5];
        view_areas(&l, &att, &los, &mut out);
        assert!((out[0].view_az_deg - 7.187).abs() < 5e-4 && (out[0].view_el_deg - 18.970).abs() < 5e-4);
        assert_eq!((out[1].view_el_deg, out[2].view_el_deg), (90.0, -90.0));
        assert!((out[3].view_az_deg - 270.0).abs() < 1e-9);
        assert_eq!((out[4].view_az_deg, out[4].view_el_deg), (0.0, 0.0));
        for k in 0..5 {
            let b = att[k].trig().ned_to_body(&los[k]);
            let (az, el) = angles::az_el_deg(&b);
            assert!(same(out[k].view_az_deg, az) && same(out[k].view_el_deg, el));
            assert!(same(out[k].a_ft2, l.area_ft2_body(&b)), "{k}");
        }
    }

    #[test]
    fn zero_range_and_missing_states() {
        let s = kin((10.0, 20.0, -30.0), (100.0, 0.0, 0.0), (0.5, 0.1, -0.2));
        let far = kin((6000.0, 20.0, -30.0), (-100.0, 0.0, 0.0), (3.1, 0.0, 0.3));
        let wrap = kin((6000.0, 20.0, -30.0), (-100.0, 0.0, 0.0), (-3.1, 0.0, -3.1));
        let mut steps = vec![[Some(s), Some(s)]; 6];
        steps.extend([[Some(s), Some(far)], [Some(s), Some(wrap)], [Some(s), Some(far)]]);
        steps.extend(vec![[Some(s), Some(wrap)]; 30]);
        let gap = steps.len();
        steps.extend([[None, Some(far)], [Some(s), Some(far)]]);
        steps.extend(vec![[Some(s), Some(wrap)]; 7]);
        for simd in Simd::available() {
            let mut out = vec![];
            step_pair_looks_with(simd, &steps, &mut out);
            assert_eq!(out.len(), steps.len() - 1);
            for m in 1..steps.len() {
                let want = step_pair_scalar(&steps[m - 1], &steps[m]);
                match (out[m - 1], want) {
                    ([Some(a), Some(b)], [Some(c), Some(d)]) => {
                        assert!(same_look(&a, &c) && same_look(&b, &d), "{simd:?} {m}")
                    }
                    (got, want) => assert_eq!(got, want, "{simd:?} {m}"),
                }
            }
        }
        let mut out = vec![];
        step_pair_looks(&steps, &mut out);
        // Zero range in a batched chunk: all angles and the closure 0.
        assert_eq!(out[0][0], Some(Look::default()));
        assert_eq!(out[gap - 1], [None, None]);
        assert_eq!(out[gap], [None, None]);
    }

    fn arb_kin() -> impl Strategy<Value = Kinematics> {
        let p = (-3e4f64..3e4, -3e4f64..3e4, -2e4f64..0.0);
        let v = (-400f64..400.0, -400f64..400.0, -50f64..50.0);
        let a = (-3.2f64..3.2, -0.5f64..0.5, -1.2f64..1.2);
        (p, v, a).prop_map(|(p, v, a)| kin(p, v, a))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]

        /// Batched views and areas equal the scalar path bit for bit (lanes and remainder).
        #[test]
        fn view_areas_equal_scalar(t in prop::collection::vec((arb_kin(), arb_kin()), 0..80)) {
            let l = lookup();
            let att: Vec<Attitude> = t.iter().map(|(_, k)| k.attitude()).collect();
            let los: Vec<Vec3> = t.iter().map(|(o, k)| o.pos_ned_ft() - k.pos_ned_ft()).collect();
            // Every instantiation this CPU runs (portable, AVX2, AVX-512), then the dispatched call.
            for simd in Simd::available().map(Some).chain([None]) {
                for chunk in [CHUNK, 1, 3, MAX_CHUNK] {
                    let mut out = vec![ViewArea::default(); t.len()];
                    match simd {
                        Some(simd) => view_areas_with(simd, &l, &att, &los, &mut out, chunk),
                        None => view_areas_chunked(&l, &att, &los, &mut out, chunk),
                    }
                    for k in 0..t.len() {
                        let b = att[k].trig().ned_to_body(&los[k]);
                        let (az, el) = angles::az_el_deg(&b);
                        prop_assert!(same(out[k].view_az_deg, az) && same(out[k].view_el_deg, el) && same(out[k].a_ft2, l.area_ft2(az, el)), "{:?}", simd);
                    }
                }
            }
        }

        /// Track looks equal per-step `Look::pair` of the midpoint poses, with random gaps
        /// (non-finite states), repeated states (zero range) and heading/bank wraps.
        #[test]
        fn step_pair_looks_equal_scalar(
            s in prop::collection::vec((arb_kin(), arb_kin(), 0u8..20), 0..80), gaps in any::<bool>()
        ) {
            let steps: Vec<[Option<Kinematics>; 2]> = s
                .iter()
                .map(|&(a, b, tag)| match tag {
                    0 if gaps => [None, Some(b)],
                    1 => [Some(a), Some(a)],
                    _ => [Some(a), Some(b)],
                })
                .collect();
            for simd in Simd::available().map(Some).chain([None]) {
                let mut out = vec![];
                match simd {
                    Some(simd) => step_pair_looks_with(simd, &steps, &mut out),
                    None => step_pair_looks(&steps, &mut out),
                }
                prop_assert_eq!(out.len(), steps.len().saturating_sub(1));
                for m in 1..steps.len() {
                    let want = step_pair_scalar(&steps[m - 1], &steps[m]);
                    match (out[m - 1], want) {
                        ([Some(a), Some(b)], [Some(c), Some(d)]) => prop_assert!(same_look(&a, &c) && same_look(&b, &d), "{:?}", simd),
                        (got, want) => prop_assert_eq!(got, want),
                    }
                }
            }
        }
    }
}
