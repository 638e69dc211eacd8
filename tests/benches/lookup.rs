//! Area lookups per second, including the attitude transform (target ≥ 20 M/s/core;
//! docs/acquisition.md, "Speed").
//!
//! `cargo bench -p seebeseen --bench lookup`
//!
//! The batched benches run at the instruction-set level `math::dispatch::selected()` picks
//! (AVX-512 or AVX2 when detected; `SEEBESEEN_SIMD=off` forces the baseline);
//! `batched_level_*` run one level each on the same inputs (a level the CPU lacks runs the
//! portable code).

use divan::counter::ItemsCount;
use rand::{Rng, SeedableRng};
use seebeseen::look::batch::{CHUNK, ViewArea, view_areas, view_areas_chunked, view_areas_with};
use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
use seebeseen::math::dispatch::Simd;
use seebeseen::math::{Attitude, Vec3};
use seebeseen::tables::{AreaTable, AzElGrid};

const N: usize = 4096;

fn main() {
    divan::main();
}

fn table() -> AreaLookup {
    let g = AzElGrid::default();
    let t = AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (az % 360.0) * 0.1 + el.abs()).collect()).unwrap();
    AreaLookup::new(&t, PoleRows::RowMean)
}

/// Random relative geometries: (own position, target position, target attitude).
fn states() -> Vec<(Vec3, Vec3, Attitude)> {
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    (0..N)
        .map(|_| {
            let p = |r: &mut rand_chacha::ChaCha8Rng| {
                Vec3::new(r.random_range(-3e4..3e4), r.random_range(-3e4..3e4), r.random_range(-3e3..3e3))
            };
            let a = Attitude::new(r.random_range(-3.1..3.1), r.random_range(-0.3..0.3), r.random_range(-0.8..0.8));
            (p(&mut r), p(&mut r), a)
        })
        .collect()
}

/// Target pose from attitude (3 sin/cos + DCM) + line of sight in both body frames + bilinear.
#[divan::bench]
fn pose_look_and_lookup(b: divan::Bencher) {
    let lookup = table();
    let s = states();
    let own = Pose::at(Vec3::zeros(), Attitude::default()).unwrap();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for (o, t, a) in &s {
            let own = Pose::at(*o, own.attitude()).unwrap();
            let tgt = Pose::at(*t, *a).unwrap();
            let l = Look::between(&own, &tgt);
            acc += lookup.area_ft2(l.view_az_deg, l.view_el_deg);
        }
        divan::black_box(acc)
    });
}

/// The target-frame transform (DCM from attitude: 3 sin/cos; rotation; az/el) and the
/// bilinear lookup: the "lookup including the attitude transform".
#[divan::bench]
fn attitude_transform_and_lookup(b: divan::Bencher) {
    let lookup = table();
    let s = states();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for (o, t, a) in &s {
            acc += lookup.area_ft2_body(&(a.ned_to_body() * (o - t)));
        }
        divan::black_box(acc)
    });
}

/// As `attitude_transform_and_lookup`, but rotating with the three plane rotations of
/// `AttitudeTrig::ned_to_body` (what `Pose` does) instead of building the matrix.
#[divan::bench]
fn attitude_rotation_and_lookup(b: divan::Bencher) {
    let lookup = table();
    let s = states();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for (o, t, a) in &s {
            acc += lookup.area_ft2_body(&a.trig().ned_to_body(&(o - t)));
        }
        divan::black_box(acc)
    });
}

/// Times `f(lookup, attitudes, lines of sight, out)` on the inputs of
/// `attitude_rotation_and_lookup` (N looks per iteration).
fn bench_batched(b: divan::Bencher, f: impl Fn(&AreaLookup, &[Attitude], &[Vec3], &mut [ViewArea])) {
    let lookup = table();
    let s = states();
    let att: Vec<Attitude> = s.iter().map(|(_, _, a)| *a).collect();
    let los: Vec<Vec3> = s.iter().map(|(o, t, _)| o - t).collect();
    let mut out = vec![ViewArea::default(); N];
    b.counter(ItemsCount::new(N)).bench_local(|| {
        f(&lookup, &att, &los, &mut out);
        divan::black_box(&out);
    });
}

/// The same work as `attitude_rotation_and_lookup` on the same inputs, batched
/// (`look::batch::view_areas`, chunks of `CHUNK` = 64; bit-identical results): the issue-3 figure.
#[divan::bench]
fn batched_attitude_transform_and_lookup(b: divan::Bencher) {
    bench_batched(b, view_areas);
}

/// `batched_attitude_transform_and_lookup` at one instruction-set level (`view_areas_with`).
fn batched_level(b: divan::Bencher, simd: Simd) {
    bench_batched(b, |l, a, v, o| view_areas_with(simd, l, a, v, o, CHUNK));
}

/// `batched_attitude_transform_and_lookup` forced to the baseline code (SSE2 on x86-64).
#[divan::bench]
fn batched_level_portable(b: divan::Bencher) {
    batched_level(b, Simd::Portable);
}

/// `batched_attitude_transform_and_lookup` compiled for AVX2 (four f64 lanes).
#[divan::bench]
fn batched_level_avx2(b: divan::Bencher) {
    batched_level(b, Simd::Avx2);
}

/// `batched_attitude_transform_and_lookup` compiled for AVX-512F (eight f64 lanes).
#[divan::bench]
fn batched_level_avx512(b: divan::Bencher) {
    batched_level(b, Simd::Avx512);
}

/// `batched_attitude_transform_and_lookup` with chunks of `C` looks (`view_areas_chunked`).
#[divan::bench(consts = [4, 8, 16, 32, 64])]
fn batched_chunk<const C: usize>(b: divan::Bencher) {
    bench_batched(b, |l, a, v, o| view_areas_chunked(l, a, v, o, C));
}

/// Bilinear lookup alone on precomputed angles.
#[divan::bench]
fn bilinear_only(b: divan::Bencher) {
    let lookup = table();
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let angles: Vec<(f64, f64)> = (0..N).map(|_| (r.random_range(0.0..360.0), r.random_range(-90.0..90.0))).collect();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for &(az, el) in &angles {
            acc += lookup.area_ft2(az, el);
        }
        divan::black_box(acc)
    });
}

/// Rotation with the target's DCM already built (one `Pose` per aircraft per step, as in the
/// closed loop), az/el and the bilinear lookup.
#[divan::bench]
fn cached_dcm_transform_and_lookup(b: divan::Bencher) {
    let lookup = table();
    let s: Vec<(Vec3, seebeseen::math::Mat3)> = states().iter().map(|(o, t, a)| (o - t, a.ned_to_body())).collect();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for (l, c) in &s {
            acc += lookup.area_ft2_body(&(c * l));
        }
        divan::black_box(acc)
    });
}

/// `math::fast_trig::sin_cos` on angles in (−π, π) (items = calls).
#[divan::bench]
fn sin_cos_fast(b: divan::Bencher) {
    let x = angles();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for &a in &x {
            let (s, c) = seebeseen::math::fast_trig::sin_cos(a);
            acc += s + c;
        }
        divan::black_box(acc)
    });
}

/// libm `f64::sin_cos` on the same angles.
#[divan::bench]
fn sin_cos_libm(b: divan::Bencher) {
    let x = angles();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for &a in &x {
            let (s, c) = divan::black_box(a).sin_cos();
            acc += s + c;
        }
        divan::black_box(acc)
    });
}

/// `math::fast_trig::atan2` on random directions.
#[divan::bench]
fn atan2_fast(b: divan::Bencher) {
    let x = angles();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for w in x.windows(2) {
            acc += seebeseen::math::fast_trig::atan2(w[0], w[1]);
        }
        divan::black_box(acc)
    });
}

/// libm `f64::atan2` on the same directions.
#[divan::bench]
fn atan2_libm(b: divan::Bencher) {
    let x = angles();
    b.counter(ItemsCount::new(N)).bench(|| {
        let mut acc = 0.0;
        for w in x.windows(2) {
            acc += divan::black_box(w[0]).atan2(w[1]);
        }
        divan::black_box(acc)
    });
}

fn angles() -> Vec<f64> {
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    (0..N).map(|_| r.random_range(-3.1..3.1)).collect()
}
