//! A crewed pilot is unlikely to see a Mavic-class drone head-on in time (docs/area-tables.md,
//! "Small uncrewed aircraft").
//!
//! Crewed aircraft at 100 kt flying north, a DJI Mavic 3 (`mavic3`, built-in table) at 20 kt
//! flying south straight at it at the same altitude: 120 kt closing, the drone seen nose-on
//! (view az 0, el 0: A = 0.120 ft²) dead ahead (bearing 0, inside the study FOV). Andrews model
//! (`visual-acquisition.md` §1): λ = β·A/r²·exp(−2.996·r/R) for r ≤ RLIM, R = 5 nmi,
//! β = 17000 sr⁻¹·s⁻¹, one pilot, scan none. P(acquired by τ = 12 s to collision):
//! * (a) closed form: P = 1 − exp(−Λ), Λ = ∫λ dt = (β·A/v)·[G(v·τ) − G(r_start)],
//!   G(r) = e^{−kr}/r − k·E₁(kr), k = 2.996/R ([`closed_form::head_on_hazard`]);
//! * (b) simulation: [`RUNS`] independent runs of [`AcquisitionProcess`] (streams keyed by run)
//!   along the same straight line at 10 Hz from 6 nmi (beyond R, so the start does not
//!   matter) to τ = 12 s; P = acquired runs / runs.
//!
//! Both with the resolution limit of the model (DLIM = 1′: RLIM = 1.1284·√A/δ = 1344 ft, which
//! the drone crosses only 6.6 s before collision, so P(12 s) is exactly 0) and without it
//! (DLIM = 0, RLIM = R: λ > 0 from 5 nmi on, the upper bound). Each: (a) < 0.05, (b) < 0.05,
//! |a − b| ≤ 4 binomial standard errors √(a(1 − a)/N).

use rayon::prelude::*;
use seebeseen::acquisition::closed_form::{self, head_on_hazard};
use seebeseen::acquisition::{AcquisitionProcess, Hazard, HazardParams, ObserverConfig, ObserverStreams};
use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
use seebeseen::math::{Attitude, Vec3};
use seebeseen::tables::AirframeLibrary;
use seebeseen::units::visual::{FT_PER_NMI, FTPS_PER_KT};

/// Crewed aircraft speed, kt.
const OWN_KT: f64 = 100.0;
/// Drone speed, kt.
const DRONE_KT: f64 = 20.0;
/// Time to collision at which P is read, s.
const TAU_END_S: f64 = 12.0;
/// Start range, nmi (beyond R = 5 nmi).
const START_NMI: f64 = 6.0;
/// Step, s (the closed loop's 10 Hz).
const DT_S: f64 = 0.1;
/// Independent runs of the simulation.
const RUNS: u64 = 100_000;
/// Probability the test bounds.
const P_MAX: f64 = 0.05;

fn config(dlim_arcmin: f64) -> ObserverConfig {
    let hazard = HazardParams { beta_per_sr_s: 17000.0, visual_range_nmi: 5.0, dlim_arcmin, ..Default::default() };
    ObserverConfig { hazard, dt_s: DT_S, ..ObserverConfig::default() }
}

/// The looks and areas at every step midpoint, from just beyond 6 nmi to τ = 12 s, built from
/// the two poses and the built-in `mavic3` table.
fn approach() -> (Vec<(Look, f64)>, f64) {
    let lib = AirframeLibrary::builtin().expect("built-in tables");
    let drone = AreaLookup::new(lib.get("mavic3").expect("mavic3 in the built-in library"), PoleRows::RowMean);
    let (v_own, v_drone) = (OWN_KT * FTPS_PER_KT, DRONE_KT * FTPS_PER_KT);
    let v = v_own + v_drone;
    // Whole steps from the start to τ = 12 s: the start is the first step boundary at or beyond
    // 6 nmi (6 nmi itself, to rounding, at 120 kt).
    let steps = ((START_NMI * FT_PER_NMI / v - TAU_END_S) / DT_S).ceil() as usize;
    let r0 = v * (TAU_END_S + DT_S * steps as f64);
    let z = -1000.0;
    let looks = (0..steps)
        .map(|k| {
            let t = DT_S * (k as f64 + 0.5);
            let own = Pose::ned(Vec3::new(v_own * t, 0.0, z), Vec3::new(v_own, 0.0, 0.0), Attitude::default()).unwrap();
            let tgt = Pose::ned(
                Vec3::new(r0 - v_drone * t, 0.0, z),
                Vec3::new(-v_drone, 0.0, 0.0),
                Attitude::new(std::f64::consts::PI, 0.0, 0.0),
            )
            .unwrap();
            let look = Look::between(&own, &tgt);
            (look, drone.area_ft2(look.view_az_deg, look.view_el_deg))
        })
        .collect();
    (looks, r0)
}

/// (a) closed form and (b) simulated P(acquired by τ = 12 s), and the runs' count of hits.
fn probabilities(looks: &[(Look, f64)], dlim_arcmin: f64) -> (f64, f64, u64) {
    let cfg = config(dlim_arcmin);
    let hazard = Hazard::new(cfg.hazard).unwrap();
    let v = (OWN_KT + DRONE_KT) * FTPS_PER_KT;
    let a_ft2 = looks[0].1;
    let lambda = head_on_hazard(&hazard, cfg.hazard.beta_per_sr_s, a_ft2, v, f64::INFINITY, v * TAU_END_S);
    let closed = -(-lambda).exp_m1();
    let hits: u64 = (0..RUNS)
        .into_par_iter()
        .map(|run| {
            let mut obs = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(19, run, 0)).unwrap();
            u64::from(looks.iter().any(|(look, a)| obs.step(look, *a).unwrap().acquired))
        })
        .sum();
    (closed, hits as f64 / RUNS as f64, hits)
}

#[test]
fn a_pilot_does_not_see_a_mavic_head_on_by_12_s_to_go() {
    let lib = AirframeLibrary::builtin().expect("built-in tables");
    assert!(
        lib.get("mavic3").is_ok() && lib.get("c172").is_ok(),
        "both tables of `run --ownship mavic3 --intruder c172`"
    );
    assert_eq!(lib.len(), 180, "the 177 DEGAS types and the 3 small UAS");
    let (looks, r0) = approach();
    assert!(r0 > START_NMI * FT_PER_NMI - 1e-6 && r0 < START_NMI * FT_PER_NMI + 25.0, "start range {r0} ft");
    // Nose-on and dead ahead at every step; the table's front cell.
    let v = (OWN_KT + DRONE_KT) * FTPS_PER_KT;
    for (look, a) in &looks {
        assert!(look.view_az_deg.min(360.0 - look.view_az_deg) < 1e-9 && look.view_el_deg.abs() < 1e-9, "{look:?}");
        assert!(look.bearing_deg.abs() < 1e-9 && (look.closure_ftps - v).abs() < 1e-9);
        assert_eq!(*a, looks[0].1);
    }
    let a_ft2 = looks[0].1;
    assert!((a_ft2 - 0.120).abs() < 1e-9, "mavic3 front view {a_ft2} ft²");
    let last = looks.last().unwrap().0.range_ft;
    assert!((last - v * (TAU_END_S + 0.5 * DT_S)).abs() < 1e-6);

    // Full model: the drone stays beyond RLIM until well inside 12 s to go.
    let rlim_ft = Hazard::new(config(1.0).hazard).unwrap().rlim_ft(a_ft2);
    eprintln!(
        "mavic3 head-on: A = {a_ft2} ft², RLIM = {rlim_ft:.0} ft = {:.1} s before collision at 120 kt",
        rlim_ft / v
    );
    assert!(rlim_ft < v * TAU_END_S);
    let (closed, sim, hits) = probabilities(&looks, 1.0);
    eprintln!("DLIM 1′ (Andrews): P(12 s) closed form {closed:.6}, simulation {sim:.6} ({hits} of {RUNS} runs)");
    assert_eq!((closed, hits), (0.0, 0), "beyond RLIM λ = 0: no acquisition, in either method");

    // No resolution limit: λ > 0 from R on, so both methods have something to agree on.
    let (closed, sim, hits) = probabilities(&looks, 0.0);
    let sigma = (closed * (1.0 - closed) / RUNS as f64).sqrt();
    eprintln!(
        "DLIM 0 (no cutoff): P(12 s) closed form {closed:.6}, simulation {sim:.6} ({hits} of {RUNS} runs), σ {sigma:.6}, |a − b| = {:.2} σ",
        (closed - sim).abs() / sigma
    );
    assert!(closed > 0.0 && closed < P_MAX, "closed form {closed}");
    assert!(sim < P_MAX, "simulation {sim}");
    assert!((closed - sim).abs() <= 4.0 * sigma, "closed form {closed} vs simulation {sim} (4σ = {})", 4.0 * sigma);
    // Λ by the formula of the module doc, from R (where λ starts) to v·τ.
    let h = Hazard::new(config(0.0).hazard).unwrap();
    let k = h.k_per_ft();
    let g = |r: f64| closed_form::g_per_ft(r, k);
    let lambda = 17000.0 * a_ft2 / v * (g(v * TAU_END_S) - g(h.visual_range_ft()));
    assert!((-(-lambda).exp_m1() - closed).abs() < 1e-12);
}
