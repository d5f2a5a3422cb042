//! `surveil validate`: checks scenario files, one line per problem.

use crate::cli::Overrides;
use crate::load;
use crate::output::say;
use anyhow::Result;

/// `surveil validate FILE...`: exit 1 if any file is invalid.
pub fn validate(files: &[String]) -> Result<i32> {
    let mut bad = 0;
    for f in files {
        match load::scenario(Some(f), &Overrides::default()) {
            Ok(sc) => say!(
                "{f}: ok ({}, {} UAVs, {} obstacles)",
                sc.name(),
                sc.uavs(),
                sc.world().obstacles.len()
            ),
            Err(e) => {
                bad += 1;
                eprintln!("{e:#}");
            }
        }
    }
    Ok(if bad > 0 { 1 } else { 0 })
}
