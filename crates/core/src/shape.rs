//! Arrays of numbers whose length is part of their meaning (a vertex is
//! `[x, y]`, a start `[x, y, heading]`): read with their exact length, so a
//! file with a third number in a vertex is refused, not silently cut short.

use serde::Deserialize;
use serde::de::{Deserializer, Error};

/// `[f64; N]` read from an array of exactly `N` numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exact<const N: usize>(pub [f64; N]);

impl<'de, const N: usize> Deserialize<'de> for Exact<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        let len = v.len();
        v.try_into().map(Exact).map_err(|_| {
            D::Error::invalid_length(len, &format!("an array of {N} numbers").as_str())
        })
    }
}

/// For `#[serde(deserialize_with)]` on `Option<[f64; N]>` (with `default`).
pub fn opt_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    Option::<Exact<N>>::deserialize(d).map(|o| o.map(|e| e.0))
}

/// For `#[serde(deserialize_with)]` on `Vec<[f64; N]>`.
pub fn arrays<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<Vec<[f64; N]>, D::Error> {
    Vec::<Exact<N>>::deserialize(d).map(|v| v.into_iter().map(|e| e.0).collect())
}

/// For `#[serde(deserialize_with)]` on `Option<Vec<[f64; N]>>` (with `default`).
pub fn opt_arrays<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<Vec<[f64; N]>>, D::Error> {
    Option::<Vec<Exact<N>>>::deserialize(d).map(|o| o.map(|v| v.into_iter().map(|e| e.0).collect()))
}

#[cfg(test)]
mod tests {
    use crate::scenario::file::ScenarioFile;

    fn parse(body: &str) -> Result<ScenarioFile, String> {
        ScenarioFile::from_toml(&format!("name = \"t\"\n{body}"), "t.toml")
            .map_err(|e| e.to_string())
    }

    #[test]
    fn every_array_has_the_length_its_key_means() {
        let cases = [
            "[[obstacles]]\nvertices = [[0.0, 0.0, 1.0], [10.0, 0.0], [0.0, 10.0]]\n",
            "[[obstacles]]\nvertices = [[0.0], [10.0, 0.0], [0.0, 10.0]]\n",
            "[swarm]\nstarts = [[10.0, 10.0]]\n",
            "[schedule]\nfixed_goal = [1.0, 2.0, 3.0]\n",
            "[[incidents]]\nkind = \"join\"\nat_s = 10.0\nuav = 6\nstart = [1.0, 2.0]\n",
            "[[incidents]]\nkind = \"no_fly\"\nat_s = 10.0\nvertices = [[0.0, 0.0, 0.0]]\n",
        ];
        for body in cases {
            let err = parse(body).expect_err(body);
            assert!(err.contains("invalid length"), "{body}: {err}");
        }
        let good = "[[obstacles]]\nvertices = [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]]\n\
                    [swarm]\nstarts = [[10.0, 10.0, 0.0]]\n";
        let f = parse(good).unwrap();
        assert_eq!(f.obstacles[0].vertices[1], [10.0, 0.0]);
        assert_eq!(f.swarm.starts, Some(vec![[10.0, 10.0, 0.0]]));
    }
}
