//! Named choices: enums written in experiment files, flags and result rows as one lowercase
//! kebab-case name per variant. [`named_choice!`] gives such an enum its spellings
//! (`NAMES`, `name()`), `FromStr` and `Display` (they round-trip) and serde as that string,
//! so the TOML schema, the grid, the rows and the command line share one spelling.

/// A name that is not one of a choice's spellings: the value given and the accepted list.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{found}` (expected one of {})", expected.join(", "))]
pub struct UnknownName {
    /// The value given.
    pub found: String,
    /// The accepted spellings.
    pub expected: &'static [&'static str],
}

/// Implements the name, `FromStr`, `Display` and serde (as the name) of a field-less enum:
/// `named_choice!(See { None => "none", Own => "own" });`.
macro_rules! named_choice {
    ($ty:ident { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every spelling, in declaration order.
            pub const NAMES: &'static [&'static str] = &[$($name),+];

            /// The spelling of this value (experiment files, flags, result rows).
            pub fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::acquisition::UnknownName;

            fn from_str(s: &str) -> Result<Self, Self::Err> {
                match s {
                    $($name => Ok($ty::$variant),)+
                    _ => Err($crate::acquisition::UnknownName { found: s.to_string(), expected: Self::NAMES }),
                }
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl ::serde::Serialize for $ty {
            fn serialize<S: ::serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $ty {
            fn deserialize<D: ::serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <::std::borrow::Cow<'de, str> as ::serde::Deserialize>::deserialize(d)?;
                s.parse().map_err(<D::Error as ::serde::de::Error>::custom)
            }
        }
    };
}

pub(crate) use named_choice;

#[cfg(test)]
mod tests {
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    enum Light {
        Red,
        AmberFlashing,
    }
    named_choice!(Light { Red => "red", AmberFlashing => "amber-flashing" });

    #[test]
    fn names_round_trip_and_unknown_names_list_the_choices() {
        for l in [Light::Red, Light::AmberFlashing] {
            assert_eq!(l.to_string().parse::<Light>(), Ok(l));
            assert_eq!(serde_json::to_string(&l).unwrap(), format!("\"{l}\""));
            assert_eq!(serde_json::from_str::<Light>(&format!("\"{l}\"")).unwrap(), l);
        }
        let e = "green".parse::<Light>().unwrap_err();
        assert_eq!(e.to_string(), "`green` (expected one of red, amber-flashing)");
        let e = serde_json::from_str::<Light>("\"Red\"").unwrap_err().to_string();
        assert!(e.starts_with("`Red` (expected one of red, amber-flashing)"), "{e}");
    }
}
