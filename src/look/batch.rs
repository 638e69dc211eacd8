//! Batched looks: the closed loop's look geometries computed many at a time, bit-identical to
//! the scalar [`Look::pair`] (spec `visual-acquisition.md` §1.3, §3.2).
//!
//! One look is a single ~300-cycle dependency chain (sin/cos → rotation → √ → division →
//! atan2 polynomial) whose iterations are too long for the out-of-order core to overlap. Here
//! the looks go in chunks of up to [`CHUNK`]; each stage runs over the whole chunk before the
//! next (`math::lanes`: all sines/cosines of the chunk in one loop, then all
//! rotations, then all atan2), so the compiler packs the lanes into vector registers and the
//! core overlaps the independent chains. Each public function runs its whole loop nest at the
//! level [`crate::math::dispatch`] selects: two lanes (SSE2, portable), four (AVX2) or eight
//! (AVX-512), with the same bits (`SEEBESEEN_SIMD=off` forces the portable code).
//!
//! [`step_pair_looks`] gives both observers' looks at every step's midpoint poses, from the
//! step states, equal to `Look::pair(&Pose::midpoint_of(..), ..)` per step.

use super::angles::az_of_bearing;
use super::{Kinematics, Look, Pose};
use crate::math::dispatch::{self, Kernel, Simd};
use crate::math::{Attitude, Real, fast_trig, lanes};
use crate::units::DEG_PER_RAD;

/// Looks per chunk (measured on SSE2: 16–64 about equal, 4 and 8 slower; on AVX-512 64 is
/// 10 % faster than 32; docs/acquisition.md).
pub const CHUNK: usize = 64;

/// Scratch arrays of one chunk (structure of arrays, on the stack).
struct Scratch {
    /// Angles [ψ…, θ…, φ…] of up to two aircraft per look, rad.
    ang: [Real; 6 * CHUNK],
    sin: [Real; 6 * CHUNK],
    cos: [Real; 6 * CHUNK],
    /// NED vectors, component-major.
    ned: [[Real; CHUNK]; 3],
    /// Body-frame vectors of up to two observers per look, component-major.
    body: [[Real; 2 * CHUNK]; 3],
    /// atan2 arguments and results: [bearings…, elevations…].
    ys: [Real; 4 * CHUNK],
    xs: [Real; 4 * CHUNK],
    at: [Real; 4 * CHUNK],
}

impl Scratch {
    fn new() -> Self {
        Self {
            ang: [0.0; 6 * CHUNK],
            sin: [0.0; 6 * CHUNK],
            cos: [0.0; 6 * CHUNK],
            ned: [[0.0; CHUNK]; 3],
            body: [[0.0; 2 * CHUNK]; 3],
            ys: [0.0; 4 * CHUNK],
            xs: [0.0; 4 * CHUNK],
            at: [0.0; 4 * CHUNK],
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

/// [`Look::pair`] of each pose pair given as rotation-free states (`a[k]` watching `b[k]` and
/// back) into `out[k]`, bit-identical to `Look::pair(&a[k].pose(), &b[k].pose())`.
#[inline(always)]
fn pair_chunk(s: &mut Scratch, a: &[Kinematics], b: &[Kinematics], out: &mut Vec<[Option<Look>; 2]>) {
    let n = a.len();
    s.put_angles(0, a.iter().map(|k| k.attitude()), n);
    s.put_angles(1, b.iter().map(|k| k.attitude()), n);
    s.sin_cos(6 * n);
    let mut range_ft = [0.0; CHUNK];
    let mut closure_ftps = [0.0; CHUNK];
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
    use super::*;
    use crate::math::Vec3;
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

    fn kin(p: (f64, f64, f64), v: (f64, f64, f64), a: (f64, f64, f64)) -> Kinematics {
        Kinematics::ned(Vec3::new(p.0, p.1, p.2), Vec3::new(v.0, v.1, v.2), Attitude::new(a.0, a.1, a.2)).unwrap()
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
