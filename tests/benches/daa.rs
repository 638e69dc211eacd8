//! DAIDALUS-compatible evaluation speed (docs/daa.md, "Performance"): fresh evaluation per state,
//! one core. `cargo bench --bench daa`.
//!
//! States follow the sampling of the reference vectors (60 % random geometry within 8 nmi,
//! 40 % converging with CPA in 20–120 s), drawn from a fixed seed.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use seebeseen::daa::config::AlertLevel;
use seebeseen::daa::detector::{Detector, WcvKind, WcvTable};
use seebeseen::daa::guidance::{degas_codes, to_units};
use seebeseen::daa::{Alerter, Config, Evaluation, Region, TrafficState, UserState, si};

fn main() {
    divan::main();
}

/// The DEGAS noncoop configuration (avoidance.md §2.2) built in code.
fn noncoop() -> Config {
    let table = |z_ft: f64| WcvTable { dthr_m: 0.55002 * si::NMI, zthr_m: z_ft * si::FT, tthr_s: 0.0, tcoa_s: 0.0 };
    let level = |z_ft, at, eat, region| AlertLevel {
        detector: Detector::Wcv(WcvKind::Taumod, table(z_ft)),
        alerting_time_s: at,
        early_alerting_time_s: eat,
        region,
        spreads: [0.0; 4],
    };
    Config {
        min_alt: 0.0,
        min_horizontal_recovery: 0.55002 * si::NMI,
        min_vertical_recovery: 450.0 * si::FT,
        ca_bands: true,
        corrective_region: Region::Mid,
        alerters: vec![Alerter {
            name: "DEGAS".into(),
            levels: vec![
                level(750.0, 60.0, 75.0, Region::None),
                level(450.0, 60.0, 75.0, Region::Mid),
                level(450.0, 30.0, 55.0, Region::Near),
            ],
        }],
        ..Config::default()
    }
}

fn states(n: usize) -> Vec<(TrafficState, TrafficState)> {
    let mut rng = ChaCha8Rng::seed_from_u64(2010001);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let vel = |rng: &mut ChaCha8Rng| {
            let gs: f64 =
                if rng.random::<f64>() < 0.15 { rng.random_range(20.0..60.0) } else { rng.random_range(40.0..250.0) };
            let trk: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let vz = if rng.random::<f64>() < 0.6 { 0.0 } else { rng.random_range(-1500.0..1500.0) };
            (gs * trk.sin(), gs * trk.cos(), vz)
        };
        let (ox, oy, oz) = vel(&mut rng);
        let (ix, iy, iz) = vel(&mut rng);
        let alt = rng.random_range(200.0..4000.0);
        let dz: f64 =
            if rng.random::<f64>() < 0.6 { rng.random_range(-500.0..500.0) } else { rng.random_range(-1000.0..1000.0) };
        let (sx, sy) = if rng.random::<f64>() < 0.6 {
            let r: f64 = rng.random_range(0.05..8.0);
            let b: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            (r * b.sin(), r * b.cos())
        } else {
            // Intruder on a straight relative track reaching CPA at t with miss m (nmi, kt).
            let t: f64 = rng.random_range(20.0..120.0) / 3600.0;
            let m: f64 = rng.random_range(0.0..0.5);
            let (rx, ry) = (ix - ox, iy - oy);
            let rv = (rx * rx + ry * ry).sqrt().max(10.0);
            let side = if rng.random::<bool>() { 1.0 } else { -1.0 };
            (-rx * t + side * m * ry / rv, -ry * t - side * m * rx / rv)
        };
        let own = UserState { sz_ft: alt, vx_kt: ox, vy_kt: oy, vz_fpm: oz, ..Default::default() };
        let intr = UserState { sx_nmi: sx, sy_nmi: sy, sz_ft: (alt + dz).max(100.0), vx_kt: ix, vy_kt: iy, vz_fpm: iz };
        out.push((TrafficState::from_user(&own), TrafficState::from_user(&intr)));
    }
    out
}

const N: usize = 300;

#[divan::bench(sample_count = 30)]
fn degas_pattern_per_300_states(bencher: divan::Bencher) {
    let cfg = noncoop();
    let st = states(N);
    bencher.bench(|| {
        let mut acc = 0i64;
        for (own, intr) in &st {
            let e = Evaluation::new(&cfg, 1, *own, *intr).unwrap();
            let a = e.alert_level();
            let h = e.hdir_bands();
            let al = e.alt_bands();
            let trk = own.v.trk().to_degrees().rem_euclid(360.0);
            let c = degas_codes(&to_units(&h.bands, si::DEG), &to_units(&al.bands, si::FT), trk, own.s.z / si::FT);
            acc += a as i64 + i64::from(c.heading[135]);
        }
        divan::black_box(acc)
    });
}

#[divan::bench(sample_count = 30)]
fn all_four_families_per_300_states(bencher: divan::Bencher) {
    let cfg = noncoop();
    let st = states(N);
    bencher.bench(|| {
        let mut acc = 0usize;
        for (own, intr) in &st {
            let e = Evaluation::new(&cfg, 1, *own, *intr).unwrap();
            acc += e.alert_level();
            acc += e.hdir_bands().bands.len() + e.hs_bands().bands.len();
            acc += e.vs_bands().bands.len() + e.alt_bands().bands.len();
            acc += e.level_conflicts().len();
        }
        divan::black_box(acc)
    });
}

#[divan::bench(sample_count = 30)]
fn direction_bands_per_300_states(bencher: divan::Bencher) {
    let cfg = noncoop();
    let st = states(N);
    bencher.bench(|| {
        st.iter().map(|(o, i)| Evaluation::new(&cfg, 1, *o, *i).unwrap().hdir_bands().bands.len()).sum::<usize>()
    });
}

#[divan::bench(sample_count = 30)]
fn altitude_bands_per_300_states(bencher: divan::Bencher) {
    let cfg = noncoop();
    let st = states(N);
    bencher.bench(|| {
        st.iter().map(|(o, i)| Evaluation::new(&cfg, 1, *o, *i).unwrap().alt_bands().bands.len()).sum::<usize>()
    });
}
