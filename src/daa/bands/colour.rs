//! Region colouring of the none sets and the resolutions (avoidance.md §6.3).
//!
//! A value outside region r's none set gets region r unless a more severe region already owns
//! it; after the first saturated region everything left is that region. Values in the
//! recovery none set are RECOVERY whatever their other regions.

use crate::daa::almost::almost_leq;
use crate::daa::region::Region;

/// One coloured interval `[lo, hi]` (SI units of the family).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Region.
    pub region: Region,
}

fn contains(set: &[(f64, f64)], x: f64) -> bool {
    set.iter().any(|&(a, b)| a <= x && x <= b)
}

/// Colours `domain` from the per-region none sets (`None` = no contributing aircraft, i.e. all
/// free), most severe first; `saturated` is the region where the computation stopped.
pub fn colour(
    domain: (f64, f64),
    regions: &[(Region, Option<super::NoneSet>)],
    saturated: Option<Region>,
    recovery: Option<&[(f64, f64)]>,
) -> Vec<Band> {
    let mut pts = vec![domain.0, domain.1];
    for (_, set) in regions {
        for &(a, b) in set.iter().flatten() {
            pts.push(a);
            pts.push(b);
        }
    }
    for &(a, b) in recovery.into_iter().flatten() {
        pts.push(a);
        pts.push(b);
    }
    pts.retain(|p| *p >= domain.0 && *p <= domain.1);
    pts.sort_by(f64::total_cmp);
    // Ends computed on both sides of the circle (own ± 180°) may differ in the last bits.
    let scale = domain.1.abs().max(domain.0.abs()).max(1.0);
    pts.dedup_by(|b, a| (*b - *a).abs() <= 1e-12 * scale);
    let mut out: Vec<Band> = Vec::new();
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if a >= b {
            continue;
        }
        let m = 0.5 * (a + b);
        let mut reg = Region::None;
        // Recovery values are RECOVERY even where a more severe, unsaturated region is red
        // (reference vectors, e.g. state 887 horizontal speed).
        let recovered = recovery.is_some_and(|rs| contains(rs, m));
        for (r, set) in regions {
            if recovered {
                reg = Region::Recovery;
                break;
            }
            if let Some(set) = set {
                if Some(*r) == saturated {
                    reg = match recovery {
                        Some(rs) if contains(rs, m) => Region::Recovery,
                        _ => *r,
                    };
                    break;
                }
                if !contains(set, m) {
                    reg = *r;
                    break;
                }
            }
        }
        match out.last_mut() {
            Some(last) if last.region == reg => last.hi = b,
            _ => out.push(Band { lo: a, hi: b, region: reg }),
        }
    }
    out
}

/// (resolution up/right, resolution down/left, preferred up/right) for current value `val`.
///
/// When `val` is in a conflict region, the resolutions are the nearest ends of NONE/RECOVERY
/// intervals above and below (±∞ if none; measured around the circle for direction);
/// otherwise NaN. Preferred = up iff (up − val) ≤ (val − down), angles taken modulo 2π.
pub fn resolutions(bands: &[Band], val: f64, circular: bool, domain: (f64, f64)) -> (f64, f64, bool) {
    // A value on the boundary of a free interval counts as free.
    let in_conflict = bands.iter().any(|b| b.lo <= val && val <= b.hi && b.region.is_conflict())
        && !bands.iter().any(|b| b.lo <= val && val <= b.hi && !b.region.is_conflict());
    if !in_conflict {
        return (f64::NAN, f64::NAN, false);
    }
    let free = |b: &Band| matches!(b.region, Region::None | Region::Recovery);
    let period = domain.1 - domain.0;
    let mut up = f64::INFINITY;
    let mut down = f64::NEG_INFINITY;
    let mut up_d = f64::INFINITY;
    let mut down_d = f64::INFINITY;
    for b in bands.iter().filter(|b| free(b)) {
        if circular {
            // Resolutions lie strictly within half a circle of the current value.
            let du = (b.lo - val).rem_euclid(period);
            if du < up_d && du < 0.5 * period * (1.0 - 1e-9) {
                up_d = du;
                up = b.lo;
            }
            let dd = (val - b.hi).rem_euclid(period);
            if dd < down_d && dd < 0.5 * period * (1.0 - 1e-9) {
                down_d = dd;
                down = b.hi;
            }
        } else {
            if b.lo >= val && b.lo < up {
                up = b.lo;
            }
            if b.hi <= val && b.hi > down {
                down = b.hi;
            }
        }
    }
    // With no resolution on either side the preference is down/left (reference state 683).
    let preferred = if up.is_infinite() && down.is_infinite() {
        false
    } else if circular {
        almost_leq(up_d, down_d)
    } else {
        // Ties (within PRECISION13) go up (reference states 1138, 2822).
        almost_leq(up - val, val - down)
    };
    (up, down, preferred)
}
