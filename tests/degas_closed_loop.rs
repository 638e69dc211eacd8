//! The DEGAS closed-loop integration run (avoidance.md §2.5, §7.3 step 4): our dynamics + DAIDALUS
//! (noncoop configuration) + alert filter + deterministic pilot + formatter, perfect surveillance,
//! `daa-alert` trigger, ownship equipped, intruder unequipped, against
//! `degas-oracles/integration-test/`.

use std::sync::Arc;

use crate::oracle_csv::Table;
use crate::util::reference;
use seebeseen::daa::conf_file;
use seebeseen::encounter::read_scripted;
use seebeseen::metrics::{RunOutcome, RunTracker, WellClearThresholds};
use seebeseen::sim::{RunMode, SimConfig, SimEncounter, StepRecord, run};
use seebeseen::sweep::track_sample as sample;

fn fly(mode: RunMode) -> Option<(Vec<StepRecord>, RunOutcome)> {
    let dir = reference::dir()?;
    let daa = conf_file::read(&dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf")).unwrap();
    let enc = read_scripted(&dir.join("degas-oracles/integration-test/encounter.json")).unwrap();
    let enc = SimEncounter::from_scripted(&enc[0]).unwrap();
    let cfg = SimConfig::degas_integration_test(Arc::new(daa));
    let mut recs = Vec::new();
    let mut tracker = RunTracker::new(WellClearThresholds::NONCOOP);
    let summary = run(&cfg, &enc, mode, |r| {
        tracker.step(&sample(r, 0), &sample(r, 1), r.aircraft[0].avoid_flag, r.aircraft[0].maneuver_flag);
        recs.push(*r);
    })
    .unwrap();
    assert_eq!(summary.steps, 1801);
    assert!(!summary.stopped_early);
    Some((recs, tracker.finish()))
}

#[test]
fn closed_loop_reproduces_the_degas_integration_run() {
    let Some((recs, out)) = fly(RunMode::Mitigated) else { return };
    let dir = reference::path("degas-oracles/integration-test").unwrap();
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let traj = Table::read(&dir.join("mitigated_trajectories.csv"));
    let (man, avoid) = (flags.col("mit_man_flag"), flags.col("mit_avoid_flag"));
    let mut flag_mismatch = 0;
    for (n, r) in recs.iter().enumerate() {
        flag_mismatch += usize::from(r.aircraft[0].maneuver_flag != (man[n] == 1.0));
        flag_mismatch += usize::from(r.aircraft[0].avoid_flag != (avoid[n] == 1.0));
    }
    let mut worst = [0.0f64; 2];
    for (i, p) in ["own", "int"].iter().enumerate() {
        let (nn, ee, hh) =
            (traj.col(&format!("{p}_north_ft")), traj.col(&format!("{p}_east_ft")), traj.col(&format!("{p}_up_ft")));
        for (n, r) in recs.iter().enumerate() {
            let s = &r.aircraft[i].state;
            let d = (s.n_ft - nn[n]).abs().max((s.e_ft - ee[n]).abs()).max((s.h_ft - hh[n]).abs());
            worst[i] = worst[i].max(d);
        }
    }
    let c = &out.common;
    println!(
        "closed loop: tFirstAlert {:?} tManeuver {:?} HMD {} VMD {} TCA {} flag mismatches {flag_mismatch} \
         max |Δpos| own {:e} ft int {:e} ft",
        out.alerts.t_first_alert_s, out.alerts.t_maneuver_s, c.hmd_ft, c.vmd_ft, c.tca_s, worst[0], worst[1]
    );
    assert_eq!(flag_mismatch, 0, "ManeuverFlag and AvoidFlag at 10 Hz");
    assert_eq!(out.alerts.t_first_alert_s, Some(78.0));
    assert_eq!(out.alerts.t_maneuver_s, Some(97.0));
    assert_eq!(out.alerts.num_alerts, 1);
    assert!(worst[0] <= 0.01 && worst[1] <= 0.01, "tracks within 0.01 ft: {worst:?}");
    assert!(!c.nmac);
    assert!((c.hmd_ft - 3571.3988336669745).abs() < 1e-3, "HMD {}", c.hmd_ft);
    assert!((c.vmd_ft - 11.205574669240036).abs() < 1e-3, "VMD {}", c.vmd_ft);
    assert!((c.tca_s - 142.4).abs() < 1e-9, "TCA {}", c.tca_s);
    assert!((c.min_slant_ft - 3571.4164128565985).abs() < 1e-3);
    assert!(out.well_clear.t_wcv_s.is_none(), "no noncoop WCV in the mitigated run");
}

#[test]
fn nominal_run_reproduces_the_degas_nominal_outcome() {
    let Some((recs, out)) = fly(RunMode::Nominal) else { return };
    let dir = reference::path("degas-oracles/integration-test").unwrap();
    let traj = Table::read(&dir.join("nominal_trajectories.csv"));
    let mut worst = 0.0f64;
    for (i, p) in ["own", "int"].iter().enumerate() {
        let nn = traj.col(&format!("{p}_north_ft"));
        let ee = traj.col(&format!("{p}_east_ft"));
        for (n, r) in recs.iter().enumerate() {
            let s = &r.aircraft[i].state;
            worst = worst.max((s.n_ft - nn[n]).abs()).max((s.e_ft - ee[n]).abs());
        }
    }
    let c = &out.common;
    println!("nominal: HMD {} VMD {} TCA {} max |Δpos| {worst:e} ft", c.hmd_ft, c.vmd_ft, c.tca_s);
    assert!(worst < 1e-9);
    assert!((c.hmd_ft - 684.544092690859).abs() < 1e-6);
    assert!((c.vmd_ft - 11.205574669240036).abs() < 1e-6);
    assert!((c.tca_s - 150.1).abs() < 1e-9);
    assert!(!out.alerts.maneuver);
}
