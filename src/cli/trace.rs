//! `seebeseen trace`: the 10 Hz trajectories of one encounter, nominal and mitigated, with the
//! acquisition and maneuver state of both aircraft (docs/simulation.md, "CLI: `seebeseen trace`").
//! Writes `DIR/trace.csv` and `DIR/trace.png` (plan view and altitude vs time) atomically.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, bail};
use seebeseen::io::atomic_write;
use seebeseen::math::wrap_deg_360;
use seebeseen::sim::{RunMode, StepRecord, run};

use super::scenario::{Scenario, build_config, load_encounters};

/// Arguments of `seebeseen trace`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scenario (the flags of `seebeseen run`).
    #[command(flatten)]
    scenario: Scenario,
    /// Encounter id to trace.
    #[arg(long, value_name = "N")]
    id: u64,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// Columns of `trace.csv` (docs/simulation.md, "CLI: `seebeseen trace`").
pub const TRACE_COLUMNS: &str = "run,t_s,own_n_ft,own_e_ft,own_h_ft,own_psi_deg,int_n_ft,int_e_ft,int_h_ft,int_psi_deg,\
range_ft,own_in_view,int_in_view,own_acquired,int_acquired,own_maneuvering,int_maneuvering,own_alerting,int_alerting";

fn row(out: &mut String, run: &str, r: &StepRecord) {
    let [o, i] = &r.aircraft;
    let (dn, de, dh) = (i.state.n_ft - o.state.n_ft, i.state.e_ft - o.state.e_ft, i.state.h_ft - o.state.h_ft);
    let range_ft = (dn * dn + de * de + dh * dh).sqrt();
    let b = |x: bool| u8::from(x);
    let obs = |a: &seebeseen::sim::AircraftStep| a.observer.unwrap_or_default();
    let _ = writeln!(
        out,
        "{run},{:.1},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        r.t_s,
        o.state.n_ft,
        o.state.e_ft,
        o.state.h_ft,
        wrap_deg_360(o.state.psi_rad.to_degrees()),
        i.state.n_ft,
        i.state.e_ft,
        i.state.h_ft,
        wrap_deg_360(i.state.psi_rad.to_degrees()),
        range_ft,
        b(obs(o).in_view),
        b(obs(i).in_view),
        b(obs(o).tracking),
        b(obs(i).tracking),
        b(o.maneuver_flag),
        b(i.maneuver_flag),
        b(o.avoid_flag),
        b(i.avoid_flag),
    );
}

/// Runs `seebeseen trace`.
pub fn run_trace(args: Args) -> anyhow::Result<()> {
    let path = &args.scenario.encounters;
    let (encs, classes) = load_encounters(path)?;
    let Some(enc) = encs.iter().find(|e| e.encounter.id == args.id) else {
        let (lo, hi) = encs.iter().fold((u64::MAX, 0), |(lo, hi), e| (lo.min(e.encounter.id), hi.max(e.encounter.id)));
        bail!(
            "{}: no encounter with id {} (the file has {} encounters with ids {lo}..={hi})",
            path.display(),
            args.id,
            encs.len()
        );
    };
    let built = build_config(&args.scenario, &classes)?;
    let mut csv = String::from(TRACE_COLUMNS);
    csv.push('\n');
    for (name, mode) in [("nominal", RunMode::Nominal), ("mitigated", RunMode::Mitigated)] {
        run(&built.cfg, &enc.encounter, mode, |r| row(&mut csv, name, r))
            .with_context(|| format!("encounter {} ({name} run)", args.id))?;
    }
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let file = args.out.join("trace.csv");
    atomic_write(&file, csv.as_bytes())?;
    let png = args.out.join("trace.png");
    seebeseen::report::trace_plot::write(&file, &png).with_context(|| format!("plotting {}", png.display()))?;
    eprintln!(
        "seebeseen: encounter {} ({} vs {}, DAIDALUS {}) → {}, {}",
        args.id,
        built.own_type,
        built.int_type,
        built.daa_label,
        file.display(),
        png.display()
    );
    Ok(())
}
