//! Area lookups per second, including the attitude transform (target ≥ 20 M/s/core;
//! docs/acquisition.md, "Speed").
//!
//! `cargo bench -p seebeseen --bench lookup`
//!
//! The batched looks the closed loop runs (`look::batch::step_pair_looks`) are measured in the
//! `acquisition` bench.

use divan::counter::ItemsCount;
use rand::{Rng, SeedableRng};
use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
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
/// bilinear lookup: the "lookup including the attitude transform" of the speed target.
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
