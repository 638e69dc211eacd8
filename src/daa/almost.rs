//! Floating-point "almost" comparisons of DAIDALUS v2.0.1 (avoidance.md §6).
//!
//! Two doubles are almost equal when they are within `max_ulps` units in the last place
//! (PRECISION13 = 16348 by default), or both smaller than 1e-13 in magnitude when one is zero.
//! Band interval arithmetic uses [`PRECISION5`] (2^40 ULPs, ≈ 5 significant digits).

/// Default tolerance in ULPs (≈ 13 significant digits).
pub const PRECISION13: i64 = 16348;
/// Band interval tolerance in ULPs (≈ 5 significant digits).
pub const PRECISION5: i64 = 1 << 40;

/// Almost-equality within `max_ulps` ULPs (see module doc).
pub fn almost_equals_ulps(a: f64, b: f64, max_ulps: i64) -> bool {
    if a == b {
        return true;
    }
    if a == 0.0 || b == 0.0 {
        return a.abs() < 1e-13 && b.abs() < 1e-13;
    }
    if !a.is_finite() || !b.is_finite() {
        return false;
    }
    // |ia − ib| without overflow (u64); a negative tolerance admits nothing, as before.
    let diff = ordered_bits(a).abs_diff(ordered_bits(b));
    u64::try_from(max_ulps).is_ok_and(|m| diff <= m)
}

/// Lexicographically ordered integer image of a double (adjacent doubles differ by 1).
fn ordered_bits(x: f64) -> i64 {
    let i = x.to_bits() as i64;
    if i < 0 { i64::MIN - i } else { i }
}

/// [`almost_equals_ulps`] with [`PRECISION13`].
pub fn almost_equals(a: f64, b: f64) -> bool {
    almost_equals_ulps(a, b, PRECISION13)
}

/// `a < b` and not almost equal.
pub fn almost_less(a: f64, b: f64) -> bool {
    a < b && !almost_equals(a, b)
}

/// `a < b` or almost equal.
pub fn almost_leq(a: f64, b: f64) -> bool {
    a < b || almost_equals(a, b)
}

/// `a > b` and not almost equal.
pub fn almost_greater(a: f64, b: f64) -> bool {
    a > b && !almost_equals(a, b)
}

/// `a > b` or almost equal.
pub fn almost_geq(a: f64, b: f64) -> bool {
    a > b || almost_equals(a, b)
}

/// Root of `a·x² + 2·b·x + c = 0` selected by `eps` (−1 smaller, +1 larger when a > 0).
///
/// Returns NaN when the discriminant `b² − a·c` is negative and not almost zero, or when
/// `a = b = 0`.
pub fn root2b(a: f64, b: f64, c: f64, eps: f64) -> f64 {
    if a == 0.0 && b == 0.0 {
        return f64::NAN;
    }
    if a == 0.0 {
        return -c / (2.0 * b);
    }
    let sqb = b * b;
    let ac = a * c;
    if almost_equals(sqb, ac) || sqb > ac { (-b + eps * (sqb - ac).max(0.0).sqrt()) / a } else { f64::NAN }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_distance_decides() {
        let x = 1.0_f64;
        let y = f64::from_bits(x.to_bits() + 16348);
        assert!(almost_equals(x, y));
        assert!(!almost_equals(x, f64::from_bits(x.to_bits() + 16349)));
        assert!(almost_equals(0.0, 1e-14));
        assert!(!almost_equals(0.0, 1e-12));
        assert!(!almost_equals(-1.0, 1.0));
        assert!(almost_less(1.0, 1.1) && !almost_less(1.0, y));
    }

    #[test]
    fn root2b_solves_quadratic() {
        // x² − 2x − 3 = 0 → a=1, b=−1, c=−3: roots −1, 3.
        assert_eq!(root2b(1.0, -1.0, -3.0, -1.0), -1.0);
        assert_eq!(root2b(1.0, -1.0, -3.0, 1.0), 3.0);
        assert!(root2b(1.0, 0.0, 1.0, 1.0).is_nan());
    }
}
