//! Branch-free f64 `sin_cos` and `atan2` for the per-step geometry (attitude → DCM, body-frame
//! direction → az/el). About 3× cheaper than libm in the lookup loops; no crate on the
//! registry offers accurate scalar f64 versions of both (the SLEEF ports need nightly SIMD or
//! cover only `sin`), so they are written here.
//!
//! Accuracy contract (tested against `std` in the unit tests below):
//! * [`sin_cos`]: absolute error ≤ 2e-16 against `f64::sin_cos` for |x| ≤ 1e5 rad; exact
//!   `(0, 1)` at 0; `f64::sin_cos` itself beyond 1e5 rad and for non-finite x (NaN out).
//!   Method: Cody–Waite reduction by π/2 (a 33-bit head, so k·head is exact for k < 2^20, and a
//!   53-bit tail; the reduction remainder is carried as r + δ), minimax polynomials of degree
//!   13 (sin) and 14 (cos) on |r| ≤ π/4, quadrant by bit operations.
//! * [`atan2`]: at most 2 ulp from `f64::atan2` for finite input with |x|, |y| < 1e300
//!   (tested bound; the result is (−π, π], signs of zero as `f64::atan2`); exact at the
//!   quadrant boundaries 0, ±π/2, ±π and the diagonals ±π/4, ±3π/4. Method: octant
//!   reduction to t = min/max ∈ [0, 1], then t > ½ → (t − 1)/(t + 1) (one division for
//!   both), a minimax polynomial of degree 25 on |t| ≤ ½, and the octant offset m·π/4 added
//!   in two parts (hi + lo).
//!
//! Coefficients: Chebyshev fits (60-digit arithmetic) of (sin √z − √z)/z^{3/2},
//! (cos √z − 1 + z/2)/z² on z ∈ [0, (π/4)²] and (atan √z − √z)/z^{3/2} on z ∈ [0, ¼].

use super::Real;

/// π/2 head with 33 significant bits (k·`PIO2_HI` is exact for |k| < 2^20).
pub(super) const PIO2_HI: Real = 1.570_796_326_734_125_6;
/// π/2 − `PIO2_HI`, rounded (residual 3.5e-27).
pub(super) const PIO2_LO: Real = 6.077_100_506_506_192e-11;
/// 1.5·2^52: adding and subtracting it rounds to the nearest integer (|v| < 2^51).
pub(super) const ROUND_MAGIC: Real = 6_755_399_441_055_744.0;
/// Largest |x| on the polynomial path of [`sin_cos`], rad.
pub const SIN_COS_FAST_MAX_RAD: Real = 1e5;

/// sin(r) = r + r·z·S(z), z = r², |r| ≤ π/4.
pub(super) const S: [Real; 6] = [
    -0.16666666666666666,
    0.008333333333330948,
    -0.00019841269836758574,
    2.755731610255244e-06,
    -2.5051131845003624e-08,
    1.5918129294866608e-10,
];
/// cos(r) = 1 − z/2 + z²·C(z), z = r², |r| ≤ π/4.
pub(super) const C: [Real; 6] = [
    0.041666666666666664,
    -0.0013888888888887398,
    2.480158729876569e-05,
    -2.7557317271729793e-07,
    2.08761462684032e-09,
    -1.1382632425521717e-11,
];
/// atan(t) = t + t·z·A(z), z = t², |t| ≤ ½.
pub(super) const A: [Real; 12] = [
    -0.33333333333333326,
    0.199999999999916,
    -0.14285714284106285,
    0.11111110990139533,
    -0.09090904370311348,
    0.07692198451257941,
    -0.06665052856794013,
    0.058664967492257074,
    -0.05157516225552972,
    0.04283578705573422,
    -0.02895352123252625,
    0.011152908092096216,
];
/// π/4 − fl(π/4): the octant offsets m·π/4 (m = 0…4) are m·fl(π/4) + m·`PI4_LO`, both
/// products exact (each equals the double nearest to m·π/4, resp. to its remainder).
const PI4_LO: Real = 3.061616997868383e-17;

/// Flips the sign of `x` when bit 1 of `q` is set.
#[inline(always)]
fn flip_if_bit1(x: Real, q: u64) -> Real {
    Real::from_bits(x.to_bits() ^ ((q & 2) << 62))
}

/// `b` where `mask` is all ones, `a` where it is zero (bitwise blend, no branch).
#[inline(always)]
fn blend(a: Real, b: Real, mask: u64) -> Real {
    Real::from_bits((a.to_bits() & !mask) | (b.to_bits() & mask))
}

/// (sin x, cos x). See the module documentation for the accuracy contract.
#[inline]
pub fn sin_cos(x: Real) -> (Real, Real) {
    // Also taken by NaN and ±∞.
    if !fast_range(x) {
        return x.sin_cos();
    }
    sin_cos_poly(x)
}

/// Whether [`sin_cos`] takes the polynomial path for `x` (|x| ≤ 1e5 rad; false for NaN).
#[inline(always)]
pub(crate) fn fast_range(x: Real) -> bool {
    x.abs() <= SIN_COS_FAST_MAX_RAD
}

/// The polynomial path of [`sin_cos`], branch free; only meaningful where [`fast_range`].
#[inline(always)]
pub(crate) fn sin_cos_poly(x: Real) -> (Real, Real) {
    // v + 1.5·2^52 has ulp 1, so its low mantissa bits are k mod 2^51 (two's complement): the
    // quadrant comes from the bits, without a float → integer conversion (which SSE2 cannot
    // do two at a time).
    let kb = x * std::f64::consts::FRAC_2_PI + ROUND_MAGIC;
    let kf = kb - ROUND_MAGIC;
    let q = kb.to_bits();
    reduced_sin_cos(x, kf, q)
}

/// (sin x, cos x) from the nearest quadrant `kf` = k (as a float) and its bits `q` (k mod 4
/// in the low bits): x − k·π/2 in two parts, the polynomials, the quadrant's swap and signs.
#[inline(always)]
fn reduced_sin_cos(x: Real, kf: Real, q: u64) -> (Real, Real) {
    // x − k·head is exact (Sterbenz); the tail's product and subtraction are carried in δ.
    let r1 = x - kf * PIO2_HI;
    let w = kf * PIO2_LO;
    let r = r1 - w;
    let delta = (r1 - r) - w;
    let z = r * r;
    // Estrin form: short dependency chains (the look is latency-bound).
    let z2 = z * z;
    let z4 = z2 * z2;
    let ps = (S[0] + S[1] * z) + (S[2] + S[3] * z) * z2 + (S[4] + S[5] * z) * z4;
    let pc = (C[0] + C[1] * z) + (C[2] + C[3] * z) * z2 + (C[4] + C[5] * z) * z4;
    let s = r + (r * z * ps + delta * (1.0 - 0.5 * z));
    let hz = 0.5 * z;
    let wc = 1.0 - hz;
    let c = wc + (((1.0 - wc) - hz) + (z2 * pc - r * delta));
    // Odd quadrants swap sine and cosine.
    let odd = 0u64.wrapping_sub(q & 1);
    (flip_if_bit1(blend(s, c, odd), q), flip_if_bit1(blend(c, s, odd), q.wrapping_add(1)))
}

/// 1.0 where `c` holds, 0.0 elsewhere.
#[inline(always)]
fn one_if(c: bool) -> Real {
    Real::from(u8::from(c))
}

/// atan2(y, x) in rad, (−π, π]. See the module documentation for the accuracy contract.
/// Branch free (selects only), so loops over it vectorise.
#[inline(always)]
pub fn atan2(y: Real, x: Real) -> Real {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = one_if(ay > ax);
    let (mn, mx) = (ax.min(ay), ax.max(ay));
    let big = one_if(mn > 0.5 * mx);
    let p = reduced_atan(mn, mx, big);
    // Result = m·π/4 ± p: |y| > |x| reflects about π/4 (m → 2 − m, sign flips), x < 0 about
    // π/2 (m → 4 − m, sign flips). m ∈ {0, …, 4} and the sign as exact small-integer floats.
    let xneg = one_if(x.is_sign_negative());
    let m1 = big + swap * (2.0 - 2.0 * big);
    let m = m1 + xneg * (4.0 - 2.0 * m1);
    let neg = swap + xneg - 2.0 * swap * xneg;
    let a = m * std::f64::consts::FRAC_PI_4 + (p * (1.0 - 2.0 * neg) + m * PI4_LO);
    a.copysign(y)
}

/// atan of the reduced argument: t = mn/mx when `big` = 0, (mn − mx)/(mx + mn) when `big` = 1
/// (mn ≤ mx, both ≥ 0). t ∈ [0, ½] directly, or (t − 1)/(t + 1) ∈ (−⅓, 0] (exact numerator by
/// Sterbenz); multiplying by 0.0 or 1.0 selects without a branch.
#[inline(always)]
fn reduced_atan(mn: Real, mx: Real, big: Real) -> Real {
    let num = mn - big * mx;
    let den = mx + big * mn;
    let t = num / if den == 0.0 { 1.0 } else { den };
    let z = t * t;
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let q0 = (A[0] + A[1] * z) + (A[2] + A[3] * z) * z2;
    let q1 = (A[4] + A[5] * z) + (A[6] + A[7] * z) * z2;
    let q2 = (A[8] + A[9] * z) + (A[10] + A[11] * z) * z2;
    t + t * z * ((q0 + q1 * z4) + q2 * z8)
}

/// The integer-quadrant sine/cosine (same reduction and polynomials, quadrant by conversion)
/// and the octant-table arctangent: the oracles of the branch-free `sin_cos_poly` and `atan2`.
#[cfg(test)]
mod previous {
    #![allow(clippy::all)]
    use super::*;

    /// m·π/4 for m = 0…4, the double nearest to it (padded to 8 for a check-free index).
    const OCTANT_HI: [Real; 8] = [
        0.0,
        std::f64::consts::FRAC_PI_4,
        std::f64::consts::FRAC_PI_2,
        2.356194490192345, // fl(3π/4)
        std::f64::consts::PI,
        0.0,
        0.0,
        0.0,
    ];
    /// m·π/4 − `OCTANT_HI[m]`.
    const OCTANT_LO: [Real; 8] = [
        0.0,
        3.061616997868383e-17,
        6.123233995736766e-17,
        9.184850993605148e-17,
        1.2246467991473532e-16,
        0.0,
        0.0,
        0.0,
    ];

    /// (sin x, cos x). See the module documentation for the accuracy contract.
    #[inline]
    pub(super) fn sin_cos(x: Real) -> (Real, Real) {
        // Also taken by NaN and ±∞.
        if x.is_nan() || x.abs() > SIN_COS_FAST_MAX_RAD {
            return x.sin_cos();
        }
        let kf = (x * std::f64::consts::FRAC_2_PI + ROUND_MAGIC) - ROUND_MAGIC;
        let q = kf as i64 as u64;
        reduced_sin_cos(x, kf, q)
    }

    /// atan2(y, x) in rad, (−π, π]. See the module documentation for the accuracy contract.
    #[inline]
    pub(super) fn atan2(y: Real, x: Real) -> Real {
        let (ax, ay) = (x.abs(), y.abs());
        let swap = u64::from(ay > ax);
        let (mn, mx) = (ax.min(ay), ax.max(ay));
        let big = u64::from(mn > 0.5 * mx);
        let p = reduced_atan(mn, mx, big as Real);
        // Result = m·π/4 ± p: |y| > |x| reflects about π/4 (m → 2 − m, sign flips), x < 0 about
        // π/2 (m → 4 − m, sign flips).
        let xneg = x.to_bits() >> 63;
        let m1 = big + swap * (2 - 2 * big);
        let m = m1 + xneg * (4 - 2 * m1);
        let neg = swap ^ xneg;
        let i = (m & 7) as usize;
        let a = OCTANT_HI[i] + (Real::from_bits(p.to_bits() ^ (neg << 63)) + OCTANT_LO[i]);
        a.copysign(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    /// Distance in units in the last place between two finite doubles of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.abs().to_bits().abs_diff(b.abs().to_bits())
    }

    fn check_sin_cos(x: f64) -> Result<(), String> {
        let (s, c) = sin_cos(x);
        let (s0, c0) = x.sin_cos();
        if (s - s0).abs() <= 2e-16 && (c - c0).abs() <= 2e-16 {
            Ok(())
        } else {
            Err(format!("x = {x:e}: sin {s:e} vs {s0:e}, cos {c:e} vs {c0:e}"))
        }
    }

    #[test]
    fn sin_cos_sweep_within_contract() {
        // Dense near the quadrant boundaries and across the whole fast range.
        for k in -40..=40 {
            let b = f64::from(k) * FRAC_PI_2;
            for i in -200..=200 {
                check_sin_cos(b + f64::from(i) * 1e-3).unwrap();
                check_sin_cos(b + f64::from(i) * 1e-12).unwrap();
            }
        }
        let mut x = -1e5;
        while x <= 1e5 {
            check_sin_cos(x).unwrap();
            x += 0.618_033_988_749_894_9;
        }
    }

    #[test]
    fn sin_cos_special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        for x in [FRAC_PI_2, -FRAC_PI_2, PI, -PI, FRAC_PI_4, 1e5, -1e5] {
            check_sin_cos(x).unwrap();
        }
        assert_eq!(sin_cos(FRAC_PI_2).0, 1.0);
        assert_eq!(sin_cos(-FRAC_PI_2).0, -1.0);
        assert_eq!(sin_cos(PI).1, -1.0);
        // Beyond the fast range: libm itself; non-finite → NaN.
        for x in [1.000_001e5, -3e7, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }

    #[test]
    fn atan2_special_values() {
        let exact = [
            ((0.0, 1.0), 0.0),
            ((1.0, 0.0), FRAC_PI_2),
            ((-1.0, 0.0), -FRAC_PI_2),
            ((0.0, -1.0), PI),
            ((-0.0, -1.0), -PI),
            ((1.0, 1.0), FRAC_PI_4),
            ((-1.0, 1.0), -FRAC_PI_4),
            ((3.0, -3.0), 0.75 * PI),
            ((-3.0, -3.0), -0.75 * PI),
            ((0.0, 0.0), 0.0),
            ((0.0, -0.0), PI),
            ((-0.0, 0.0), -0.0),
        ];
        for ((y, x), want) in exact {
            let got = atan2(y, x);
            assert_eq!(got, want, "atan2({y}, {x})");
            assert_eq!(got.to_bits(), y.atan2(x).to_bits(), "atan2({y}, {x}) vs std");
        }
    }

    #[test]
    fn atan2_sweep_within_2_ulp() {
        let mut worst = 0;
        for i in 0..400_000 {
            let a = f64::from(i) * 1.570_796_326_794_896_6e-5 - PI;
            let rho = 1.0 + f64::from(i % 97) * 37.5;
            let (y, x) = (rho * a.sin(), rho * a.cos());
            worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
        }
        assert!(worst <= 2, "worst {worst} ulp");
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn rewrites_equal_previous_at_edges() {
        let mut v = vec![0.0, -0.0, 1e5, -1e5, 1e300, 5e-324, f64::NAN, f64::INFINITY, -f64::INFINITY, 0.5, 2.0];
        for k in -12..=12 {
            let b = f64::from(k) * FRAC_PI_4;
            v.extend([b, b.next_up(), b.next_down(), b + 1e-12, b - 1e-9]);
        }
        for &x in &v {
            let ((s, c), (s0, c0)) = (sin_cos(x), previous::sin_cos(x));
            assert!(same(s, s0) && same(c, c0), "sin_cos({x:e})");
            for &y in &v {
                assert!(same(atan2(y, x), previous::atan2(y, x)), "atan2({y:e}, {x:e})");
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn sin_cos_matches_std_small(x in -8.0f64..8.0) {
            prop_assert!(check_sin_cos(x).is_ok(), "{:?}", check_sin_cos(x));
        }

        #[test]
        fn sin_cos_matches_std_full_range(x in -1e5f64..1e5) {
            prop_assert!(check_sin_cos(x).is_ok(), "{:?}", check_sin_cos(x));
        }

        /// The bit-level quadrant and the arithmetic octant offset are exact rewrites.
        #[test]
        fn rewrites_equal_previous(x in -2e5f64..2e5, y in -1e6f64..1e6, e in -300i32..300) {
            let (s, c) = sin_cos(x);
            let (s0, c0) = previous::sin_cos(x);
            prop_assert!(same(s, s0) && same(c, c0), "sin_cos({})", x);
            let yb = y * 10f64.powi(e);
            for (a, b) in [(y, x), (yb, x), (x, yb), (x, x), (-x, x), (y, -y)] {
                prop_assert!(same(atan2(a, b), previous::atan2(a, b)), "atan2({}, {})", a, b);
            }
        }

        #[test]
        fn atan2_within_2_ulp(y in -1e6f64..1e6, x in -1e6f64..1e6) {
            let (a, a0) = (atan2(y, x), y.atan2(x));
            prop_assert!(ulps(a, a0) <= 2, "atan2({}, {}) = {} vs {}", y, x, a, a0);
        }

        #[test]
        fn atan2_extreme_ratios_finite(ey in -150i32..150, ex in -150i32..150, sy in any::<bool>(), sx in any::<bool>()) {
            let y = if sy { -1.3 } else { 1.3 } * 10f64.powi(ey);
            let x = if sx { -0.7 } else { 0.7 } * 10f64.powi(ex);
            let (a, a0) = (atan2(y, x), y.atan2(x));
            prop_assert!(a.is_finite());
            prop_assert!(ulps(a, a0) <= 2 || (a - a0).abs() < 1e-300, "atan2({}, {}) = {} vs {}", y, x, a, a0);
        }
    }
}
