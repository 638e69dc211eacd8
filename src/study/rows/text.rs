//! The text form of result rows: one CSV line per row ([`to_line`], [`from_line`],
//! [`from_lines`]), rows read by column name ([`from_record`]), and the serde helpers of the
//! number, flag and id columns (Rust `{}` of f64, `0`/`1`, decimal ids).

use serde::Serialize;

/// Why a row cannot be written or read back. Each variant either forwards its cause
/// (`transparent`) or has none, so no cause is printed twice.
#[derive(Debug, thiserror::Error)]
pub enum RowError {
    /// The CSV writer or reader failed.
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// Flushing the CSV writer failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// The written bytes are not UTF-8.
    #[error(transparent)]
    Utf8(#[from] std::string::FromUtf8Error),
    /// A value does not match its column's type.
    #[error(transparent)]
    Field(#[from] FieldError),
    /// No row at all.
    #[error("empty row")]
    Empty,
    /// A row with the wrong number of fields.
    #[error("row with {found} fields (expected {expected}): {line}")]
    FieldCount {
        /// Fields found.
        found: usize,
        /// Columns of the type.
        expected: usize,
        /// The line.
        line: String,
    },
    /// Fewer rows than lines.
    #[error("missing row: {0}")]
    Missing(String),
    /// More rows than lines (a quoted newline or a line holding several rows).
    #[error("a row spans several lines or a line holds several rows near: {0}")]
    Misaligned(String),
}

/// A row as one CSV line (no newline), in the column order of its type.
pub fn to_line<R: Serialize>(row: &R) -> Result<String, RowError> {
    let mut w = csv::WriterBuilder::new().has_headers(false).buffer_capacity(512).from_writer(Vec::with_capacity(256));
    w.serialize(row)?;
    let mut bytes = w.into_inner().map_err(|e| e.into_error())?;
    if bytes.last() == Some(&b'\n') {
        bytes.pop();
    }
    Ok(String::from_utf8(bytes)?)
}

/// Parses one CSV line written by [`to_line`] for a type whose header is `columns`.
pub fn from_line<R: serde::de::DeserializeOwned>(line: &str, columns: &csv::StringRecord) -> Result<R, RowError> {
    let mut rdr = csv::ReaderBuilder::new().has_headers(false).from_reader(line.as_bytes());
    let rec = rdr.records().next().ok_or(RowError::Empty)??;
    if rec.len() != columns.len() {
        return Err(RowError::FieldCount { found: rec.len(), expected: columns.len(), line: line.to_string() });
    }
    Ok(from_record(columns, &rec)?)
}

/// Parses lines written by [`to_line`] (one row each) with one CSV reader (building a reader
/// per line cost 4 % of a study's CPU).
pub fn from_lines<R: serde::de::DeserializeOwned>(
    lines: &[String],
    columns: &csv::StringRecord,
) -> Result<Vec<R>, RowError> {
    let text = lines.join("\n");
    let mut rdr = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(text.as_bytes());
    let mut out = Vec::with_capacity(lines.len());
    let mut rec = csv::StringRecord::new();
    for line in lines {
        if !rdr.read_record(&mut rec)? {
            return Err(RowError::Missing(line.clone()));
        }
        if rec.len() != columns.len() {
            return Err(RowError::FieldCount { found: rec.len(), expected: columns.len(), line: line.clone() });
        }
        out.push(from_record(columns, &rec)?);
    }
    if rdr.read_record(&mut rec)? {
        return Err(RowError::Misaligned(format!("{rec:?}")));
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
pub(super) mod num {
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
pub(super) mod flag {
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
pub(super) mod id {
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

/// A named choice of a column added after the first results were written: its name, or an
/// empty cell (`None`) in rows that predate it.
pub(super) mod later {
    use std::fmt::Display;
    use std::str::FromStr;

    /// Writes the name, or nothing for `None`.
    pub fn serialize<T: Display, S: serde::Serializer>(v: &Option<T>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(v) => s.collect_str(v),
            None => s.serialize_str(""),
        }
    }

    /// Reads a name, `None` from an empty cell.
    pub fn deserialize<'de, T, D>(d: D) -> Result<Option<T>, D::Error>
    where
        T: FromStr<Err: Display>,
        D: serde::Deserializer<'de>,
    {
        let s = <std::borrow::Cow<'de, str> as serde::Deserialize>::deserialize(d)?;
        if s.trim().is_empty() { Ok(None) } else { s.parse().map(Some).map_err(serde::de::Error::custom) }
    }
}
