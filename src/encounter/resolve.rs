//! Resolution of an [`EncounterConfig`] into a [`Generator`]: values validated, bins built,
//! model files found (`--model` paths, the config's folder, `models/encounter/`, the embedded
//! copies), loaded and checked against their pinned sha256.

use std::path::{Path, PathBuf};

use super::aircraft::AircraftModel;
use super::bayes::BayesSampler;
use super::config::{ConfigError, EncounterConfig, SYNTHETIC};
use super::drone::{DRONE, DRONE_PROVENANCE};
use super::embedded::{EMBEDDED_MODELS, embedded_label, embedded_model};
use super::filter::AircraftFilter;
use super::format::ModelProvenance;
use super::generate::Generator;
use super::model_file::EncounterModel;
use super::pairing::PairingConfig;
use super::weight::Bins;
use crate::io::{Located, Location};
use crate::units::encounter::FT_PER_NMI;

impl EncounterConfig {
    /// Validates and loads the models: `model_paths` are files (matched by file name) or
    /// directories searched for the configured names; `config_dir` is searched last.
    pub fn resolve(
        &self,
        path: &Path,
        model_paths: &[PathBuf],
        config_dir: Option<&Path>,
    ) -> Result<Generator, Located<ConfigError>> {
        let bad =
            |key: &str, msg: String| Located::new(Location::file(path).with_field(key), ConfigError::Invalid(msg));
        if self.duration_s == 0 || self.t_cpa_s == 0 || self.t_cpa_s >= self.duration_s || self.duration_s > 3600 {
            return Err(bad(
                "t_cpa_s",
                format!(
                    "t_cpa_s {} / duration_s {} (expected 0 < t_cpa_s < duration_s ≤ 3600)",
                    self.t_cpa_s, self.duration_s
                ),
            ));
        }
        let hmd = Bins::new(&self.hmd_edges_ft, &self.hmd_proportions).map_err(|m| bad("hmd_edges_ft", m))?;
        let vmd = Bins::new(&self.vmd_edges_ft, &self.vmd_proportions).map_err(|m| bad("vmd_edges_ft", m))?;
        let max_hmd_ft = self.max_hmd_nmi * FT_PER_NMI;
        if max_hmd_ft.is_nan() || max_hmd_ft <= 0.0 || self.hmd_edges_ft.iter().any(|e| e.abs() > max_hmd_ft) {
            return Err(bad(
                "max_hmd_nmi",
                format!("{} nmi (expected > 0 and covering the HMD edges)", self.max_hmd_nmi),
            ));
        }
        if self.min_initial_range_nmi.is_nan() || self.min_initial_range_nmi < 0.0 {
            return Err(bad("min_initial_range_nmi", format!("{} (expected ≥ 0 nmi)", self.min_initial_range_nmi)));
        }
        for (k, v) in [
            ("hmd_tolerance_ft", self.hmd_tolerance_ft),
            ("vmd_tolerance_ft", self.vmd_tolerance_ft),
            ("tca_margin_s", self.tca_margin_s),
        ] {
            if v.is_nan() || v < 0.0 {
                return Err(bad(k, format!("{v} (expected ≥ 0)")));
            }
        }
        if self.max_trials == 0 {
            return Err(bad("max_trials", "0 (expected ≥ 1)".into()));
        }
        let mut models = Vec::new();
        let mut filters = Vec::new();
        let mut provenance = Vec::new();
        for (role, ac) in [("ownship", &self.ownship), ("intruder", &self.intruder)] {
            let key = |k: &str| format!("{role}.{k}");
            let f =
                AircraftFilter { alt_ft: [ac.min_alt_ft, ac.max_alt_ft], speed_kt: [ac.min_speed_kt, ac.max_speed_kt] };
            for (k, r) in [("min_alt_ft", f.alt_ft), ("min_speed_kt", f.speed_kt)] {
                if let [Some(lo), Some(hi)] = r {
                    if lo.is_nan() || hi.is_nan() || lo > hi {
                        return Err(bad(&key(k), format!("range [{lo}, {hi}] is empty: no encounter can pass")));
                    }
                }
            }
            if ac.drone.is_some() && ac.model != DRONE {
                return Err(bad(
                    &key("drone"),
                    format!(
                        "section given with model = {:?} (expected model = \"drone\", or no [{role}.drone])",
                        ac.model
                    ),
                ));
            }
            if ac.model == DRONE {
                if ac.quantize_alt_500 {
                    return Err(bad(
                        &key("quantize_alt_500"),
                        "true with the drone model (expected false: quantisation applies to model files only)".into(),
                    ));
                }
                let d = ac.drone.clone().unwrap_or_default();
                let at = |(k, m): (&str, String)| bad(&key(&format!("drone.{k}")), m);
                d.validate().map_err(at)?;
                d.check_filter(&f).map_err(at)?;
                models.push(AircraftModel::Drone(d));
                provenance.push(ModelProvenance {
                    role: role.into(),
                    class: ac.class.clone(),
                    file: DRONE_PROVENANCE.into(),
                    sha256: String::new(),
                    embedded: false,
                });
            } else if ac.model == SYNTHETIC {
                if ac.quantize_alt_500 {
                    return Err(bad(
                        &key("quantize_alt_500"),
                        "true with the synthetic model (expected false: quantisation applies to model files only)"
                            .into(),
                    ));
                }
                let s = ac.synthetic.clone().unwrap_or_default();
                s.validate().map_err(|m| bad(&key("synthetic"), m))?;
                models.push(AircraftModel::Synthetic(s));
                provenance.push(ModelProvenance {
                    role: role.into(),
                    class: ac.class.clone(),
                    file: "builtin-synthetic".into(),
                    sha256: String::new(),
                    embedded: false,
                });
            } else {
                let found = find_model(&ac.model, model_paths, config_dir)
                    .map_err(|e| Located::new(Location::file(path).with_field(key("model")), e))?;
                let (model, file, embedded) = match found {
                    Found::File(p) => (EncounterModel::read(&p), p, false),
                    Found::Embedded(bytes) => {
                        let label = PathBuf::from(embedded_label(&ac.model));
                        (EncounterModel::from_bytes(bytes, &label), label, true)
                    }
                };
                let model = model.map_err(|e| {
                    Located::new(Location::file(path).with_field(key("model")), ConfigError::Model(Box::new(e)))
                })?;
                if let Some(pin) = &ac.model_sha256 {
                    if !pin.eq_ignore_ascii_case(&model.sha256) {
                        return Err(Located::new(
                            Location::file(path).with_field(key("model_sha256")),
                            ConfigError::Checksum(format!(
                                "{}: sha256 {} differs from the pinned {pin}",
                                file.display(),
                                model.sha256
                            )),
                        ));
                    }
                }
                provenance.push(ModelProvenance {
                    role: role.into(),
                    class: ac.class.clone(),
                    file: ac.model.clone(),
                    sha256: model.sha256.clone(),
                    embedded,
                });
                let s = BayesSampler::new(
                    model,
                    ac.preset_g,
                    ac.preset_a,
                    ac.alt_layers_ft.clone(),
                    ac.dbn,
                    ac.zero_column,
                )
                .map_err(|e| bad(&key("model"), e.to_string()))?
                .with_quantized_altitude(ac.quantize_alt_500);
                models.push(AircraftModel::Bayes(Box::new(s)));
            }
            filters.push(f);
        }
        let pairing = PairingConfig {
            duration_s: self.duration_s,
            t_cpa_s: self.t_cpa_s,
            hmd,
            vmd,
            max_hmd_ft,
            min_r0_ft: self.min_initial_range_nmi * FT_PER_NMI,
            filters: [filters[0], filters[1]],
            filter_mode: self.filter_mode,
            hmd_tolerance_ft: self.hmd_tolerance_ft,
            vmd_tolerance_ft: self.vmd_tolerance_ft,
            elliptic: self.elliptic,
            tca_check: self.tca_check,
            tca_margin_s: self.tca_margin_s,
            max_trials: self.max_trials,
            vmd_screen: self.vmd_screen,
        };
        let mut it = models.into_iter();
        let (Some(m0), Some(m1)) = (it.next(), it.next()) else {
            return Err(bad("ownship", "internal: two models expected".into()));
        };
        let echo = serde_json::to_value(self).unwrap_or(serde_json::Value::Null);
        let name = if self.is_synthetic() && !self.name.contains("synthetic") {
            format!("{} (synthetic)", self.name)
        } else {
            self.name.clone()
        };
        Ok(Generator::new(
            name,
            pairing,
            [m0, m1],
            [self.ownship.class.clone(), self.intruder.class.clone()],
            provenance,
            echo,
        ))
    }
}

/// Where a model file was found.
enum Found {
    File(PathBuf),
    Embedded(&'static [u8]),
}

/// Search order: an absolute `name`; the `--model` / `model_dir` paths (files matched by
/// file name, directories joined with `name`); the config's folder; `models/encounter/` (of
/// the working directory); the copy embedded in the binary (`super::embedded`).
fn find_model(name: &str, paths: &[PathBuf], config_dir: Option<&Path>) -> Result<Found, ConfigError> {
    let mut looked = Vec::new();
    let direct = Path::new(name);
    if direct.is_absolute() && direct.is_file() {
        return Ok(Found::File(direct.to_path_buf()));
    }
    let mut dirs: Vec<PathBuf> = Vec::new();
    for p in paths {
        if p.is_file() {
            if p.file_name().is_some_and(|f| Some(f) == direct.file_name()) {
                return Ok(Found::File(p.clone()));
            }
            looked.push(p.display().to_string());
        } else {
            dirs.push(p.clone());
        }
    }
    if let Some(d) = config_dir {
        dirs.push(d.to_path_buf());
    }
    dirs.push(PathBuf::from("models/encounter"));
    for d in dirs {
        let c = d.join(name);
        if c.is_file() {
            return Ok(Found::File(c));
        }
        looked.push(d.display().to_string());
    }
    if let Some(bytes) = embedded_model(name) {
        return Ok(Found::Embedded(bytes));
    }
    let names: Vec<&str> = EMBEDDED_MODELS.iter().map(|(n, _)| *n).collect();
    let looked = format!("{}; embedded in this build: {}", looked.join(", "), names.join(", "));
    Err(ConfigError::ModelNotFound { name: name.into(), looked })
}
