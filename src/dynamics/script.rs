//! Nominal control scripts (DEGAS `NominalTrajectory`, pairing-tool controls) and flying them.

use super::point_mass::{DT_S, PointMass, TrigMemo};
use super::state::{AircraftState, Command};
use crate::math::Real;

/// One script row: from `t_s` on (zero-order hold) fly these commands.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ScriptRow {
    /// Start time of the row, s.
    pub t_s: Real,
    /// Commanded vertical rate, ft/s.
    pub dh_ftps: Real,
    /// Commanded turn rate, rad/s.
    pub dpsi_radps: Real,
    /// Commanded longitudinal acceleration, ft/s².
    pub dv_ftps2: Real,
}

/// Why a script was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScriptError {
    /// The script has no rows.
    #[error("control script is empty (expected at least the row at t = 0 s)")]
    Empty,
    /// A value is NaN or infinite.
    #[error("row {row}: non-finite value (expected finite numbers)")]
    NonFinite {
        /// 0-based row.
        row: usize,
    },
    /// Row times decrease.
    #[error("row {row}: time {t_s} s is before the previous row's {prev_s} s (expected non-decreasing times)")]
    Unordered {
        /// 0-based row.
        row: usize,
        /// This row's time, s.
        t_s: Real,
        /// Previous row's time, s.
        prev_s: Real,
    },
}

/// Event script `[t_s, dh_ftps, dpsi_radps, dv_ftps2]` with zero-order hold: the command at
/// time t is the last row with `t_s ≤ t` (the first row is also held before its time).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ControlScript {
    rows: Vec<ScriptRow>,
}

/// Tolerance of the schedule's time comparison, s.
const T_EPS_S: Real = 1e-9;

impl ControlScript {
    /// A validated script (times non-decreasing, all values finite, at least one row).
    pub fn new(rows: Vec<ScriptRow>) -> Result<Self, ScriptError> {
        if rows.is_empty() {
            return Err(ScriptError::Empty);
        }
        for (i, r) in rows.iter().enumerate() {
            if ![r.t_s, r.dh_ftps, r.dpsi_radps, r.dv_ftps2].iter().all(|x| x.is_finite()) {
                return Err(ScriptError::NonFinite { row: i });
            }
            if i > 0 && r.t_s < rows[i - 1].t_s {
                return Err(ScriptError::Unordered { row: i, t_s: r.t_s, prev_s: rows[i - 1].t_s });
            }
        }
        Ok(Self { rows })
    }

    /// Straight, level, constant-speed flight.
    pub fn level() -> Self {
        Self { rows: vec![ScriptRow::default()] }
    }

    /// The rows.
    pub fn rows(&self) -> &[ScriptRow] {
        &self.rows
    }

    /// The command in force at `t_s` (binary search; use a [`ScriptCursor`] in loops).
    pub fn command_at(&self, t_s: Real) -> Command {
        let k = self.rows.partition_point(|r| r.t_s <= t_s + T_EPS_S);
        row_command(&self.rows[k.saturating_sub(1)])
    }
}

fn row_command(r: &ScriptRow) -> Command {
    Command::scripted(r.dh_ftps, r.dpsi_radps, r.dv_ftps2)
}

/// Forward-only position in a script for monotone time queries (O(1) amortised, no allocation).
#[derive(Debug, Clone, Copy, Default)]
pub struct ScriptCursor {
    next: usize,
}

impl ScriptCursor {
    /// The command at `t_s`; times must not decrease between calls.
    pub fn command_at(&mut self, script: &ControlScript, t_s: Real) -> Command {
        let rows = &script.rows;
        while self.next < rows.len() && rows[self.next].t_s <= t_s + T_EPS_S {
            self.next += 1;
        }
        row_command(&rows[self.next.saturating_sub(1)])
    }
}

/// Flies `script` from `ic` for `n_steps` steps of [`DT_S`] and writes the `n_steps + 1`
/// states (t = 0, 0.1, …) into `out` (cleared first; its capacity is reused).
///
/// Step n uses the command at `t_n = 0.1·n` (`avoidance.md` §4: an event at 3.0 s drives y(30)).
pub fn fly(
    model: &PointMass,
    ic: &AircraftState,
    script: &ControlScript,
    n_steps: usize,
    out: &mut Vec<AircraftState>,
) {
    out.clear();
    out.reserve(n_steps + 1);
    fly_until(model, ic, script, n_steps, |_, s| {
        out.push(*s);
        true
    });
}

/// Flies like [`fly`] but hands each state (index, state) to `visit` instead of storing it;
/// stops early when `visit` returns `false`. Returns whether all `n_steps` steps were flown.
pub fn fly_until(
    model: &PointMass,
    ic: &AircraftState,
    script: &ControlScript,
    n_steps: usize,
    mut visit: impl FnMut(usize, &AircraftState) -> bool,
) -> bool {
    let mut s = *ic;
    let mut cursor = ScriptCursor::default();
    let mut trig = TrigMemo::default();
    if !visit(0, &s) {
        return false;
    }
    for n in 1..=n_steps {
        let c = cursor.command_at(script, n as Real * DT_S);
        model.step_memo(&mut s, &c, &mut trig);
        if !visit(n, &s) {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(t_s: Real, dpsi: Real) -> ScriptRow {
        ScriptRow { t_s, dpsi_radps: dpsi, ..Default::default() }
    }

    #[test]
    fn zero_order_hold_and_cursor_agree() {
        let s = ControlScript::new(vec![row(0.0, 0.0), row(3.0, 0.1), row(3.0, 0.2), row(7.0, 0.3)]).unwrap();
        let mut c = ScriptCursor::default();
        for n in 0..100 {
            let t = n as Real * DT_S;
            assert_eq!(s.command_at(t), c.command_at(&s, t), "t {t}");
        }
        assert_eq!(s.command_at(2.9).dpsi_radps, 0.0);
        assert_eq!(s.command_at(3.0).dpsi_radps, 0.2);
        assert_eq!(s.command_at(100.0).dpsi_radps, 0.3);
    }

    #[test]
    fn bad_scripts_are_rejected() {
        assert_eq!(ControlScript::new(vec![]), Err(ScriptError::Empty));
        assert!(matches!(
            ControlScript::new(vec![row(1.0, 0.0), row(0.5, 0.0)]),
            Err(ScriptError::Unordered { row: 1, .. })
        ));
        assert!(matches!(ControlScript::new(vec![row(0.0, Real::NAN)]), Err(ScriptError::NonFinite { row: 0 })));
    }

    proptest::proptest! {
        /// Horizontal rotation + translation of the initial state rotates the whole track
        /// (what the pairing's rigid transform relies on, encounters.md §3.5).
        #[test]
        fn tracks_are_invariant_under_horizontal_rigid_motion(
            delta in -3.0f64..3.0, dn in -1e4f64..1e4, de in -1e4f64..1e4,
            v in 60.0f64..300.0, turn in -0.1f64..0.1, climb in -20.0f64..20.0,
        ) {
            let script = ControlScript::new(vec![
                ScriptRow { t_s: 0.0, dh_ftps: climb, dpsi_radps: turn, dv_ftps2: 0.5 },
                ScriptRow { t_s: 7.0, dh_ftps: -climb, dpsi_radps: -turn, dv_ftps2: -0.5 },
            ]).unwrap();
            let ic = AircraftState { v_ftps: v, h_ft: 1000.0, psi_rad: 0.3, ..Default::default() };
            let (sd, cd) = delta.sin_cos();
            let moved = AircraftState { n_ft: dn, e_ft: de, psi_rad: ic.psi_rad + delta, ..ic };
            let (mut a, mut b) = (Vec::new(), Vec::new());
            fly(&PointMass::em_core(), &ic, &script, 150, &mut a);
            fly(&PointMass::em_core(), &moved, &script, 150, &mut b);
            for (x, y) in a.iter().zip(&b) {
                let (n, e) = (x.n_ft * cd - x.e_ft * sd + dn, x.n_ft * sd + x.e_ft * cd + de);
                proptest::prop_assert!((n - y.n_ft).abs() < 1e-6 && (e - y.e_ft).abs() < 1e-6);
                proptest::prop_assert!((x.h_ft - y.h_ft).abs() < 1e-9 && (x.phi_rad - y.phi_rad).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn fly_until_stops_early() {
        let ic = AircraftState { v_ftps: 100.0, ..Default::default() };
        let mut seen = 0;
        let done = fly_until(&PointMass::em_core(), &ic, &ControlScript::level(), 50, |n, _| {
            seen = n;
            n < 10
        });
        assert!(!done);
        assert_eq!(seen, 10);
    }
}
