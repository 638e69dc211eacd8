//! Per-encounter cost of the pilot model and the metrics (docs/pilot-and-metrics.md, "Speed"). Run:
//! `cargo bench --bench pilot_metrics`.

use seebeseen::metrics::{
    BootstrapConfig, PairedOutcome, RunTracker, TrackSample, WellClearThresholds, bootstrap_ci, risk_ratio,
};
use seebeseen::pilot::{
    AircraftCommand, CommandFormatter, Guidance, OwnState, PilotConfig, PilotInput, PilotKey, PilotModel, PilotParams,
};

fn main() {
    divan::main();
}

/// A 180 s encounter at 1 Hz: corrective alert with a MID band from 60 s to 120 s.
fn pilot_run(cfg: &PilotConfig, id: u64) -> f64 {
    let mut g_alert = Guidance::default();
    for c in &mut g_alert.heading_codes[110..160] {
        *c = 3;
    }
    let g_free = Guidance::default();
    let mut p = PilotModel::new(cfg.clone(), PilotKey { seed: 1, encounter_id: id, aircraft: 0 });
    let mut f = CommandFormatter::new();
    let nominal = AircraftCommand::nominal_script(0.0, 0.0, 0.0);
    let mut acc = 0.0;
    for k in 0..=180u32 {
        let alert = (60..120).contains(&k);
        let own = OwnState { psi_rad: acc, h_ft: 1000.0, dh_ftps: 0.0 };
        let inp = PilotInput {
            t_s: f64::from(k),
            own,
            daa_alert_level: if alert { 2 } else { 0 },
            guidance: if alert { &g_alert } else { &g_free },
            valid: true,
            visual_trigger_s: None,
        };
        let out = p.tick(&inp);
        acc += f.format(cfg, &out, &own, &nominal, 0.0).dpsi_radps;
    }
    acc
}

#[divan::bench]
fn pilot_encounter_stochastic(b: divan::Bencher) {
    let cfg = PilotConfig::new(PilotParams::stochastic());
    let mut id = 0;
    b.bench_local(|| {
        id += 1;
        pilot_run(&cfg, id)
    });
}

#[divan::bench]
fn pilot_encounter_deterministic(b: divan::Bencher) {
    let cfg = PilotConfig::degas_integration_test();
    b.bench_local(|| pilot_run(&cfg, 0));
}

/// 1801 steps of a crossing encounter.
#[divan::bench]
fn run_metrics_1801_steps(b: divan::Bencher) {
    let own: Vec<TrackSample> = (0..1801)
        .map(|n| {
            let t = f64::from(n) * 0.1;
            TrackSample { t_s: t, n_ft: 165.0 * t, h_ft: 1000.0, vn_ftps: 165.0, ..Default::default() }
        })
        .collect();
    let int: Vec<TrackSample> = (0..1801)
        .map(|n| {
            let t = f64::from(n) * 0.1;
            TrackSample {
                t_s: t,
                n_ft: 15_000.0,
                e_ft: 20_000.0 - 120.0 * t,
                h_ft: 1050.0,
                ve_ftps: -120.0,
                ..Default::default()
            }
        })
        .collect();
    b.bench_local(|| {
        let mut r = RunTracker::new(WellClearThresholds::DEFAULT);
        for (o, i) in own.iter().zip(&int) {
            r.step(o, i, false, false);
        }
        r.finish()
    });
}

fn pairs() -> Vec<PairedOutcome> {
    (0..10_000u32)
        .map(|i| PairedOutcome { weight: 1.0 + f64::from(i % 97), mitigated: i % 150 == 0, nominal: i % 17 == 0 })
        .collect()
}

#[divan::bench]
fn risk_ratio_10k(b: divan::Bencher) {
    let p = pairs();
    b.bench_local(|| risk_ratio(&p));
}

#[divan::bench(sample_count = 5)]
fn bootstrap_10k_b1000(b: divan::Bencher) {
    let p = pairs();
    b.bench_local(|| bootstrap_ci(&p, &BootstrapConfig::default()));
}
