//! The clap value parser of a named choice (`--scan`, `--pilot`, `--own-role`, …).

use std::str::FromStr;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use seebeseen::acquisition::UnknownName;

/// The value parser of a named choice: one of `names` (listed by `--help` and in errors),
/// parsed by the type's `FromStr`.
pub fn choice<T>(names: &'static [&'static str]) -> impl TypedValueParser<Value = T>
where
    T: FromStr<Err = UnknownName> + Clone + Send + Sync + 'static,
{
    PossibleValuesParser::new(names).try_map(|s| s.parse::<T>())
}
