//! The acquisition process of one observer: per step Δt the hazard integrated by the midpoint
//! rule, p = 1 − exp(−∫λ dt), drawn against an independent uniform from the observer's own
//! keyed stream; `Latch` or `TrackWhileInFov` afterwards (spec `visual-acquisition.md` §1.4).

use rand::Rng;

use super::scan::GazeState;
use super::{AcquisitionError, Crew, FieldOfView, Hazard, HazardParams, Scan, ScanMode};
use crate::look::{AreaLookup, Look, Pose};
use crate::math::Real;
use crate::rng::{Purpose, Stream, substream};

/// Purpose of the per-step acquisition draws (one substream per observer index).
pub const DRAW: Purpose = Purpose("acquisition/draw");
/// Purpose of the gaze draws of the `gaze` scan mode (one substream per observer index).
pub const GAZE: Purpose = Purpose("acquisition/gaze");

/// What happens after an acquisition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum PostAcquisition {
    /// Acquired for good (Andrews; default; DEGAS-spec name `LatchForever`).
    #[default]
    Latch,
    /// The track is lost on the first step with the target outside the field of view of
    /// every searching seat; re-acquisition needs a new event (the study; DEGAS
    /// `DropWhenOutOfFov`).
    TrackWhileInFov,
}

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
}

/// The acquisition state machine of one observer watching one target.
#[derive(Debug, Clone)]
pub struct AcquisitionProcess {
    hazard: Hazard,
    fov: FieldOfView,
    crew: Crew,
    scan: Scan,
    post: PostAcquisition,
    dt_s: Real,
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
        Ok(Self {
            hazard,
            fov: config.fov,
            crew: config.crew,
            scan: config.scan.clone(),
            post: config.post,
            dt_s: config.dt_s,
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
        if !(a_ft2 > 0.0 && a_ft2.is_finite()) {
            return Err(AcquisitionError::NonFinite { what: "projected area a_ft2", value: a_ft2 });
        }
        if !(mid.range_ft >= 0.0 && mid.bearing_deg.is_finite() && mid.elevation_deg.is_finite()) {
            return Err(AcquisitionError::NonFinite { what: "look geometry", value: mid.range_ft });
        }
        let dt = self.dt_s;
        let (b, e) = (mid.bearing_deg, mid.elevation_deg);
        let left = self.crew.pl > 0.0 && self.fov.left_seat_sees(b, e);
        let right = self.crew.pr > 0.0 && self.fov.right_seat_sees(b, e);
        let in_view = left || right;
        let weight = self.seat_weight(left, right, b, dt);
        let in_rlim = mid.range_ft <= self.hazard.rlim_ft(a_ft2);
        let beta = self.hazard.beta_per_sr_s(self.alerted);
        let lambda = self.hazard.rate_per_s(beta * weight, a_ft2, mid.range_ft);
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
            if integral > 0.0 {
                let p = -(-integral).exp_m1();
                let u: Real = self.streams.draw.random();
                if u < p {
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
        Ok(StepOutcome { hazard_integral: integral, in_view, acquired, tracking: self.tracking })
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
