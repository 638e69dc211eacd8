//! Off-track steps flown ahead of their observers. The steps from n to the next tick take
//! their commands from ticks already made, so they can be flown first and the looks of the
//! whole block computed in one batched call ([`step_pair_looks`], ≈ 3 % of a study's
//! instructions over looks one at a time). The driver then takes the steps one by one, so
//! states, observers, records, the stop test and errors are those of flying one step at a
//! time: a non-finite state is reported only when the driver reaches its step.

use crate::dynamics::{Command, DT_S, PointMass, TrigMemo};
use crate::look::batch::step_pair_looks;
use crate::look::{Kinematics, Look};

use super::SimError;
use super::flight::{check_finite, pose};
use super::surveillance::Surveillance;

/// One step flown ahead.
#[derive(Debug, Clone, Copy)]
pub(super) struct FlownStep {
    /// Both aircraft after the step.
    pub(super) states: [Surveillance; 2],
    /// Both observers' looks over the step (`[None, None]` when not asked for).
    pub(super) looks: [Option<Look>; 2],
}

/// A block of steps flown ahead (see the module documentation).
pub(super) struct FlyAhead {
    dynamics: PointMass,
    /// Encounter id (for errors).
    id: u64,
    /// Both aircraft's trig memos ([`TrigMemo`]), along the flown track.
    trig: [TrigMemo; 2],
    /// Step index m of `steps[0]`.
    first_m: usize,
    steps: Vec<FlownStep>,
    /// The step after the last of `steps` and why it failed.
    error: Option<SimError>,
    /// Both poses at the block's start and after each of its steps (when looks are asked for).
    poses: Vec<[Option<Kinematics>; 2]>,
}

impl FlyAhead {
    /// Nothing flown yet, for encounter `id`.
    pub(super) fn new(dynamics: PointMass, id: u64) -> Self {
        FlyAhead {
            dynamics,
            id,
            trig: Default::default(),
            first_m: 0,
            steps: Vec::new(),
            error: None,
            poses: Vec::new(),
        }
    }

    /// Whether step m is flown (or is the failing one).
    pub(super) fn covers(&self, m: usize) -> bool {
        let j = m.wrapping_sub(self.first_m);
        j < self.steps.len() || (j == self.steps.len() && self.error.is_some())
    }

    /// Step m, or the error of the step that failed. Call only when [`FlyAhead::covers`] m.
    pub(super) fn take(&mut self, m: usize) -> Result<FlownStep, SimError> {
        match self.steps.get(m.wrapping_sub(self.first_m)) {
            Some(s) => Ok(*s),
            None => Err(self.error.take().expect("take is called only for a covered step")),
        }
    }

    /// Flies the steps `span.start` → … → `span.end` from `at` (both aircraft at
    /// `span.start`) with `command(i, m)` for aircraft i into step m, until a state is
    /// non-finite; with `looks`, the observers' looks of every step.
    pub(super) fn fly(
        &mut self,
        at: &[Surveillance; 2],
        span: std::ops::Range<usize>,
        looks: bool,
        mut command: impl FnMut(usize, usize) -> Command,
    ) {
        let mut states = [at[0].state, at[1].state];
        self.first_m = span.start + 1;
        self.steps.clear();
        self.error = None;
        self.poses.clear();
        if looks {
            self.poses.push(at.each_ref().map(|a| pose(&a.state, &a.rates)));
        }
        for m in span.start + 1..=span.end {
            let (c0, c1) = (command(0, m), command(1, m));
            // Both aircraft in one call: their computations overlap (each as `step_memo`).
            let rates = self.dynamics.step_memo_lanes(&mut states, [&c0, &c1], &mut self.trig);
            if let Some(e) = (0..2).find_map(|i| check_finite(self.id, m as f64 * DT_S, i, &states[i]).err()) {
                self.error = Some(e);
                break;
            }
            let after = [0, 1].map(|i| Surveillance { state: states[i], rates: rates[i] });
            if looks {
                self.poses.push(after.each_ref().map(|a| pose(&a.state, &a.rates)));
            }
            self.steps.push(FlownStep { states: after, looks: [None, None] });
        }
        if looks {
            let mut out = Vec::with_capacity(self.steps.len());
            step_pair_looks(&self.poses, &mut out);
            for (s, l) in self.steps.iter_mut().zip(out) {
                s.looks = l;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::tests::scalar_looks;

    /// A block equals flying its steps one at a time with the scalar looks, and a
    /// non-finite state is held back until its step is taken.
    #[test]
    fn a_block_equals_steps_flown_one_at_a_time() {
        let dynamics = PointMass::degas_basic();
        let enc = crate::sim::tests::synthetic_encounters(11, 1..=1).remove(0);
        let at = [0, 1].map(|i| Surveillance {
            state: enc.aircraft[i].initial,
            rates: dynamics.rates(&enc.aircraft[i].initial, &Command::default()),
        });
        let turn = Command { dpsi_radps: 0.05, dv_ftps2: -1.0, ..Command::default() };
        let command = |i: usize, m: usize| if i == 0 && m > 3 { turn } else { Command::default() };
        let mut ahead = FlyAhead::new(dynamics, enc.id);
        ahead.fly(&at, 0..10, true, command);
        let mut s = [at[0].state, at[1].state];
        let mut prev = at.each_ref().map(|a| pose(&a.state, &a.rates));
        for m in 1..=10 {
            assert!(ahead.covers(m));
            let got = ahead.take(m).expect("flown");
            for (i, s) in s.iter_mut().enumerate() {
                let r = dynamics.step_memo(s, &command(i, m), &mut TrigMemo::default());
                assert_eq!((got.states[i].state, got.states[i].rates), (*s, r), "step {m} aircraft {i}");
            }
            let now = got.states.each_ref().map(|a| pose(&a.state, &a.rates));
            assert_eq!(got.looks, scalar_looks(&prev, &now), "step {m}");
            prev = now;
        }
        assert!(!ahead.covers(11));
        let mut bad = at;
        bad[1].state.v_ftps = f64::INFINITY;
        ahead = FlyAhead::new(dynamics, enc.id);
        ahead.fly(&bad, 0..10, false, command);
        assert!(ahead.covers(1) && !ahead.covers(2));
        assert!(matches!(ahead.take(1), Err(SimError::NonFinite { aircraft: 1, .. })));
    }
}
