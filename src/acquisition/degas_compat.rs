//! `DegasCompat`: the DEGAS `VisualAqSurveillanceBlock_devAlt` block reproduced quirk by
//! quirk (spec `visual-acquisition.md` §2, V8). For comparison runs only: its numbers are not
//! the Andrews model (units mixed, R missing from the exponent, compass angles, nearest
//! neighbour without wrap, cumulative probability against a fresh uniform each step).

use crate::math::Real;
use crate::tables::AreaTable;
use crate::units::visual::FT_PER_NMI;

/// Mask parameters of the block (DEGAS class defaults).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DegasParams {
    /// `t2`, s (default 0): RNG2 = RNG_ft − RDOT_kt·t2 (Q14).
    pub t2_s: Real,
    /// `pl`: presence flag of the left seat (any non-zero counts as 1, Q11). Default 1.
    pub pl: Real,
    /// `pr`: presence flag of the right seat. Default 0.
    pub pr: Real,
    /// `fovl`, deg (default −110): left seat's left limit, compass-bearing frame.
    pub fovl_deg: Real,
    /// `fovr`, deg (default 90): left seat's right limit.
    pub fovr_deg: Real,
    /// `fovu`, deg (default 35).
    pub fovu_deg: Real,
    /// `fovd`, deg (default −20).
    pub fovd_deg: Real,
    /// `beta0` (default 17000).
    pub beta0: Real,
    /// `r`, "nmi" (default 20): only caps RLIM (Q17).
    pub r: Real,
    /// `dlim`, arc-minutes used as radians (default 1, Q16).
    pub dlim: Real,
    /// `vis` (default 1).
    pub vis: Real,
    /// `vdf` (default 1).
    pub vdf: Real,
}

impl Default for DegasParams {
    fn default() -> Self {
        Self {
            t2_s: 0.0,
            pl: 1.0,
            pr: 0.0,
            fovl_deg: -110.0,
            fovr_deg: 90.0,
            fovu_deg: 35.0,
            fovd_deg: -20.0,
            beta0: 17000.0,
            r: 20.0,
            dlim: 1.0,
            vis: 1.0,
            vdf: 1.0,
        }
    }
}

/// A DEGAS `AircraftState` + `AircraftStateRate` (only N, E, h and their rates are used).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DegasState {
    /// North, ft.
    pub n_ft: Real,
    /// East, ft.
    pub e_ft: Real,
    /// Altitude, ft (up).
    pub h_ft: Real,
    /// North rate, ft/s.
    pub n_dot_ftps: Real,
    /// East rate, ft/s.
    pub e_dot_ftps: Real,
}

/// The block's intermediate values and output for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DegasStep {
    /// Horizontal range, ft (Q3).
    pub rng_ft: Real,
    /// Compass bearing ownship → intruder, deg, wrapped into (−180, 180] (Q4).
    pub ths_deg: Real,
    /// Local-level elevation, deg (Q5; ±90 at zero horizontal range, NaN if also dh = 0).
    pub thz_deg: Real,
    /// |v_I − v_O| horizontal, "kt" (Q6).
    pub rdot_kt: Real,
    /// Nearest-row area ÷ 6076.115486 ("nmi²", really ft·nmi, Q7).
    pub area: Real,
    /// In the FOV of a present seat.
    pub in_fov: bool,
    /// RLIM = min(1.1284·√area/dlim, r) (Q16).
    pub rlim: Real,
    /// RNG2 = RNG_ft − RDOT_kt·t2 (Q14).
    pub rng2: Real,
    /// PACQ, the block's (cumulative) probability.
    pub pacq: Real,
}

/// L1 nearest-neighbour row (Q8: no wrap; ties to the first row in file order) → (az, el, a).
pub fn nearest_row(table: &AreaTable, ths_deg: Real, thz_deg: Real) -> (Real, Real, Real) {
    // Strict `<` keeps the first row on ties; a NaN distance (THZ NaN) never wins.
    let mut best = (0.0, 0.0, 0.0);
    let mut best_d = Real::INFINITY;
    for (k, ((az, el), &a)) in table.grid().cells().zip(table.values_ft2()).enumerate() {
        let d = (az - ths_deg).abs() + (el - thz_deg).abs();
        if k == 0 || d < best_d {
            best_d = if d.is_nan() { Real::INFINITY } else { d };
            best = (az, el, a);
        }
    }
    best
}

/// One evaluation of the block's Modules 2–7.
pub fn block_step(intruder: &DegasState, ownship: &DegasState, table: &AreaTable, p: &DegasParams) -> DegasStep {
    let (dn, de, dh) = (intruder.n_ft - ownship.n_ft, intruder.e_ft - ownship.e_ft, intruder.h_ft - ownship.h_ft);
    let rng_ft = dn.hypot(de);
    let ths_raw = 90.0 - dn.atan2(de).to_degrees();
    let thz_deg = (dh / rng_ft).atan().to_degrees();
    let (vn, ve) = (intruder.n_dot_ftps - ownship.n_dot_ftps, intruder.e_dot_ftps - ownship.e_dot_ftps);
    let rdot_kt = vn.hypot(ve) * 3600.0 / FT_PER_NMI;
    // Module 3 uses the raw compass bearing in [−90, 270).
    let (_, _, a) = nearest_row(table, ths_raw, thz_deg);
    let area = a / FT_PER_NMI;
    // Module 4 wraps THS into (−180, 180].
    let ths_deg = if ths_raw > 180.0 {
        ths_raw - 360.0
    } else if ths_raw <= -180.0 {
        ths_raw + 360.0
    } else {
        ths_raw
    };
    let el_ok = p.fovd_deg <= thz_deg && thz_deg <= p.fovu_deg;
    let pl_fov = p.pl != 0.0 && p.fovl_deg <= ths_deg && ths_deg <= p.fovr_deg && el_ok;
    let pr_fov = p.pr != 0.0 && -p.fovr_deg <= ths_deg && ths_deg <= -p.fovl_deg && el_ok;
    let bef0 = p.beta0 * (Real::from(u8::from(pl_fov)) + Real::from(u8::from(pr_fov)));
    let rng2 = rng_ft - rdot_kt * p.t2_s;
    let rlim = (super::RLIM_FACTOR * area.sqrt() / p.dlim).min(p.r);
    let pacq = if rng2 > rlim {
        0.0
    } else {
        const N: usize = 1000;
        const DELTA: Real = 1e-4;
        let sum: Real = (0..=N)
            .map(|k| {
                let r = rng2 + rdot_kt * (k as Real * DELTA);
                area / (r * r) * (-2.996 * r).exp() * DELTA
            })
            .sum();
        let i = N as Real / (N as Real + 1.0) * sum;
        1.0 - (-bef0 * p.vis * p.vdf * i).exp()
    };
    DegasStep { rng_ft, ths_deg, thz_deg, rdot_kt, area, in_fov: pl_fov || pr_fov, rlim, rng2, pacq }
}

/// The block's latch: isValid_k = inFOV_k ∧ (isValid_{k−1} ∨ PACQ_k ≥ U_k) (§2.7, Q22).
/// A NaN PACQ never detects.
pub fn latch(previous_valid: bool, step: &DegasStep, u: Real) -> bool {
    step.in_fov && (previous_valid || step.pacq >= u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::AzElGrid;

    fn table() -> AreaTable {
        let g = AzElGrid::default();
        AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (az % 360.0) + el.abs()).collect()).unwrap()
    }

    #[test]
    fn nearest_row_has_no_wrap_and_first_row_wins_ties() {
        let t = table();
        assert_eq!(nearest_row(&t, -30.0, 0.0), (0.0, 0.0, 100.0));
        assert_eq!(nearest_row(&t, 359.0, 0.0), (360.0, 0.0, 100.0));
        assert_eq!(nearest_row(&t, 7.5, 7.5), (0.0, 0.0, 100.0));
    }

    #[test]
    fn head_on_pacq_and_latch() {
        let t = table(); // A(0, 0) = 100
        let own = DegasState { n_dot_ftps: 150.0 * FT_PER_NMI / 3600.0, ..Default::default() };
        let mut intr = DegasState { n_ft: 0.1, n_dot_ftps: -110.0 * FT_PER_NMI / 3600.0, ..Default::default() };
        let s = block_step(&intr, &own, &t, &DegasParams::default());
        assert!((s.rdot_kt - 260.0).abs() < 1e-9 && s.ths_deg.abs() < 1e-12 && s.in_fov);
        assert!(s.pacq > 0.99);
        assert!(latch(false, &s, 0.5) && !latch(false, &DegasStep { in_fov: false, ..s }, 0.0));
        intr.n_ft = 1000.0;
        assert_eq!(block_step(&intr, &own, &t, &DegasParams::default()).pacq, 0.0);
    }
}
