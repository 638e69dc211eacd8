//! Pilot model R6.1, deterministic mode, against the DEGAS integration-test oracle
//! (avoidance.md §2.5, §3, §7.3 step 4): recorded 1 Hz guidance and alert flags in,
//! `pilot_commands.csv` and the 10 Hz ManeuverFlag out.

use crate::oracle_csv::Table;
use crate::util::reference;
use seebeseen::pilot::*;

/// Nominal script command of the ownship at t (zero-order hold of `updates` rows).
fn script_command(updates: &[Vec<f64>], t_s: f64) -> AircraftCommand {
    let row = updates.iter().rev().find(|r| r[0] <= t_s).unwrap_or(&updates[0]);
    AircraftCommand::nominal_script(row[1], row[2], row[3])
}

struct Replay {
    commands: Vec<AircraftCommand>,
    outputs: Vec<PilotOutput>,
    decisions: Vec<f64>,
}

/// Runs the pilot + formatter on the recorded inputs at ticks k = 0..=180.
fn replay(dir: &std::path::Path, cfg: &PilotConfig) -> Replay {
    let guidance = Table::read(&dir.join("daa_guidance.csv"));
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let mit = Table::read(&dir.join("mitigated_trajectories.csv"));
    let nom = Table::read(&dir.join("nominal_trajectories.csv"));
    let enc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("encounter.json")).unwrap()).unwrap();
    let updates: Vec<Vec<f64>> = enc["aircraft"][0]["updates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect())
        .collect();
    let avoid = flags.col("mit_avoid_flag");
    let (psi, up, vs) = (mit.col("own_psi_rad"), mit.col("own_up_ft"), mit.col("own_vertical_speed_ftps"));
    let nom_vs = nom.col("own_vertical_speed_ftps");
    let mut pilot = PilotModel::new(cfg.clone(), PilotKey { seed: 0, encounter_id: 8, aircraft: 0 });
    let mut fmt = CommandFormatter::new();
    let mut r = Replay { commands: vec![], outputs: vec![], decisions: vec![] };
    for (k, row) in guidance.rows.iter().enumerate() {
        assert_eq!(row[0], k as f64);
        let g = Guidance::from_flat(&row[1..]).unwrap();
        // The filtered level f_k is seen by the dynamics as AvoidFlag during [k+1, k+2) (§2.4);
        // only f > 0 is recorded. Corrective (2) is used for f > 0: the first decision at
        // 77 + 16 = 93 s shows no warning before it, and after the first decision levels 2 and 3
        // act identically (same update times; the coordination delay no longer applies).
        let n = 10 * k;
        let level = if avoid.get(n + 10).is_some_and(|&a| a == 1.0) { 2 } else { 0 };
        let own = OwnState { psi_rad: psi[n], h_ft: up[n], dh_ftps: vs[n] };
        let before = pilot.decisions();
        let inp = PilotInput {
            t_s: k as f64,
            own,
            daa_alert_level: level,
            guidance: &g,
            valid: true,
            visual_trigger_s: None,
        };
        let out = pilot.tick(&inp);
        if pilot.decisions() > before {
            r.decisions.push(k as f64);
        }
        let cmd = fmt.format(cfg, &out, &own, &script_command(&updates, k as f64), nom_vs[n]);
        r.outputs.push(out);
        r.commands.push(cmd);
    }
    r
}

fn check_against_oracle(cfg: &PilotConfig) {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let r = replay(&dir, cfg);
    // §2.5: decisions at 93 (heading 0 → 20°) and 103 (→ 25°), release at 96.
    assert_eq!(&r.decisions[..2], &[93.0, 103.0]);
    assert_eq!(r.outputs[96].turn.map(|t| t.desired_heading_deg), Some(20.0));
    assert!(!r.outputs[95].maneuver_flag && r.outputs[96].maneuver_flag);
    assert_eq!(r.outputs[106].turn.map(|t| t.desired_heading_deg), Some(25.0));
    let cmds = Table::read(&dir.join("pilot_commands.csv"));
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let man = flags.col("mit_man_flag");
    assert_eq!(cmds.rows.len(), 1801);
    let mut worst = 0.0f64;
    let mut inexact = 0;
    for (n, row) in cmds.rows.iter().enumerate() {
        // Slow→fast rate transition (§1 step 6): step n sees tick n/10 − 1, zeros before 1 s.
        let held = held_tick(n, 10);
        let bus = held.map_or([0.0; 20], |k| r.commands[k].to_bus());
        for (j, (&want, got)) in row[1..].iter().zip(bus).enumerate() {
            let d = (want - got).abs();
            assert!(d <= 1e-15, "step {n} (t = {}) element {}: {got} vs {want}", row[0], j + 1);
            worst = worst.max(d);
            inexact += usize::from(d != 0.0);
        }
        let flag = held.is_some_and(|k| r.outputs[k].maneuver_flag);
        assert_eq!(flag, man[n] == 1.0, "ManeuverFlag at step {n}");
    }
    println!("pilot_commands.csv: 1801 × 20 elements, {inexact} not bit-identical, max |Δ| = {worst:e}");
    assert_eq!(inexact, 0, "commands reproduced bit for bit");
}

#[test]
fn deterministic_pilot_reproduces_degas_commands_and_maneuver_flag() {
    check_against_oracle(&PilotConfig::degas_integration_test());
}

#[test]
fn degas_quirks_do_not_change_the_oracle_run() {
    // None of the §3.9 quirks is exercised by this encounter: both settings give the oracle.
    check_against_oracle(&PilotConfig::degas_integration_test().with_quirks(PilotQuirks::degas()));
}
