//! The DEGAS guidance vector (avoidance.md §2.3–2.4): 271 heading cells −135…+135° about the
//! current track and six (altitude, level) pairs, built from the direction and altitude bands,
//! then DEGAS's `processGuidance` post-processing.

use super::bands::Band;

/// Number of heading cells.
pub const HEADING_CELLS: usize = 271;
/// Number of altitude pairs in the raw S-function output.
pub const ALT_PAIRS: usize = 7;
/// Length of the processed guidance vector G (271 + 2·6).
pub const GUIDANCE_LEN: usize = 283;

/// The raw DEGAS codes: heading cells and seven (alt_ft, code) pairs (§2.3).
#[derive(Debug, Clone, PartialEq)]
pub struct DegasCodes {
    /// Heading cells, k = 0…270 ↔ track −135…+135°.
    pub heading: Vec<i32>,
    /// (altitude ft or 0, minimum region code or 999).
    pub alt_pairs: [(f64, i32); ALT_PAIRS],
}

/// Builds the raw codes from direction bands in degrees, altitude bands in ft, the ownship
/// track (deg) and altitude (ft) (§2.3).
pub fn degas_codes(hdir_deg: &[Band], alt_ft: &[Band], track_deg: f64, own_alt_ft: f64) -> DegasCodes {
    let mut table = [999i32; 361];
    for b in hdir_deg {
        let lo = (b.lo + 0.5).floor() as i64;
        let hi = (b.hi + 0.5).floor() as i64;
        let code = b.region.degas_code();
        for d in lo.max(0)..=hi.min(360) {
            let c = &mut table[d as usize];
            *c = (*c).min(code);
        }
    }
    // 360° is North again: it takes North's code, not that of a band ending in (359.5°, 360°)
    // (reference vectors, state 1475).
    table[360] = table[0];
    let h = (track_deg.rem_euclid(360.0) + 0.5).floor() as i64;
    let heading = (0..HEADING_CELLS as i64)
        .map(|k| {
            let mut j = h + k - 135;
            if j < 0 {
                j += 360;
            }
            if j > 360 {
                j -= 360;
            }
            table[j as usize]
        })
        .collect();
    let base = (own_alt_ft / 500.0).floor() * 500.0;
    let mut alt_pairs = [(0.0, 999); ALT_PAIRS];
    for (i, p) in alt_pairs.iter_mut().enumerate() {
        let alt = base + (i as f64 - 3.0) * 500.0;
        for b in alt_ft.iter().filter(|b| b.lo <= alt && alt <= b.hi) {
            p.0 = alt;
            p.1 = p.1.min(b.region.degas_code());
        }
    }
    DegasCodes { heading, alt_pairs }
}

/// DEGAS `processGuidance` (§2.4) → the 283-element G: 271 heading cells, then six
/// (altitude, level) pairs. `pref_right` / single-direction recovery apply rule 3.
pub fn process(codes: &DegasCodes, single_dir_recovery: bool, pref_right: bool) -> [f64; GUIDANCE_LEN] {
    let mut h: Vec<i32> = codes.heading.clone();
    let all: Vec<i32> = codes.alt_pairs.iter().map(|p| p.1).collect();
    let mut lv: Vec<i32> = all[..6].to_vec();
    // 1. Level-999 handling.
    let n999 = lv.iter().filter(|&&c| c == 999).count();
    if n999 == lv.len() {
        lv.iter_mut().for_each(|c| *c = 4);
    } else if n999 > 0 {
        let last = lv.iter().rposition(|&c| c == 999).unwrap_or(0);
        let repl = all.get(last + 1).copied().unwrap_or(4);
        lv.iter_mut().filter(|c| **c == 999).for_each(|c| *c = repl);
    }
    // 2./3. Recovery cells.
    let hrec = h.contains(&1);
    let vrec = lv.contains(&1);
    if hrec != vrec {
        if hrec {
            let m = h.iter().copied().max().unwrap_or(0);
            h.iter_mut().filter(|c| **c == 1).for_each(|c| *c = m);
        } else {
            let m = lv.iter().copied().max().unwrap_or(0);
            lv.iter_mut().filter(|c| **c == 1).for_each(|c| *c = m);
        }
    } else if hrec && single_dir_recovery {
        let m = h.iter().copied().max().unwrap_or(0);
        let range = if pref_right { 0..136 } else { 135..HEADING_CELLS };
        h[range].iter_mut().for_each(|c| *c = m);
    }
    let mut g = [0.0; GUIDANCE_LEN];
    for (i, c) in h.iter().enumerate() {
        g[i] = f64::from(*c);
    }
    for i in 0..6 {
        g[HEADING_CELLS + 2 * i] = codes.alt_pairs[i].0;
        g[HEADING_CELLS + 2 * i + 1] = f64::from(lv[i]);
    }
    g
}

/// Maps bands in SI (rad or m) to display units by dividing by `factor`.
pub fn to_units(bands: &[Band], factor: f64) -> Vec<Band> {
    bands.iter().map(|b| Band { lo: b.lo / factor, hi: b.hi / factor, region: b.region }).collect()
}

/// Region code of the heading cell at the current track (k = 135), for quick checks.
pub fn current_track_code(codes: &DegasCodes) -> i32 {
    codes.heading[135]
}
