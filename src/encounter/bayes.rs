//! Per-aircraft sampling from an em-model-manned-bayes model file ([`BayesSampler`], spec
//! `encounters.md` §1.3–1.7): initial
//! Bayesian network with presets and prior 0, 1 s dynamic network, within-bin resampling,
//! dediscretisation, altitude in layer, the vertical-rate redraw, conversion to controls.

use rand::Rng;

use super::model_file::{CountTable, EncounterModel};
use super::sample::{AircraftSample, SampleError, u01_open};
use crate::math::Real;
use crate::rng::Stream;
use crate::units::{G_FTPS2, RAD_PER_DEG, S_PER_MIN, encounter::FTPS_PER_KT};

/// How the dynamic network picks the count column each second (§1.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DbnSemantics {
    /// The parents' current values select the column every second (v1.3; a true Markov chain).
    #[default]
    Markov,
    /// em-model-manned-bayes v1.4.0…HEAD: the column is fixed from the initial state and every
    /// second is drawn i.i.d. from it.
    HeadCompat,
}

/// What to do when the selected count column is all zero (§1.3 gotcha).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ZeroColumnPolicy {
    /// Discard this aircraft's draw and sample it again from scratch: the model has no data for
    /// the parent configuration, so the sample is conditioned on staying where it has data.
    #[default]
    Redraw,
    /// MATLAB behaviour: bin 1.
    FirstBin,
    /// Keep the variable's current bin (no data, no change).
    Hold,
}

/// The quantities the sampler needs from a model, with options.
#[derive(Debug, Clone)]
pub struct BayesSampler {
    model: EncounterModel,
    presets: Vec<Option<usize>>,
    alt_layers_ft: Vec<[Real; 2]>,
    dbn: DbnSemantics,
    zero_column: ZeroColumnPolicy,
    idx_l: usize,
    idx_v: usize,
    /// Initial indices of vdot, hdot, psidot (the controls), in that order.
    idx_ctrl: [usize; 3],
    /// Transition index of each control's `(t+1)` variable.
    next_ctrl: [usize; 3],
    /// Round level initial altitudes to 500 ft (tool `quantize…Alt500`, §1.7 step 2).
    quantize_alt_500: bool,
}

/// Maximum redraws of one aircraft before giving up.
const MAX_REDRAWS: usize = 100_000;

const LABELS: [&str; 7] = ["\"G\"", "\"A\"", "\"L\"", "\"v\"", "\"\\dot v\"", "\"\\dot h\"", "\"\\dot \\psi\""];

impl BayesSampler {
    /// A sampler with presets G = `g`, A = `a` (1-based, as in the tool: G = 1, A = 4),
    /// `alt_layers_ft[L−1] = [lo, hi]` ft AGL.
    pub fn new(
        model: EncounterModel,
        g: usize,
        a: usize,
        alt_layers_ft: Vec<[Real; 2]>,
        dbn: DbnSemantics,
        zero_column: ZeroColumnPolicy,
    ) -> Result<Self, SampleError> {
        let find = |l: &str| model.variable(l).ok_or_else(|| SampleError::Model(format!("model has no variable {l}")));
        let idx = LABELS.iter().map(|l| find(l)).collect::<Result<Vec<_>, _>>()?;
        let n = model.initial.labels.len();
        let r = &model.initial.r;
        if g == 0 || g > r[idx[0]] || a == 0 || a > r[idx[1]] {
            return Err(SampleError::Model(format!(
                "presets G = {g}, A = {a} out of range (G in 1..={}, A in 1..={})",
                r[idx[0]], r[idx[1]]
            )));
        }
        if alt_layers_ft.len() != r[idx[2]] {
            return Err(SampleError::Model(format!(
                "{} altitude layers given, the model's L has {} bins",
                alt_layers_ft.len(),
                r[idx[2]]
            )));
        }
        for (k, &c) in idx.iter().enumerate().skip(3) {
            if model.boundaries[c].is_empty() {
                return Err(SampleError::Model(format!("variable {} has no bin edges", LABELS[k])));
            }
        }
        let mut presets = vec![None; n];
        presets[idx[0]] = Some(g - 1);
        presets[idx[1]] = Some(a - 1);
        for (v, p) in presets.iter().enumerate() {
            if p.is_some() && model.initial.parents[v].iter().any(|q| presets[*q].is_none()) {
                return Err(SampleError::Model(format!("preset {} has unset parents", LABELS[v])));
            }
        }
        let mut next_ctrl = [0; 3];
        for (k, &c) in idx[4..7].iter().enumerate() {
            next_ctrl[k] = model
                .temporal_map
                .iter()
                .find(|(t, _)| *t == c)
                .map(|(_, t1)| *t1)
                .ok_or_else(|| SampleError::Model(format!("no (t+1) variable for {}", LABELS[c])))?;
        }
        Ok(Self {
            model,
            presets,
            alt_layers_ft,
            dbn,
            zero_column,
            idx_l: idx[2],
            idx_v: idx[3],
            idx_ctrl: [idx[4], idx[5], idx[6]],
            next_ctrl,
            quantize_alt_500: false,
        })
    }

    /// Enables the optional 500-ft altitude quantisation of level aircraft (spec §1.7 step 2,
    /// the tool's `quantizeOwnshipAlt500` / `quantizeIntruderAlt500`; off by default as in
    /// every shipped config): when the initial vertical rate is exactly 0 (zero bin), the
    /// initial height is rounded with [`quantize_alt_500_ft`].
    pub fn with_quantized_altitude(mut self, on: bool) -> Self {
        self.quantize_alt_500 = on;
        self
    }

    /// The model.
    pub fn model(&self) -> &EncounterModel {
        &self.model
    }

    /// Samples the initial network only; returns 0-based bins per initial variable.
    pub fn sample_initial_bins(&self, rng: &mut Stream) -> Result<Vec<usize>, SampleError> {
        for _ in 0..MAX_REDRAWS {
            if let Some(x) = self.try_initial(rng) {
                return Ok(x);
            }
        }
        Err(SampleError::TooManyRedraws(MAX_REDRAWS))
    }

    fn try_initial(&self, rng: &mut Stream) -> Option<Vec<usize>> {
        let net = &self.model.initial;
        let mut x = vec![0usize; net.r.len()];
        for &v in &net.order {
            x[v] = match self.presets[v] {
                Some(b) => b,
                None => {
                    let t = net.tables[v].as_ref()?;
                    match draw(t, t.column(&x), rng) {
                        Some(b) => b,
                        None if self.zero_column == ZeroColumnPolicy::FirstBin => 0,
                        None => return None,
                    }
                }
            };
        }
        Some(x)
    }

    /// One aircraft: initial conditions and 1 Hz controls for `duration_s` seconds (§1.7).
    pub fn sample(&self, rng: &mut Stream, duration_s: u32) -> Result<AircraftSample, SampleError> {
        self.sample_if(rng, duration_s, &|_, _| true)?.ok_or(SampleError::TooManyRedraws(MAX_REDRAWS))
    }

    /// Like [`BayesSampler::sample`], but returns `Ok(None)` as soon as the initial height (ft)
    /// and speed (ft/s) fail `accept`, before the dynamic network is run (cheap early rejection
    /// for filters that must hold at t = 0).
    pub fn sample_if(
        &self,
        rng: &mut Stream,
        duration_s: u32,
        accept: &dyn Fn(Real, Real) -> bool,
    ) -> Result<Option<AircraftSample>, SampleError> {
        for _ in 0..MAX_REDRAWS {
            match self.try_sample(rng, duration_s, accept)? {
                Draw::Sample(s) => return Ok(Some(*s)),
                Draw::Rejected => return Ok(None),
                Draw::Redraw => {}
            }
        }
        Err(SampleError::TooManyRedraws(MAX_REDRAWS))
    }

    fn value(&self, var: usize, bin: usize, rng: &mut Stream) -> Real {
        if self.model.zero_bins[var] == Some(bin) {
            return 0.0;
        }
        let e = &self.model.boundaries[var];
        e[bin] + rng.random::<Real>() * (e[bin + 1] - e[bin])
    }

    fn try_sample(
        &self,
        rng: &mut Stream,
        duration_s: u32,
        accept: &dyn Fn(Real, Real) -> bool,
    ) -> Result<Draw, SampleError> {
        let Some(x0) = self.try_initial(rng) else { return Ok(Draw::Redraw) };
        let n = x0.len();
        let trans = &self.model.transition;
        let mut xt = vec![0usize; trans.r.len()];
        xt[..n].copy_from_slice(&x0);
        let tables: Vec<&CountTable> = self
            .next_ctrl
            .iter()
            .map(|&j| {
                trans.tables[j].as_ref().ok_or_else(|| SampleError::Model("transition variable without counts".into()))
            })
            .collect::<Result<_, _>>()?;
        let fixed_cols: [usize; 3] = std::array::from_fn(|k| tables[k].column(&xt));
        // Initial continuous values.
        let v_kt = self.value(self.idx_v, x0[self.idx_v], rng);
        let mut vals = [0.0; 3];
        for k in 0..3 {
            vals[k] = self.value(self.idx_ctrl[k], x0[self.idx_ctrl[k]], rng);
        }
        let layer = self.alt_layers_ft[x0[self.idx_l]];
        let mut h_ft = layer[0] + rng.random::<Real>() * (layer[1] - layer[0]);
        if self.quantize_alt_500 && vals[1] == 0.0 {
            h_ft = quantize_alt_500_ft(h_ft);
        }
        // §1.7 step 3: the vertical rate must stay below the airspeed (initial values).
        if v_kt * 1.68781 <= vals[1].abs() / S_PER_MIN {
            return Ok(Draw::Redraw);
        }
        let v0_ftps = v_kt * FTPS_PER_KT;
        if !accept(h_ft, v0_ftps) {
            return Ok(Draw::Rejected);
        }
        let mut rows: Vec<[Real; 4]> = Vec::with_capacity(32);
        rows.push(control_row(0.0, &vals));
        let rates: [Real; 3] = std::array::from_fn(|k| self.model.resample_rates[self.idx_ctrl[k]]);
        let mut new_bins = [0usize; 3];
        // Markov columns are a pure function of xt: recomputed only after xt changed.
        let mut cols = fixed_cols;
        let mut dirty = false;
        for t in 1..duration_s {
            if dirty && self.dbn == DbnSemantics::Markov {
                cols = std::array::from_fn(|k| tables[k].column(&xt));
                dirty = false;
            }
            for k in 0..3 {
                new_bins[k] = match draw(tables[k], cols[k], rng) {
                    Some(b) => b,
                    None => match self.zero_column {
                        ZeroColumnPolicy::Redraw => return Ok(Draw::Redraw),
                        ZeroColumnPolicy::FirstBin => 0,
                        ZeroColumnPolicy::Hold => xt[self.idx_ctrl[k]],
                    },
                };
            }
            let mut changed = false;
            for k in 0..3 {
                let var = self.idx_ctrl[k];
                let resample = rng.random::<Real>() < rates[k];
                if new_bins[k] != xt[var] || resample {
                    vals[k] = self.value(var, new_bins[k], rng);
                    changed = true;
                }
                dirty |= xt[var] != new_bins[k] || xt[self.next_ctrl[k]] != new_bins[k];
                xt[var] = new_bins[k];
                xt[self.next_ctrl[k]] = new_bins[k];
            }
            if changed {
                rows.push(control_row(t as Real, &vals));
            }
        }
        let pitch = (rows[0][1] / v0_ftps).asin();
        let bank = (v0_ftps * rows[0][2] / G_FTPS2).atan();
        AircraftSample::new(v0_ftps, h_ft, pitch, bank, rows[0][3], rows).map(|a| Draw::Sample(Box::new(a)))
    }
}

enum Draw {
    Sample(Box<AircraftSample>),
    Rejected,
    Redraw,
}

/// Rounds a height to a multiple of 500 ft (spec §1.7 step 2): with the remainder
/// `ρ = h − 500·⌊h/500⌋ ∈ [0, 500)`, h rounds **up** when ρ > 250 ft and down otherwise, so an
/// exact tie (ρ = 250 ft) rounds down. Heights in ft; any finite h (negative heights follow the
/// same floor-based rule).
pub fn quantize_alt_500_ft(h_ft: Real) -> Real {
    let base = 500.0 * (h_ft / 500.0).floor();
    if h_ft - base > 250.0 { base + 500.0 } else { base }
}

/// `[t_s, dh_ftps, dpsi_radps, dv_ftps2]` from (vdot kt/s, hdot ft/min, psidot deg/s).
fn control_row(t_s: Real, vals: &[Real; 3]) -> [Real; 4] {
    [t_s, vals[1] / S_PER_MIN, vals[2] * RAD_PER_DEG, vals[0] * FTPS_PER_KT]
}

/// Inverse-CDF draw from column `j`: the first bin whose cumulative count ≥ U·total,
/// U ∈ (0, 1). `None` for an all-zero column.
fn draw(t: &CountTable, j: usize, rng: &mut Stream) -> Option<usize> {
    let cum = t.column_cumulative(j);
    let total = cum[t.r - 1];
    if total <= 0.0 {
        return None;
    }
    let target = u01_open(rng) * total;
    Some(cum.iter().position(|&c| c >= target).unwrap_or(t.r - 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn altitude_quantisation_ties_round_down() {
        for (h, q) in [
            (0.0, 0.0),
            (250.0, 0.0),
            (250.000_000_001, 500.0),
            (749.0, 500.0),
            (750.0, 500.0),
            (750.5, 1000.0),
            (1000.0, 1000.0),
            (1249.999, 1000.0),
            (1250.0, 1000.0),
            (1250.001, 1500.0),
            (4999.0, 5000.0),
            (3123.4, 3000.0),
            (-100.0, 0.0),
            (-300.0, -500.0),
        ] {
            assert_eq!(quantize_alt_500_ft(h), q, "h = {h}");
        }
    }

    proptest::proptest! {
        /// The result is a multiple of 500 ft within 250 ft of the input.
        #[test]
        fn quantised_altitude_is_nearest_multiple(h in -1e4f64..2e4) {
            let q = quantize_alt_500_ft(h);
            proptest::prop_assert_eq!(q % 500.0, 0.0);
            proptest::prop_assert!((q - h).abs() <= 250.0);
            proptest::prop_assert!((q - h).abs() < 250.0 || q < h);
        }
    }

    #[test]
    fn draw_follows_counts_and_skips_empty_bins() {
        let t = CountTable {
            parents: vec![],
            strides: vec![],
            r: 4,
            q: 1,
            counts: vec![0.0, 1.0, 0.0, 3.0],
            cumulative: vec![0.0, 1.0, 1.0, 4.0],
        };
        let mut rng = stream(1, 1, Purpose("test/draw"));
        let mut hits = [0usize; 4];
        for _ in 0..40_000 {
            hits[draw(&t, 0, &mut rng).unwrap()] += 1;
        }
        assert_eq!((hits[0], hits[2]), (0, 0));
        let p1 = hits[1] as f64 / 40_000.0;
        assert!((p1 - 0.25).abs() < 4.0 * (0.25f64 * 0.75 / 40_000.0).sqrt(), "{p1}");
    }
}
