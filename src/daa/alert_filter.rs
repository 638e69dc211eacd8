//! DEGAS alert-filter chain at 1 Hz (avoidance.md §2.4), a component of the pilot side:
//! preventive suppression (1 → 0), M-of-N (N = 4, M_up = M_down = 2, zeros before t = 0) and
//! a 4-sample hold on downgrades. AvoidFlag = (filtered level > 0).

/// Parameters of the chain (DEGAS defaults in [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AlertFilterParams {
    /// Suppress preventive alerts (`ignorePrevAlert`, default true).
    pub ignore_preventive: bool,
    /// Window length N (default 4).
    pub n: usize,
    /// Samples needed to pass an upgrade (default 2).
    pub m_up: usize,
    /// Samples needed to pass a downgrade or equal value (default 2).
    pub m_down: usize,
    /// Hold of downgrades, samples (default 4).
    pub hold: u32,
}

impl Default for AlertFilterParams {
    fn default() -> Self {
        Self { ignore_preventive: true, n: 4, m_up: 2, m_down: 2, hold: 4 }
    }
}

/// The stateful filter; feed one raw alert per 1 Hz tick.
#[derive(Debug, Clone)]
pub struct AlertFilter {
    p: AlertFilterParams,
    window: Vec<i32>,
    mofn_out: i32,
    out: i32,
    age: u32,
}

impl AlertFilter {
    /// A filter with zero history (the state before t = 0).
    pub fn new(p: AlertFilterParams) -> Self {
        Self { p, window: vec![0; p.n.max(1)], mofn_out: 0, out: 0, age: 0 }
    }

    /// Processes raw alert `a` (0…3) and returns the filtered level f_k.
    pub fn step(&mut self, a: i32) -> i32 {
        let a = if self.p.ignore_preventive && a == 1 { 0 } else { a };
        self.window.remove(0);
        self.window.push(a);
        let c = self.window.iter().filter(|&&x| x == a).count();
        let m = if a > self.mofn_out { self.p.m_up } else { self.p.m_down };
        if c >= m {
            self.mofn_out = a;
        }
        let x = self.mofn_out;
        self.age += 1;
        if x >= self.out {
            if x != self.out {
                self.age = 0;
            }
            self.out = x;
        } else if self.age >= self.p.hold {
            self.out = x;
            self.age = 0;
        }
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(raw: &[i32]) -> Vec<i32> {
        let mut f = AlertFilter::new(AlertFilterParams::default());
        raw.iter().map(|&a| f.step(a)).collect()
    }

    #[test]
    fn preventive_is_suppressed_and_single_spikes_do_not_pass() {
        assert_eq!(run(&[1, 1, 1, 1]), vec![0, 0, 0, 0]);
        assert_eq!(run(&[0, 2, 0, 0, 0]), vec![0, 0, 0, 0, 0]);
    }

    #[test]
    fn two_of_four_passes_then_holds_four_samples() {
        // §2.5: raw 2 first at t = 76, passed at 77.
        let out = run(&[0, 2, 2, 0, 0, 0, 0, 0, 0, 0]);
        assert_eq!(out[..3], [0, 0, 2]);
        // M-of-N drops to 0 at index 3 (window [0,2,2,0]: two zeros); the hold keeps 2
        // until age ≥ 4 after the change at index 2.
        assert_eq!(out, vec![0, 0, 2, 2, 2, 2, 0, 0, 0, 0]);
    }
}
