//! Enums named as scenario files and flags spell them: strum derives the
//! names (`Display`, `&'static str`, every variant); [`Named`] adds the
//! parse whose error lists them ("unknown side `up` (expected south, east,
//! north or west)").

/// An enum whose variants have names (derived with strum).
pub trait Named: strum::VariantArray + Copy + Into<&'static str> + 'static {
    /// What a value names, for errors: "side", "scheme".
    const WHAT: &'static str;

    /// The name used in files and on the command line.
    fn name(self) -> &'static str {
        self.into()
    }

    /// The variant named `s`, or an error that lists the names.
    fn parse(s: &str) -> Result<Self, UnknownName> {
        Self::VARIANTS
            .iter()
            .copied()
            .find(|v| v.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::VARIANTS.iter().map(|v| v.name()).collect();
                let expected = match names.split_last() {
                    Some((last, rest)) if !rest.is_empty() => {
                        format!("{} or {last}", rest.join(", "))
                    }
                    _ => names.join(""),
                };
                UnknownName {
                    what: Self::WHAT,
                    given: s.to_string(),
                    expected,
                }
            })
    }
}

/// A name that names no variant: "unknown side `up` (expected south, east,
/// north or west)".
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} `{given}` (expected {expected})")]
pub struct UnknownName {
    /// What a value names: "side", "scheme".
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The names there are, in words.
    pub expected: String,
}

/// Serialises a [`Named`] enum as its name and reads it back with
/// [`Named::parse`]'s message, so that a scenario file's section can hold the
/// enum itself: `named_serde!(Side);`.
macro_rules! named_serde {
    ($t:ty) => {
        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(crate::named::Named::name(*self))
            }
        }
        impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <std::borrow::Cow<'de, str> as serde::Deserialize>::deserialize(d)?;
                <$t as crate::named::Named>::parse(&s).map_err(serde::de::Error::custom)
            }
        }
    };
}

pub(crate) use named_serde;

#[cfg(test)]
mod tests {
    use super::Named;
    use crate::Scheme;
    use crate::world::Side;
    use strum::VariantArray;

    #[test]
    fn names_round_trip_and_a_wrong_one_lists_them() {
        for s in Side::VARIANTS.iter().copied() {
            assert_eq!(Side::parse(s.name()), Ok(s));
            assert_eq!(s.to_string(), s.name());
        }
        assert_eq!(Scheme::ToAndFro.name(), "to-and-fro");
        assert_eq!(Scheme::parse("cell-based"), Ok(Scheme::CellBased));
        assert_eq!(
            Side::parse("up").unwrap_err().to_string(),
            "unknown side `up` (expected south, east, north or west)"
        );
    }
}
