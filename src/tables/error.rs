//! Errors of the table formats. Each is wrapped in [`crate::io::Located`] by the readers.

/// What is wrong with a table file or pack.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// The first line is not the DEGAS header.
    #[error("bad header {found:?} (expected \"az_deg,el_deg,a_ft\")")]
    BadHeader {
        /// The header line found.
        found: String,
    },
    /// A row does not have three comma-separated fields.
    #[error("{found} fields (expected 3: az_deg,el_deg,a_ft)")]
    FieldCount {
        /// Number of fields found.
        found: usize,
    },
    /// A field is not a number.
    #[error("not a number: {text:?} (expected a decimal number)")]
    NotANumber {
        /// The offending text.
        text: String,
    },
    /// A value is NaN or infinite.
    #[error("non-finite value {value} (expected a finite number)")]
    NonFinite {
        /// The value.
        value: f64,
    },
    /// An area is zero or negative.
    #[error("non-positive area {value} (expected > 0 ft²)")]
    NonPositiveArea {
        /// The value, ft².
        value: f64,
    },
    /// A row's angle is not the one the el-major layout requires here.
    #[error(
        "angle {found} deg out of order (expected {expected} deg: el-major rows, az 0..360 inner, el -90..90 outer)"
    )]
    UnexpectedAngle {
        /// Angle found, degrees.
        found: f64,
        /// Angle expected, degrees.
        expected: f64,
    },
    /// The file ends before the grid is complete.
    #[error("{found} data rows (expected {expected} for a {step_deg} deg grid)")]
    RowCount {
        /// Rows found.
        found: usize,
        /// Rows the grid needs.
        expected: usize,
        /// Grid step, degrees.
        step_deg: u32,
    },
    /// The grid step does not divide 90°.
    #[error("grid step {step_deg} deg does not divide 90 (expected e.g. 1, 5 or 15)")]
    GridStep {
        /// The step, degrees.
        step_deg: f64,
    },
    /// The az = 360 column differs from az = 0.
    #[error(
        "az 360 value {a360} differs from az 0 value {a0} at el {el_deg} deg (expected equal: the column repeats az 0)"
    )]
    SeamMismatch {
        /// Elevation, degrees.
        el_deg: f64,
        /// Value at az 0, ft².
        a0: f64,
        /// Value at az 360, ft².
        a360: f64,
    },
    /// The number of values does not match the grid.
    #[error("{found} values (expected {expected} for the grid)")]
    ValueCount {
        /// Values given.
        found: usize,
        /// Values the grid needs.
        expected: usize,
    },
    /// The pack does not start with the magic bytes.
    #[error("not a seebeseen area pack (bad magic bytes; expected a file written by `areagen build`)")]
    BadMagic,
    /// The pack's format version is not supported by this build.
    #[error(
        "area pack format version {found} is not supported (this build reads version {supported}); regenerate it with `areagen build`"
    )]
    UnsupportedVersion {
        /// Version in the file.
        found: u32,
        /// Version this build reads.
        supported: u32,
    },
    /// The pack payload cannot be decoded.
    #[error("corrupt area pack payload: {0}")]
    Decode(String),
    /// A type designator appears twice in a pack.
    #[error("type {0:?} appears twice (expected one table per type)")]
    DuplicateType(String),
    /// A type designator is not a plausible ICAO designator.
    #[error("bad type designator {0:?} (expected 1-8 lower-case letters or digits)")]
    BadDesignator(String),
}
