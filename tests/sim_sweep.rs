//! Closed-loop sweeps (docs/simulation.md, "Sweeps"): a see-nothing run equals the nominal run
//! exactly, results do not depend on the thread count, failures are recorded with id and reason,
//! and the visual trigger respects the response delay. Inputs: the 100 DEGAS unit-test encounters,
//! a synthetic 150 ft² area table, the study's pilot (stochastic, `visual` trigger), both aircraft
//! seeing.

use std::sync::Arc;

use crate::util::reference;
use seebeseen::acquisition::ObserverConfig;
use seebeseen::daa::conf_file;
use seebeseen::dynamics::ControlScript;
use seebeseen::encounter::read_scripted;
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::metrics::WellClearThresholds;
use seebeseen::pilot::{PilotConfig, PilotParams, Trigger};
use seebeseen::sim::{RunMode, See, SimAircraft, SimConfig, SimEncounter, TriggerMode, VisualSetup, run};
use seebeseen::sweep::{WeightedEncounter, run_all};
use seebeseen::tables::{AreaTable, AzElGrid};

fn visual_config(dir: &std::path::Path, see: See) -> SimConfig {
    let daa = conf_file::read(&dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf")).unwrap();
    let g = AzElGrid::default();
    let table = AreaTable::new(g, g.cells().map(|_| 150.0).collect()).unwrap();
    let area = Arc::new(AreaLookup::new(&table, PoleRows::RowMean));
    let v = VisualSetup { observer: ObserverConfig::default(), target_area: area };
    let mut cfg = SimConfig::degas_integration_test(Arc::new(daa));
    cfg.pilot = PilotConfig::new(PilotParams::stochastic()).with_trigger(Trigger::Visual);
    cfg.trigger = TriggerMode::Visual;
    cfg.see = see;
    cfg.visual = [Some(v.clone()), Some(v)];
    cfg.seed = 7;
    cfg
}

fn unit_test_encounters(dir: &std::path::Path, n: usize) -> Vec<WeightedEncounter> {
    let list = read_scripted(&dir.join("degas-oracles/unit-test-encounters/encounters.json")).unwrap();
    list.iter()
        .take(n)
        .map(|e| WeightedEncounter { encounter: SimEncounter::from_scripted(e).unwrap(), weight: 1.0 + e.id as f64 })
        .collect()
}

#[test]
fn see_nothing_run_equals_the_nominal_run_exactly() {
    let Some(dir) = reference::dir() else { return };
    let cfg = visual_config(&dir, See::None);
    for e in unit_test_encounters(&dir, 25) {
        let (mut nom, mut mit) = (Vec::new(), Vec::new());
        let sn = run(&cfg, &e.encounter, RunMode::Nominal, |r| nom.push(*r)).unwrap();
        let sm = run(&cfg, &e.encounter, RunMode::Mitigated, |r| mit.push(*r)).unwrap();
        assert_eq!(nom.len(), sn.steps);
        assert_eq!(nom, mit, "encounter {}", e.encounter.id);
        assert_eq!(sn, sm);
    }
}

#[test]
fn sweep_is_independent_of_the_thread_count_and_respects_the_delay() {
    let Some(dir) = reference::dir() else { return };
    let cfg = visual_config(&dir, See::Both);
    let encs = unit_test_encounters(&dir, 40);
    let th = WellClearThresholds::DEFAULT;
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let one = pool(1).install(|| run_all(&cfg, &encs, th, || {}));
    let two = pool(2).install(|| run_all(&cfg, &encs, th, || {}));
    assert_eq!(one, two);
    assert!(one.failures.is_empty(), "{:?}", one.failures);
    assert_eq!(one.outcomes.len(), 40);
    let mut maneuvers = 0;
    for o in &one.outcomes {
        assert!(!o.nominal.outcome.alerts.maneuver);
        for i in 0..2 {
            let a = &o.mitigated.acquisition[i];
            if let Some(tm) = a.t_first_maneuver_s {
                maneuvers += 1;
                let ta = a.t_acquisitions_s[0];
                // Trigger at the first tick ≥ t_acq + 10 s − 1 s; the dynamics see it 1 s later,
                // within [10, 11) s of the acquisition (sim::DelayReference::Maneuver).
                assert!(tm >= ta + 10.0 - 1e-9, "encounter {} aircraft {i}: {tm} vs {ta}", o.id);
                assert!(tm < ta + 11.0 - 1e-9 && tm <= (ta + 9.0).ceil() + 1.0 + 1e-9);
            }
        }
    }
    println!("40 unit-test encounters, visual trigger, both seeing: {maneuvers} maneuvering aircraft");
    assert!(maneuvers > 0, "the test must exercise maneuvers");
}

#[test]
fn non_finite_encounters_are_recorded_failures() {
    let Some(dir) = reference::dir() else { return };
    let cfg = visual_config(&dir, See::Both);
    let mut encs = unit_test_encounters(&dir, 2);
    let mut bad = encs[0].encounter.aircraft[1].initial;
    bad.v_ftps = f64::NAN;
    encs[1].encounter.id = 99;
    encs[1].encounter.aircraft[1] = SimAircraft { initial: bad, script: ControlScript::level() };
    let r = run_all(&cfg, &encs, WellClearThresholds::DEFAULT, || {});
    assert_eq!(r.outcomes.len(), 1);
    assert_eq!(r.failures.len(), 1);
    assert_eq!(r.failures[0].id, 99);
    assert!(r.failures[0].reason.contains("non-finite v_ftps"), "{}", r.failures[0].reason);
}
