//! The acquisition process of one observer: per step Δt the hazard integrated by the midpoint
//! rule, p = 1 − exp(−∫λ dt), drawn against an independent uniform from the observer's own
//! keyed stream; `Latch` or `TrackWhileInFov` afterwards (spec `visual-acquisition.md` §1.4).

use rand::Rng;

use super::scan::GazeState;
use super::{AcquisitionError, Crew, Draw, FieldOfView, Hazard, HazardParams, PostAcquisition, Scan, ScanMode};
use crate::look::{AreaLookup, Look, Pose};
use crate::math::Real;
use crate::rng::{Purpose, Stream, substream};

/// Purpose of the per-step acquisition draws (one substream per observer index).
pub const DRAW: Purpose = Purpose("acquisition/draw");
/// Purpose of the gaze draws of the `gaze` scan mode (one substream per observer index).
pub const GAZE: Purpose = Purpose("acquisition/gaze");

/// Everything that defines one observer's acquisition model.
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverConfig {
    /// Rate-equation parameters.
    pub hazard: HazardParams,
    /// Left-seat field of view (right seat mirrored).
    pub fov: FieldOfView,
    /// Seat search intensities.
    pub crew: Crew,
    /// Direction-of-view model.
    pub scan: Scan,
    /// After acquisition.
    pub post: PostAcquisition,
    /// How each step is drawn (default: the correct per-step draw).
    pub draw: Draw,
    /// Step Δt, s, > 0. Default 0.1 (the closed loop's 10 Hz).
    pub dt_s: Real,
}

impl Default for ObserverConfig {
    fn default() -> Self {
        Self {
            hazard: HazardParams::default(),
            fov: FieldOfView::default(),
            crew: Crew::default(),
            scan: Scan::None,
            post: PostAcquisition::Latch,
            draw: Draw::PerStep,
            dt_s: 0.1,
        }
    }
}

/// The random streams of one observer.
#[derive(Debug, Clone)]
pub struct ObserverStreams {
    /// Per-step acquisition uniforms.
    pub draw: Stream,
    /// Gaze choices and residual dwell.
    pub gaze: Stream,
}

impl ObserverStreams {
    /// Streams keyed by (seed, encounter id, purpose, observer index), e.g. 0 = ownship,
    /// 1 = intruder: independent of thread, shard and the other observer.
    pub fn keyed(seed: u64, encounter_id: u64, observer: u64) -> Self {
        Self {
            draw: substream(seed, encounter_id, DRAW, observer),
            gaze: substream(seed, encounter_id, GAZE, observer),
        }
    }
}

/// One acquisition (or re-acquisition) with the geometry of its step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AcquisitionEvent {
    /// Time at the end of the step in which the draw succeeded, s.
    pub t_s: Real,
    /// Slant range at the step midpoint, ft.
    pub range_ft: Real,
    /// Target bearing in the observer body frame, deg.
    pub bearing_deg: Real,
    /// Target elevation in the observer body frame, deg.
    pub elevation_deg: Real,
    /// Projected area used, ft².
    pub a_ft2: Real,
    /// Closure rate, ft/s (positive closing).
    pub closure_ftps: Real,
    /// Time with r ≤ RLIM since the start (or the last track loss), s.
    pub in_rlim_s: Real,
    /// Time in the field of view of a searching seat since the start (or last loss), s.
    pub in_view_s: Real,
    /// Time both in view and within RLIM (λ could be > 0) since the start (or last loss), s.
    pub visible_s: Real,
    /// Cumulative hazard Λ since the start (all steps), at this event.
    pub cumulative_hazard: Real,
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepOutcome {
    /// ∫λ dt over the step (midpoint rule).
    pub hazard_integral: Real,
    /// The target is in the FOV of a searching seat.
    pub in_view: bool,
    /// A new acquisition happened in this step.
    pub acquired: bool,
    /// The target is acquired (tracked) at the end of the step.
    pub tracking: bool,
    /// The slant range was within RLIM(A) (spec §1.2).
    pub in_rlim: bool,
}

/// The acquisition state machine of one observer watching one target.
#[derive(Debug, Clone)]
pub struct AcquisitionProcess {
    hazard: Hazard,
    fov: FieldOfView,
    crew: Crew,
    scan: Scan,
    post: PostAcquisition,
    draw: Draw,
    dt_s: Real,
    /// Per-partition rate factors: w_i/w̄ ([`ScanMode::MeanPreserving`]) or w_i/max w
    /// ([`ScanMode::MaxNormalised`]); empty otherwise.
    scan_factors: Vec<Real>,
    streams: ObserverStreams,
    gaze: [GazeState; 2],
    alerted: bool,
    tracking: bool,
    t_s: Real,
    cumulative_hazard: Real,
    in_rlim_s: Real,
    in_view_s: Real,
    visible_s: Real,
    events: Vec<AcquisitionEvent>,
}

impl AcquisitionProcess {
    /// A validated process starting at `t0_s` (finite) with the given streams.
    pub fn new(config: &ObserverConfig, t0_s: Real, mut streams: ObserverStreams) -> Result<Self, AcquisitionError> {
        let hazard = Hazard::new(config.hazard)?;
        config.fov.validate()?;
        config.crew.validate()?;
        config.scan.validate()?;
        if !(config.dt_s.is_finite() && config.dt_s > 0.0) {
            return Err(AcquisitionError::OutOfRange {
                field: "dt_s",
                value: config.dt_s,
                expected: "a finite step > 0 s",
            });
        }
        if !t0_s.is_finite() {
            return Err(AcquisitionError::NonFinite { what: "start time t0_s", value: t0_s });
        }
        let start = GazeState { partition: 0, remaining_s: Real::INFINITY };
        let gaze = match &config.scan {
            Scan::Pattern(p, ScanMode::Gaze { dwell_s }) => {
                let l = GazeState::start(p, *dwell_s, &mut streams.gaze);
                let r = GazeState::start(p, *dwell_s, &mut streams.gaze);
                [l, r]
            }
            _ => [start, start],
        };
        // The right seat's mirrored view in its mirrored frame is the left seat's view, so
        // both seats share one w̄.
        let scan_factors = match &config.scan {
            Scan::Pattern(p, ScanMode::MeanPreserving) => {
                p.relative_weights(-config.fov.left_deg, config.fov.right_deg)
            }
            Scan::Pattern(p, ScanMode::MaxNormalised) => p.max_relative_weights(),
            _ => Vec::new(),
        };
        Ok(Self {
            hazard,
            fov: config.fov,
            crew: config.crew,
            scan: config.scan.clone(),
            post: config.post,
            draw: config.draw,
            dt_s: config.dt_s,
            scan_factors,
            streams,
            gaze,
            alerted: false,
            tracking: false,
            t_s: t0_s,
            cumulative_hazard: 0.0,
            in_rlim_s: 0.0,
            in_view_s: 0.0,
            visible_s: 0.0,
            events: Vec::new(),
        })
    }

    /// The alert event (TCAS/DAA traffic advisory): β switches to the alerted value from the
    /// next step on (spec §1.5). No effect when no alerted β is configured.
    pub fn alert(&mut self) {
        self.alerted = true;
    }

    /// One step over [t, t + Δt] with the geometry at the step midpoint `mid` and the
    /// target's projected area `a_ft2` (> 0, finite) seen along that line of sight.
    ///
    /// β_eff = β·(PL·1[left FOV]·s_L + PR·1[right FOV]·s_R), s the scan factor of each seat;
    /// ∫λ dt = λ(mid)·Δt; if not tracking, acquire when U < 1 − exp(−∫λ dt), U ~ U(0, 1)
    /// drawn only when the probability is positive.
    #[inline]
    pub fn step(&mut self, mid: &Look, a_ft2: Real) -> Result<StepOutcome, AcquisitionError> {
        check_area(a_ft2)?;
        self.step_with(mid, || a_ft2)
    }

    /// [`AcquisitionProcess::step`] with the area looked up only when it matters: within the
    /// visual range R. Beyond it, RLIM = min(1.1284·√A/δ, R) ≤ R < r whatever A, so λ = 0
    /// and the RLIM flag is false, and `a_ft2` is not called (same outcome, bit for bit).
    #[inline]
    pub fn step_with(&mut self, mid: &Look, a_ft2: impl FnOnce() -> Real) -> Result<StepOutcome, AcquisitionError> {
        if !(mid.range_ft >= 0.0 && mid.bearing_deg.is_finite() && mid.elevation_deg.is_finite()) {
            return Err(AcquisitionError::NonFinite { what: "look geometry", value: mid.range_ft });
        }
        let dt = self.dt_s;
        let (b, e) = (mid.bearing_deg, mid.elevation_deg);
        let left = self.crew.pl > 0.0 && self.fov.left_seat_sees(b, e);
        let right = self.crew.pr > 0.0 && self.fov.right_seat_sees(b, e);
        let in_view = left || right;
        // (A, RLIM); beyond R neither is needed (A = NaN is never read there).
        let (a_ft2, rlim_ft) = if mid.range_ft > self.hazard.visual_range_ft() {
            (Real::NAN, self.hazard.visual_range_ft())
        } else {
            let a = a_ft2();
            check_area(a)?;
            (a, self.hazard.rlim_ft(a))
        };
        let in_rlim = mid.range_ft <= rlim_ft;
        // Outside RLIM λ = 0 whatever the weight, so only a gaze (whose state advances every
        // step) needs it there.
        let gaze = matches!(self.scan, Scan::Pattern(_, ScanMode::Gaze { .. }));
        let weight = if in_rlim || gaze { self.seat_weight(left, right, b, dt) } else { 0.0 };
        let beta = self.hazard.beta_per_sr_s(self.alerted);
        let lambda = self.hazard.rate_within_rlim(beta * weight, a_ft2, mid.range_ft, rlim_ft);
        let integral = lambda * dt;
        self.cumulative_hazard += integral;
        self.t_s += dt;
        if self.tracking && !in_view && self.post == PostAcquisition::TrackWhileInFov {
            self.tracking = false;
            self.in_rlim_s = 0.0;
            self.in_view_s = 0.0;
            self.visible_s = 0.0;
        }
        let mut acquired = false;
        if !self.tracking {
            self.in_rlim_s += if in_rlim { dt } else { 0.0 };
            self.in_view_s += if in_view { dt } else { 0.0 };
            self.visible_s += if in_rlim && in_view { dt } else { 0.0 };
            // Acquire when U < p = 1 − exp(−x), x the hazard drawn against (a U is drawn only when
            // x > 0, exactly when p > 0). p ≤ x, so U ≥ x already decides "no" without the
            // `expm1` (bit-identical decisions; most steps have x ≪ 1).
            let x = match self.draw {
                Draw::PerStep => integral,
                // DEGAS draws only where its probability is defined: in view and within RLIM.
                Draw::DegasCumulative if in_view && in_rlim => self.cumulative_hazard,
                Draw::DegasCumulative => 0.0,
            };
            if x > 0.0 {
                let u: Real = self.streams.draw.random();
                if u < x && u < -(-x).exp_m1() {
                    acquired = true;
                    self.tracking = true;
                    self.events.push(AcquisitionEvent {
                        t_s: self.t_s,
                        range_ft: mid.range_ft,
                        bearing_deg: b,
                        elevation_deg: e,
                        a_ft2,
                        closure_ftps: mid.closure_ftps,
                        in_rlim_s: self.in_rlim_s,
                        in_view_s: self.in_view_s,
                        visible_s: self.visible_s,
                        cumulative_hazard: self.cumulative_hazard,
                    });
                }
            }
        }
        Ok(StepOutcome { hazard_integral: integral, in_view, acquired, tracking: self.tracking, in_rlim })
    }

    /// [`AcquisitionProcess::step`] from the two aircraft at the step midpoint (see
    /// [`Pose::midpoint`]) and the target's area table.
    #[inline]
    pub fn step_poses(
        &mut self,
        observer_mid: &Pose,
        target_mid: &Pose,
        target_area: &AreaLookup,
    ) -> Result<StepOutcome, AcquisitionError> {
        let look = Look::between(observer_mid, target_mid);
        self.step(&look, target_area.area_ft2(look.view_az_deg, look.view_el_deg))
    }

    /// PL·1[left]·s_L + PR·1[right]·s_R, advancing any gaze state by `dt`.
    #[inline]
    fn seat_weight(&mut self, left: bool, right: bool, bearing_deg: Real, dt: Real) -> Real {
        match &self.scan {
            Scan::None => self.crew.pl * Real::from(u8::from(left)) + self.crew.pr * Real::from(u8::from(right)),
            Scan::Pattern(p, ScanMode::Expected) => {
                let f =
                    |seat: bool, b: Real| if seat { p.partition_of(b).map_or(0.0, |i| p.fractions()[i]) } else { 0.0 };
                self.crew.pl * f(left, bearing_deg) + self.crew.pr * f(right, -bearing_deg)
            }
            Scan::Pattern(p, ScanMode::MeanPreserving | ScanMode::MaxNormalised) => {
                let k = &self.scan_factors;
                let f = |seat: bool, b: Real| if seat { p.partition_of(b).map_or(0.0, |i| k[i]) } else { 0.0 };
                self.crew.pl * f(left, bearing_deg) + self.crew.pr * f(right, -bearing_deg)
            }
            Scan::Pattern(p, ScanMode::Gaze { dwell_s }) => {
                let mut w = 0.0;
                for (seat, (sees, intensity, b)) in
                    [(left, self.crew.pl, bearing_deg), (right, self.crew.pr, -bearing_deg)].into_iter().enumerate()
                {
                    if intensity <= 0.0 {
                        continue;
                    }
                    let target = if sees { p.partition_of(b) } else { None };
                    let on = self.gaze[seat].advance(p, *dwell_s, dt, target, &mut self.streams.gaze);
                    w += intensity * on / dt;
                }
                w
            }
        }
    }

    /// Whether the target is currently acquired.
    pub fn tracking(&self) -> bool {
        self.tracking
    }

    /// Current time (end of the last step), s.
    pub fn t_s(&self) -> Real {
        self.t_s
    }

    /// Λ = Σ∫λ dt over all steps so far (whether or not acquired). With `Latch` and scan
    /// `None`/`Expected`, P(acquired by now | geometry) = 1 − exp(−Λ).
    pub fn cumulative_hazard(&self) -> Real {
        self.cumulative_hazard
    }

    /// All acquisitions so far, in time order.
    pub fn events(&self) -> &[AcquisitionEvent] {
        &self.events
    }

    /// The first acquisition, if any.
    pub fn first_acquisition(&self) -> Option<&AcquisitionEvent> {
        self.events.first()
    }

    /// The validated hazard model.
    pub fn hazard(&self) -> &Hazard {
        &self.hazard
    }
}

/// A projected area must be > 0 and finite.
#[inline]
fn check_area(a_ft2: Real) -> Result<(), AcquisitionError> {
    if a_ft2 > 0.0 && a_ft2.is_finite() {
        Ok(())
    } else {
        Err(AcquisitionError::NonFinite { what: "projected area a_ft2", value: a_ft2 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::acquisition::ScanPattern;

    fn at(range_ft: Real, bearing_deg: Real) -> Look {
        Look { range_ft, closure_ftps: 500.0, bearing_deg, elevation_deg: 0.0, ..Look::default() }
    }

    fn process(cfg: &ObserverConfig) -> AcquisitionProcess {
        AcquisitionProcess::new(cfg, 0.0, ObserverStreams::keyed(5, 6, 0)).unwrap()
    }

    /// ∫λ dt of one first step at 4000 ft, bearing `bearing`, 110 ft², β = 1.
    fn integral(scan: Scan, crew: Crew, bearing: Real) -> Real {
        let hazard = HazardParams { beta_per_sr_s: 1.0, ..HazardParams::default() };
        let mut p = process(&ObserverConfig { hazard, crew, scan, ..ObserverConfig::default() });
        p.step(&at(4000.0, bearing), 110.0).unwrap().hazard_integral
    }

    fn sure() -> HazardParams {
        HazardParams { beta_per_sr_s: 1e12, ..HazardParams::default() }
    }

    /// The lazy area and weight of `step_with` change nothing: along random looks (ranges up
    /// to 2 R, all bearings) the hazard integral and RLIM flag equal the full formula with
    /// the area always looked up, and the area is never asked for beyond R.
    #[test]
    fn step_with_needs_the_area_only_within_the_visual_range() {
        use rand::SeedableRng;
        for (scan, mode) in [("weighted", "expected"), ("uniform", "mean-preserving"), ("weighted", "gaze")] {
            let cfg = ObserverConfig {
                hazard: HazardParams { beta_per_sr_s: 8500.0, visual_range_nmi: 3.0, ..HazardParams::default() },
                scan: Scan::from_names(scan, mode, 2.0).unwrap(),
                ..ObserverConfig::default()
            };
            let (mut lazy, mut full) = (process(&cfg), process(&cfg));
            let r_ft = lazy.hazard().visual_range_ft();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
            let (mut asked, mut skipped) = (0, 0);
            for _ in 0..20_000 {
                let look = Look {
                    range_ft: rng.random_range(0.0..2.0 * r_ft),
                    bearing_deg: rng.random_range(-180.0..180.0),
                    elevation_deg: rng.random_range(-30.0..30.0),
                    ..Look::default()
                };
                let a_ft2 = rng.random_range(5.0..300.0);
                // The full formula on a twin that only draws weights: its gaze advances with
                // the lazy one's (a gaze's weight is computed at every step).
                let (b, e) = (look.bearing_deg, look.elevation_deg);
                let (left, right) = (full.fov.left_seat_sees(b, e), full.fov.right_seat_sees(b, e));
                let w = full.seat_weight(left, right, b, full.dt_s);
                let h = full.hazard();
                let want = h.rate_per_s(h.beta_per_sr_s(false) * w, a_ft2, look.range_ft) * full.dt_s;
                let want_rlim = look.range_ft <= h.rlim_ft(a_ft2);
                let got = lazy
                    .step_with(&look, || {
                        assert!(look.range_ft <= r_ft, "area asked for at {} ft beyond R", look.range_ft);
                        asked += 1;
                        a_ft2
                    })
                    .unwrap();
                skipped += usize::from(look.range_ft > r_ft);
                assert_eq!(got.hazard_integral.to_bits(), want.to_bits(), "{scan}/{mode} at {look:?}");
                assert_eq!(got.in_rlim, want_rlim);
            }
            assert!(asked > 5000 && skipped > 5000, "{asked} asked, {skipped} skipped");
        }
    }

    #[test]
    fn latch_and_track_while_in_fov() {
        for post in [PostAcquisition::Latch, PostAcquisition::TrackWhileInFov] {
            let cfg = ObserverConfig { hazard: sure(), post, ..ObserverConfig::default() };
            let mut p = process(&cfg);
            let s = p.step(&at(5000.0, -30.0), 110.0).unwrap();
            assert!(s.acquired && s.tracking && s.in_view);
            let ev = *p.first_acquisition().unwrap();
            assert_eq!((ev.range_ft, ev.bearing_deg, ev.a_ft2, ev.closure_ftps), (5000.0, -30.0, 110.0, 500.0));
            assert!((ev.t_s - 0.1).abs() < 1e-12 && (ev.in_view_s - 0.1).abs() < 1e-12);
            // Out of the study FOV (right limit 80°).
            let s = p.step(&at(5000.0, 100.0), 110.0).unwrap();
            assert!(!s.in_view && !s.acquired);
            assert_eq!(s.tracking, post == PostAcquisition::Latch);
            let s = p.step(&at(5000.0, 10.0), 110.0).unwrap();
            assert_eq!(s.acquired, post == PostAcquisition::TrackWhileInFov);
            assert_eq!(p.events().len(), if post == PostAcquisition::Latch { 1 } else { 2 });
        }
    }

    #[test]
    fn alert_switches_beta() {
        let hazard = HazardParams { beta_per_sr_s: 0.0, beta_alerted_per_sr_s: Some(1e12), ..HazardParams::default() };
        let mut p = process(&ObserverConfig { hazard, ..ObserverConfig::default() });
        for _ in 0..10 {
            assert!(!p.step(&at(3000.0, 0.0), 110.0).unwrap().acquired);
        }
        assert_eq!(p.cumulative_hazard(), 0.0);
        p.alert();
        assert!(p.step(&at(3000.0, 0.0), 110.0).unwrap().acquired);
        assert!((p.first_acquisition().unwrap().t_s - 1.1).abs() < 1e-9);
        assert!((p.first_acquisition().unwrap().visible_s - 1.1).abs() < 1e-9);
    }

    #[test]
    fn crew_intensities_scale_the_rate() {
        let integral = |crew: Crew, bearing: Real| integral(Scan::None, crew, bearing);
        let one = integral(Crew::default(), 0.0);
        let want = 110.0 / 4000f64.powi(2) * (-2.996f64 * 4000.0 / (20.0 * 6076.115486)).exp() * 0.1;
        assert!((one - want).abs() < 1e-15);
        assert!((integral(Crew { pl: 0.5, pr: 0.0 }, 0.0) - 0.5 * one).abs() < 1e-18);
        assert!((integral(Crew::BOTH, 0.0) - 2.0 * one).abs() < 1e-18);
        // Bearing −100: left seat sees (limit 120), right seat (mirrored: −80..120) does not.
        assert!((integral(Crew::BOTH, -100.0) - one).abs() < 1e-18);
        assert!((integral(Crew { pl: 0.0, pr: 1.0 }, 100.0) - one).abs() < 1e-18);
        assert_eq!(integral(Crew { pl: 1.0, pr: 0.0 }, 100.0), 0.0);
    }

    #[test]
    fn expected_scan_uses_partition_fractions_and_gaze_matches_on_average() {
        let hazard = HazardParams { beta_per_sr_s: 1.0, ..HazardParams::default() };
        let run = |scan: Scan, crew: Crew, bearing: Real, steps: usize| {
            let mut p = process(&ObserverConfig { hazard, crew, scan, ..ObserverConfig::default() });
            (0..steps).map(|_| p.step(&at(4000.0, bearing), 110.0).unwrap().hazard_integral).sum::<Real>()
        };
        let none = run(Scan::None, Crew::default(), -90.0, 1);
        let w = ScanPattern::study_weighted();
        let exp = |crew, b| run(Scan::Pattern(w.clone(), ScanMode::Expected), crew, b, 1);
        assert!((exp(Crew::default(), -90.0) - none * 3.5 / 18.5).abs() < 1e-18);
        assert!((exp(Crew::default(), 30.0) - none * 5.75 / 18.5).abs() < 1e-18);
        // Right seat mirrored: its Left partition is at bearings 60..120.
        assert!((exp(Crew { pl: 0.0, pr: 1.0 }, 70.0) - none * 3.5 / 18.5).abs() < 1e-18);
        let uniform = run(Scan::Pattern(ScanPattern::study_uniform(), ScanMode::Expected), Crew::default(), -90.0, 1);
        assert!((uniform - none * 0.25).abs() < 1e-18);
        // Gaze: 20,000 s of 2 s fixations; time on the Left partition ≈ 3.5/18.5 (σ ≈ 0.004).
        let n = 200_000;
        let gaze = run(Scan::Pattern(w.clone(), ScanMode::Gaze { dwell_s: 2.0 }), Crew::default(), -90.0, n);
        let frac = gaze / (none * n as Real);
        assert!((frac - 3.5 / 18.5).abs() < 0.015, "{frac}");
    }

    #[test]
    fn mean_preserving_scan_keeps_the_fov_average() {
        let none = integral(Scan::None, Crew::default(), 10.0);
        let mp = |pattern: ScanPattern| Scan::Pattern(pattern, ScanMode::MeanPreserving);
        // Uniform weights: no change anywhere in the FOV.
        for b in [-110.0, -30.0, 30.0, 75.0] {
            assert!((integral(mp(ScanPattern::study_uniform()), Crew::default(), b) - none).abs() < 1e-18);
        }
        // Study FOV −120..80: w̄ = (3.5·60 + 5.75·60 + 5.75·60 + 3.5·20)/200 = 4.85.
        let w = || mp(ScanPattern::study_weighted());
        assert!((integral(w(), Crew::default(), -90.0) - none * 3.5 / 4.85).abs() < 1e-15 * none);
        assert!((integral(w(), Crew::default(), 30.0) - none * 5.75 / 4.85).abs() < 1e-15 * none);
        assert!((integral(w(), Crew::default(), 70.0) - none * 3.5 / 4.85).abs() < 1e-15 * none);
        // Right seat mirrored: bearing 90 is its Left partition (−90 mirrored).
        assert!((integral(w(), Crew { pl: 0.0, pr: 1.0 }, 90.0) - none * 3.5 / 4.85).abs() < 1e-15 * none);
        // The width-weighted average of the factors over the FOV is 1.
        let p = ScanPattern::study_weighted();
        let k = p.relative_weights(-120.0, 80.0);
        let avg = (k[0] * 60.0 + k[1] * 60.0 + k[2] * 60.0 + k[3] * 20.0) / 200.0;
        assert!((avg - 1.0).abs() < 1e-15);
        assert_eq!(p.mean_weight_over(10.0, 10.0), 0.0);
    }

    #[test]
    fn degas_cumulative_draw_over_detects_as_q22_says() {
        // Constant per-step hazard h: correct P(acquired within n steps) = 1 − exp(−n·h);
        // the DEGAS draw gives 1 − Π_k (1 − (1 − exp(−k·h))) = 1 − Π_k exp(−k·h).
        let (n_obs, steps) = (20_000u64, 10usize);
        let hazard = HazardParams { beta_per_sr_s: 1.0, ..HazardParams::default() };
        let h = {
            let mut p = process(&ObserverConfig { hazard, ..ObserverConfig::default() });
            p.step(&at(4000.0, 0.0), 110.0).unwrap().hazard_integral
        };
        // Scale β so that h = 0.01 per step.
        let hazard = HazardParams { beta_per_sr_s: 0.01 / h, ..hazard };
        let frac = |draw: Draw| {
            let cfg = ObserverConfig { hazard, draw, ..ObserverConfig::default() };
            let hits = (0..n_obs)
                .filter(|&id| {
                    let mut p = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(9, id, 0)).unwrap();
                    (0..steps).any(|_| p.step(&at(4000.0, 0.0), 110.0).unwrap().acquired)
                })
                .count();
            hits as Real / n_obs as Real
        };
        let correct = 1.0 - (-0.01 * steps as Real).exp(); // 0.0952
        let degas = 1.0 - (1..=steps).map(|k| (-0.01 * k as Real).exp()).product::<Real>(); // 0.423
        for (draw, want) in [(Draw::PerStep, correct), (Draw::DegasCumulative, degas)] {
            let got = frac(draw);
            let sigma = (want * (1.0 - want) / n_obs as Real).sqrt();
            assert!((got - want).abs() < 4.0 * sigma, "{draw:?}: {got} vs {want} (σ {sigma})");
        }
    }

    /// A target outside the field of view (or beyond RLIM) is never acquired, under either
    /// draw, even after Λ has grown in view: DEGAS masks its detection with inFOV and has no
    /// PACQ beyond RLIM. (Before this gate the cumulative draw acquired such a target within a
    /// few thousand steps: 20,000 draws against P ≈ 1e-3.)
    #[test]
    fn no_acquisition_out_of_view_or_beyond_rlim_under_either_draw() {
        let hazard = HazardParams { beta_per_sr_s: 1.0, ..HazardParams::default() };
        let h = process(&ObserverConfig { hazard, ..ObserverConfig::default() })
            .step(&at(4000.0, 0.0), 110.0)
            .unwrap()
            .hazard_integral;
        // 1e-4 per step in view, so Λ ≈ 1e-3 after ten steps.
        let hazard = HazardParams { beta_per_sr_s: 1e-4 / h, ..hazard };
        for draw in [Draw::PerStep, Draw::DegasCumulative] {
            let cfg = ObserverConfig { hazard, draw, ..ObserverConfig::default() };
            let r_ft = process(&cfg).hazard().visual_range_ft();
            let mut watched = 0;
            for id in 0..200 {
                let mut p = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(3, id, 0)).unwrap();
                if (0..10).any(|_| p.step(&at(4000.0, 0.0), 110.0).unwrap().acquired) {
                    continue;
                }
                watched += 1;
                let lambda = p.cumulative_hazard();
                assert!(lambda > 9e-4);
                for k in 0..20_000 {
                    // Out of the study FOV (right limit 80°), then in view beyond R.
                    let look = if k % 2 == 0 { at(4000.0, 100.0) } else { at(1.1 * r_ft, 0.0) };
                    let s = p.step(&look, 110.0).unwrap();
                    assert!(!s.acquired && !s.tracking, "{draw:?}, observer {id}, step {k}");
                }
                assert_eq!(p.cumulative_hazard(), lambda);
            }
            assert!(watched > 190, "{draw:?}: {watched}");
        }
    }

    /// With track-while-in-fov a target that leaves the field of view is lost, is not
    /// re-acquired while out of view, and must be drawn again when it comes back.
    #[test]
    fn a_target_that_leaves_the_fov_is_lost_and_drawn_again_under_either_draw() {
        for draw in [Draw::PerStep, Draw::DegasCumulative] {
            let cfg =
                ObserverConfig { hazard: sure(), post: PostAcquisition::TrackWhileInFov, draw, ..Default::default() };
            let mut p = process(&cfg);
            assert!(p.step(&at(5000.0, 0.0), 110.0).unwrap().acquired);
            for _ in 0..50 {
                let s = p.step(&at(5000.0, 100.0), 110.0).unwrap();
                assert!(!s.acquired && !s.tracking && !s.in_view, "{draw:?}");
            }
            assert_eq!(p.events().len(), 1);
            let s = p.step(&at(5000.0, 10.0), 110.0).unwrap();
            assert!(s.acquired && s.tracking, "{draw:?}");
            let second = p.events()[1];
            assert!((second.t_s - 5.2).abs() < 1e-9 && second.bearing_deg == 10.0, "{draw:?}: {second:?}");
        }
    }

    /// `weighted-max`: rate × w_i / max w, so the centre sectors keep the whole-FOV rate and
    /// the side sectors get 3.5/5.75 of it; the uniform pattern in this mode is `none`.
    #[test]
    fn max_normalised_scan_keeps_the_centre_rate() {
        let none = integral(Scan::None, Crew::default(), 10.0);
        let max = |pattern: ScanPattern| Scan::Pattern(pattern, ScanMode::MaxNormalised);
        for b in [-110.0, -30.0, 30.0, 75.0] {
            assert_eq!(integral(max(ScanPattern::study_uniform()), Crew::default(), b), none);
        }
        let w = || crate::acquisition::ScanPreset::WeightedMax.scan();
        assert_eq!(integral(w(), Crew::default(), -30.0), none);
        assert_eq!(integral(w(), Crew::default(), 30.0), none);
        for b in [-90.0, 70.0] {
            assert!((integral(w(), Crew::default(), b) - none * 3.5 / 5.75).abs() < 1e-15 * none);
        }
        // Right seat mirrored: bearing 90 is its Left partition.
        assert!((integral(w(), Crew { pl: 0.0, pr: 1.0 }, 90.0) - none * 3.5 / 5.75).abs() < 1e-15 * none);
        // Never above the unweighted rate: the reading that can only lower acquisition.
        for b in (-120..=80).map(Real::from) {
            assert!(integral(w(), Crew::default(), b) <= none);
        }
    }

    #[test]
    fn invalid_input_is_an_error() {
        let e = |cfg: ObserverConfig| AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(0, 0, 0)).unwrap_err();
        let d = ObserverConfig::default();
        assert!(e(ObserverConfig { dt_s: 0.0, ..d.clone() }).to_string().starts_with("dt_s = 0"));
        let bad_fov = FieldOfView { right_deg: 200.0, ..FieldOfView::default() };
        assert!(e(ObserverConfig { fov: bad_fov, ..d.clone() }).to_string().starts_with("fov.right_deg = 200"));
        assert!(
            e(ObserverConfig { crew: Crew { pl: f64::NAN, pr: 0.0 }, ..d.clone() }).to_string().starts_with("crew.pl")
        );
        let mut p = process(&d);
        assert!(p.step(&at(1000.0, 0.0), f64::NAN).is_err());
        assert!(p.step(&at(f64::NAN, 0.0), 100.0).is_err());
        assert!(p.step(&at(1000.0, f64::INFINITY), 100.0).is_err());
    }
}
