//! The study's response delay, measured on designed head-on encounters: "maneuvers commence
//! 10 s after visual acquisition". The effective delay is the time from the acquisition (end of
//! the 0.1 s step whose draw succeeded) to the first step whose dynamics fly the pilot's
//! command (the ManeuverFlag the dynamics see), measured from the 10 Hz records. By default it
//! lies in [10 s, 11 s); `DelayReference::PilotOutput` (the delay counted to the pilot block's
//! trigger, as DEGAS counts its pilot delays) gives [11 s, 12 s). Needs no reference data.

use std::sync::Arc;

use seebeseen::acquisition::{HazardParams, ObserverConfig, Scan};
use seebeseen::daa::Config as DaaConfig;
use seebeseen::dynamics::{AircraftState, ControlScript, ScriptRow};
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::pilot::{PilotConfig, PilotParams, Trigger};
use seebeseen::sim::{
    DelayReference, RunMode, See, SimAircraft, SimConfig, SimEncounter, StepRecord, TrackLoss, TriggerMode,
    VisualSetup, run,
};
use seebeseen::tables::{AreaTable, AzElGrid};

const V_FTPS: f64 = 200.0;
/// R = 3 nmi, in the units of the hazard (international nmi).
const R_FT: f64 = 3.0 * 6076.115486;

fn area(a_ft2: f64) -> Arc<AreaLookup> {
    let g = AzElGrid::default();
    Arc::new(AreaLookup::new(&AreaTable::new(g, g.cells().map(|_| a_ft2).collect()).unwrap(), PoleRows::RowMean))
}

/// Head-on at equal altitude, closing at 400 ft/s, from `r0_ft`; both fly straight.
fn head_on(id: u64, r0_ft: f64) -> SimEncounter {
    let straight =
        ControlScript::new(vec![ScriptRow { t_s: 0.0, dh_ftps: 0.0, dpsi_radps: 0.0, dv_ftps2: 0.0 }]).unwrap();
    let at =
        |n_ft: f64, psi_rad: f64| AircraftState { v_ftps: V_FTPS, n_ft, h_ft: 2000.0, psi_rad, ..Default::default() };
    SimEncounter {
        id,
        run_time_s: 100.0,
        aircraft: [
            SimAircraft { initial: at(0.0, 0.0), script: straight.clone() },
            SimAircraft { initial: at(r0_ft, std::f64::consts::PI), script: straight },
        ],
    }
}

/// The ownship sees with a certain hazard (β huge): it acquires in the first step whose midpoint
/// is within R.
fn config(reference: DelayReference) -> SimConfig {
    let observer = ObserverConfig {
        hazard: HazardParams { beta_per_sr_s: 1e12, visual_range_nmi: 3.0, ..Default::default() },
        scan: Scan::None,
        ..ObserverConfig::default()
    };
    let mut cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
    cfg.pilot = PilotConfig::new(PilotParams::deterministic(true)).with_trigger(Trigger::Visual);
    cfg.trigger = TriggerMode::Visual;
    cfg.see = See::Own;
    cfg.response_delay_s = 10.0;
    cfg.delay_reference = reference;
    cfg.track_loss = TrackLoss::HoldLastManeuver;
    cfg.visual = [
        Some(VisualSetup { observer: observer.clone(), target_area: area(300.0) }),
        Some(VisualSetup { observer, target_area: area(300.0) }),
    ];
    cfg
}

/// (t_acq, effective delay) of one run: acquisition → first step flown with the pilot command,
/// checked against the nominal run (the state first differs at that step, not before).
fn measured(cfg: &SimConfig, enc: &SimEncounter) -> (f64, f64) {
    let mut records: Vec<StepRecord> = Vec::new();
    let summary = run(cfg, enc, RunMode::Mitigated, |r: &StepRecord| records.push(*r)).unwrap();
    let mut nominal: Vec<StepRecord> = Vec::new();
    run(cfg, enc, RunMode::Nominal, |r: &StepRecord| nominal.push(*r)).unwrap();
    let t_acq = summary.acquisitions[0].first().expect("the ownship acquires").t_s;
    let first = records.iter().position(|r| r.aircraft[0].maneuver_flag).expect("the ownship maneuvers");
    let differs = records.iter().zip(&nominal).position(|(m, n)| m.aircraft[0].state != n.aircraft[0].state);
    assert_eq!(differs, Some(first), "the dynamics change exactly where the flag is first seen");
    (t_acq, records[first].t_s - t_acq)
}

#[test]
fn maneuvers_commence_within_a_tick_after_the_stated_delay() {
    // Twenty start ranges: the acquisition falls at every tenth of a second between ticks.
    for (reference, lo, hi) in [(DelayReference::Maneuver, 10.0, 11.0), (DelayReference::PilotOutput, 11.0, 12.0)] {
        let cfg = config(reference);
        let mut phases = std::collections::BTreeSet::new();
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0u32..20 {
            let r0_ft = R_FT + 2.0 * V_FTPS * (20.0 + 0.05 * f64::from(k));
            let (t_acq, delay) = measured(&cfg, &head_on(k.into(), r0_ft));
            println!("{reference:?}: start {r0_ft:.0} ft, acquired at {t_acq:.1} s, maneuver after {delay:.2} s");
            assert!(delay >= lo - 1e-9 && delay < hi - 1e-9, "{reference:?}: {delay} s after acquisition at {t_acq} s");
            phases.insert(((t_acq * 10.0).round() as i64).rem_euclid(10));
            (min, max) = (min.min(delay), max.max(delay));
        }
        println!("{reference:?}: effective delay {min:.2}–{max:.2} s over {} acquisition phases", phases.len());
        assert_eq!(phases.len(), 10, "every phase of the acquisition within a second is tried");
        // The whole interval is used: a tick later the delay wraps from hi − 0.1 back to lo.
        assert!((min - lo).abs() < 1e-6 && (max - (hi - 0.1)).abs() < 1e-6, "{min} … {max}");
    }
}
