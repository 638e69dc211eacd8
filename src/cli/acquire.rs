//! `seebeseen acquire`: P(visual acquisition) on a straight, constant-speed head-on approach,
//! by exact hazard integration (closed form with E₁, spec `visual-acquisition.md` §1.5).

use std::io::Write as _;
use std::path::PathBuf;

use anyhow::{Context, bail};
use seebeseen::acquisition::closed_form::head_on_hazard;
use seebeseen::acquisition::{Hazard, HazardParams, limits};
use seebeseen::io::AtomicFile;
use seebeseen::tables::AirframeLibrary;
use seebeseen::units::visual::{FT_PER_NMI, FTPS_PER_KT};

use super::scenario::AreaSourceArg;

/// Searching pilots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Pilots {
    /// One pilot searching: β_eff = β.
    Left,
    /// Both seats searching (PL = PR = 1): β_eff = 2β. A head-on target is in both FOVs.
    Both,
}

/// Arguments of `seebeseen acquire`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Target projected area A, ft² (> 0). Alternative to --target.
    #[arg(long, value_name = "A", required_unless_present = "target", conflicts_with = "target")]
    area_ft2: Option<f64>,
    /// Target type (ICAO designator, e.g. c172): uses its head-on table value A(0°, 0°).
    #[arg(long, value_name = "TYPE")]
    target: Option<String>,
    /// Area tables for --target: a directory of DEGAS-format <icao>.csv files, one such file,
    /// or an areas.bin pack; default: the built-in --area-source.
    #[arg(long, value_name = "DIR", requires = "target")]
    area_tables: Option<PathBuf>,
    /// Built-in area tables for --target: seebeseen (ours) or degas (the DEGAS tables).
    #[arg(long, value_enum, default_value_t = AreaSourceArg::Seebeseen, conflicts_with = "area_tables")]
    area_source: AreaSourceArg,
    /// Closing speed v, kt (> 0).
    #[arg(long, value_name = "V")]
    closing_kt: f64,
    /// Time to collision τ at which P is evaluated, s (> 0): range v·τ.
    #[arg(long, value_name = "T")]
    tau_s: f64,
    /// Meteorological visual range R, nmi (> 0; `inf` = no attenuation and no R cap).
    #[arg(long, value_name = "R", default_value_t = limits::DEFAULT_VISUAL_RANGE_NMI)]
    visual_range_nmi: f64,
    /// Search effectiveness β per pilot, sr⁻¹·s⁻¹ (finite, ≥ 0).
    #[arg(long, visible_alias = "beta", value_name = "B", default_value_t = limits::DEFAULT_BETA_PER_SR_S)]
    beta_per_sr_s: f64,
    /// Resolution limit DLIM, arc-minutes (≥ 0; 0 = no resolution cutoff).
    #[arg(long, value_name = "D", default_value_t = limits::DEFAULT_DLIM_ARCMIN)]
    dlim_arcmin: f64,
    /// Initial range, nmi (> 0). Default: beyond RLIM (the hazard is 0 there).
    #[arg(long, value_name = "S")]
    start_nmi: Option<f64>,
    /// Searching pilots.
    #[arg(long, value_enum, default_value_t = Pilots::Left)]
    pilots: Pilots,
    /// Write P versus time to go to this file: `.csv` (columns tau_s,range_ft,cumulative_hazard,p_acq)
    /// or `.png` (a plot, 1000 × 600 px).
    #[arg(long, value_name = "FILE.csv|FILE.png")]
    curve: Option<PathBuf>,
}

fn positive(name: &str, v: f64) -> anyhow::Result<f64> {
    if v.is_finite() && v > 0.0 { Ok(v) } else { bail!("--{name} {v}: expected a finite number > 0") }
}

/// Runs `seebeseen acquire`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let a_ft2 = match (&args.target, args.area_ft2) {
        (Some(name), _) => {
            let lib = match &args.area_tables {
                Some(path) => AirframeLibrary::from_path(path)?,
                None => args.area_source.library()?,
            };
            let table = lib.get(name)?;
            for w in lib.warnings().iter().filter(|w| w.icao.eq_ignore_ascii_case(name)) {
                eprintln!("seebeseen: warning: {w}");
            }
            let g = table.grid();
            table.at(0, g.n_el() / 2)
        }
        (None, Some(a)) => positive("area-ft2", a)?,
        (None, None) => bail!("give --area-ft2 A or --target TYPE"),
    };
    let v_ftps = positive("closing-kt", args.closing_kt)? * FTPS_PER_KT;
    let tau_s = positive("tau-s", args.tau_s)?;
    let start_ft = match args.start_nmi {
        Some(s) => positive("start-nmi", s)? * FT_PER_NMI,
        None => f64::INFINITY,
    };
    let hazard = Hazard::new(HazardParams {
        beta_per_sr_s: args.beta_per_sr_s,
        visual_range_nmi: args.visual_range_nmi,
        dlim_arcmin: args.dlim_arcmin,
        ..HazardParams::default()
    })
    .context("invalid acquisition parameters")?;
    let beta_eff = args.beta_per_sr_s * if args.pilots == Pilots::Both { 2.0 } else { 1.0 };
    let rlim_ft = hazard.rlim_ft(a_ft2);
    let r_start = start_ft.min(rlim_ft);
    let lambda_at = |tau: f64| head_on_hazard(&hazard, beta_eff, a_ft2, v_ftps, start_ft, v_ftps * tau);
    let lam = lambda_at(tau_s);
    let p = -(-lam).exp_m1();
    if let Some(path) = &args.curve {
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("csv") => write_curve(path, r_start, v_ftps, tau_s, &lambda_at),
            Some("png") => {
                let title = format!(
                    "P(acquisition), head-on: A = {a_ft2:.1} ft², {:.0} kt, R = {} nmi, β = {} sr⁻¹ s⁻¹",
                    args.closing_kt, args.visual_range_nmi, beta_eff
                );
                write_curve_png(path, &title, r_start, v_ftps, tau_s, &lambda_at)
            }
            _ => bail!("--curve {}: expected a file name ending in .csv or .png", path.display()),
        }
        .with_context(|| format!("writing {}", path.display()))?;
    }
    let mut out = std::io::stdout().lock();
    writeln!(out, "a_ft2 {a_ft2:.3}")?;
    writeln!(out, "rlim_ft {rlim_ft:.1} ({:.4} nmi)", rlim_ft / FT_PER_NMI)?;
    writeln!(out, "start_range_ft {r_start:.1}")?;
    writeln!(out, "end_range_ft {:.1} ({:.4} nmi)", v_ftps * tau_s, v_ftps * tau_s / FT_PER_NMI)?;
    writeln!(out, "cumulative_hazard {lam:.6}")?;
    writeln!(out, "p_acq {p:.6}")?;
    Ok(())
}

/// Where the curves start: the time to go at the start range, or 10·τ when it is unbounded, s.
fn curve_start_tau_s(r_start_ft: f64, v_ftps: f64, tau_s: f64) -> f64 {
    if r_start_ft.is_finite() { (r_start_ft / v_ftps).max(tau_s) } else { 10.0 * tau_s }
}

/// The curve of [`write_curve`] as a PNG plot (P vs time to go τ).
fn write_curve_png(
    path: &std::path::Path,
    title: &str,
    r_start_ft: f64,
    v_ftps: f64,
    tau_s: f64,
    lambda_at: &dyn Fn(f64) -> f64,
) -> anyhow::Result<()> {
    use seebeseen::report::plot::{Chart, Figure, LegendCorner, XyChart, XySeries, write_png};
    let tau_start = curve_start_tau_s(r_start_ft, v_ftps, tau_s);
    let points: Vec<(f64, f64)> = (0..=500)
        .map(|k| {
            let tau = tau_s + (tau_start - tau_s) * f64::from(k) / 500.0;
            (tau, -(-lambda_at(tau)).exp_m1())
        })
        .collect();
    let chart = XyChart {
        title: title.to_string(),
        x_label: "time to go τ (s)".into(),
        y_label: "P(acquired before τ)".into(),
        series: vec![XySeries::line("P(acquisition)", points, 0)],
        x_range: Some((0.0, tau_start.max(tau_s + 1.0))),
        y_range: Some((0.0, 1.0)),
        legend: LegendCorner::UpperRight,
    };
    write_png(&Figure::single(Chart::Xy(chart), (1000, 600)), path)?;
    Ok(())
}

/// P versus time to go from the start (or 10·τ when the start is unbounded) down to τ.
fn write_curve(
    path: &std::path::Path,
    r_start_ft: f64,
    v_ftps: f64,
    tau_s: f64,
    lambda_at: &dyn Fn(f64) -> f64,
) -> anyhow::Result<()> {
    let tau_start = curve_start_tau_s(r_start_ft, v_ftps, tau_s);
    let dt = ((tau_start - tau_s) / 100_000.0).max(0.1);
    let n = ((tau_start - tau_s) / dt).ceil() as usize;
    let mut f = AtomicFile::create(path)?;
    writeln!(f, "tau_s,range_ft,cumulative_hazard,p_acq")?;
    for k in 0..=n {
        let tau = (tau_start - k as f64 * dt).max(tau_s);
        let lam = lambda_at(tau);
        writeln!(f, "{tau:.3},{:.3},{lam:.9},{:.9}", v_ftps * tau, -(-lam).exp_m1())?;
    }
    f.commit()?;
    Ok(())
}
