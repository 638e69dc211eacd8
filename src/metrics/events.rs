//! Alert and maneuver outcome fields from the 10 Hz (delayed) flags (avoidance.md §5.3).

/// Alert / maneuver outcome of one run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AlertOutcome {
    /// Any AvoidFlag sample true.
    pub alert: bool,
    /// AvoidFlag rising edges strictly before the first maneuver (all edges if none).
    pub num_alerts: u32,
    /// First AvoidFlag rising edge, s.
    pub t_first_alert_s: Option<f64>,
    /// Last AvoidFlag rising edge, s.
    pub t_last_alert_s: Option<f64>,
    /// Any ManeuverFlag sample true.
    pub maneuver: bool,
    /// First time ManeuverFlag is true, s.
    pub t_maneuver_s: Option<f64>,
}

/// Incremental tracker: [`AlertTracker::step`] every 10 Hz step with the flags the dynamics see.
#[derive(Debug, Clone, Default)]
pub struct AlertTracker {
    prev_avoid: bool,
    edges_s: Vec<f64>,
    out: AlertOutcome,
}

impl AlertTracker {
    /// A tracker before the first step (flags false before t = 0).
    pub fn new() -> Self {
        Self::default()
    }

    /// One step at `t_s` with AvoidFlag and ManeuverFlag.
    pub fn step(&mut self, t_s: f64, avoid: bool, maneuver: bool) {
        if avoid && !self.prev_avoid {
            self.edges_s.push(t_s);
        }
        self.prev_avoid = avoid;
        self.out.alert |= avoid;
        if maneuver && !self.out.maneuver {
            self.out.maneuver = true;
            self.out.t_maneuver_s = Some(t_s);
        }
    }

    /// The outcome so far.
    pub fn finish(&self) -> AlertOutcome {
        let mut o = self.out;
        o.t_first_alert_s = self.edges_s.first().copied();
        o.t_last_alert_s = self.edges_s.last().copied();
        let before = |t: &&f64| o.t_maneuver_s.is_none_or(|m| **t < m);
        o.num_alerts = self.edges_s.iter().filter(before).count() as u32;
        o
    }
}

/// The outcome of whole flag series (`times`, `avoid`, `maneuver` of equal length).
pub fn alert_outcome(times_s: &[f64], avoid: &[bool], maneuver: &[bool]) -> AlertOutcome {
    let mut t = AlertTracker::new();
    for ((&ts, &a), &m) in times_s.iter().zip(avoid).zip(maneuver) {
        t.step(ts, a, m);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_before_the_maneuver_are_counted() {
        let t: Vec<f64> = (0..8).map(f64::from).collect();
        let a = [false, true, false, true, true, false, true, false];
        let m = [false, false, false, false, true, true, true, true];
        let o = alert_outcome(&t, &a, &m);
        assert!(o.alert && o.maneuver);
        assert_eq!(o.num_alerts, 2);
        assert_eq!((o.t_first_alert_s, o.t_last_alert_s, o.t_maneuver_s), (Some(1.0), Some(6.0), Some(4.0)));
        assert_eq!(alert_outcome(&t, &[false; 8], &[false; 8]), AlertOutcome::default());
    }
}
