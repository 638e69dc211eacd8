//! The results-row schema (docs/study.md, "Results directory"): ONE definition of the
//! `configurations.csv` and `encounters/<config_id>.csv` columns, used by the study writer
//! (`study::results`) and the report reader (`report::results`). The column names are the serde
//! field names of [`ConfigurationRow`] and [`EncounterRow`] (checked against
//! [`CONFIGURATION_COLUMNS`] / [`ENCOUNTER_COLUMNS`] by a unit test), so renaming a field renames
//! the column on both sides.
//!
//! Text form: numbers are Rust `{}` of f64 (shortest round-trip form, `NaN` when undefined,
//! `inf`/`-inf` allowed); booleans `0`/`1` (`true`/`false` also read); ids non-negative integers.
//! Readers find columns by header name and ignore unknown columns (extra axes after `see`, kept
//! in [`ConfigurationRow::extra`]); `post_acquisition` may be absent (older results: empty).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::acquisition::{Draw, Fov, PostAcquisition, ScanPreset};
use crate::pilot::PilotMode;
use crate::sim::{DelayReference, Role, See};

mod text;

pub use text::{FieldError, RowError, from_line, from_lines, from_record, header, to_line};
use text::{flag, id, later, num};

/// `encounters/<config_id>.csv` header (the field names of [`EncounterRow`], in order).
pub const ENCOUNTER_COLUMNS: &str = "encounter_id,weight,nom_nmac,mit_nmac,nom_hmd_ft,nom_vmd_ft,nom_tca_s,mit_hmd_ft,\
mit_vmd_ft,mit_tca_s,nom_lowc,mit_lowc,own_acquired,own_t_acq_s,int_acquired,int_t_acq_s,own_t_maneuver_s,\
int_t_maneuver_s";

/// `configurations.csv` header (the field names of [`ConfigurationRow`], in order).
pub const CONFIGURATION_COLUMNS: &str = "config_id,encounter_set,area_source,ownship,intruder,visual_range_nmi,\
beta_per_sr_s,scan,fov,delay_s,pilot,see,post_acquisition,n_encounters,n_failed,n_nominal_nmac,n_mitigated_nmac,rr,\
rr_unresolved,rr_induced,rr_sigma,rr_ci_lo,rr_ci_hi,unresolved_ci_lo,unresolved_ci_hi,induced_ci_lo,induced_ci_hi,\
lowc_ratio,p_acq_own,p_acq_int,acquisition_draw,delay_reference,own_role,int_role,sensor_range_nmi,daa_delay_s";

/// Columns a reader may miss (filled with their default, an empty text): added after the first
/// results format. Columns added later are appended at the end (`acquisition_draw`,
/// `delay_reference`), so positional readers of older files keep working.
pub const OPTIONAL_CONFIGURATION_COLUMNS: &[&str] = &[
    "post_acquisition",
    "acquisition_draw",
    "delay_reference",
    "own_role",
    "int_role",
    "sensor_range_nmi",
    "daa_delay_s",
];

/// `failures.csv` header.
pub const FAILURE_COLUMNS: &str = "config_id,encounter_id,reason";

/// One row of `encounters/<config_id>.csv`: one encounter of one configuration. Times in s from
/// encounter start, `NaN` when the event did not happen.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EncounterRow {
    /// Encounter id (1-based).
    #[serde(with = "id")]
    pub encounter_id: u64,
    /// Importance weight (unnormalised).
    #[serde(with = "num")]
    pub weight: f64,
    /// Nominal NMAC.
    #[serde(with = "flag")]
    pub nom_nmac: bool,
    /// Mitigated NMAC.
    #[serde(with = "flag")]
    pub mit_nmac: bool,
    /// Nominal HMD at TCA, ft.
    #[serde(with = "num")]
    pub nom_hmd_ft: f64,
    /// Nominal VMD at TCA, ft.
    #[serde(with = "num")]
    pub nom_vmd_ft: f64,
    /// Nominal TCA, s.
    #[serde(with = "num")]
    pub nom_tca_s: f64,
    /// Mitigated HMD at TCA, ft.
    #[serde(with = "num")]
    pub mit_hmd_ft: f64,
    /// Mitigated VMD at TCA, ft.
    #[serde(with = "num")]
    pub mit_vmd_ft: f64,
    /// Mitigated TCA, s.
    #[serde(with = "num")]
    pub mit_tca_s: f64,
    /// Nominal loss of well clear.
    #[serde(with = "flag")]
    pub nom_lowc: bool,
    /// Mitigated loss of well clear.
    #[serde(with = "flag")]
    pub mit_lowc: bool,
    /// Ownship pilot acquired the intruder.
    #[serde(with = "flag")]
    pub own_acquired: bool,
    /// Ownship first acquisition time, s.
    #[serde(with = "num")]
    pub own_t_acq_s: f64,
    /// Intruder pilot acquired the ownship.
    #[serde(with = "flag")]
    pub int_acquired: bool,
    /// Intruder first acquisition time, s.
    #[serde(with = "num")]
    pub int_t_acq_s: f64,
    /// Ownship first maneuver time, s.
    #[serde(with = "num")]
    pub own_t_maneuver_s: f64,
    /// Intruder first maneuver time, s.
    #[serde(with = "num")]
    pub int_t_maneuver_s: f64,
}

/// One row of `configurations.csv`: a configuration's axes and its ratios recomputed from its
/// encounter rows (avoidance.md §5.4). Counts are written as integers (`{}` of f64).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ConfigurationRow {
    /// Stable slug (unique).
    pub config_id: String,
    /// Encounter set name.
    pub encounter_set: String,
    /// Area-table source name.
    pub area_source: String,
    /// Ownship airframe (ICAO).
    pub ownship: String,
    /// Intruder airframe (ICAO).
    pub intruder: String,
    /// Meteorological visual range R, nmi.
    #[serde(with = "num")]
    pub visual_range_nmi: f64,
    /// Search effectiveness β, sr⁻¹·s⁻¹.
    #[serde(with = "num")]
    pub beta_per_sr_s: f64,
    /// Scan pattern.
    pub scan: ScanPreset,
    /// Field-of-view model.
    pub fov: Fov,
    /// Delay from acquisition to the pilot trigger, s.
    #[serde(with = "num")]
    pub delay_s: f64,
    /// Pilot mode.
    pub pilot: PilotMode,
    /// Who sees and maneuvers.
    pub see: See,
    /// Behaviour after acquisition (`None`, an empty cell, when the results predate the
    /// column: their pilots latched).
    #[serde(default, with = "later")]
    pub post_acquisition: Option<PostAcquisition>,
    /// Encounters run (count).
    #[serde(with = "num")]
    pub n_encounters: f64,
    /// Failed encounters (count).
    #[serde(with = "num")]
    pub n_failed: f64,
    /// Nominal NMACs (count).
    #[serde(with = "num")]
    pub n_nominal_nmac: f64,
    /// Mitigated NMACs (count).
    #[serde(with = "num")]
    pub n_mitigated_nmac: f64,
    /// Risk ratio (weighted).
    #[serde(with = "num")]
    pub rr: f64,
    /// Unresolved part of RR.
    #[serde(with = "num")]
    pub rr_unresolved: f64,
    /// Induced part of RR.
    #[serde(with = "num")]
    pub rr_induced: f64,
    /// Analytic σ of RR.
    #[serde(with = "num")]
    pub rr_sigma: f64,
    /// 95 % bootstrap CI of RR, low.
    #[serde(with = "num")]
    pub rr_ci_lo: f64,
    /// 95 % bootstrap CI of RR, high.
    #[serde(with = "num")]
    pub rr_ci_hi: f64,
    /// 95 % CI of the unresolved part, low.
    #[serde(with = "num")]
    pub unresolved_ci_lo: f64,
    /// 95 % CI of the unresolved part, high.
    #[serde(with = "num")]
    pub unresolved_ci_hi: f64,
    /// 95 % CI of the induced part, low.
    #[serde(with = "num")]
    pub induced_ci_lo: f64,
    /// 95 % CI of the induced part, high.
    #[serde(with = "num")]
    pub induced_ci_hi: f64,
    /// LoWC ratio.
    #[serde(with = "num")]
    pub lowc_ratio: f64,
    /// Weighted P(ownship pilot acquires before nominal TCA).
    #[serde(with = "num")]
    pub p_acq_own: f64,
    /// Weighted P(intruder pilot acquires before nominal TCA).
    #[serde(with = "num")]
    pub p_acq_int: f64,
    /// Acquisition draw (`None`, an empty cell, when the results predate the column: their
    /// draws were per step).
    #[serde(default, with = "later")]
    pub acquisition_draw: Option<Draw>,
    /// What `delay_s` is counted to (`None`, an empty cell, when the results predate the
    /// column: their runs counted it to the pilot output).
    #[serde(default, with = "later")]
    pub delay_reference: Option<DelayReference>,
    /// Ownship role (`None`, an empty cell, when the results predate the column: pilots).
    #[serde(default, with = "later")]
    pub own_role: Option<Role>,
    /// Intruder role (as `own_role`).
    #[serde(default, with = "later")]
    pub int_role: Option<Role>,
    /// Drone DAA sensor range, nmi (empty when no aircraft has the `daa` role).
    #[serde(default, with = "later")]
    pub sensor_range_nmi: Option<f64>,
    /// Drone remote-pilot delay, s (empty when no aircraft has the `daa` role).
    #[serde(default, with = "later")]
    pub daa_delay_s: Option<f64>,
    /// Unknown columns (extra axes), header → value: filled by readers, never written.
    #[serde(skip)]
    pub extra: BTreeMap<String, String>,
}

impl ConfigurationRow {
    /// The acquisition draw (rows that predate the column drew per step, the default).
    pub fn draw(&self) -> Draw {
        self.acquisition_draw.unwrap_or_default()
    }

    /// [ownship, intruder] roles (rows that predate the columns: pilots).
    pub fn roles(&self) -> [Role; 2] {
        [self.own_role.unwrap_or_default(), self.int_role.unwrap_or_default()]
    }

    /// Whether an aircraft of this configuration has the `daa` role (a drone configuration).
    pub fn has_daa(&self) -> bool {
        self.roles().contains(&Role::Daa)
    }

    /// Whether the ownship has the `daa` role (else the intruder, in a drone configuration).
    pub fn drone_is_ownship(&self) -> bool {
        self.own_role == Some(Role::Daa)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The header serde derives from a type (its field names, in order).
    fn serde_header<R: Serialize + Default>() -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.serialize(R::default()).unwrap();
        let text = String::from_utf8(w.into_inner().unwrap()).unwrap();
        text.lines().next().unwrap().to_string()
    }

    #[test]
    fn the_column_constants_are_the_field_names() {
        assert_eq!(serde_header::<EncounterRow>(), ENCOUNTER_COLUMNS);
        assert_eq!(serde_header::<ConfigurationRow>(), CONFIGURATION_COLUMNS);
        assert_eq!(ENCOUNTER_COLUMNS.split(',').count(), 18);
        assert_eq!(CONFIGURATION_COLUMNS.split(',').count(), 36);
    }

    #[test]
    fn encounter_rows_use_rust_number_text_and_round_trip() {
        let r = EncounterRow {
            encounter_id: 7,
            weight: 0.1 + 0.2,
            nom_nmac: true,
            nom_hmd_ft: 250.0,
            nom_vmd_ft: -0.0,
            nom_tca_s: 60.5,
            own_t_acq_s: f64::NAN,
            int_t_acq_s: 1e-7,
            own_t_maneuver_s: f64::INFINITY,
            ..Default::default()
        };
        let line = to_line(&r).unwrap();
        assert_eq!(line, "7,0.30000000000000004,1,0,250,-0,60.5,0,0,0,0,0,0,NaN,0,0.0000001,inf,0");
        let back: EncounterRow = from_line(&line, &header(ENCOUNTER_COLUMNS)).unwrap();
        let many: Vec<EncounterRow> =
            from_lines(&[line.clone(), line.clone(), line.clone()], &header(ENCOUNTER_COLUMNS)).unwrap();
        // Debug text compares NaN fields too.
        assert_eq!(format!("{many:?}"), format!("{:?}", vec![back; 3]));
        let short = line.rsplit_once(',').unwrap().0.to_string();
        let e = from_lines::<EncounterRow>(&[line.clone(), short], &header(ENCOUNTER_COLUMNS)).unwrap_err();
        assert!(e.to_string().starts_with("row with "), "{e}");
        assert_eq!(to_line(&back).unwrap(), line);
        assert!(back.own_t_acq_s.is_nan() && back.weight == r.weight);
        let e = from_line::<EncounterRow>(&line.replacen(",1,0,", ",yes,0,", 1), &header(ENCOUNTER_COLUMNS));
        assert_eq!(e.unwrap_err().to_string(), "column nom_nmac: \"yes\" is not a boolean 0 or 1");
        let e = from_line::<EncounterRow>("7,1", &header(ENCOUNTER_COLUMNS));
        assert_eq!(e.unwrap_err().to_string(), "row with 2 fields (expected 18): 7,1");
    }

    #[test]
    fn configuration_rows_quote_only_when_needed() {
        let r = ConfigurationRow {
            config_id: "fw-r3".into(),
            encounter_set: "a,b".into(),
            n_encounters: 100.0,
            rr: f64::NAN,
            ..Default::default()
        };
        let line = to_line(&r).unwrap();
        assert!(line.starts_with("fw-r3,\"a,b\",,,,0,0,none,study,0,stochastic,both,,100,0,0,0,NaN,"), "{line}");
        let back: ConfigurationRow = from_line(&line, &header(CONFIGURATION_COLUMNS)).unwrap();
        assert_eq!((back.encounter_set.as_str(), back.n_encounters), ("a,b", 100.0));
    }

    /// The choice columns read back as the types they were written from; an empty cell of a
    /// later column is `None` (the results predate it); a misspelt value names its column and
    /// the accepted names.
    #[test]
    fn choice_columns_are_typed_and_later_ones_may_be_empty() {
        let r = ConfigurationRow {
            config_id: "x".into(),
            scan: ScanPreset::WeightedGaze,
            fov: "110,90,35,20".parse().unwrap(),
            pilot: PilotMode::Deterministic,
            see: See::Own,
            post_acquisition: Some(PostAcquisition::TrackWhileInFov),
            acquisition_draw: Some(Draw::DegasCumulative),
            delay_reference: Some(DelayReference::PilotOutput),
            ..Default::default()
        };
        let columns = header(CONFIGURATION_COLUMNS);
        let line = to_line(&r).unwrap();
        let back: ConfigurationRow = from_line(&line, &columns).unwrap();
        assert_eq!((back.scan, back.fov, back.pilot, back.see), (r.scan, r.fov, r.pilot, r.see), "{line}");
        assert_eq!(
            (back.post_acquisition, back.acquisition_draw, back.delay_reference),
            (r.post_acquisition, r.acquisition_draw, r.delay_reference)
        );
        let old =
            ConfigurationRow { post_acquisition: None, acquisition_draw: None, delay_reference: None, ..r.clone() };
        let back: ConfigurationRow = from_line(&to_line(&old).unwrap(), &columns).unwrap();
        assert_eq!((back.post_acquisition, back.acquisition_draw, back.delay_reference), (None, None, None));
        let bad = line.replace("weighted-gaze", "weighted-gazing");
        let e = from_line::<ConfigurationRow>(&bad, &columns).unwrap_err().to_string();
        assert!(e.starts_with("column scan: `weighted-gazing` (expected one of none, uniform"), "{e}");
    }
}
