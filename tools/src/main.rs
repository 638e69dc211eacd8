//! `areagen`: build, render, compare and validate projected-area tables from aircraft meshes.
//!
//! Main command (README): `cargo run --release -p seebeseen-tools --bin areagen -- build --all --out area_tables`.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Context, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};
use seebeseen::tables::AzElGrid;
use seebeseen_tools::build::{compare, render, tables, validate, validate_uas};
use seebeseen_tools::mesh::{self, AxisMap, LengthUnit, LoadOptions, Rescale};
use seebeseen_tools::project::{Method, RasterSettings};

mod models_cmd;

/// areagen: aircraft meshes → projected-area tables (ft² on an az/el grid, DEGAS layout).
#[derive(Debug, Parser)]
#[command(name = "areagen", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the view convention used by every table.
    Convention,
    /// Compute tables: all meshes of --models, chosen --types, or user --mesh files.
    Build(BuildArgs),
    /// Render a silhouette PNG (one view, or a six-view contact sheet with --sheet).
    Render(RenderArgs),
    /// Compare our tables (file or directory) with DEGAS-format tables (file or directory).
    Compare(CompareArgs),
    /// Validate a table: c172 against published figures, a small UAS (class uas-rotor or
    /// uas-fixed) against closed-form estimates from its catalogue dimensions.
    Validate(ValidateArgs),
    /// Regenerate models/<icao>.obj from models/catalog.toml (or --check them).
    Models(models_cmd::ModelsArgs),
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum MethodArg {
    /// Polygon union (ground truth).
    Exact,
    /// Coverage bitmap (default).
    Raster,
}

#[derive(Debug, Args)]
struct MeshArgs {
    /// Length unit of user mesh files: m, ft, cm, in (default: sidecar `<mesh>.toml`, else ft).
    #[arg(long)]
    unit: Option<String>,
    /// Body axes (x nose, y right wing, z down) as signed file axes, e.g. "+x,-y,-z".
    #[arg(long)]
    axes: Option<String>,
    /// Rescale so the wing span (y extent) is this many ft.
    #[arg(long, conflicts_with = "length_ft")]
    span_ft: Option<f64>,
    /// Rescale so the length (x extent) is this many ft.
    #[arg(long)]
    length_ft: Option<f64>,
}

impl MeshArgs {
    fn options(&self) -> anyhow::Result<LoadOptions> {
        Ok(LoadOptions {
            unit: self.unit.as_deref().map(str::parse::<LengthUnit>).transpose()?,
            axes: self.axes.as_deref().map(str::parse::<AxisMap>).transpose()?,
            rescale: self.span_ft.map(Rescale::SpanFt).or(self.length_ft.map(Rescale::LengthFt)),
        })
    }
}

#[derive(Debug, Args)]
struct BuildArgs {
    /// Every `*.obj` / `*.stl` in --models.
    #[arg(long, conflicts_with_all = ["types", "mesh"])]
    all: bool,
    /// Comma-separated type designators found in --models (e.g. c172,b738).
    #[arg(long, value_delimiter = ',')]
    types: Vec<String>,
    /// A user mesh file (repeatable); the table is named after the file stem or --name.
    #[arg(long)]
    mesh: Vec<PathBuf>,
    /// Table name for a single --mesh (lower-case letters and digits).
    #[arg(long)]
    name: Option<String>,
    /// Directory of meshes.
    #[arg(long, default_value = "models")]
    models: PathBuf,
    /// Output directory for `<icao>.csv` and `areas.bin`.
    #[arg(long, default_value = "area_tables")]
    out: PathBuf,
    /// Grid step in degrees; must divide 90 (15 = the DEGAS grid, 325 cells).
    #[arg(long, default_value_t = 15)]
    step_deg: u32,
    /// Projection method.
    #[arg(long, value_enum, default_value = "raster")]
    method: MethodArg,
    /// Raster: pixels across the larger side of the silhouette.
    #[arg(long, default_value_t = RasterSettings::default().resolution_px)]
    resolution_px: u32,
    /// Raster: samples per pixel side.
    #[arg(long, default_value_t = RasterSettings::default().subsamples)]
    subsamples: u32,
    /// Write only `areas.bin`, no per-type CSV files.
    #[arg(long)]
    no_csv: bool,
    /// Hide the progress bar.
    #[arg(long)]
    quiet: bool,
    #[command(flatten)]
    mesh_args: MeshArgs,
}

#[derive(Debug, Args)]
struct RenderArgs {
    /// Type designator (mesh `<models>/<type>.obj`), or use --mesh.
    #[arg(required_unless_present = "mesh")]
    r#type: Option<String>,
    /// A user mesh file instead of a type.
    #[arg(long)]
    mesh: Option<PathBuf>,
    /// Directory of meshes.
    #[arg(long, default_value = "models")]
    models: PathBuf,
    /// Azimuth of the viewer, deg (body frame, clockwise from the nose).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    az_deg: f64,
    /// Elevation of the viewer, deg (> 0 above the wing plane).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    el_deg: f64,
    /// Six-view contact sheet (front, right, top / rear, left, bottom).
    #[arg(long)]
    sheet: bool,
    /// Image (or tile) size, px.
    #[arg(long, default_value_t = 400)]
    size_px: u32,
    /// Output PNG.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    mesh_args: MeshArgs,
}

#[derive(Debug, Args)]
struct CompareArgs {
    /// Our table file or directory.
    #[arg(long, default_value = "area_tables")]
    ours: PathBuf,
    /// Their table file or directory (default: the committed DEGAS tables `area_tables/degas`,
    /// else the reference `degas-target-area`).
    #[arg(long)]
    theirs: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct ValidateArgs {
    /// Type to validate: c172, or a small UAS of the catalogue (mavic3, m300, scaneagl).
    r#type: String,
    /// Catalogue file (small UAS).
    #[arg(long, default_value = "models/catalog.toml")]
    catalog: PathBuf,
    /// Our tables directory.
    #[arg(long, default_value = "area_tables")]
    tables: PathBuf,
    /// The DEGAS table to show beside ours (default: area_tables/degas/<type>.csv, else the
    /// reference degas-target-area/<type>.csv).
    #[arg(long)]
    degas: Option<PathBuf>,
}

/// `$SEEBESEEN_REFERENCE`, else `../shared/reference` next to the workspace.
fn reference_dir() -> PathBuf {
    std::env::var_os("SEEBESEEN_REFERENCE")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/reference"))
}

/// The DEGAS tables: the committed copy `area_tables/degas` (in the working directory), else
/// the reference folder's `degas-target-area`.
fn degas_dir() -> PathBuf {
    let committed = PathBuf::from("area_tables/degas");
    if committed.is_dir() { committed } else { reference_dir().join("degas-target-area") }
}

fn run_build(a: &BuildArgs) -> anyhow::Result<()> {
    let grid = AzElGrid::new(a.step_deg)?;
    let method = match a.method {
        MethodArg::Exact => Method::Exact,
        MethodArg::Raster => {
            Method::Raster(RasterSettings { resolution_px: a.resolution_px, subsamples: a.subsamples })
        }
    };
    let mut jobs = if a.all {
        tables::jobs_in_dir(&a.models)?
    } else if !a.types.is_empty() {
        tables::jobs_for_types(&a.models, &a.types)?
    } else if !a.mesh.is_empty() {
        let options = a.mesh_args.options()?;
        let mut jobs = Vec::new();
        for p in &a.mesh {
            let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("mesh").to_ascii_lowercase();
            jobs.push(tables::MeshJob { icao: stem, path: p.clone(), options: options.clone() });
        }
        jobs
    } else {
        bail!("nothing to build: give --all, --types T1,T2 or --mesh FILE");
    };
    if let Some(name) = &a.name {
        if jobs.len() != 1 {
            bail!("--name needs exactly one --mesh");
        }
        jobs[0].icao = name.clone();
    }
    let t0 = std::time::Instant::now();
    let meshes = tables::load_all(&jobs)?;
    let total = (meshes.len() * (grid.n_az() - 1) * grid.n_el()) as u64;
    let bar = if a.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(total) };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} views ({per_sec}, eta {eta})",
        )?
        .progress_chars("=> "),
    );
    let done = AtomicU64::new(0);
    let tick = || {
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        if n % 64 == 0 || n == total {
            bar.set_position(n);
        }
    };
    let built = tables::build_tables(&jobs, &meshes, grid, method, &tick)?;
    bar.finish_and_clear();
    let mode = tables::WriteMode { csv: !a.no_csv, merge: !a.all };
    tables::write_outputs(&a.out, &built, grid, mode).with_context(|| format!("writing {}", a.out.display()))?;
    let tris: usize = built.iter().map(|b| b.report.triangles).sum();
    let degenerate: usize = built.iter().map(|b| b.report.degenerate_triangles).sum();
    let worst = built.iter().map(|b| b.max_rel_bound).fold(0.0, f64::max);
    eprintln!(
        "areagen: {} tables ({} views, {} triangles, {} degenerate) with {} on a {}° grid in {:.1} s -> {}; worst error bound {:.3} %",
        built.len(),
        total,
        tris,
        degenerate,
        method.name(),
        grid.step_deg(),
        t0.elapsed().as_secs_f64(),
        a.out.display(),
        100.0 * worst
    );
    Ok(())
}

fn run_render(a: &RenderArgs) -> anyhow::Result<()> {
    let path = match (&a.mesh, &a.r#type) {
        (Some(p), _) => p.clone(),
        (None, Some(t)) => tables::jobs_for_types(&a.models, std::slice::from_ref(t))?.remove(0).path,
        (None, None) => bail!("give a type or --mesh"),
    };
    let loaded = mesh::load(&path, &a.mesh_args.options()?)?;
    let img = if a.sheet {
        let label =
            a.r#type.clone().unwrap_or_else(|| path.file_stem().and_then(|s| s.to_str()).unwrap_or("mesh").to_string());
        render::contact_sheet(&loaded.mesh, a.size_px, &label)
    } else {
        render::silhouette(&loaded.mesh, a.az_deg, a.el_deg, a.size_px)
    };
    let mut png = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)?;
    seebeseen::io::atomic_write(&a.out, &png).with_context(|| format!("writing {}", a.out.display()))?;
    Ok(())
}

/// `areagen validate <small UAS>`: principal views against the catalogue estimates.
fn run_validate_uas(a: &ValidateArgs) -> anyhow::Result<()> {
    let cat = seebeseen_tools::airframe::catalog::read(&a.catalog).map_err(|e| anyhow::anyhow!("{e}"))?;
    let entry = cat.aircraft.iter().find(|e| e.icao == a.r#type);
    let Some(entry) = entry.filter(|e| e.is_multirotor() || e.is_small_fixed_wing()) else {
        bail!(
            "no reference figures for {:?}; expected c172 or a small UAS of {} (class uas-rotor or uas-fixed)",
            a.r#type,
            a.catalog.display()
        );
    };
    let ours = tables::read_csv(&a.tables.join(format!("{}.csv", entry.icao)))?;
    let Some(v) = validate_uas::validate_uas(entry, &ours) else { bail!("{} is not a small UAS", entry.icao) };
    print!("{}", validate_uas::format_uas_validation(&v));
    if !v.passes() {
        bail!("{}: a principal view is outside the band around its estimate", entry.icao);
    }
    Ok(())
}

fn run() -> anyhow::Result<()> {
    match Cli::parse().command {
        Command::Convention => println!("{}", seebeseen::tables::VIEW_CONVENTION),
        Command::Build(a) => run_build(&a)?,
        Command::Render(a) => run_render(&a)?,
        Command::Models(a) => models_cmd::run(&a)?,
        Command::Compare(a) => {
            let theirs = a.theirs.unwrap_or_else(degas_dir);
            print!("{}", compare::format_report(&compare::compare_paths(&a.ours, &theirs)?));
        }
        Command::Validate(a) if a.r#type != "c172" => run_validate_uas(&a)?,
        Command::Validate(a) => {
            let ours = tables::read_csv(&a.tables.join("c172.csv"))?;
            let degas_path = a.degas.unwrap_or_else(|| degas_dir().join("c172.csv"));
            let degas = tables::read_csv(&degas_path).ok();
            let v = validate::validate_c172(&ours, degas.as_ref());
            print!("{}", validate::format_validation(&v));
            if !v.top_plausible {
                bail!("c172 top view {:.1} ft² is outside the expected range", v.top_ft2);
            }
        }
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // The cause chain once: located errors already end with their cause's text.
            let mut msg = e.to_string();
            for cause in e.chain().skip(1) {
                let c = cause.to_string();
                if !msg.ends_with(&c) {
                    msg = format!("{msg}: {c}");
                }
            }
            eprintln!("areagen: {msg}");
            std::process::ExitCode::from(2)
        }
    }
}
