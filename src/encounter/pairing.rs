//! Importance-sampled pairing of two independently sampled aircraft (spec `encounters.md`
//! §3.1–3.7): VMD acceptance, flux-weighted intruder heading, HMD proposal, CPA placement,
//! rigid transform, weight, and the post-geometry checks with the study's explicit
//! R(0) ≥ 3.5 nmi rule.

use rand::Rng;

use super::aircraft::AircraftModel;
use super::filter::{AircraftFilter, FilterMode};
use super::format::{AircraftRecord, EncounterRecord, Outcome};
use super::sample::{AircraftSample, SampleError, u01_open};
use super::screen::{VmdScreen, screen_script, vmd_surely_outside};
use super::weight::{Bins, EllipticArgument, hmd_weight, vrelnorm_ftps};
use crate::dynamics::{AircraftState, DT_S, PointMass, ScriptCursor, TrigMemo};
use crate::math::Real;
use crate::rng::{Purpose, Stream, substream};

/// Stream purposes (one sub-stream per trial index).
pub const PURPOSE_OWN: Purpose = Purpose("encounter/ownship");
/// Intruder sample stream.
pub const PURPOSE_INT: Purpose = Purpose("encounter/intruder");
/// Pairing draws (VMD acceptance, heading, HMD).
pub const PURPOSE_PAIR: Purpose = Purpose("encounter/pairing");

/// Semantics of the "TCA too early" check (§3.7 item 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TcaCheck {
    /// Reject if the actual TCA (s) < tCPA − margin.
    #[default]
    Seconds,
    /// The tool: reject if the 1-based 10 Hz index of the TCA < tCPA in seconds.
    IndexCompat,
}

/// Resolved pairing parameters.
#[derive(Debug, Clone)]
pub struct PairingConfig {
    /// Encounter duration T, s (the DBN runs T s; 10·T + 1 samples).
    pub duration_s: u32,
    /// Designed CPA time, s (< duration).
    pub t_cpa_s: u32,
    /// HMD proposal (signed ft).
    pub hmd: Bins,
    /// VMD acceptance bins (intruder − ownship, ft).
    pub vmd: Bins,
    /// Half-width of the nominal uniform HMD, ft (10 nmi = 60,761.15 ft).
    pub max_hmd_ft: Real,
    /// Minimum initial horizontal range R(0), ft (3.5 nmi).
    pub min_r0_ft: Real,
    /// Filters for ownship and intruder.
    pub filters: [AircraftFilter; 2],
    /// Where the filters apply.
    pub filter_mode: FilterMode,
    /// Mismatch tolerance on HMD, ft (500).
    pub hmd_tolerance_ft: Real,
    /// Mismatch tolerance on VMD, ft (20).
    pub vmd_tolerance_ft: Real,
    /// Elliptic-integral argument of the flux term.
    pub elliptic: EllipticArgument,
    /// TCA check semantics.
    pub tca_check: TcaCheck,
    /// Margin of [`TcaCheck::Seconds`], s.
    pub tca_margin_s: Real,
    /// Trials per encounter before giving up.
    pub max_trials: u64,
    /// Pre-flight VMD screen (screen.rs).
    pub vmd_screen: VmdScreen,
}

/// Rejection counts by reason (one encounter or a whole run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct Rejections {
    /// A sample below 0 ft.
    pub below_ground: u64,
    /// Whole-encounter or at-CPA altitude/speed filter.
    pub filter: u64,
    /// Nominal VMD outside the bins or not accepted.
    pub vmd: u64,
    /// Degenerate geometry (zero relative velocity at tCPA).
    pub geometry: u64,
    /// R(0) below the minimum.
    pub initial_range: u64,
    /// Actual HMD/VMD differ from the sampled ones beyond tolerance.
    pub mismatch: u64,
    /// Actual TCA too early.
    pub tca: u64,
}

impl Rejections {
    /// Adds `o` to `self`.
    pub fn add(&mut self, o: &Rejections) {
        self.below_ground += o.below_ground;
        self.filter += o.filter;
        self.vmd += o.vmd;
        self.geometry += o.geometry;
        self.initial_range += o.initial_range;
        self.mismatch += o.mismatch;
        self.tca += o.tca;
    }
}

/// Why generation of one encounter failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PairingError {
    /// A model could not produce an aircraft.
    #[error("encounter {id}: {error}")]
    Sample {
        /// Encounter id.
        id: u64,
        /// Cause (in the message, not the `source()`).
        error: SampleError,
    },
    /// No trial was accepted within the bound.
    #[error(
        "encounter {id}: no trial accepted after {trials} trials (rejections: {rejections:?}); the filters, bins or separation rule are probably impossible to meet (raise max_trials only if acceptance is merely rare)"
    )]
    Impossible {
        /// Encounter id.
        id: u64,
        /// Trials made.
        trials: u64,
        /// Rejection counts.
        rejections: Rejections,
    },
}

/// Reusable per-thread buffers (two 10 Hz tracks); no allocation per trial once warm.
#[derive(Debug, Default)]
pub struct Workspace {
    tracks: [Vec<AircraftState>; 2],
}

/// An accepted encounter plus its rejection counts.
#[derive(Debug, Clone)]
pub struct Accepted {
    /// The record to store.
    pub record: EncounterRecord,
    /// Rejections before acceptance.
    pub rejections: Rejections,
}

enum Trial {
    Accepted(Box<EncounterRecord>),
    Rejected(fn(&mut Rejections)),
}

/// Generates encounter `id` of run `seed`: trials until one is accepted (§3.1).
pub fn generate_one(
    cfg: &PairingConfig,
    models: [&AircraftModel; 2],
    classes: [&str; 2],
    seed: u64,
    id: u64,
    ws: &mut Workspace,
) -> Result<Accepted, PairingError> {
    let mut rejections = Rejections::default();
    for trial in 0..cfg.max_trials {
        let mut own_rng = substream(seed, id, PURPOSE_OWN, trial);
        let mut int_rng = substream(seed, id, PURPOSE_INT, trial);
        // Initial states failing the ground/whole-encounter checks are rejected before the
        // rest of the aircraft (and the intruder) is drawn; the accepted set is unchanged.
        let whole = cfg.filter_mode == FilterMode::WholeEncounter;
        let ok = |k: usize| {
            move |h_ft: Real, v_ftps: Real| {
                let s = AircraftState { h_ft, v_ftps, ..AircraftState::default() };
                h_ft >= 0.0 && (!whole || cfg.filters[k].pass(&s))
            }
        };
        let sample = |k: usize, rng: &mut Stream| {
            models[k].sample_if(rng, cfg.duration_s, &ok(k)).map_err(|error| PairingError::Sample { id, error })
        };
        // Pre-flight screens (screen.rs): exact speed track, conservative VMD bound.
        let (n_cpa, n_end) = (10 * cfg.t_cpa_s as usize, 10 * cfg.duration_s as usize);
        let screen = |k: usize, a: &AircraftSample| screen_script(a, whole.then_some(&cfg.filters[k]), n_cpa, n_end);
        let Some(own) = sample(0, &mut own_rng)? else {
            rejections.filter += 1;
            continue;
        };
        let own_screen = screen(0, &own);
        if !own_screen.speed_ok {
            rejections.filter += 1;
            continue;
        }
        let Some(int) = sample(1, &mut int_rng)? else {
            rejections.filter += 1;
            continue;
        };
        let int_screen = screen(1, &int);
        if !int_screen.speed_ok {
            rejections.filter += 1;
            continue;
        }
        if cfg.vmd_screen == VmdScreen::Bounded && vmd_surely_outside(&cfg.vmd, &own_screen, &int_screen) {
            rejections.vmd += 1;
            continue;
        }
        let mut rng = substream(seed, id, PURPOSE_PAIR, trial);
        match try_trial(cfg, [&own, &int], &mut rng, ws) {
            Trial::Accepted(mut rec) => {
                rec.id = id;
                rec.seed = seed;
                rec.trials = trial + 1;
                for (a, c) in rec.aircraft.iter_mut().zip(classes) {
                    a.class = Some(c.to_string());
                }
                return Ok(Accepted { record: *rec, rejections });
            }
            Trial::Rejected(bump) => bump(&mut rejections),
        }
    }
    Err(PairingError::Impossible { id, trials: cfg.max_trials, rejections })
}

/// Flies both aircraft in lockstep up to sample `to` (inclusive) into `ws`, checking ground
/// and (when given) the filters at every sample, so a failing aircraft stops both early.
fn fly_pair(
    model: &PointMass,
    ac: [&AircraftSample; 2],
    cursors: &mut [ScriptCursor; 2],
    ws: &mut Workspace,
    to: usize,
    filters: Option<&[AircraftFilter; 2]>,
) -> Result<(), fn(&mut Rejections)> {
    let check = |k: usize, s: &AircraftState| -> Result<(), fn(&mut Rejections)> {
        if s.h_ft < 0.0 {
            return Err(|r| r.below_ground += 1);
        }
        if filters.is_some_and(|f| !f[k].pass(s)) {
            return Err(|r| r.filter += 1);
        }
        Ok(())
    };
    if ws.tracks[0].is_empty() {
        for (k, a) in ac.iter().enumerate() {
            check(k, &a.initial)?;
        }
        for (t, a) in ws.tracks.iter_mut().zip(ac) {
            t.push(a.initial);
        }
    }
    let mut s = [ws.tracks[0][ws.tracks[0].len() - 1], ws.tracks[1][ws.tracks[1].len() - 1]];
    let mut trig = [TrigMemo::default(); 2];
    for n in ws.tracks[0].len()..=to {
        let t_s = n as Real * DT_S;
        for k in 0..2 {
            let c = cursors[k].command_at(&ac[k].script, t_s);
            model.step_memo(&mut s[k], &c, &mut trig[k]);
            ws.tracks[k].push(s[k]);
            check(k, &s[k])?;
        }
    }
    Ok(())
}

fn try_trial(cfg: &PairingConfig, ac: [&AircraftSample; 2], rng: &mut Stream, ws: &mut Workspace) -> Trial {
    let model = PointMass::em_core();
    let n_end = 10 * cfg.duration_s as usize;
    let n_cpa = 10 * cfg.t_cpa_s as usize;
    let whole = cfg.filter_mode == FilterMode::WholeEncounter;
    let mut cursors = [ScriptCursor::default(); 2];
    for t in &mut ws.tracks {
        t.clear();
    }
    // Fly to tCPA, test the VMD (cheap rejection), then fly to the end (§3.1 steps 2–4). The
    // order of the checks does not change which trials are accepted.
    let filters = whole.then_some(&cfg.filters);
    if let Err(bump) = fly_pair(&model, ac, &mut cursors, ws, n_cpa, filters) {
        return Trial::Rejected(bump);
    }
    let (own, int) = (&ws.tracks[0][n_cpa], &ws.tracks[1][n_cpa]);
    let rel_ft = int.h_ft - own.h_ft;
    let Some(bin) = cfg.vmd.bin(rel_ft) else { return Trial::Rejected(|r| r.vmd += 1) };
    let a_i = cfg.vmd.acceptance(bin);
    if u01_open(rng) > a_i {
        return Trial::Rejected(|r| r.vmd += 1);
    }
    if let Err(bump) = fly_pair(&model, ac, &mut cursors, ws, n_end, filters) {
        return Trial::Rejected(bump);
    }
    let [t_own, t_int] = &ws.tracks;
    // Intruder heading at TCA by relative-flux rejection with the t = 0 speeds (§3.3).
    let hv = |s: &AircraftState| ((s.v_ftps * s.theta_rad.cos()).max(0.1), s.v_ftps * s.theta_rad.sin());
    let ((v1, d1), (v2, d2)) = (hv(&t_own[0]), hv(&t_int[0]));
    let env = ((v1 + v2).powi(2) + (d2 - d1).powi(2)).sqrt();
    let mut psi = None;
    for _ in 0..100_000 {
        let cand = (2.0 * rng.random::<Real>() - 1.0) * std::f64::consts::PI;
        let vr = ((v2 * cand.cos() - v1).powi(2) + (v2 * cand.sin()).powi(2) + (d2 - d1).powi(2)).sqrt();
        if rng.random::<Real>() * env <= vr {
            psi = Some(cand);
            break;
        }
    }
    let Some(psi) = psi else { return Trial::Rejected(|r| r.geometry += 1) };
    let hmd_ft = cfg.hmd.sample(rng);
    // CPA placement with the TCA speeds (§3.4).
    let tca_speeds = |s: &AircraftState| {
        let d = s.v_ftps * s.theta_rad.sin();
        ((s.v_ftps * s.v_ftps - d * d).max(0.1).sqrt(), d)
    };
    let ((w1, e1), (w2, e2)) = (tca_speeds(&t_own[n_cpa]), tca_speeds(&t_int[n_cpa]));
    let vr = (w2 * psi.cos() - w1, w2 * psi.sin());
    let vr_norm = vr.0.hypot(vr.1);
    if vr_norm < 1e-9 {
        return Trial::Rejected(|r| r.geometry += 1);
    }
    let offset = (hmd_ft * vr.1 / vr_norm, -hmd_ft * vr.0 / vr_norm);
    // Rigid transforms p' = R(δ_k)(p − p_k(tCPA)) + c_k, then shift so the ownship starts at 0.
    let xf = |track: &[AircraftState], target: Real, c: (Real, Real)| {
        let s = &track[n_cpa];
        let (sd, cd) = (target - s.psi_rad).sin_cos();
        (target - s.psi_rad, s.n_ft, s.e_ft, sd, cd, c)
    };
    let tf = [xf(t_own, 0.0, (0.0, 0.0)), xf(t_int, psi, offset)];
    let apply = |k: usize, s: &AircraftState| {
        let (_, n0, e0, sd, cd, c) = tf[k];
        let (dn, de) = (s.n_ft - n0, s.e_ft - e0);
        (dn * cd - de * sd + c.0, dn * sd + de * cd + c.1)
    };
    let origin = apply(0, &t_own[0]);
    let weight_parts =
        (vrelnorm_ftps(w1, w2, e1, e2, cfg.elliptic), hmd_weight(&cfg.hmd, hmd_ft, cfg.max_hmd_ft), 1.0 / a_i);
    // Post-geometry checks on the transformed 10 Hz tracks (§3.7).
    let (mut hmd_act, mut tca_n, mut nmac) = (Real::INFINITY, 0usize, false);
    let mut r0_ft = 0.0;
    for n in 0..=n_end {
        let (po, pi) = (apply(0, &t_own[n]), apply(1, &t_int[n]));
        let r = (pi.0 - po.0).hypot(pi.1 - po.1);
        let dh = (t_int[n].h_ft - t_own[n].h_ft).abs();
        if n == 0 {
            r0_ft = r;
        }
        nmac |= r < 500.0 && dh < 100.0;
        if r < hmd_act {
            hmd_act = r;
            tca_n = n;
        }
    }
    if r0_ft < cfg.min_r0_ft {
        return Trial::Rejected(|r| r.initial_range += 1);
    }
    let vmd_act = (t_int[tca_n].h_ft - t_own[tca_n].h_ft).abs();
    if (vmd_act - rel_ft.abs()).abs() >= cfg.vmd_tolerance_ft || (hmd_act - hmd_ft.abs()).abs() >= cfg.hmd_tolerance_ft
    {
        return Trial::Rejected(|r| r.mismatch += 1);
    }
    if cfg.filter_mode == FilterMode::AtCpa
        && !(cfg.filters[0].pass(&t_own[tca_n]) && cfg.filters[1].pass(&t_int[tca_n]))
    {
        return Trial::Rejected(|r| r.filter += 1);
    }
    let tca_s = tca_n as Real * DT_S;
    let too_early = match cfg.tca_check {
        TcaCheck::Seconds => tca_s < cfg.t_cpa_s as Real - cfg.tca_margin_s,
        TcaCheck::IndexCompat => ((tca_n + 1) as Real) < cfg.t_cpa_s as Real,
    };
    if too_early {
        return Trial::Rejected(|r| r.tca += 1);
    }
    let aircraft = (0..2)
        .map(|k| {
            let t = if k == 0 { t_own } else { t_int };
            let p = apply(k, &t[0]);
            let ic =
                AircraftState { n_ft: p.0 - origin.0, e_ft: p.1 - origin.1, psi_rad: t[0].psi_rad + tf[k].0, ..t[0] };
            AircraftRecord::from_state(["ownship", "intruder"][k], None, &ic, ac[k].a_ftpss, &ac[k].script)
        })
        .collect();
    Trial::Accepted(Box::new(EncounterRecord {
        id: 0,
        seed: 0,
        weight: weight_parts.0 * weight_parts.1 * weight_parts.2,
        vrelnorm_ftps: weight_parts.0,
        hmd_weight: weight_parts.1,
        vmd_weight: weight_parts.2,
        hmd_sampled_ft: hmd_ft,
        vmd_sampled_ft: rel_ft,
        intruder_heading_rad: psi,
        trials: 0,
        run_time_s: cfg.duration_s as Real,
        t_cpa_s: cfg.t_cpa_s as Real,
        aircraft,
        outcome: Outcome { hmd_ft: hmd_act, vmd_ft: vmd_act, tca_s, r0_ft, nmac },
    }))
}
