//! Nominal sharing (docs/simulation.md, "Nominal sharing"): `run_mitigated` / `nominal_result` on
//! one shared `NominalRun` equal the runs flown from scratch, field by field (`RunResult` derives
//! `PartialEq`: outcome, both acquisition outcomes, summary with the acquisition events), over 60
//! built-in synthetic encounters × 8 configurations that vary R, β, scan, FOV, delay, `see`, pilot
//! mode, trigger and the target area. One nominal run per encounter serves them all. Needs no
//! reference data.

use std::path::Path;
use std::sync::Arc;

use seebeseen::acquisition::{FieldOfView, HazardParams, ObserverConfig, PostAcquisition, Scan};
use seebeseen::daa::Config as DaaConfig;
use seebeseen::encounter::EncounterConfig;
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::metrics::WellClearThresholds;
use seebeseen::pilot::{PilotConfig, PilotParams, Trigger};
use seebeseen::sim::{
    RunMode, RunPlan, See, SimConfig, SimEncounter, StepRecord, TrackLoss, TriggerMode, VisualSetup, run_planned,
};
use seebeseen::sweep::{
    WeightedEncounter, nominal_result, run_encounter, run_encounter_unshared, run_metrics, run_mitigated, run_nominal,
};
use seebeseen::tables::{AreaTable, AzElGrid};

fn synthetic(n: u64) -> Vec<SimEncounter> {
    let g = EncounterConfig::builtin_synthetic().resolve(Path::new("builtin"), &[], None).unwrap();
    let (records, _) = g.generate(11, 1..=n, &|| {}).unwrap();
    records.iter().map(|r| SimEncounter::from_record(r).unwrap()).collect()
}

fn area(a_ft2: f64) -> Arc<AreaLookup> {
    let g = AzElGrid::default();
    Arc::new(AreaLookup::new(&AreaTable::new(g, g.cells().map(|_| a_ft2).collect()).unwrap(), PoleRows::RowMean))
}

struct Variant {
    r_nmi: f64,
    beta: f64,
    scan: &'static str,
    fov: FieldOfView,
    delay_s: f64,
    see: See,
    stochastic: bool,
    a_ft2: f64,
    in_fov_only: bool,
}

fn config(daa: &Arc<DaaConfig>, v: &Variant) -> SimConfig {
    let observer = ObserverConfig {
        hazard: HazardParams { beta_per_sr_s: v.beta, visual_range_nmi: v.r_nmi, ..Default::default() },
        fov: v.fov,
        scan: Scan::from_names(v.scan, "expected", 2.0).unwrap(),
        post: if v.in_fov_only { PostAcquisition::TrackWhileInFov } else { PostAcquisition::Latch },
        ..ObserverConfig::default()
    };
    let mut cfg = SimConfig::degas_integration_test(daa.clone());
    let params = if v.stochastic { PilotParams::stochastic() } else { PilotParams::deterministic(true) };
    cfg.pilot = PilotConfig::new(params).with_trigger(Trigger::Visual);
    cfg.trigger = TriggerMode::Visual;
    cfg.see = v.see;
    cfg.response_delay_s = v.delay_s;
    cfg.track_loss = TrackLoss::HoldLastManeuver;
    cfg.seed = 5;
    cfg.visual = [
        Some(VisualSetup { observer: observer.clone(), target_area: area(v.a_ft2) }),
        Some(VisualSetup { observer, target_area: area(v.a_ft2 * 0.7) }),
    ];
    cfg
}

#[test]
fn run_mitigated_on_a_shared_nominal_equals_flying_from_scratch() {
    let daa = Arc::new(DaaConfig::builtin_noncoop());
    let encs = synthetic(60);
    let study = FieldOfView::default();
    let narrow = FieldOfView { left_deg: 60.0, right_deg: 60.0, up_deg: 10.0, down_deg: 10.0 };
    let v = |r_nmi, beta, scan, fov, delay_s, see, stochastic, a_ft2, in_fov_only| Variant {
        r_nmi,
        beta,
        scan,
        fov,
        delay_s,
        see,
        stochastic,
        a_ft2,
        in_fov_only,
    };
    let variants = [
        v(3.0, 8500.0, "weighted", study, 10.0, See::Both, true, 150.0, false),
        v(10.0, 30000.0, "none", study, 10.0, See::Both, true, 400.0, false),
        v(3.0, 8500.0, "uniform", narrow, 4.0, See::Own, true, 150.0, true),
        v(20.0, 17000.0, "none", study, 0.0, See::Int, false, 250.0, false),
        v(5.0, 50000.0, "weighted", study, 10.0, See::Both, false, 800.0, true),
        v(1.0, 2000.0, "none", narrow, 10.0, See::Both, true, 60.0, false),
        v(8.0, 20000.0, "weighted", study, 2.0, See::None, true, 300.0, false),
    ];
    let mut cfgs: Vec<SimConfig> = variants.iter().map(|x| config(&daa, x)).collect();
    // The DEGAS reference setting too (daa-alert trigger, deterministic pilot, ownship only).
    let mut degas = SimConfig::degas_integration_test(daa.clone());
    degas.visual = cfgs[0].visual.clone();
    cfgs.push(degas);
    let th = WellClearThresholds::DEFAULT;
    let (mut maneuvering, mut quiet) = (0, 0);
    for e in &encs {
        let nom = run_nominal(&cfgs[0], e, th).unwrap();
        let scratch_nominal = run_metrics(&cfgs[0], e, RunMode::Nominal, th).unwrap();
        assert_eq!(nom.outcome, scratch_nominal.outcome, "encounter {}", e.id);
        for (c, cfg) in cfgs.iter().enumerate() {
            let want_nom = run_metrics(cfg, e, RunMode::Nominal, th).unwrap();
            let want_mit = run_metrics(cfg, e, RunMode::Mitigated, th).unwrap();
            assert_eq!(nominal_result(cfg, e, &nom, th).unwrap(), want_nom, "encounter {} config {c}", e.id);
            assert_eq!(run_mitigated(cfg, e, &nom, th).unwrap(), want_mit, "encounter {} config {c}", e.id);
            if want_mit.outcome.alerts.maneuver || want_mit.acquisition.iter().any(|a| a.t_first_maneuver_s.is_some()) {
                maneuvering += 1;
            } else {
                quiet += 1;
            }
        }
    }
    println!(
        "{} encounters × {} configurations: {maneuvering} runs with maneuvers, {quiet} without",
        encs.len(),
        cfgs.len()
    );
    assert!(maneuvering > 50 && quiet > 50, "both paths must be exercised: {maneuvering} / {quiet}");
    // run_encounter (shared track, nominal derived when nobody maneuvers, else replayed on
    // the track) equals the unshared reference.
    for e in &encs {
        let w = WeightedEncounter { encounter: e.clone(), weight: 2.5 };
        for (c, cfg) in cfgs.iter().enumerate() {
            let (got, want) = (run_encounter(cfg, &w, th).unwrap(), run_encounter_unshared(cfg, &w, th).unwrap());
            assert_eq!(got, want, "encounter {} config {c}", e.id);
        }
    }
}

#[test]
fn a_nominal_run_of_another_encounter_or_configuration_is_rejected() {
    let daa = Arc::new(DaaConfig::builtin_noncoop());
    let encs = synthetic(2);
    let cfg = SimConfig::degas_integration_test(daa);
    let th = WellClearThresholds::DEFAULT;
    let nom = run_nominal(&cfg, &encs[0], th).unwrap();
    let e = run_mitigated(&cfg, &encs[1], &nom, th).unwrap_err();
    assert!(e.to_string().contains("nominal track of encounter 1 used for encounter 2"), "{e}");
    let mut other = cfg.clone();
    let mut d = (*cfg.daa).clone();
    d.turn_rate *= 2.0;
    other.daa = Arc::new(d);
    let e = run_mitigated(&other, &encs[0], &nom, th).unwrap_err();
    assert!(e.to_string().contains("other dynamics or DAIDALUS parameters"), "{e}");
}

#[test]
fn run_on_track_gives_the_same_10hz_records() {
    let daa = Arc::new(DaaConfig::builtin_noncoop());
    let encs = synthetic(15);
    let study = FieldOfView::default();
    let cfg = config(
        &daa,
        &Variant {
            r_nmi: 10.0,
            beta: 30000.0,
            scan: "none",
            fov: study,
            delay_s: 5.0,
            see: See::Both,
            stochastic: true,
            a_ft2: 400.0,
            in_fov_only: true,
        },
    );
    for e in &encs {
        let track = seebeseen::sim::NominalTrack::fly(&cfg, e).unwrap();
        for mode in [RunMode::Nominal, RunMode::Mitigated] {
            let (mut want, mut got) = (Vec::new(), Vec::new());
            let sw = seebeseen::sim::run(&cfg, e, mode, |r| want.push(*r)).unwrap();
            let sg = run_planned(&cfg, e, mode, RunPlan::OnTrack(&track), &mut |r: &StepRecord| got.push(*r)).unwrap();
            assert_eq!(sw, sg, "encounter {} {mode:?}", e.id);
            assert_eq!(want, got, "encounter {} {mode:?}", e.id);
        }
    }
}

#[test]
fn alerted_search_switches_beta_at_the_first_daidalus_alert() {
    let daa = Arc::new(DaaConfig::builtin_noncoop());
    let encs = synthetic(40);
    let v = Variant {
        r_nmi: 10.0,
        beta: 0.0,
        scan: "none",
        fov: FieldOfView::default(),
        delay_s: 10.0,
        see: See::Own,
        stochastic: true,
        a_ft2: 400.0,
        in_fov_only: false,
    };
    let mut cfg = config(&daa, &v);
    for s in cfg.visual.iter_mut().flatten() {
        s.observer.hazard.beta_alerted_per_sr_s = Some(40000.0);
    }
    let th = WellClearThresholds::DEFAULT;
    // Off (the default): β = 0, nobody ever acquires.
    assert!(!cfg.alerted_search);
    for e in &encs {
        let r = run_metrics(&cfg, e, RunMode::Mitigated, th).unwrap();
        assert!(!r.acquisition[0].acquired && !r.acquisition[1].acquired);
    }
    cfg.alerted_search = true;
    let mut acquired = 0;
    for e in &encs {
        let r = run_metrics(&cfg, e, RunMode::Mitigated, th).unwrap();
        assert!(!r.acquisition[1].acquired, "the unequipped intruder is never alerted");
        if let Some(&t_acq) = r.acquisition[0].t_acquisitions_s.first() {
            acquired += 1;
            // Alert at tick k (recorded AvoidFlag from k + 1 s); β switches from the next step.
            let t_alert = r.outcome.alerts.t_first_alert_s.expect("an alert precedes the acquisition");
            assert!(t_acq >= t_alert - 0.9 - 1e-9, "encounter {}: acquired {t_acq} s, alert {t_alert} s", e.id);
        }
        let w = WeightedEncounter { encounter: e.clone(), weight: 1.0 };
        assert_eq!(run_encounter(&cfg, &w, th).unwrap(), run_encounter_unshared(&cfg, &w, th).unwrap());
    }
    println!("alerted search: {acquired} of {} ownship pilots acquired after an alert", encs.len());
    assert!(acquired > 0);
}
