//! Lane (batched) versions of the per-step kernels over slices of independent arguments (a
//! few dozen per call), each kernel one plain loop whose body is the scalar kernel (branch
//! free: selects only), so the compiler's loop vectoriser packs the dependency chains into
//! SSE2 registers and the out-of-order core overlaps many of them. Without this a look is
//! one ~300-cycle latency chain that the core cannot overlap with the next
//! (docs/acquisition.md, "Batched lookups").
//!
//! Every lane function is **bit-identical** to its scalar counterpart: the loop bodies *are*
//! the scalar kernels (the polynomial path of [`super::fast_trig::sin_cos`], the plane
//! rotations of [`AttitudeTrig::ned_to_body`](super::AttitudeTrig::ned_to_body)); Rust never
//! contracts to FMA and vectorised IEEE operations round as scalar ones. The tests below check
//! it at every instruction-set level.
//!
//! The functions are always inlined into a kernel that is itself dispatched by
//! [`super::dispatch`] (the closed loop's batched looks, `look::batch`), which sets the
//! instruction set they are compiled for.

use super::Real;
use super::fast_trig::{self, fast_range, sin_cos_poly};

/// (sin x, cos x) of every element of `x` into `sin`, `cos` (same lengths), bit-identical to
/// [`super::fast_trig::sin_cos`] element by element (libm for |x| > 1e5 rad or non-finite x,
/// as the scalar path). Inlined into the caller, whose dispatch sets the instruction set.
///
/// # Panics
/// When the slices differ in length.
#[inline(always)]
pub(crate) fn sin_cos_inline(x: &[Real], sin: &mut [Real], cos: &mut [Real]) {
    let n = x.len();
    assert!(sin.len() == n && cos.len() == n, "lanes::sin_cos: slice lengths differ");
    let (sin, cos) = (&mut sin[..n], &mut cos[..n]);
    let mut all_fast = true;
    for i in 0..n {
        (sin[i], cos[i]) = sin_cos_poly(x[i]);
        all_fast &= fast_range(x[i]);
    }
    if !all_fast {
        libm_lanes(x, sin, cos);
    }
}

/// Rare: the elements beyond the polynomial range (or NaN/±∞) take libm, as the scalar path.
#[cold]
#[inline(never)]
fn libm_lanes(x: &[Real], sin: &mut [Real], cos: &mut [Real]) {
    for ((x, s), c) in x.iter().zip(sin).zip(cos) {
        (*s, *c) = fast_trig::sin_cos(*x);
    }
}

/// `R1(φ)·R2(θ)·R3(ψ)·v` per element (NED → body), bit-identical to
/// [`AttitudeTrig::ned_to_body`](super::AttitudeTrig::ned_to_body): `sin`, `cos` hold the sines
/// and cosines of `[ψ_0 … ψ_n−1, θ_0 … θ_n−1, φ_0 … φ_n−1]` (3n each, as [`sin_cos_inline`]
/// gives them), `v` and `out` the n vectors as component slices `[x, y, z]`. Inlined into the
/// caller, whose dispatch sets the instruction set.
///
/// # Panics
/// When the slices do not have these lengths.
#[inline(always)]
pub(crate) fn ned_to_body_inline(sin: &[Real], cos: &[Real], v: [&[Real]; 3], out: [&mut [Real]; 3]) {
    let [ox, oy, oz] = out;
    let n = ox.len();
    assert!(
        oy.len() == n && oz.len() == n && v.iter().all(|c| c.len() == n) && sin.len() == 3 * n && cos.len() == 3 * n,
        "lanes::ned_to_body: slice lengths differ"
    );
    let (oy, oz) = (&mut oy[..n], &mut oz[..n]);
    let (vx, vy, vz) = (&v[0][..n], &v[1][..n], &v[2][..n]);
    let (sps, sth, sph) = (&sin[..n], &sin[n..2 * n], &sin[2 * n..3 * n]);
    let (cps, cth, cph) = (&cos[..n], &cos[n..2 * n], &cos[2 * n..3 * n]);
    for i in 0..n {
        let x1 = cps[i] * vx[i] + sps[i] * vy[i];
        let y1 = cps[i] * vy[i] - sps[i] * vx[i];
        let x2 = cth[i] * x1 - sth[i] * vz[i];
        let z2 = sth[i] * x1 + cth[i] * vz[i];
        ox[i] = x2;
        oy[i] = cph[i] * y1 + sph[i] * z2;
        oz[i] = cph[i] * z2 - sph[i] * y1;
    }
}

#[cfg(test)]
mod tests {
    use super::super::dispatch::{self, Kernel, Simd};
    use super::super::{Attitude, Vec3};
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// [`sin_cos_inline`] as a kernel, so the tests run it at every instruction-set level.
    struct SinCos<'a> {
        x: &'a [Real],
        sin: &'a mut [Real],
        cos: &'a mut [Real],
    }

    impl Kernel for SinCos<'_> {
        type Output = ();
        #[inline(always)]
        fn run(self) {
            sin_cos_inline(self.x, self.sin, self.cos);
        }
    }

    /// [`ned_to_body_inline`] as a kernel.
    struct NedToBody<'a> {
        sin: &'a [Real],
        cos: &'a [Real],
        v: [&'a [Real]; 3],
        out: [&'a mut [Real]; 3],
    }

    impl Kernel for NedToBody<'_> {
        type Output = ();
        #[inline(always)]
        fn run(self) {
            ned_to_body_inline(self.sin, self.cos, self.v, self.out);
        }
    }

    fn check_sin_cos(x: &[f64]) -> Result<(), TestCaseError> {
        for simd in Simd::available() {
            let (mut s, mut c) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            dispatch::run_with(simd, SinCos { x, sin: &mut s, cos: &mut c });
            for i in 0..x.len() {
                let (s0, c0) = fast_trig::sin_cos(x[i]);
                prop_assert!(
                    same(s[i], s0) && same(c[i], c0),
                    "{simd:?} x = {:e}: ({}, {}) vs ({}, {})",
                    x[i],
                    s[i],
                    c[i],
                    s0,
                    c0
                );
            }
        }
        Ok(())
    }

    /// Edge cases: quadrant and octant boundaries, signed zeros, the fast-range limit,
    /// non-finite values.
    fn edges() -> Vec<f64> {
        let mut v = vec![0.0, -0.0, 1e5, -1e5, 1.000_000_1e5, 3e7, 1e300, f64::NAN, f64::INFINITY, -f64::INFINITY];
        for k in -8..=8 {
            let b = f64::from(k) * FRAC_PI_2;
            v.extend([b, b + 1e-12, b - 1e-12, b.next_up(), b.next_down(), 0.5 * b, PI * f64::from(k)]);
        }
        v.extend([1.0, -1.0, 0.5, 2.0, 3.0, -3.0, 1e-300, 5e-324, 1e299]);
        v
    }

    #[test]
    fn edge_cases_bit_identical() {
        let e = edges();
        check_sin_cos(&e).unwrap();
        for n in 0..9 {
            check_sin_cos(&e[..n]).unwrap();
            check_sin_cos(&e[e.len() - n..]).unwrap();
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3_000))]

        #[test]
        fn sin_cos_lanes_equal_scalar(x in prop::collection::vec(-40.0f64..40.0, 0..40), y in prop::collection::vec(-2e5f64..2e5, 0..40)) {
            check_sin_cos(&x)?;
            check_sin_cos(&y)?;
        }

        #[test]
        fn rotation_lanes_equal_scalar(av in prop::collection::vec(((-7.0f64..7.0, -1.6f64..1.6, -3.5f64..3.5), (-3e4f64..3e4, -3e4f64..3e4, -3e3f64..3e3)), 0..20)) {
            let n = av.len();
            let ang: Vec<f64> = [0, 1, 2].iter().flat_map(|&c| av.iter().map(move |(a, _)| [a.0, a.1, a.2][c])).collect();
            let (mut sn, mut cs) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            sin_cos_inline(&ang, &mut sn, &mut cs);
            let v: Vec<Vec<f64>> = (0..3).map(|c| av.iter().map(|(_, v)| [v.0, v.1, v.2][c]).collect()).collect();
            for simd in Simd::available() {
                let (mut bx, mut by, mut bz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                let (v, out) = ([&v[0][..], &v[1], &v[2]], [&mut bx[..], &mut by, &mut bz]);
                dispatch::run_with(simd, NedToBody { sin: &sn, cos: &cs, v, out });
                for (i, (a, v)) in av.iter().enumerate() {
                    let want = Attitude::new(a.0, a.1, a.2).trig().ned_to_body(&Vec3::new(v.0, v.1, v.2));
                    prop_assert!(same(bx[i], want.x) && same(by[i], want.y) && same(bz[i], want.z), "{simd:?}");
                }
            }
        }
    }
}
