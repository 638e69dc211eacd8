//! Exact cumulative hazard of a straight, constant-speed head-on approach (spec
//! `visual-acquisition.md` §1.5), and the exponential integral E₁ it needs.
//!
//! With r decreasing at closing speed v and k = 2.996/R (per ft):
//! Λ(r_end; r_start) = (β_eff·VIS·VDF·A/v)·[G(r_end) − G(r_start)],
//! G(r) = e^{−k r}/r − k·E₁(k r), r_start = min(RLIM, initial range); G(∞) = 0; k = 0 gives
//! G = 1/r.

use super::Hazard;
use crate::math::Real;

/// Euler–Mascheroni constant γ.
const EULER_GAMMA: Real = 0.577_215_664_901_532_9;

/// The exponential integral E₁(x) = ∫ₓ^∞ e^{−t}/t dt for x > 0 (relative error < 1e-14).
///
/// x ≤ 1: the convergent series −γ − ln x − Σ_{n≥1} (−x)ⁿ/(n·n!); x > 1: the continued
/// fraction e^{−x}/(x + 1 − 1²/(x + 3 − 2²/(x + 5 − …))) evaluated by the modified Lentz
/// method. Returns +∞ at 0 and NaN for x < 0 or NaN.
pub fn e1(x: Real) -> Real {
    if x.is_nan() || x < 0.0 {
        return Real::NAN;
    }
    if x == 0.0 {
        return Real::INFINITY;
    }
    if x <= 1.0 {
        let mut sum = 0.0;
        let mut term = 1.0; // (−x)ⁿ/n!
        for n in 1..60 {
            term *= -x / n as Real;
            let add = term / n as Real;
            sum += add;
            if add.abs() < 1e-17 * sum.abs().max(1e-300) {
                break;
            }
        }
        -EULER_GAMMA - x.ln() - sum
    } else {
        const TINY: Real = 1e-300;
        let mut b = x + 1.0;
        let mut c = 1.0 / TINY;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..500 {
            let an = -((i * i) as Real);
            b += 2.0;
            d = 1.0 / (an * d + b);
            c = b + an / c;
            let del = c * d;
            h *= del;
            if (del - 1.0).abs() < 1e-16 {
                break;
            }
        }
        h * (-x).exp()
    }
}

/// G(r) = e^{−k r}/r − k·E₁(k r), per ft; G(∞) = 0.
pub fn g_per_ft(range_ft: Real, k_per_ft: Real) -> Real {
    if range_ft == Real::INFINITY {
        return 0.0;
    }
    if k_per_ft == 0.0 {
        return 1.0 / range_ft;
    }
    (-k_per_ft * range_ft).exp() / range_ft - k_per_ft * e1(k_per_ft * range_ft)
}

/// Λ = (c/v)·[G(r_end) − G(r_start)] for λ = c·e^{−k r}/r² on a straight approach from
/// `start_range_ft` (may be ∞) down to `end_range_ft` (> 0) at `closing_ftps` (> 0), with
/// c = β_eff·VIS·VDF·A in ft²·s⁻¹. No cutoff is applied: pass r_start = min(RLIM, r₀).
pub fn head_on_hazard_raw(
    c_ft2_per_s: Real,
    k_per_ft: Real,
    closing_ftps: Real,
    start_range_ft: Real,
    end_range_ft: Real,
) -> Real {
    if end_range_ft >= start_range_ft {
        return 0.0;
    }
    c_ft2_per_s / closing_ftps * (g_per_ft(end_range_ft, k_per_ft) - g_per_ft(start_range_ft, k_per_ft))
}

/// Λ of the full model (R in the exponent, RLIM cutoff) for a head-on approach with constant
/// area `a_ft2` and effective β `beta_eff_per_sr_s` (β times the searching seats), from
/// `start_range_ft` (∞ = from beyond RLIM) to `end_range_ft` = v·τ.
pub fn head_on_hazard(
    hazard: &Hazard,
    beta_eff_per_sr_s: Real,
    a_ft2: Real,
    closing_ftps: Real,
    start_range_ft: Real,
    end_range_ft: Real,
) -> Real {
    let p = hazard.params();
    let c = beta_eff_per_sr_s * p.vis * p.vdf * a_ft2;
    let r_start = start_range_ft.min(hazard.rlim_ft(a_ft2));
    head_on_hazard_raw(c, hazard.k_per_ft(), closing_ftps, r_start, end_range_ft)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::acquisition::HazardParams;
    use crate::units::visual::FTPS_PER_KT;

    #[test]
    #[allow(clippy::excessive_precision)]
    fn e1_reference_values() {
        // 60-digit series evaluations.
        for (x, want) in [
            (0.01, 4.037_929_576_538_113_8),
            (0.5, 0.559_773_594_776_160_8),
            (1.0, 0.219_383_934_395_520_27),
            (2.0, 0.048_900_510_708_061_12),
            (2.996, 0.013_114_941_207_592_877),
            (5.0, 0.001_148_295_591_275_325_8),
            (10.0, 4.156_968_929_685_324_3e-6),
        ] {
            let got = e1(x);
            assert!(((got - want) / want).abs() < 1e-13, "E1({x}) = {got:e}, want {want:e}");
        }
        // Continuity across the branch switch.
        assert!((e1(1.0) - e1(1.0 + 1e-12)).abs() < 1e-11);
        assert_eq!(e1(0.0), f64::INFINITY);
        assert!(e1(-1.0).is_nan());
    }

    /// One Simpson panel [a, b]: its end and midpoint values and its estimate `s`.
    #[derive(Clone, Copy)]
    struct Panel {
        a: f64,
        b: f64,
        fa: f64,
        fm: f64,
        fb: f64,
        s: f64,
    }

    /// Adaptive Simpson quadrature, absolute tolerance `tol`.
    fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
        fn rec(f: &dyn Fn(f64) -> f64, p: Panel, tol: f64, d: u32) -> f64 {
            let Panel { a, b, fa, fm, fb, s } = p;
            let m = 0.5 * (a + b);
            let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
            let (flm, frm) = (f(lm), f(rm));
            let sl = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
            let sr = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
            if d == 0 || (sl + sr - s).abs() <= 15.0 * tol {
                return sl + sr + (sl + sr - s) / 15.0;
            }
            let left = Panel { a, b: m, fa, fm: flm, fb: fm, s: sl };
            let right = Panel { a: m, b, fa: fm, fm: frm, fb, s: sr };
            rec(f, left, tol / 2.0, d - 1) + rec(f, right, tol / 2.0, d - 1)
        }
        let (fa, fm, fb) = (f(a), f(0.5 * (a + b)), f(b));
        rec(f, Panel { a, b, fa, fm, fb, s: (b - a) / 6.0 * (fa + 4.0 * fm + fb) }, tol, 50)
    }

    #[test]
    fn closed_form_matches_quadrature_and_v2() {
        let h = Hazard::new(HazardParams::default()).unwrap();
        let v = 380.0 * FTPS_PER_KT;
        let (a, beta) = (35.0, 17000.0);
        let r_end = v * 12.0;
        let lam = head_on_hazard(&h, beta, a, v, f64::INFINITY, r_end);
        let rlim = h.rlim_ft(a);
        let k = h.k_per_ft();
        let quad = simpson(&|r| beta * a * (-k * r).exp() / (r * r) / v, r_end, rlim, 1e-12);
        assert!((lam - quad).abs() < 1e-9, "{lam} vs {quad}");
        assert!((lam - 0.058935).abs() < 1e-6, "V2 full model Λ {lam}");
        assert!((1.0 - (-lam).exp() - 0.05723).abs() < 1e-4);
        // k = 0 and r_start = ∞: Λ = β·A/(v·r).
        let inv = head_on_hazard_raw(beta * a, 0.0, v, f64::INFINITY, r_end);
        assert!((inv - beta * a / (v * r_end)).abs() < 1e-15);
    }
}
