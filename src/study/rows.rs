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

/// `encounters/<config_id>.csv` header (the field names of [`EncounterRow`], in order).
pub const ENCOUNTER_COLUMNS: &str = "encounter_id,weight,nom_nmac,mit_nmac,nom_hmd_ft,nom_vmd_ft,nom_tca_s,mit_hmd_ft,\
mit_vmd_ft,mit_tca_s,nom_lowc,mit_lowc,own_acquired,own_t_acq_s,int_acquired,int_t_acq_s,own_t_maneuver_s,\
int_t_maneuver_s";

/// `configurations.csv` header (the field names of [`ConfigurationRow`], in order).
pub const CONFIGURATION_COLUMNS: &str = "config_id,encounter_set,area_source,ownship,intruder,visual_range_nmi,\
beta_per_sr_s,scan,fov,delay_s,pilot,see,post_acquisition,n_encounters,n_failed,n_nominal_nmac,n_mitigated_nmac,rr,\
rr_unresolved,rr_induced,rr_sigma,rr_ci_lo,rr_ci_hi,unresolved_ci_lo,unresolved_ci_hi,induced_ci_lo,induced_ci_hi,\
lowc_ratio,p_acq_own,p_acq_int,acquisition_draw,delay_reference";

/// Columns a reader may miss (filled with their default, an empty text): added after the first
/// results format. Columns added later are appended at the end (`acquisition_draw`,
/// `delay_reference`), so positional readers of older files keep working.
pub const OPTIONAL_CONFIGURATION_COLUMNS: &[&str] = &["post_acquisition", "acquisition_draw", "delay_reference"];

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
    pub scan: String,
    /// Field-of-view model.
    pub fov: String,
    /// Delay from acquisition to the pilot trigger, s.
    #[serde(with = "num")]
    pub delay_s: f64,
    /// Pilot mode.
    pub pilot: String,
    /// Who sees and maneuvers.
    pub see: String,
    /// Behaviour after acquisition (empty when the results predate the column).
    #[serde(default)]
    pub post_acquisition: String,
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
    /// Acquisition draw (`per-step` / `degas-cumulative`; empty when the results predate the
    /// column, which means `per-step`).
    #[serde(default)]
    pub acquisition_draw: String,
    /// What `delay_s` is counted to (`maneuver` / `pilot-output`; empty when the results
    /// predate the column, whose runs counted it to the pilot output).
    #[serde(default)]
    pub delay_reference: String,
    /// Unknown columns (extra axes), header → value: filled by readers, never written.
    #[serde(skip)]
    pub extra: BTreeMap<String, String>,
}

/// A row as one CSV line (no newline), in the column order of its type.
pub fn to_line<R: Serialize>(row: &R) -> Result<String, String> {
    let mut w = csv::WriterBuilder::new().has_headers(false).buffer_capacity(512).from_writer(Vec::with_capacity(256));
    w.serialize(row).map_err(|e| e.to_string())?;
    let mut bytes = w.into_inner().map_err(|e| e.to_string())?;
    if bytes.last() == Some(&b'\n') {
        bytes.pop();
    }
    String::from_utf8(bytes).map_err(|e| e.to_string())
}

/// Parses one CSV line written by [`to_line`] for a type whose header is `columns`.
pub fn from_line<R: serde::de::DeserializeOwned>(line: &str, columns: &csv::StringRecord) -> Result<R, String> {
    let mut rdr = csv::ReaderBuilder::new().has_headers(false).from_reader(line.as_bytes());
    let rec = rdr.records().next().ok_or("empty row")?.map_err(|e| e.to_string())?;
    if rec.len() != columns.len() {
        return Err(format!("row with {} fields (expected {}): {line}", rec.len(), columns.len()));
    }
    from_record(columns, &rec).map_err(|e| e.to_string())
}

/// Parses lines written by [`to_line`] (one row each) with one CSV reader (building a reader
/// per line cost 4 % of a study's CPU).
pub fn from_lines<R: serde::de::DeserializeOwned>(
    lines: &[String],
    columns: &csv::StringRecord,
) -> Result<Vec<R>, String> {
    let text = lines.join("\n");
    let mut rdr = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(text.as_bytes());
    let mut out = Vec::with_capacity(lines.len());
    let mut rec = csv::StringRecord::new();
    for line in lines {
        if !rdr.read_record(&mut rec).map_err(|e| e.to_string())? {
            return Err(format!("missing row: {line}"));
        }
        if rec.len() != columns.len() {
            return Err(format!("row with {} fields (expected {}): {line}", rec.len(), columns.len()));
        }
        out.push(from_record(columns, &rec).map_err(|e| e.to_string())?);
    }
    if rdr.read_record(&mut rec).map_err(|e| e.to_string())? {
        return Err(format!("a row spans several lines or a line holds several rows near: {:?}", rec));
    }
    Ok(out)
}

/// Why a row does not match its type: the column (when known) and the message.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}{message}", field.as_ref().map(|f| format!("column {f}: ")).unwrap_or_default())]
pub struct FieldError {
    /// The column whose value is bad.
    pub field: Option<String>,
    /// What was wrong and what was expected (e.g. `"ten" is not a number (f64, NaN allowed)`).
    pub message: String,
}

impl serde::de::Error for FieldError {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        FieldError { field: None, message: msg.to_string() }
    }
}

/// A row of type `R` from the fields of `record` named by `header` (columns matched by name;
/// unknown columns ignored; the error names the bad column).
pub fn from_record<R: serde::de::DeserializeOwned>(
    header: &csv::StringRecord,
    record: &csv::StringRecord,
) -> Result<R, FieldError> {
    R::deserialize(Fields { it: header.iter().zip(record.iter()), value: None })
}

/// The (column, value) pairs of a row as a serde map.
struct Fields<'a, I: Iterator<Item = (&'a str, &'a str)>> {
    it: I,
    value: Option<(&'a str, &'a str)>,
}

impl<'de, 'a, I: Iterator<Item = (&'a str, &'a str)>> serde::Deserializer<'de> for Fields<'a, I> {
    type Error = FieldError;
    fn deserialize_any<V: serde::de::Visitor<'de>>(self, v: V) -> Result<V::Value, FieldError> {
        v.visit_map(self)
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit
        unit_struct newtype_struct seq tuple tuple_struct map struct enum identifier ignored_any
    }
}

impl<'de, 'a, I: Iterator<Item = (&'a str, &'a str)>> serde::de::MapAccess<'de> for Fields<'a, I> {
    type Error = FieldError;
    fn next_key_seed<K: serde::de::DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, FieldError> {
        use serde::de::IntoDeserializer;
        match self.it.next() {
            Some((k, v)) => {
                self.value = Some((k, v));
                seed.deserialize(k.into_deserializer()).map(Some)
            }
            None => Ok(None),
        }
    }
    fn next_value_seed<V: serde::de::DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, FieldError> {
        use serde::de::IntoDeserializer;
        let (k, v) = self.value.take().unwrap_or(("?", ""));
        let de: serde::de::value::StrDeserializer<'_, FieldError> = v.into_deserializer();
        seed.deserialize(de).map_err(|e| FieldError { field: Some(k.to_string()), message: e.message })
    }
}

/// The header of a column list as a CSV record.
pub fn header(columns: &str) -> csv::StringRecord {
    csv::StringRecord::from(columns.split(',').collect::<Vec<_>>())
}

/// f64 as Rust `{}` text (`NaN`, `inf`); read with `str::parse::<f64>`.
mod num {
    /// Writes `{}` of `v`.
    pub fn serialize<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(v)
    }

    /// Reads an f64 (text; also native numbers from self-describing formats).
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = f64;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number (f64, NaN allowed)")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<f64, E> {
                v.trim().parse().map_err(|_| E::custom(format!("{v:?} is not a number (f64, NaN allowed)")))
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<f64, E> {
                Ok(v)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<f64, E> {
                Ok(v as f64)
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<f64, E> {
                Ok(v as f64)
            }
        }
        d.deserialize_str(V)
    }
}

/// bool as `0`/`1` (`true`/`false` also read).
mod flag {
    /// Writes `0` or `1`.
    pub fn serialize<S: serde::Serializer>(v: &bool, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u8(u8::from(*v))
    }

    /// Reads `0`/`1`/`false`/`true`.
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<bool, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = bool;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a boolean 0 or 1")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<bool, E> {
                match v.trim() {
                    "0" | "false" => Ok(false),
                    "1" | "true" => Ok(true),
                    _ => Err(E::custom(format!("{v:?} is not a boolean 0 or 1"))),
                }
            }
            fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<bool, E> {
                Ok(v)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<bool, E> {
                self.visit_str(&v.to_string())
            }
        }
        d.deserialize_str(V)
    }
}

/// u64 ids as decimal text.
mod id {
    /// Writes the decimal id.
    pub fn serialize<S: serde::Serializer>(v: &u64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u64(*v)
    }

    /// Reads a non-negative integer.
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = u64;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a non-negative integer")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<u64, E> {
                v.trim().parse().map_err(|_| E::custom(format!("{v:?} is not a non-negative integer")))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<u64, E> {
                Ok(v)
            }
        }
        d.deserialize_str(V)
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
        assert_eq!(CONFIGURATION_COLUMNS.split(',').count(), 32);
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
        assert!(e.starts_with("row with "), "{e}");
        assert_eq!(to_line(&back).unwrap(), line);
        assert!(back.own_t_acq_s.is_nan() && back.weight == r.weight);
        let e = from_line::<EncounterRow>(&line.replacen(",1,0,", ",yes,0,", 1), &header(ENCOUNTER_COLUMNS));
        assert_eq!(e.unwrap_err(), "column nom_nmac: \"yes\" is not a boolean 0 or 1");
        let e = from_line::<EncounterRow>("7,1", &header(ENCOUNTER_COLUMNS));
        assert_eq!(e.unwrap_err(), "row with 2 fields (expected 18): 7,1");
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
        assert!(line.starts_with("fw-r3,\"a,b\",,,,0,0,,,0,,,,100,0,0,0,NaN,"), "{line}");
        let back: ConfigurationRow = from_line(&line, &header(CONFIGURATION_COLUMNS)).unwrap();
        assert_eq!((back.encounter_set.as_str(), back.n_encounters), ("a,b", 100.0));
    }
}
