//! Timing rules of the deterministic model (avoidance.md §3.2, §7.2 pilot unit test) and
//! statistical tests of the stochastic model (§3.1, §3.7, §7.3 step 5).

use super::*;

const OWN: OwnState = OwnState { psi_rad: 0.0, h_ft: 1000.0, dh_ftps: 0.0 };

/// Guidance with a band of `code` over relative headings lo..=hi deg.
fn band(lo: i32, hi: i32, code: i32) -> Guidance {
    let mut g = Guidance::default();
    for d in lo..=hi {
        g.heading_codes[(d + 135) as usize] = code;
    }
    g
}

struct Run {
    decisions: Vec<f64>,
    first_release_s: Option<f64>,
    out: PilotOutput,
}

/// Ticks 0..n with the filtered level from `level(t)`.
fn run(cfg: &PilotConfig, key: PilotKey, g: &Guidance, n: u32, level: impl Fn(u32) -> u8, trig: Option<f64>) -> Run {
    let mut p = PilotModel::new(cfg.clone(), key);
    let mut r = Run { decisions: vec![], first_release_s: None, out: PilotOutput::default() };
    for k in 0..n {
        let before = p.decisions();
        let inp = PilotInput {
            t_s: f64::from(k),
            own: OWN,
            daa_alert_level: level(k),
            guidance: g,
            valid: true,
            visual_trigger_s: trig,
        };
        let out = p.tick(&inp);
        if p.decisions() > before {
            r.decisions.push(f64::from(k));
        }
        if out.maneuver_flag && r.first_release_s.is_none() {
            r.first_release_s = Some(f64::from(k));
        }
        r.out = out;
    }
    r
}

fn key(i: u64) -> PilotKey {
    PilotKey { seed: 2026, encounter_id: i, aircraft: 0 }
}

#[test]
fn deterministic_corrective_and_warning_delays() {
    let cfg = PilotConfig::new(PilotParams::deterministic(false));
    let g = band(-10, 10, 3);
    // Corrective from t = 20: decision +16, release +19; then a decision every 10 s.
    let r = run(&cfg, key(0), &g, 60, |k| if k >= 20 { 2 } else { 0 }, None);
    assert_eq!(r.decisions, vec![36.0, 46.0, 56.0]);
    assert_eq!(r.first_release_s, Some(39.0));
    // Warning: the coordination delay is skipped: decision +5, release +8.
    let r = run(&cfg, key(0), &g, 40, |k| if k >= 20 { 3 } else { 0 }, None);
    assert_eq!(r.decisions[0], 25.0);
    assert_eq!(r.first_release_s, Some(28.0));
    // The minimum turn is chosen: ±11° tie → left (probLeftTurn = 1); +30° buffer (not noBuffer).
    let t = r.out.turn.unwrap();
    assert_eq!(t.desired_heading_deg, -40.0);
    assert!(r.out.altitude.is_none());
}

#[test]
fn deterministic_short_pulses_give_no_maneuver() {
    // §7.2: 5 s and 11 s alert pulses do not reach a decision (5 s initial + 11 s coordination).
    let cfg = PilotConfig::degas_integration_test();
    let g = band(-10, 10, 3);
    for len in [5, 11, 16] {
        let r = run(&cfg, key(0), &g, 80, |k| if (20..20 + len).contains(&k) { 2 } else { 0 }, None);
        assert!(r.decisions.is_empty(), "pulse of {len} s");
    }
    // The trigger must still be on at t0 + 16 (c1 > 5 at t0 + 5, then c2 > 11 at t0 + 16).
    let r = run(&cfg, key(0), &g, 80, |k| if (20..37).contains(&k) { 2 } else { 0 }, None);
    assert_eq!(r.decisions[0], 36.0, "17 s pulse decides at its last tick");
}

#[test]
fn visual_trigger_decides_and_releases_at_the_trigger_time() {
    for params in [PilotParams::deterministic(true), PilotParams::stochastic()] {
        let cfg = PilotConfig::new(params).with_trigger(Trigger::Visual);
        let g = band(-10, 10, 3);
        let r = run(&cfg, key(3), &g, 200, |_| 0, Some(30.0));
        assert_eq!(r.decisions[0], 30.0);
        assert_eq!(r.first_release_s, Some(30.0));
        // Later decisions (update gate, level 1 → every 25 s deterministic) are released at once.
        let last = *r.decisions.last().unwrap();
        assert!(r.decisions.len() >= 2, "{:?}", r.decisions);
        assert_eq!(r.out.turn.unwrap().t_s, last);
        let r = run(&cfg, key(3), &g, 60, |_| 2, None);
        assert!(r.decisions.is_empty(), "no acquisition, no maneuver");
    }
}

#[test]
fn invalid_ticks_hold_everything() {
    let cfg = PilotConfig::degas_integration_test();
    let g = band(-10, 10, 3);
    let mut p = PilotModel::new(cfg, key(0));
    for k in 0..40u32 {
        let inp = PilotInput {
            t_s: f64::from(k),
            own: OWN,
            daa_alert_level: 2,
            guidance: &g,
            valid: k % 2 == 0,
            visual_trigger_s: None,
        };
        p.tick(&inp);
    }
    // Only the 20 valid ticks count: trigger at 0, c1 > 5 at the 6th valid tick (t = 10),
    // c2 > 11 at the 12th counted tick after that (t = 32).
    assert_eq!(p.last_decision_s(), Some(32.0));
}

/// P(round(Exp(5)) = n), the rounded initial delay.
fn p_initial(n: u32) -> f64 {
    let f = |x: f64| 1.0 - (-x.max(0.0) / 5.0).exp();
    f(f64::from(n) + 0.5) - f(f64::from(n) - 0.5)
}

#[test]
fn stochastic_delays_have_the_spec_distributions() {
    let cfg = PilotConfig::new(PilotParams::stochastic());
    let n = 20_000u64;
    let d: Vec<DrawnDelays> = (0..n).map(|i| PilotModel::new(cfg.clone(), key(i)).delays()).collect();
    // Initial delay: pmf of round(Exp(5)); binomial se ≤ 0.0021 → 4.5 σ bound 0.01.
    for v in 0..6u32 {
        let got = d.iter().filter(|x| x.initial_s == f64::from(v)).count() as f64 / n as f64;
        assert!((got - p_initial(v)).abs() < 0.01, "initial {v}: {got} vs {}", p_initial(v));
    }
    // Coordination: round(Gamma(5.5, 2)): mean 11.0, var 22 + 1/12 (rounding); se(mean) 0.033.
    let m = d.iter().map(|x| x.coordination_s).sum::<f64>() / n as f64;
    let v = d.iter().map(|x| (x.coordination_s - m).powi(2)).sum::<f64>() / (n - 1) as f64;
    assert!((m - 11.0).abs() < 0.15, "coordination mean {m}");
    assert!((v - 22.08).abs() < 1.2, "coordination var {v}");
}

#[test]
fn stochastic_execution_and_update_delays_are_geometric() {
    // Warning from t = 0: no coordination delay; decision at D_init, release at decision + K,
    // K ~ Geometric(p = 1 − e^{−1/3}) on {0, 1, …} (mean 2.528 s): a per-tick release hazard p,
    // estimated with censoring at the next decision.
    let cfg = PilotConfig::new(PilotParams::stochastic());
    let g = band(-10, 10, 3);
    let n = 4000u64;
    // Release hazard with censoring at the next decision: events / ticks at risk (MLE of p).
    let (mut events, mut at_risk) = (0.0, 0.0);
    let mut gaps = Vec::new();
    for i in 0..n {
        let r = run(&cfg, key(i), &g, 200, |_| 3, None);
        let (Some(&d0), Some(rel)) = (r.decisions.first(), r.first_release_s) else { continue };
        let end = r.decisions.get(1).copied().unwrap_or(200.0);
        if rel < end {
            events += 1.0;
            at_risk += rel - d0 + 1.0;
        } else {
            at_risk += end - d0;
        }
        // Update interval at U = 4 (warning): blocked for e < 6, then p = 0.2835 per tick.
        gaps.extend(r.decisions.windows(2).map(|w| w[1] - w[0]));
    }
    let p = 1.0 - (-1.0f64 / 3.0).exp();
    let hazard = events / at_risk;
    // se ≈ p·sqrt((1 − p)/events) ≈ 0.004 for ~3900 events.
    assert!((hazard - p).abs() < 0.02, "release hazard {hazard} vs {p} ({events} releases)");
    let mean_gap = gaps.iter().sum::<f64>() / gaps.len() as f64;
    let expect = 6.0 + (1.0 - p) / p;
    assert!((mean_gap - expect).abs() < 0.1, "update interval {mean_gap} vs {expect} over {}", gaps.len());
    assert!(gaps.iter().all(|&x| x >= 6.0));
}

/// ln Γ(x) (Lanczos, g = 7, n = 9), for the test's reference integrals.
fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + 7.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// E[f(X)] for X ~ Gamma(k, θ) by the midpoint rule on [0, 40kθ].
fn gamma_expect(k: f64, theta: f64, f: impl Fn(f64) -> f64) -> f64 {
    let n = 400_000;
    let top = 40.0 * k * theta;
    let h = top / n as f64;
    let lg = ln_gamma(k);
    (0..n)
        .map(|i| {
            let x = (i as f64 + 0.5) * h;
            f(x) * ((k - 1.0) * x.ln() - x / theta - lg - k * theta.ln()).exp() * h
        })
        .sum()
}

/// The first decision's released outputs with the `visual` trigger at t = 0 (released at once).
fn first_decision(cfg: &PilotConfig, key: PilotKey, g: &Guidance) -> PilotOutput {
    let mut p = PilotModel::new(cfg.clone().with_trigger(Trigger::Visual), key);
    let inp =
        PilotInput { t_s: 0.0, own: OWN, daa_alert_level: 3, guidance: g, valid: true, visual_trigger_s: Some(0.0) };
    let out = p.tick(&inp);
    assert_eq!(p.decisions(), 1);
    assert!(out.maneuver_flag);
    out
}

#[test]
fn stochastic_turn_choice_and_magnitude() {
    // Band −20…+10: left −21 (larger), right +11 (minimum). preferMin with p 0.8 → right,
    // complying (Gamma(6.21, 9.67) − 30); else left, not complying (Gamma(k, 8.25) − 30 with
    // k = 5.47 documented, 6.21 with the quirk). The desired heading is rounded to 5°.
    let g = band(-20, 10, 3);
    let n = 6000u64;
    for quirk in [false, true] {
        let quirks = PilotQuirks { turn_k_opposite_as_run: quirk, ..Default::default() };
        let cfg = PilotConfig::new(PilotParams::stochastic()).with_quirks(quirks);
        let (mut right, mut left) = (Vec::new(), Vec::new());
        for i in 0..n {
            let out = first_decision(&cfg, key(i), &g);
            let d = out.turn.expect("turn chosen (wcH 0 < wcV 4)").desired_heading_deg;
            if d > 0.0 { right.push(d) } else { left.push(d) }
        }
        let p_right = right.len() as f64 / n as f64;
        assert!((p_right - 0.8).abs() < 0.025, "P(right) {p_right}");
        let round5 = |x: f64| (x / 5.0).round() * 5.0;
        let e_right = gamma_expect(6.21, 9.67, |x| {
            let d = 11.0 + x - 30.0;
            round5(if d > 0.0 { d } else { 11.0 })
        });
        let k_opp = if quirk { 6.21 } else { 5.47 };
        let e_left = gamma_expect(k_opp, 8.25, |x| {
            let d = -21.0 - (x - 30.0);
            round5(if d < 0.0 { d } else { -21.0 })
        });
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        // sd ≈ 24° (right), 22° (left); n ≈ 4800 / 1200 → 4 σ bounds 1.4° / 2.6°.
        assert!((mean(&right) - e_right).abs() < 1.5, "right mean {} vs {e_right}", mean(&right));
        assert!((mean(&left) - e_left).abs() < 2.7, "left mean {} vs {e_left} (quirk {quirk})", mean(&left));
    }
}

#[test]
fn stochastic_plane_choice_is_0_65_when_both_planes_are_blocked() {
    // All heading cells NEAR and altitudes disabled (wcV = 4): preferTurn with P 0.65 picks the
    // turn, otherwise the vertical (nominal-rate) maneuver (§3.6).
    let cfg = PilotConfig::new(PilotParams::stochastic());
    let g = band(-135, 135, 4);
    let n = 5000u64;
    let turns = (0..n).filter(|&i| first_decision(&cfg, key(i), &g).turn.is_some()).count() as f64 / n as f64;
    // se = sqrt(0.65·0.35/5000) = 0.0067.
    assert!((turns - 0.65).abs() < 0.03, "P(turn) {turns}");
    // With a free cell the turn always wins (wcH 0 < wcV 4).
    let g = band(-10, 10, 3);
    assert!((0..200).all(|i| first_decision(&cfg, key(i), &g).turn.is_some()));
}

/// All heading cells NEAR; altitude pairs for h = 1000 ft: 500/1000 ft MID, 1500/2000 ft free.
fn climb_guidance() -> Guidance {
    let mut g = band(-135, 135, 4);
    let alts = [0.0, 0.0, 500.0, 1000.0, 1500.0, 2000.0];
    let lv = [3, 3, 3, 3, 0, 0];
    for j in 0..6 {
        g.alt_pairs[j] = AltitudePair { alt_ft: alts[j], level: lv[j] };
    }
    g
}

#[test]
fn stochastic_altitude_magnitude_and_climb_command() {
    // Minimum climb +500 ft (to the free 1500 ft pair); Δ' = 500 + Y − 1500 with
    // Y ~ Gamma(9.73, 207.98) (mean extra +523.6 ft, §3.1), no reversal, rounded to 100 ft.
    let mut cfg = PilotConfig::new(PilotParams::stochastic());
    cfg.enable_vert_man = true;
    let g = climb_guidance();
    let n = 4000u64;
    let mut d = Vec::new();
    for i in 0..n {
        let out = first_decision(&cfg, key(i), &g);
        assert!(out.turn.is_none(), "wcH 4 > wcV 0: always the vertical plane");
        d.push(out.altitude.unwrap().desired_alt_ft - OWN.h_ft);
    }
    let want = gamma_expect(9.73, 207.98, |y| {
        let x = 500.0 + y - 1500.0;
        ((if x > 0.0 { x } else { 500.0 }) / 100.0).round() * 100.0
    });
    let mean = d.iter().sum::<f64>() / n as f64;
    // sd ≈ 640 ft → se ≈ 10 ft.
    assert!((mean - want).abs() < 45.0, "mean climb {mean} vs {want}");
    // No reversal keeps the sign only: small positive Δ' may round down to 0.
    assert!(d.iter().all(|&x| x >= 0.0 && x % 100.0 == 0.0));
    // Formatter: full 500 ft/min climb while more than 50 ft below the target.
    let out = first_decision(&cfg, key(0), &g);
    let c = CommandFormatter::new().format(&cfg, &out, &OWN, &AircraftCommand::nominal_script(0.0, 0.0, 0.0), 0.0);
    assert!(c.dh_flag && (c.dh_ftps - 500.0 / 60.0).abs() < 1e-12);
}

#[test]
fn vertical_maneuver_is_reused_while_outside_the_band() {
    // §3.5 step 2: a later decision keeps the previous vertical output (same t_s) while its
    // target is still at or above the climb target.
    let mut cfg = PilotConfig::new(PilotParams::deterministic(false)).with_trigger(Trigger::Visual);
    cfg.enable_vert_man = true;
    let r = run(&cfg, key(0), &climb_guidance(), 40, |_| 2, Some(0.0));
    assert!(r.decisions.len() >= 3, "{:?}", r.decisions);
    let alt = r.out.altitude.unwrap();
    assert_eq!((alt.t_s, alt.desired_alt_ft), (0.0, 2000.0), "deterministic: +500 + 500 ft buffer");
}

#[test]
fn same_key_same_run_and_quirk_switches() {
    let cfg = PilotConfig::new(PilotParams::stochastic());
    let g = band(-20, 10, 3);
    let a = run(&cfg, key(5), &g, 150, |k| if k > 10 { 2 } else { 0 }, None);
    let b = run(&cfg, key(5), &g, 150, |k| if k > 10 { 2 } else { 0 }, None);
    assert_eq!((a.decisions.clone(), a.out), (b.decisions, b.out));
    let other = PilotKey { aircraft: 1, ..key(5) };
    let delays = |k: PilotKey| PilotModel::new(cfg.clone(), k).delays();
    assert!((0..20).any(|i| delays(PilotKey { encounter_id: i, ..other }) != delays(key(i))));

    // reseed_each_decision: every decision repeats the same turn draws (§3.7), so with fixed
    // guidance and heading every decision gives the same candidate.
    let q = cfg
        .clone()
        .with_trigger(Trigger::Visual)
        .with_quirks(PilotQuirks { reseed_each_decision: true, ..Default::default() });
    let mut p = PilotModel::new(q, key(9));
    let mut seen = Vec::new();
    for k in 0..400u32 {
        let inp = PilotInput {
            t_s: f64::from(k),
            own: OWN,
            daa_alert_level: 2,
            guidance: &g,
            valid: true,
            visual_trigger_s: Some(0.0),
        };
        let before = p.decisions();
        let out = p.tick(&inp);
        if p.decisions() > before {
            seen.push(out.turn.unwrap().desired_heading_deg);
        }
    }
    assert!(seen.len() > 10 && seen.iter().all(|&x| x == seen[0]), "{seen:?}");

    // t_dec_zero_blocks_release: a decision at exactly t = 0 is never released upstream.
    let warn_at_0 = |quirks: PilotQuirks| {
        let mut params = PilotParams::deterministic(true);
        params.initial_delay.offset_s = 0.0;
        params.exec_min_s = 0.0;
        let c = PilotConfig::new(params).with_quirks(quirks);
        run(&c, key(0), &g, 5, |_| 3, None)
    };
    let up = warn_at_0(PilotQuirks { t_dec_zero_blocks_release: true, ..Default::default() });
    assert_eq!((up.decisions[0], up.first_release_s), (0.0, None));
    let fixed = warn_at_0(PilotQuirks::default());
    assert_eq!(fixed.first_release_s, Some(0.0));
}

#[test]
fn descend_acceptance_quirk() {
    // h = 1000 ft: pairs 0, 0 (no band), 500 (MID), 1000 (MID), 1500, 2000 free. Upstream the
    // zero cells and the ≤ 500 ft pairs are always accepted, so the descend target walks up to
    // 500 ft (level 3, its lower neighbour not worse); fixed, 500 ft is accepted by level only.
    let g = climb_guidance();
    assert_eq!(g.altitude_targets(1000.0, true)[0], (1000.0, 3));
    assert_eq!(g.altitude_targets(1000.0, false)[0], (1000.0, 3));
    let mut g2 = g.clone();
    g2.alt_pairs[2].level = 0; // 500 ft free, 1000 ft MID
    // Fixed: 500 ft (0) is the best below r; the 0-ft cells are no pairs (not even neighbours).
    assert_eq!(g2.altitude_targets(1000.0, false)[0], (500.0, 0));
    // Upstream: the 0-ft cells (level 3) come first; 500 ft is accepted; its lower neighbour
    // (0 ft, level 3) is worse → the target becomes r = 1000 ft.
    assert_eq!(g2.altitude_targets(1000.0, true)[0], (1000.0, 0));
}

/// Counts what a tick asks of its G.
struct Counting<'a> {
    g: &'a Guidance,
    recovery_asked: u32,
    g_asked: u32,
}

impl GuidanceSource for Counting<'_> {
    fn has_heading_recovery(&mut self) -> bool {
        self.recovery_asked += 1;
        self.g.has_heading_recovery()
    }

    fn guidance(&mut self) -> Guidance {
        self.g_asked += 1;
        self.g.clone()
    }
}

/// The lazy tick (G asked only where it matters) equals the eager reference tick (recovery
/// test whenever the enabler is on) tick by tick — outputs, decisions, decision times — for
/// both parameter sets, both triggers, guidance with and without recovery cells, random
/// levels and validity; and it asks for G less often.
#[test]
fn lazy_guidance_ticks_equal_eager_ticks() {
    use rand::{Rng, SeedableRng};
    let gs = [band(-20, 10, 3), band(-60, 40, guidance::CODE_RECOVERY), Guidance::default(), climb_guidance()];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
    let (mut asked_eager, mut asked_lazy, mut decisions) = (0, 0, 0);
    for case in 0..64u64 {
        let params = if case % 2 == 0 { PilotParams::stochastic() } else { PilotParams::deterministic(case % 4 == 1) };
        let cfg = PilotConfig::new(params);
        let cfg = if case % 3 == 0 { cfg.with_trigger(Trigger::Visual) } else { cfg };
        let (mut eager, mut lazy) = (PilotModel::new(cfg.clone(), key(case)), PilotModel::new(cfg, key(case)));
        let trig = Some(f64::from(rng.random_range(0..20u32)));
        for k in 0..300u32 {
            let g = &gs[rng.random_range(0..gs.len())];
            let inp = PilotInput {
                t_s: f64::from(k),
                own: OWN,
                daa_alert_level: rng.random_range(0..4u8),
                guidance: &Guidance::default(),
                valid: rng.random_bool(0.95),
                visual_trigger_s: trig,
            };
            let mut se = Counting { g, recovery_asked: 0, g_asked: 0 };
            let mut sl = Counting { g, recovery_asked: 0, g_asked: 0 };
            let oe = eager.tick_impl(&inp, &mut se, true);
            let ol = lazy.tick_with(&inp, &mut sl);
            assert_eq!(ol, oe, "case {case} tick {k}");
            assert_eq!(lazy.decisions(), eager.decisions(), "case {case} tick {k}");
            assert_eq!(lazy.last_decision_s(), eager.last_decision_s(), "case {case} tick {k}");
            assert!(sl.recovery_asked <= 1 && sl.g_asked <= 1 && se.g_asked == sl.g_asked);
            asked_eager += se.recovery_asked;
            asked_lazy += sl.recovery_asked;
        }
        decisions += eager.decisions();
    }
    assert!(decisions > 500, "{decisions} decisions");
    assert!(asked_lazy * 2 < asked_eager, "recovery asked {asked_lazy} (lazy) vs {asked_eager} (eager)");
}
