//! Study sweeps (docs/study.md, "Tests"): bad experiment files are rejected before any work with
//! exact messages; merged shards equal an unsharded run byte for byte; a run resumes after chunks
//! are lost, recomputing only those; results do not depend on the thread count; the qualitative
//! trends hold (RR falls as R or β grows). Inputs: built-in synthetic encounter sets, built-in area
//! tables, `DEGAS_noncoop.conf` from the reference folder.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::util::reference;
use seebeseen::acquisition::PostAcquisition;
use seebeseen::encounter::Shard;
use seebeseen::study::{Experiment, GeneratorKind, STUDY_TOML, merge, prepare};

/// A small valid experiment: 2 synthetic sets × R {2, 5} (4 configurations).
pub fn small_toml(daa: &Path, count: u64, chunk: u64) -> String {
    format!(
        r#"name = "small"
seed = 5
bootstrap_resamples = 100
chunk_encounters = {chunk}
daa_config = "{}"

[fixed]
beta_per_sr_s = 17000.0
scan = "weighted"

[axes]
visual_range_nmi = [2.0, 5.0]

[[encounter_set]]
name = "fixed-wing"
short = "fw"
generator = "synthetic"
encounter_config = "fixed-wing"
count = {count}

[[encounter_set]]
name = "rotary-wing"
short = "rw"
generator = "synthetic"
encounter_config = "rotary-wing"
count = {count}
"#,
        daa.display()
    )
}

/// The results files of a directory (everything except timing.json, chunks/ and shard-*/).
pub fn results_tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for name in ["experiment.toml", "manifest.json", "configurations.csv", "failures.csv"] {
        out.insert(name.to_string(), std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}")));
    }
    for e in std::fs::read_dir(dir.join("encounters")).unwrap() {
        let p = e.unwrap().path();
        out.insert(format!("encounters/{}", p.file_name().unwrap().to_string_lossy()), std::fs::read(&p).unwrap());
    }
    out
}

pub fn daa_conf() -> Option<PathBuf> {
    reference::path("daidalus-v2.0.1/DEGAS_noncoop.conf")
}

/// An error and its sources, as the command line prints them (`a: b: c`).
fn chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        s = format!("{s}: {c}");
        cause = c.source();
    }
    s
}

fn parse_err(text: &str) -> String {
    match Experiment::parse(text, Path::new("exp.toml")) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_experiment_files_are_rejected_with_exact_messages() {
    let base = small_toml(Path::new("/x/DEGAS_noncoop.conf"), 10, 5);
    assert!(Experiment::parse(&base, Path::new("exp.toml")).is_ok());
    let with = |from: &str, to: &str| {
        assert!(base.contains(from), "{from}");
        base.replacen(from, to, 1)
    };
    let cases: Vec<(String, &str)> = vec![
        (
            with("beta_per_sr_s = 17000.0", "visual_range = 3.0"),
            "exp.toml: line 8: unknown key `visual_range`; did you mean `visual_range_nmi`? (keys carry their unit; expected one of `visual_range_nmi`,",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "beta = [2.0, 5.0]"),
            "exp.toml: line 12: unknown key `beta`; did you mean `beta_per_sr_s`?",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = []"),
            "exp.toml: line 12: field axes.visual_range_nmi: empty axis (expected at least one value)",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = [2.0, 3.0, 2.0]"),
            "exp.toml: line 12: field axes.visual_range_nmi: duplicate value 2 (expected distinct values)",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = [0.0, 5.0]"),
            "exp.toml: line 12: field axes.visual_range_nmi: 0 (expected R > 0 nmi, inf for no attenuation)",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = [2.0]\nbeta_per_sr_s = [4250.0]"),
            "exp.toml: line 13: field axes.beta_per_sr_s: `beta_per_sr_s` is set in both [fixed] and [axes] (contradictory: keep one)",
        ),
        (
            with("scan = \"weighted\"", "scan = \"weigthed\""),
            "exp.toml: line 9: field fixed.scan: `weigthed` (expected one of none, uniform, weighted, uniform-gaze, weighted-gaze, weighted-mean-preserving, weighted-max)",
        ),
        (
            with("count = 10\n", "count = 0\n"),
            "exp.toml: line 19: field encounter_set[0].count: 0 (expected 1 ..= 1e9 encounters)",
        ),
        (
            with("name = \"rotary-wing\"", "name = \"fixed-wing\""),
            "exp.toml: line 22: field encounter_set[1].name: duplicate set name `fixed-wing`",
        ),
        (
            with("encounter_config = \"fixed-wing\"", "encounter_config = \"fixed-wing\"\nmodel_dir = \"models\""),
            "exp.toml: line 19: field encounter_set[0].model_dir: given for a synthetic set (contradictory: model files are used only with generator = \"mit-ll\")",
        ),
        (
            with("scan = \"weighted\"", "scan = \"weighted\"\narea_source = \"paper\""),
            "exp.toml: line 10: field fixed.area_source: `paper` is not a declared area source (expected `seebeseen`, `degas` or a [[area_source]] name)",
        ),
        (
            with("seed = 5", "seed = \"five\""),
            "exp.toml: line 2: field seed: invalid type: string \"five\", expected u64",
        ),
        (
            with("bootstrap_resamples = 100", "bootstrap_resamples = 0"),
            "exp.toml: line 3: field bootstrap_resamples: 0 (expected ≥ 1; 1000 or more for study-grade CIs)",
        ),
        (
            with("generator = \"synthetic\"", "generator = \"mitll\""),
            "exp.toml: line 17: field encounter_set[0].generator: unknown variant `mitll`, expected `synthetic` or `mit-ll`",
        ),
        (
            base.split("[[encounter_set]]").next().unwrap().to_string(),
            "exp.toml: field encounter_set: no [[encounter_set]] declared (expected at least one)",
        ),
        (
            with("scan = \"weighted\"", "scan = \"weighted\"\ndelay_s = -1.0"),
            "exp.toml: line 10: field fixed.delay_s: -1 (expected a finite delay ≥ 0 s)",
        ),
        (
            with("scan = \"weighted\"", "scan = \"weighted\"\nfov = \"wide\""),
            "exp.toml: line 10: field fixed.fov: `wide` (expected one of study, degas, unlimited or four numbers LEFT,RIGHT,UP,DOWN",
        ),
        (
            with("scan = \"weighted\"", "scan = \"weighted\"\nfov = \"120,80,95,17\""),
            "exp.toml: line 10: field fixed.fov: `120,80,95,17`: UP 95 is outside 0–90°",
        ),
        (
            with("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = [2.0]\npilot = [\"stochastic\", \"random\"]"),
            "exp.toml: line 13: field axes.pilot: `random` (expected one of stochastic, deterministic)",
        ),
        (
            with("beta_per_sr_s = 17000.0", "beta_per_sr_s = nan"),
            "exp.toml: line 8: field fixed.beta_per_sr_s: NaN (expected finite β ≥ 0 sr⁻¹·s⁻¹)",
        ),
    ];
    for (text, want) in &cases {
        let got = parse_err(text);
        assert!(got.starts_with(want), "\n got: {got}\nwant: {want}");
    }
    assert!(cases.len() >= 8);
}

/// Typed values keep their spelling: an infinite R and a custom field of view parse, normalise
/// and print back unchanged, and their grid ids are slugs.
#[test]
fn infinite_visual_range_and_custom_fov_round_trip_through_the_normalised_file() {
    let base = small_toml(Path::new("/x/DEGAS_noncoop.conf"), 10, 5)
        .replace("visual_range_nmi = [2.0, 5.0]", "visual_range_nmi = [3.0, inf]\nfov = [\"study\", \"90,90,20,20\"]");
    let exp = Experiment::parse(&base, Path::new("exp.toml")).unwrap();
    let text = exp.to_toml().unwrap();
    assert!(
        text.contains("visual_range_nmi = [3.0, inf]") && text.contains("fov = [\"study\", \"90,90,20,20\"]"),
        "{text}"
    );
    let again = Experiment::parse(&text, Path::new("experiment.toml")).unwrap();
    assert_eq!(again.to_toml().unwrap(), text);
    let af = vec![["c172".to_string(), "c172".to_string()]; 2];
    let ids: Vec<String> = seebeseen::study::expand(&exp, &af, &vec![[seebeseen::sim::Role::Pilot; 2]; af.len()])
        .into_iter()
        .map(|c| c.id)
        .collect();
    assert_eq!(ids[..4], ["fw-r3-fov-study", "fw-r3-fov-90-90-20-20", "fw-rinf-fov-study", "fw-rinf-fov-90-90-20-20"]);
}

#[test]
fn unknown_airframes_and_missing_files_fail_before_any_work() {
    let base = small_toml(Path::new("/nonexistent/DEGAS_noncoop.conf"), 10, 5);
    let dir = tempfile::tempdir().unwrap();
    let exp = Experiment::parse(&base, Path::new("exp.toml")).unwrap();
    let e = chain(&prepare(&exp, &dir.path().join("exp.toml")).unwrap_err());
    assert!(e.starts_with("daa_config: /nonexistent/DEGAS_noncoop.conf"), "{e}");
    let Some(daa) = daa_conf() else { return };
    let text = small_toml(&daa, 10, 5).replace("scan = \"weighted\"", "scan = \"weighted\"\nownship = \"zz99\"");
    let exp = Experiment::parse(&text, Path::new("exp.toml")).unwrap();
    let e = chain(&prepare(&exp, &dir.path().join("exp.toml")).unwrap_err());
    assert!(e.starts_with("area source `seebeseen`: unknown aircraft type \"zz99\""), "{e}");
    let text = small_toml(&daa, 10, 5).replace("encounter_config = \"fixed-wing\"", "encounter_config = \"nope.toml\"");
    let exp = Experiment::parse(&text, Path::new("exp.toml")).unwrap();
    let err = prepare(&exp, &dir.path().join("exp.toml")).unwrap_err();
    assert_eq!(err.to_string(), format!("{}: encounter set `fixed-wing`", dir.path().join("exp.toml").display()));
    let e = chain(&err);
    assert!(e.contains("nope.toml") && e.matches("nope.toml").count() == 1, "{e}");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing written");
}

#[test]
fn the_study_file_is_the_64_configuration_grid() {
    let exp = Experiment::parse(STUDY_TOML, Path::new("configs/study.toml")).unwrap();
    assert_eq!(exp.encounter_sets.len(), 2);
    assert!(exp.encounter_sets.iter().all(|s| s.count == 10_000));
    // The MIT LL models by default (embedded in the binary; no model_dir needed).
    assert!(exp.encounter_sets.iter().all(|s| s.generator == GeneratorKind::MitLl && s.model_dir.is_none()));
    // Normalising is idempotent and the normalised text parses to the same experiment.
    let text = exp.to_toml().unwrap();
    let again = Experiment::parse(&text, Path::new("experiment.toml")).unwrap();
    assert_eq!(again, exp.normalised());
    assert_eq!(again.to_toml().unwrap(), text);
}

#[test]
fn merged_shards_equal_the_unsharded_run_and_threads_do_not_matter() {
    let Some(daa) = daa_conf() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp_path = tmp.path().join("exp.toml");
    let exp = Experiment::parse(&small_toml(&daa, 14, 4), &exp_path).unwrap();
    let p = prepare(&exp, &exp_path).unwrap();
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let one = tmp.path().join("one");
    let s1 = pool(1).install(|| p.run(&one, None, &|_| {})).unwrap();
    assert_eq!((s1.chunks_computed, s1.chunks_reused), (8, 0));
    let two = tmp.path().join("two");
    pool(2).install(|| p.run(&two, None, &|_| {})).unwrap();
    let reference_tree = results_tree(&one);
    assert_eq!(reference_tree, results_tree(&two), "1 vs 2 threads");
    assert_eq!(reference_tree.len(), 4 + 4);
    let sharded = tmp.path().join("sharded");
    for i in [2, 0, 1] {
        let s = pool(2).install(|| p.run(&sharded, Some(Shard::new(i, 3).unwrap()), &|_| {})).unwrap();
        assert_eq!(s.work_dir, sharded.join(format!("shard-{i}-of-3")));
        assert!(!sharded.join("configurations.csv").exists(), "a shard writes only its own directory");
    }
    let m = merge(&sharded).unwrap();
    assert_eq!((m.shards, m.configurations), (3, 4));
    assert_eq!(reference_tree, results_tree(&sharded), "merge(shards) = unsharded");
    // Table sanity: 14 encounters per configuration, ratios recomputed, header as the contract.
    let conf = String::from_utf8(reference_tree["configurations.csv"].clone()).unwrap();
    assert!(conf.starts_with("config_id,encounter_set,area_source,ownship,intruder,visual_range_nmi,beta_per_sr_s,scan,fov,delay_s,pilot,see,"));
    let ids: Vec<&str> = conf.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(ids, ["fw-r2", "fw-r5", "rw-r2", "rw-r5"]);
    for l in conf.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f[13].parse::<usize>().unwrap() + f[14].parse::<usize>().unwrap(), 14, "{l}");
    }
    // A missing shard is named.
    std::fs::remove_dir_all(sharded.join("shard-1-of-3")).unwrap();
    let e = merge(&sharded).unwrap_err().to_string();
    assert!(e.ends_with("shard-1-of-3: missing (expected all 3 shards 0..2; run that shard first)"), "{e}");
}

#[test]
fn a_rerun_resumes_recomputing_only_lost_chunks_and_guards_the_experiment() {
    let Some(daa) = daa_conf() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp_path = tmp.path().join("exp.toml");
    let exp = Experiment::parse(&small_toml(&daa, 12, 4), &exp_path).unwrap();
    let p = prepare(&exp, &exp_path).unwrap();
    let out = tmp.path().join("out");
    let first = p.run(&out, None, &|_| {}).unwrap();
    assert_eq!((first.chunks_computed, first.chunks_reused), (6, 0));
    let before = results_tree(&out);
    // Simulate a kill: one chunk never written, another cut short.
    std::fs::remove_file(out.join("chunks/fw-5-8.txt")).unwrap();
    let cut = out.join("chunks/rw-9-12.txt");
    let text = std::fs::read_to_string(&cut).unwrap();
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    std::fs::remove_file(out.join("configurations.csv")).unwrap();
    let counted = std::sync::atomic::AtomicU64::new(0);
    let again = p.run(&out, None, &|n| _ = counted.fetch_add(n, std::sync::atomic::Ordering::Relaxed)).unwrap();
    assert_eq!((again.chunks_computed, again.chunks_reused), (2, 4));
    assert_eq!(counted.into_inner(), 24, "progress counts reused encounters too");
    assert_eq!(before, results_tree(&out));
    let timing: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("timing.json")).unwrap()).unwrap();
    assert_eq!(timing["chunks_computed"], 2);
    assert_eq!(timing["chunks_reused"], 4);
    // Another experiment in the same directory is refused, naming the file.
    let other = Experiment::parse(&small_toml(&daa, 12, 4).replace("seed = 5", "seed = 6"), &exp_path).unwrap();
    let e = prepare(&other, &exp_path).unwrap().run(&out, None, &|_| {}).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!(
            "{}: this directory holds a different experiment (sha256 ",
            out.join("experiment.toml").display()
        )),
        "{e}"
    );
    // A non-empty directory without an experiment is refused too.
    let foreign = tmp.path().join("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
    let e = p.run(&foreign, None, &|_| {}).unwrap_err().to_string();
    assert!(e.ends_with("not empty (found `notes.txt`) and holds no experiment.toml: expected an empty directory or seebeseen results"), "{e}");
}

/// RR and nominal NMAC count per configuration id of a 2 × 2 (R {2, 5} × β {4250, 17000}) sweep
/// over `count` designed conflicts (|HMD| < 450 ft, |VMD| < 90 ft, so most nominal runs are
/// NMACs) with the extra `[fixed]` lines.
fn trend_sweep(daa: &Path, fixed: &str, count: u64) -> BTreeMap<String, (f64, usize)> {
    let tmp = tempfile::tempdir().unwrap();
    let fw = seebeseen::study::sets::BUILTIN_ENCOUNTER_CONFIGS[0].1;
    let conflicts = fw
        .replace("hmd_edges_ft = [-2000.0, -500.0, 500.0, 2000.0]", "hmd_edges_ft = [-450.0, 0.0, 450.0]")
        .replace("hmd_proportions = [1.0, 1.0, 1.0]", "hmd_proportions = [1.0, 1.0]")
        .replace("vmd_edges_ft = [-450.0, -100.0, 100.0, 450.0]", "vmd_edges_ft = [-90.0, 0.0, 90.0]")
        .replace("vmd_proportions = [1.0, 1.0, 1.0]", "vmd_proportions = [1.0, 1.0]");
    assert_ne!(conflicts, fw);
    std::fs::write(tmp.path().join("conflicts.toml"), conflicts).unwrap();
    let text = format!(
        r#"name = "trends"
seed = 3
bootstrap_resamples = 200
daa_config = "{}"
[fixed]
post_acquisition = "track-while-in-fov"
{fixed}
[axes]
visual_range_nmi = [2.0, 5.0]
beta_per_sr_s = [4250.0, 17000.0]
[[encounter_set]]
name = "conflicts"
short = "c"
generator = "synthetic"
encounter_config = "conflicts.toml"
count = {count}
"#,
        daa.display()
    );
    let exp_path = tmp.path().join("exp.toml");
    let p = prepare(&Experiment::parse(&text, &exp_path).unwrap(), &exp_path).unwrap();
    let out = tmp.path().join("out");
    p.run(&out, None, &|_| {}).unwrap();
    let rr: BTreeMap<String, (f64, usize)> = seebeseen::report::ResultsDir::read(&out)
        .unwrap()
        .configurations
        .into_iter()
        .map(|c| (c.config_id, (c.rr, c.n_nominal_nmac as usize)))
        .collect();
    println!("{fixed}: {rr:?}");
    assert!(rr.values().all(|&(_, nominal)| nominal as u64 >= count * 2 / 3), "enough nominal NMACs");
    rr
}

#[test]
fn risk_ratio_falls_as_visual_range_or_search_effectiveness_grows() {
    let Some(daa) = daa_conf() else { return };
    // Two large airframes, so acquisitions come early enough for maneuvers to matter.
    let rr = trend_sweep(&daa, "scan = \"weighted\"\nownship = \"b744\"\nintruder = \"b744\"", 150);
    let r = |k: &str| rr[k].0;
    assert!(r("c-r2-b4250") > r("c-r2-b17000"), "β helps at R = 2");
    assert!(r("c-r5-b4250") > r("c-r5-b17000"), "β helps at R = 5");
    assert!(r("c-r2-b4250") > r("c-r5-b4250"), "R helps at β = 4250");
    assert!(r("c-r2-b17000") > r("c-r5-b17000"), "R helps at β = 17000");
}

/// One results-row schema: a directory written by the study writer is read by the report reader,
/// and re-serialising what it read gives the files byte for byte.
#[test]
fn the_report_reader_reads_what_the_study_writer_writes() {
    use seebeseen::report::ResultsDir;
    use seebeseen::study::rows::to_line;
    use seebeseen::study::{CONFIGURATION_COLUMNS, ENCOUNTER_COLUMNS};
    let Some(daa) = daa_conf() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp_path = tmp.path().join("exp.toml");
    let exp = Experiment::parse(&small_toml(&daa, 6, 3), &exp_path).unwrap();
    let p = prepare(&exp, &exp_path).unwrap();
    let out = tmp.path().join("out");
    p.run(&out, None, &|_| {}).unwrap();
    let r = ResultsDir::read(&out).unwrap();
    let ids: Vec<&str> = r.configurations.iter().map(|c| c.config_id.as_str()).collect();
    let planned: Vec<&str> = p.configurations().iter().map(|c| c.id.as_str()).collect();
    assert_eq!(ids, planned);
    let mut text = format!("{CONFIGURATION_COLUMNS}\n");
    for c in &r.configurations {
        assert!(c.extra.is_empty(), "{:?}", c.extra);
        assert_eq!((c.post_acquisition, c.n_encounters, c.n_failed), (Some(PostAcquisition::Latch), 6.0, 0.0));
        text += &(to_line(c).unwrap() + "\n");
        let rows = r.encounters(&c.config_id).unwrap();
        assert_eq!(rows.iter().map(|e| e.encounter_id).collect::<Vec<_>>(), (1..=6).collect::<Vec<_>>());
        assert_eq!(rows.iter().filter(|e| e.nom_nmac).count() as f64, c.n_nominal_nmac);
        let mut enc = format!("{ENCOUNTER_COLUMNS}\n");
        for e in &rows {
            enc += &(to_line(e).unwrap() + "\n");
        }
        assert_eq!(enc, std::fs::read_to_string(r.encounters_path(&c.config_id)).unwrap());
    }
    assert_eq!(text, std::fs::read_to_string(out.join("configurations.csv")).unwrap());
    // A renamed column is a located error of the reader, not a silently empty figure.
    let renamed = text.replacen("rr_ci_lo", "rr_low", 1);
    std::fs::write(out.join("configurations.csv"), renamed).unwrap();
    let e = ResultsDir::read(&out).unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{}: line 1: field rr_ci_lo: missing column (expected header with rr_ci_lo)",
            out.join("configurations.csv").display()
        )
    );
}

/// The study's second qualitative finding, "β matters more at small R", appears with the DEGAS
/// cumulative-probability draw (acquisitions early, at ranges where attenuation matters) and
/// not with the correct per-step draw (docs/study.md, "Plausibility"): c172 vs c172, no scan.
#[test]
fn beta_matters_more_at_small_r_only_with_the_degas_cumulative_draw() {
    let Some(daa) = daa_conf() else { return };
    let gain = |rr: &BTreeMap<String, (f64, usize)>, r_nmi: u32| {
        rr[&format!("c-r{r_nmi}-b4250")].0 - rr[&format!("c-r{r_nmi}-b17000")].0
    };
    let degas = trend_sweep(&daa, "scan = \"none\"\nacquisition_draw = \"degas-cumulative\"", 150);
    assert!(gain(&degas, 2) > gain(&degas, 5) + 0.05, "DEGAS draw: β gain at R 2 > at R 5");
    let correct = trend_sweep(&daa, "scan = \"none\"", 150);
    assert!(gain(&correct, 2) > 0.0 && gain(&correct, 5) > 0.0, "β helps with the correct draw");
    // Measured: gains 0.14 (R 2) and 0.16 (R 5) with the correct draw, 0.20 and 0.07 with the
    // DEGAS draw; the R contrast of the correct draw is far below the DEGAS one.
    let contrast = |rr| gain(rr, 2) - gain(rr, 5);
    assert!(contrast(&correct) < 0.5 * contrast(&degas), "correct draw: no strong R dependence of the β gain");
    // The DEGAS draw acquires far more often, so its RR is far lower.
    assert!(degas["c-r5-b17000"].0 < 0.5 * correct["c-r5-b17000"].0);
}

/// `area_source = "degas"` names the built-in DEGAS tables with no `[[area_source]]`; a declared
/// `degas` with a path replaces them. Built in and read from the reference folder, the results
/// are identical (only the manifest's label differs).
#[test]
fn built_in_degas_area_source_needs_no_declaration_and_a_declared_one_replaces_it() {
    let small = |extra: &str| {
        small_toml(Path::new("/unused.conf"), 3, 3)
            .replace("daa_config = \"/unused.conf\"\n", "")
            .replace("scan = \"weighted\"", "scan = \"weighted\"\narea_source = \"degas\"")
            + extra
    };
    let tmp = tempfile::tempdir().unwrap();
    let exp_path = tmp.path().join("exp.toml");
    let builtin = Experiment::parse(&small(""), &exp_path).unwrap();
    let p = prepare(&builtin, &exp_path).unwrap();
    assert_eq!(p.plan.area_sources, [("degas".to_string(), "<embedded area_tables/degas>".to_string())]);
    let Some(dir) = reference::path("degas-target-area") else { return };
    let declared = format!("\n[[area_source]]\nname = \"degas\"\npath = \"{}\"\n", dir.display());
    let declared = Experiment::parse(&small(&declared), &exp_path).unwrap();
    let q = prepare(&declared, &exp_path).unwrap();
    assert_eq!(q.plan.area_sources, [("degas".to_string(), dir.display().to_string())]);
    let (a, b) = (tmp.path().join("builtin"), tmp.path().join("declared"));
    p.run(&a, None, &|_| {}).unwrap();
    q.run(&b, None, &|_| {}).unwrap();
    let (ta, tb) = (results_tree(&a), results_tree(&b));
    for (name, bytes) in &ta {
        if name != "experiment.toml" && name != "manifest.json" {
            assert!(bytes == &tb[name], "{name} differs between the built-in and the declared degas tables");
        }
    }
    assert_eq!(ta.len(), tb.len());
}

/// The shipped `configs/paper-gap.toml` runs as it is (at 6 encounters per set here; the file's
/// own count is the measured one, docs/study.md) on the MIT LL models built into the binary,
/// and its report has the section "Against the paper" with every factor present: only the gaze
/// reading, which the sweep does not cross, is listed as absent.
#[test]
fn the_paper_gap_experiment_runs_and_its_report_has_the_section() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/paper-gap.toml");
    let mut exp = Experiment::read(&path).unwrap();
    assert!(exp.encounter_sets.iter().all(|s| s.generator == GeneratorKind::MitLl && s.model_dir.is_none()));
    for s in &mut exp.encounter_sets {
        s.count = 6;
    }
    let p = prepare(&exp, &path).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    p.run(&out, None, &|_| {}).unwrap();
    let results = seebeseen::report::ResultsDir::read(&out).unwrap();
    assert_eq!(results.configurations.len(), 360);
    let scans: std::collections::BTreeSet<&str> = results.configurations.iter().map(|c| c.scan.name()).collect();
    assert!(scans.contains("weighted-max") && scans.contains("weighted-mean-preserving"));
    let files = seebeseen::report::write_report(&out).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(html.contains("id=\"against-the-paper\"") && html.contains("id=\"findings-box\""));
    let absent =
        html.split("id=\"paper-gap-absent\"").nth(1).map(|s| s.split("</ul>").next().unwrap_or("").to_string());
    println!("absent: {absent:?}");
    assert!(absent.as_deref().is_none_or(|a| a.contains("gaze") && a.matches("<li>").count() == 1), "{absent:?}");
    let summary = std::fs::read_to_string(&files.summary).unwrap();
    assert!(summary.contains("Against the paper"));
}
