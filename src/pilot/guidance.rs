//! The pilot's view of DAIDALUS guidance: the 283-element vector G (avoidance.md §2.3–2.4) and
//! the minimum suggestions the pilot reads from it (§3.3).

/// Number of heading cells (−135° … +135° relative to the rounded current track, 1° apart).
pub const HEADING_CELLS: usize = 271;
/// Index (0-based) of the current-track heading cell (`G[136]` in the spec's 1-based numbering).
pub const CENTER_CELL: usize = 135;
/// Number of (altitude, level) pairs the pilot reads (the 7th DAIDALUS pair is dropped, §2.4).
pub const ALT_PAIRS: usize = 6;
/// Length of the flat guidance vector G (271 + 2·6).
pub const G_LEN: usize = HEADING_CELLS + 2 * ALT_PAIRS;

/// Band code of a worst-case cell (NEAR / warning, also what the enablers write).
pub const CODE_NEAR: i32 = 4;
/// Band code of a recovery cell.
pub const CODE_RECOVERY: i32 = 1;

/// One (altitude, level) guidance pair (§2.3): `alt_ft` = base + {−1500 … +1000} ft if some
/// altitude band contains it, else 0; `level` = the minimum band code over those bands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AltitudePair {
    /// Altitude, ft (0 = not covered by any altitude band).
    pub alt_ft: f64,
    /// Band code (0 none, 1 recovery, 3 MID, 4 NEAR).
    pub level: i32,
}

/// Processed DAIDALUS guidance G (after DEGAS `processGuidance`, §2.4), the pilot's input.
#[derive(Debug, Clone, PartialEq)]
pub struct Guidance {
    /// Band codes for relative headings −135° … +135° (index i ↔ i − 135 deg, i.e. G[i+1]);
    /// codes 0 none, 1 recovery, 3 MID (corrective), 4 NEAR (warning).
    pub heading_codes: [i32; HEADING_CELLS],
    /// The six altitude pairs, lowest altitude first (G[272..283]).
    pub alt_pairs: [AltitudePair; ALT_PAIRS],
}

/// A malformed flat guidance vector.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GuidanceError {
    /// Wrong number of elements.
    #[error("guidance vector has {got} elements (expected {G_LEN}: 271 heading cells + 6 altitude pairs)")]
    Length {
        /// Elements found.
        got: usize,
    },
    /// A band code that is not an integer or not finite.
    #[error("guidance element {index} (1-based) = {value} is not an integer band code")]
    NotACode {
        /// 1-based position in G.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A non-finite altitude.
    #[error("guidance element {index} (1-based) = {value} is not a finite altitude in ft")]
    BadAltitude {
        /// 1-based position in G.
        index: usize,
        /// Offending value.
        value: f64,
    },
}

impl Default for Guidance {
    /// Conflict-free guidance (all codes 0, altitude cells 0).
    fn default() -> Self {
        Self::NONE
    }
}

impl Guidance {
    /// Conflict-free guidance (all codes 0, altitude cells 0), as a constant (no per-use fill).
    pub const NONE: Guidance =
        Guidance { heading_codes: [0; HEADING_CELLS], alt_pairs: [AltitudePair { alt_ft: 0.0, level: 0 }; ALT_PAIRS] };

    /// Parse the flat 283-element G (heading cells, then alt1, level1, …, alt6, level6), e.g. one
    /// row of the DEGAS `daaGuidance` matrix.
    pub fn from_flat(g: &[f64]) -> Result<Self, GuidanceError> {
        if g.len() != G_LEN {
            return Err(GuidanceError::Length { got: g.len() });
        }
        let code = |i: usize| {
            let v = g[i];
            if v.is_finite() && v.fract() == 0.0 && v.abs() < 1e6 {
                Ok(v as i32)
            } else {
                Err(GuidanceError::NotACode { index: i + 1, value: v })
            }
        };
        let mut out = Guidance::default();
        for i in 0..HEADING_CELLS {
            out.heading_codes[i] = code(i)?;
        }
        for j in 0..ALT_PAIRS {
            let ia = HEADING_CELLS + 2 * j;
            if !g[ia].is_finite() {
                return Err(GuidanceError::BadAltitude { index: ia + 1, value: g[ia] });
            }
            out.alt_pairs[j] = AltitudePair { alt_ft: g[ia], level: code(ia + 1)? };
        }
        Ok(out)
    }

    /// The pilot-side enablers of §2.4: `!vert` sets the six altitude levels to 4, `!horz` sets
    /// every heading cell to 4.
    pub fn enabled(&self, horz: bool, vert: bool) -> Guidance {
        let mut g = self.clone();
        if !horz {
            g.heading_codes = [CODE_NEAR; HEADING_CELLS];
        }
        if !vert {
            for p in &mut g.alt_pairs {
                p.level = CODE_NEAR;
            }
        }
        g
    }

    /// `true` when any heading cell is a recovery cell (update level U = 5, §3.2 step 1).
    pub fn has_heading_recovery(&self) -> bool {
        self.heading_codes.contains(&CODE_RECOVERY)
    }

    /// Minimum left and right turns (§3.3): `(left_deg ≤ 0, wc_left), (right_deg ≥ 0, wc_right)`.
    /// Left = the cell closest to the track with the minimum level over −135°…0°; right = the
    /// cell closest to the track with the minimum level over 0°…+135°.
    pub fn min_turns(&self) -> [(f64, i32); 2] {
        let c = &self.heading_codes;
        // Left: scan −135 → 0, update on ≤ (last minimum = closest to 0).
        let (mut best_l, mut idx_l) = (i32::MAX, 0usize);
        for (i, &v) in c[..=CENTER_CELL].iter().enumerate() {
            if v <= best_l {
                best_l = v;
                idx_l = i;
            }
        }
        // Right: scan 0 → +135, update on < (first minimum = closest to 0).
        let (mut best_r, mut idx_r) = (i32::MAX, 0usize);
        for (j, &v) in c[CENTER_CELL..].iter().enumerate() {
            if v < best_r {
                best_r = v;
                idx_r = j;
            }
        }
        [(idx_l as f64 - CENTER_CELL as f64, best_l), (idx_r as f64, best_r)]
    }

    /// Descend and climb targets (§3.3 "Altitudes"): `[(down_ft, wc_down), (up_ft, wc_up)]` for
    /// own altitude `h_ft`, with down ≤ h ≤ up unless both collapse to h. `accept_low` is the
    /// §3.9 "≤ 500 ft descend acceptance" quirk (see [`super::PilotQuirks`]); without it, pairs
    /// whose altitude cell is 0 (no altitude band, e.g. below `min_alt`) are ignored entirely.
    pub fn altitude_targets(&self, h_ft: f64, accept_low: bool) -> [(f64, i32); 2] {
        let p = &self.alt_pairs;
        let r = (h_ft / 500.0).round() * 500.0;
        let usable = |q: &AltitudePair| accept_low || q.alt_ft != 0.0;
        // Descend: low → high among alt ≤ r; accept level ≤ best (or alt ≤ 500 ft with the quirk).
        let mut down: Option<usize> = None;
        let mut best = i32::MAX;
        for (j, q) in p.iter().enumerate() {
            if q.alt_ft <= r && usable(q) && (q.level <= best || (accept_low && q.alt_ft <= 500.0)) {
                best = q.level;
                down = Some(j);
            }
        }
        // Climb: low → high among alt ≥ r; first strictly better level.
        let mut up: Option<usize> = None;
        let mut best = i32::MAX;
        for (j, q) in p.iter().enumerate() {
            if q.alt_ft >= r && usable(q) && q.level < best {
                best = q.level;
                up = Some(j);
            }
        }
        // No candidate (only possible with zeroed cells): stay at r with the worst level.
        let mut d = down.map_or((r, CODE_NEAR), |j| (p[j].alt_ft, p[j].level));
        let mut u = up.map_or((r, CODE_NEAR), |j| (p[j].alt_ft, p[j].level));
        // Adjacent worse pair → the target becomes r (unusable cells are no neighbours).
        if let Some(j) = down {
            if j > 0 && usable(&p[j - 1]) && p[j - 1].level > p[j].level {
                d.0 = r;
            }
        }
        if let Some(j) = up {
            if j + 1 < ALT_PAIRS && usable(&p[j + 1]) && p[j + 1].level > p[j].level {
                u.0 = r;
            }
        }
        if d.0 == u.0 && d.1 == u.1 {
            d.0 = h_ft;
            u.0 = h_ft;
        } else {
            d.0 = d.0.min(h_ft);
            u.0 = u.0.max(h_ft);
        }
        [d, u]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn min_turns_pick_the_closest_minimum_cells(codes in prop::collection::vec(prop::sample::select(vec![0, 1, 3, 4]), HEADING_CELLS)) {
            let mut g = Guidance::default();
            g.heading_codes.copy_from_slice(&codes);
            let [(l, wl), (r, wr)] = g.min_turns();
            let min_l = *codes[..=CENTER_CELL].iter().min().unwrap();
            let min_r = *codes[CENTER_CELL..].iter().min().unwrap();
            prop_assert!(l <= 0.0 && r >= 0.0);
            prop_assert_eq!((wl, wr), (min_l, min_r));
            let il = (l + 135.0) as usize;
            let ir = (r + 135.0) as usize;
            prop_assert_eq!(codes[il], min_l);
            prop_assert_eq!(codes[ir], min_r);
            // Closest to the track: no minimum cell between it and the track.
            prop_assert!(codes[il + 1..=CENTER_CELL].iter().all(|&c| c > min_l));
            prop_assert!(codes[CENTER_CELL..ir].iter().all(|&c| c > min_r));
        }
    }

    fn with_band(lo_deg: i32, hi_deg: i32, code: i32) -> Guidance {
        let mut g = Guidance::default();
        for d in lo_deg..=hi_deg {
            g.heading_codes[(d + 135) as usize] = code;
        }
        g
    }

    #[test]
    fn min_turns_are_the_free_cells_closest_to_the_track() {
        // Oracle tick 93: MID over −29…+20 → left −30, right +21.
        let g = with_band(-29, 20, 3);
        assert_eq!(g.min_turns(), [(-30.0, 0), (21.0, 0)]);
        // Free track: both 0.
        assert_eq!(Guidance::default().min_turns(), [(0.0, 0), (0.0, 0)]);
        // All MID: left is the cell closest to 0 (0), right the first (0).
        assert_eq!(with_band(-135, 135, 3).min_turns(), [(0.0, 3), (0.0, 3)]);
    }

    #[test]
    fn altitude_targets_follow_the_adjacent_rule() {
        let mut g = Guidance::default();
        let alts = [1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0];
        let lv = [0, 0, 3, 3, 0, 0];
        for j in 0..6 {
            g.alt_pairs[j] = AltitudePair { alt_ft: alts[j], level: lv[j] };
        }
        // h = 2600 → r = 2500. Down: pairs ≤ 2500 best level 0 at 1500 (pair below 1000 not worse).
        // Up: pairs ≥ 2500: 2500 (3) then 3000 (0) strictly better; pair above (3500, 0) not worse.
        assert_eq!(g.altitude_targets(2600.0, false), [(1500.0, 0), (3000.0, 0)]);
    }

    #[test]
    fn flat_vector_round_trip_and_errors() {
        let mut v = vec![0.0; G_LEN];
        v[0] = 3.0;
        v[G_LEN - 2] = 1500.0;
        v[G_LEN - 1] = 1.0;
        let g = Guidance::from_flat(&v).unwrap();
        assert_eq!(g.heading_codes[0], 3);
        assert_eq!(g.alt_pairs[5], AltitudePair { alt_ft: 1500.0, level: 1 });
        assert!(matches!(Guidance::from_flat(&v[1..]), Err(GuidanceError::Length { got: 282 })));
        v[7] = 0.5;
        assert!(matches!(Guidance::from_flat(&v), Err(GuidanceError::NotACode { index: 8, .. })));
    }
}
