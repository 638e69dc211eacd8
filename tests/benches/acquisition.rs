//! Acquisition steps per second (target ≥ 10 M/s/core; docs/acquisition.md, "Speed").
//!
//! `cargo bench -p seebeseen --bench acquisition`

use divan::counter::ItemsCount;
use seebeseen::acquisition::{
    AcquisitionProcess, HazardParams, ObserverConfig, ObserverStreams, Scan, ScanMode, ScanPattern,
};
use seebeseen::look::batch::{step_pair_looks, step_pair_looks_with};
use seebeseen::look::{AreaLookup, Kinematics, Look, PoleRows, Pose};
use seebeseen::math::dispatch::Simd;
use seebeseen::math::{Attitude, Vec3};
use seebeseen::tables::{AreaTable, AzElGrid};
use seebeseen::units::visual::FTPS_PER_KT;

const N: usize = 4096;

fn main() {
    divan::main();
}

/// β so small that no acquisition happens: every step computes λ > 0 and draws a uniform.
fn config(scan: Scan) -> ObserverConfig {
    ObserverConfig { hazard: HazardParams { beta_per_sr_s: 1e-9, ..Default::default() }, scan, ..Default::default() }
}

/// A slightly off-axis approach inside RLIM (λ > 0 on every step).
fn looks() -> Vec<Look> {
    let v = 300.0 * FTPS_PER_KT;
    (0..N)
        .map(|k| Look {
            range_ft: 20_000.0 - k as f64 * 4.0,
            closure_ftps: v,
            bearing_deg: -100.0 + 0.04 * k as f64,
            elevation_deg: 2.0,
            ..Look::default()
        })
        .collect()
}

fn run_steps(b: divan::Bencher, scan: Scan) {
    let cfg = config(scan);
    let ls = looks();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut p = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(1, 2, 0)).unwrap();
        for l in &ls {
            divan::black_box(p.step(l, 110.0).unwrap());
        }
        p.cumulative_hazard()
    });
}

/// One step from a precomputed look and area: FOV, crew, RLIM, rate, draw.
#[divan::bench]
fn step_scan_none(b: divan::Bencher) {
    run_steps(b, Scan::None);
}

/// Same with the study's weighted DOV pattern, `expected` mode.
#[divan::bench]
fn step_scan_expected(b: divan::Bencher) {
    run_steps(b, Scan::Pattern(ScanPattern::study_weighted(), ScanMode::Expected));
}

/// Same with the stochastic gaze (dwell 2 s).
#[divan::bench]
fn step_scan_gaze(b: divan::Bencher) {
    run_steps(b, Scan::Pattern(ScanPattern::study_weighted(), ScanMode::Gaze { dwell_s: 2.0 }));
}

/// The whole per-aircraft step of the closed loop: both poses built from attitudes, the look,
/// the target-table lookup and the acquisition step.
#[divan::bench]
fn step_from_poses(b: divan::Bencher) {
    let g = AzElGrid::default();
    let t = AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (az % 360.0) * 0.1 + el.abs()).collect()).unwrap();
    let lookup = AreaLookup::new(&t, PoleRows::RowMean);
    let cfg = config(Scan::None);
    let v = 150.0 * FTPS_PER_KT;
    let states: Vec<(Vec3, Vec3)> = (0..N)
        .map(|k| {
            let x = 20_000.0 - k as f64 * 4.0;
            (Vec3::new(0.0, 0.0, -1000.0), Vec3::new(x, 0.02 * x, -1200.0))
        })
        .collect();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut p = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(1, 2, 0)).unwrap();
        for (o, t) in &states {
            let own = Pose::ned(*o, Vec3::new(v, 0.0, 0.0), Attitude::new(0.01, 0.02, 0.1)).unwrap();
            let tgt = Pose::ned(*t, Vec3::new(-v, 0.0, 0.0), Attitude::new(3.13, 0.01, -0.05)).unwrap();
            divan::black_box(p.step_poses(&own, &tgt, &lookup).unwrap());
        }
        p.cumulative_hazard()
    });
}

/// The closed loop's per-step work for a pair, reported per aircraft step: both poses, one
/// `Look::pair`, two lookups, two acquisition steps.
#[divan::bench]
fn pair_step_from_poses(b: divan::Bencher) {
    let g = AzElGrid::default();
    let t = AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (az % 360.0) * 0.1 + el.abs()).collect()).unwrap();
    let lookup = AreaLookup::new(&t, PoleRows::RowMean);
    let cfg = config(Scan::None);
    let v = 150.0 * FTPS_PER_KT;
    let states: Vec<(Vec3, Vec3)> = (0..N / 2)
        .map(|k| {
            let x = 20_000.0 - k as f64 * 8.0;
            (Vec3::new(0.0, 0.0, -1000.0), Vec3::new(x, 0.02 * x, -1200.0))
        })
        .collect();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut p = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(1, 2, 0)).unwrap();
        let mut q = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(1, 2, 1)).unwrap();
        for (o, t) in &states {
            let own = Pose::ned(*o, Vec3::new(v, 0.0, 0.0), Attitude::new(0.01, 0.02, 0.1)).unwrap();
            let tgt = Pose::ned(*t, Vec3::new(-v, 0.0, 0.0), Attitude::new(3.13, 0.01, -0.05)).unwrap();
            let (ot, to) = Look::pair(&own, &tgt);
            divan::black_box(p.step(&ot, lookup.area_ft2(ot.view_az_deg, ot.view_el_deg)).unwrap());
            divan::black_box(q.step(&to, lookup.area_ft2(to.view_az_deg, to.view_el_deg)).unwrap());
        }
        p.cumulative_hazard() + q.cumulative_hazard()
    });
}

/// A turning, climbing pair over N + 1 steps of 0.1 s (the nominal track's states).
fn track_states() -> Vec<[Option<Kinematics>; 2]> {
    (0..=N)
        .map(|k| {
            let t = k as f64 * 0.1;
            let own = Kinematics::ned(
                Vec3::new(250.0 * t, 30.0 * t, -1000.0 - 5.0 * t),
                Vec3::new(250.0, 30.0, -5.0),
                Attitude::new(0.12 + 0.01 * t, 0.02, 0.3 * (0.05 * t).sin()),
            );
            let intr = Kinematics::ned(
                Vec3::new(30_000.0 - 240.0 * t, 2_000.0 - 20.0 * t, -1200.0),
                Vec3::new(-240.0, -20.0, 0.0),
                Attitude::new(3.0 - 0.02 * t, -0.01, -0.2),
            );
            [own.ok(), intr.ok()]
        })
        .collect()
}

/// Both observers' looks at every step midpoint of a track, scalar: per step two
/// `Pose::midpoint_of` and one `Look::pair` (items = looks, two per step).
#[divan::bench]
fn track_looks_scalar(b: divan::Bencher) {
    let steps = track_states();
    let mut out = Vec::with_capacity(N);
    b.counter(ItemsCount::new(2 * N)).bench_local(|| {
        out.clear();
        for m in 1..steps.len() {
            let mid = |i: usize| Pose::midpoint_of(&steps[m - 1][i].unwrap(), &steps[m][i].unwrap());
            let (a, b) = Look::pair(&mid(0), &mid(1));
            out.push([Some(a), Some(b)]);
        }
        out.len()
    });
}

/// The same looks batched (`look::batch::step_pair_looks`, what `NominalTrack::fly` uses;
/// bit-identical).
#[divan::bench]
fn track_looks_batched(b: divan::Bencher) {
    let steps = track_states();
    let mut out = Vec::with_capacity(N);
    b.counter(ItemsCount::new(2 * N)).bench_local(|| {
        out.clear();
        step_pair_looks(&steps, &mut out);
        out.len()
    });
}

/// `track_looks_batched` at one instruction-set level (`step_pair_looks_with`).
fn track_looks_level(b: divan::Bencher, simd: Simd) {
    let steps = track_states();
    let mut out = Vec::with_capacity(N);
    b.counter(ItemsCount::new(2 * N)).bench_local(|| {
        out.clear();
        step_pair_looks_with(simd, &steps, &mut out);
        out.len()
    });
}

/// `track_looks_batched` forced to the baseline code (SSE2 on x86-64).
#[divan::bench]
fn track_looks_level_portable(b: divan::Bencher) {
    track_looks_level(b, Simd::Portable);
}

/// `track_looks_batched` compiled for AVX2.
#[divan::bench]
fn track_looks_level_avx2(b: divan::Bencher) {
    track_looks_level(b, Simd::Avx2);
}

/// `track_looks_batched` compiled for AVX-512F.
#[divan::bench]
fn track_looks_level_avx512(b: divan::Bencher) {
    track_looks_level(b, Simd::Avx512);
}
