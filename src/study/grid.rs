//! Grid expansion: per encounter set, the Cartesian product of the axes (fixed parameters as
//! one-value axes) → [`Configuration`]s with stable slug ids such as `fw-r3-b8500-weighted`
//! (the set prefix, then every axis with two or more values, in the column order).

use serde::{Deserialize, Serialize};

use super::experiment::Experiment;
use crate::acquisition::{Draw, Fov, PostAcquisition, ScanPreset};
use crate::pilot::PilotMode;
use crate::sim::{DaaEquipment, DelayReference, Role, See};

/// One point of the grid: everything that distinguishes a mitigated run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// Unique slug (`configurations.csv` `config_id`, file name under `encounters/`).
    pub id: String,
    /// Index of its encounter set in the experiment.
    pub set: usize,
    /// Encounter-set name.
    pub encounter_set: String,
    /// Area-table source name.
    pub area_source: String,
    /// Ownship airframe (ICAO).
    pub ownship: String,
    /// Intruder airframe (ICAO).
    pub intruder: String,
    /// R, nmi.
    pub visual_range_nmi: f64,
    /// β, sr⁻¹·s⁻¹.
    pub beta_per_sr_s: f64,
    /// Scan.
    pub scan: ScanPreset,
    /// Field of view.
    pub fov: Fov,
    /// Response delay, s.
    pub delay_s: f64,
    /// What the delay is counted to (`maneuver` or `pilot-output`).
    pub delay_reference: DelayReference,
    /// Pilot mode.
    pub pilot: PilotMode,
    /// Who sees.
    pub see: See,
    /// Post-acquisition behaviour.
    pub post_acquisition: PostAcquisition,
    /// Acquisition draw (`per-step` or the DEGAS quirk `degas-cumulative`).
    pub acquisition_draw: Draw,
    /// [ownship, intruder] roles (the set's).
    #[serde(default, skip_serializing_if = "is_pilots")]
    pub roles: [Role; 2],
    /// Drone DAA sensor range, nmi (`None` in a set without a `daa` role: not used).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_range_nmi: Option<f64>,
    /// Drone remote-pilot delay, s (`None` in a set without a `daa` role: not used).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub daa_delay_s: Option<f64>,
}

fn is_pilots(r: &[Role; 2]) -> bool {
    *r == [Role::Pilot; 2]
}

impl Configuration {
    /// Whether an aircraft of this configuration has the `daa` role.
    pub fn has_daa(&self) -> bool {
        self.roles.contains(&Role::Daa)
    }
}

/// The values of one parameter: its axis, else its (normalised) fixed value.
fn values<T: Clone>(axis: &Option<Vec<T>>, fixed: &Option<T>) -> Vec<T> {
    axis.clone().unwrap_or_else(|| fixed.iter().cloned().collect())
}

/// Number formatting in slugs: Rust `{}` of f64 (`3`, `2.5`, `4250`).
fn num(v: f64) -> String {
    format!("{v}")
}

/// Expands the grid. `airframes[i]` are set i's default [ownship, intruder] types (its own keys
/// or the class defaults), `roles[i]` its roles; `[fixed]`/`[axes]` airframes override them, and
/// a set's own axes replace the experiment's for it. The drone parameters (`sensor_range_nmi`,
/// `daa_delay_s`) apply to sets with a `daa` role only: other sets run once per remaining point.
pub fn expand(exp: &Experiment, airframes: &[[String; 2]], roles: &[[Role; 2]]) -> Vec<Configuration> {
    let normalised = exp.normalised();
    let mut out = Vec::new();
    for (si, set) in exp.encounter_sets.iter().enumerate() {
        if exp.axes.encounter_set.as_ref().is_some_and(|list| !list.contains(&set.name)) {
            continue;
        }
        let axes = exp.axes.overlaid(set.axes.as_ref());
        expand_set(exp, &normalised.fixed, &axes, si, &airframes[si], roles[si], &mut out);
    }
    out
}

/// The configurations of set `si` with its parameters `f` (fixed) and `a` (axes).
fn expand_set(
    exp: &Experiment,
    f: &super::experiment::Fixed,
    a: &super::experiment::Axes,
    si: usize,
    airframes: &[String; 2],
    roles: [Role; 2],
    out: &mut Vec<Configuration>,
) {
    let set = &exp.encounter_sets[si];
    let drone = roles.contains(&Role::Daa);
    let drone_values = |axis: &Option<Vec<f64>>, fixed: Option<f64>, default: f64| -> Vec<Option<f64>> {
        match (drone, axis) {
            (false, _) => vec![None],
            (true, Some(v)) => v.iter().copied().map(Some).collect(),
            (true, None) => vec![Some(fixed.unwrap_or(default))],
        }
    };
    let preset_range_nmi = exp.drone_daa().sensor_model().range_nmi;
    let sensor_ranges = drone_values(&a.sensor_range_nmi, f.sensor_range_nmi, preset_range_nmi);
    let daa_delays = drone_values(&a.daa_delay_s, f.daa_delay_s, DaaEquipment::DEFAULT_DELAY_S);
    let ranges = values(&a.visual_range_nmi, &f.visual_range_nmi);
    let betas = values(&a.beta_per_sr_s, &f.beta_per_sr_s);
    let delays = values(&a.delay_s, &f.delay_s);
    let scans = values(&a.scan, &f.scan);
    let fovs = values(&a.fov, &f.fov);
    let sources = values(&a.area_source, &f.area_source);
    let pilots = values(&a.pilot, &f.pilot);
    let sees = values(&a.see, &f.see);
    let posts = values(&a.post_acquisition, &f.post_acquisition);
    let draws = values(&a.acquisition_draw, &Some(f.acquisition_draw.unwrap_or_default()));
    let refs = values(&a.delay_reference, &f.delay_reference);
    let owns = a.ownship.clone().unwrap_or_else(|| vec![f.ownship.clone().unwrap_or(airframes[0].clone())]);
    let ints = a.intruder.clone().unwrap_or_else(|| vec![f.intruder.clone().unwrap_or(airframes[1].clone())]);
    // Axis order = column order; the last axis varies fastest.
    let dims = [
        sources.len(),
        owns.len(),
        ints.len(),
        ranges.len(),
        betas.len(),
        scans.len(),
        fovs.len(),
        delays.len(),
        pilots.len(),
        sees.len(),
        posts.len(),
        draws.len(),
        refs.len(),
        sensor_ranges.len(),
        daa_delays.len(),
    ];
    let mut k = [0usize; 15];
    loop {
        let (src, own, int) = (&sources[k[0]], &owns[k[1]], &ints[k[2]]);
        let (r, b, scan, fov, d) = (ranges[k[3]], betas[k[4]], scans[k[5]], fovs[k[6]], delays[k[7]]);
        let (pilot, see, post, draw) = (pilots[k[8]], sees[k[9]], posts[k[10]], draws[k[11]]);
        let delay_reference = refs[k[12]];
        let (sensor_range_nmi, daa_delay_s) = (sensor_ranges[k[13]], daa_delays[k[14]]);
        let opt = |v: Option<f64>| v.map_or_else(String::new, num);
        let parts = [
            format!("area-{src}"),
            format!("own-{own}"),
            format!("int-{int}"),
            format!("r{}", num(r)),
            format!("b{}", num(b)),
            scan.to_string(),
            format!("fov-{}", fov.slug()),
            format!("d{}", num(d)),
            pilot.to_string(),
            format!("see-{see}"),
            post.to_string(),
            draw.to_string(),
            format!("dref-{delay_reference}"),
            format!("s{}", opt(sensor_range_nmi)),
            format!("dd{}", opt(daa_delay_s)),
        ];
        let mut id = exp.short(si).to_string();
        for (p, n) in parts.iter().zip(dims) {
            if n > 1 {
                id.push('-');
                id.push_str(p);
            }
        }
        out.push(Configuration {
            id,
            set: si,
            encounter_set: set.name.clone(),
            area_source: src.clone(),
            ownship: own.clone(),
            intruder: int.clone(),
            visual_range_nmi: r,
            beta_per_sr_s: b,
            scan,
            fov,
            delay_s: d,
            pilot,
            see,
            post_acquisition: post,
            acquisition_draw: draw,
            delay_reference,
            roles,
            sensor_range_nmi,
            daa_delay_s,
        });
        // Odometer step.
        let mut axis = dims.len();
        loop {
            if axis == 0 {
                break;
            }
            axis -= 1;
            k[axis] += 1;
            if k[axis] < dims[axis] {
                break;
            }
            k[axis] = 0;
        }
        if k.iter().all(|&x| x == 0) {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn study_grid_has_64_configurations_with_unique_slugs() {
        let exp = Experiment::parse(crate::study::STUDY_TOML, std::path::Path::new("study.toml")).unwrap();
        let af = vec![["c172".to_string(), "c172".to_string()], ["r22".to_string(), "r22".to_string()]];
        let g = expand(&exp, &af, &[[Role::Pilot; 2]; 2]);
        assert_eq!(g.len(), 64);
        let ids: std::collections::BTreeSet<_> = g.iter().map(|c| c.id.clone()).collect();
        assert_eq!(ids.len(), 64);
        assert_eq!(g[0].id, "fw-r2-b4250-uniform");
        assert_eq!(g[1].id, "fw-r2-b4250-weighted");
        assert_eq!(g[63].id, "rw-r5-b17000-weighted");
        assert_eq!(g[63].ownship, "r22");
    }

    #[test]
    fn degas_draw_sensitivity_grid_doubles_the_study() {
        let text = include_str!("../../configs/study-degas-draw.toml");
        let exp = Experiment::parse(text, std::path::Path::new("study-degas-draw.toml")).unwrap();
        let af = vec![["c172".to_string(), "c172".to_string()], ["r22".to_string(), "r22".to_string()]];
        let g = expand(&exp, &af, &[[Role::Pilot; 2]; 2]);
        assert_eq!(g.len(), 128);
        assert_eq!(g[0].id, "fw-r2-b4250-uniform-per-step");
        assert_eq!(g[1].id, "fw-r2-b4250-uniform-degas-cumulative");
        assert_eq!(g.iter().filter(|c| c.acquisition_draw == Draw::DegasCumulative).count(), 64);
    }
}
