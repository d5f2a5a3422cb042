//! `surveil scenarios`: the built-in scenarios, listed or printed as TOML.

use crate::output::{plural, say};
use anyhow::Result;
use surveil_core::scenario::builtin;

/// `surveil scenarios [--dump NAME]`.
pub fn scenarios(dump: Option<&str>) -> Result<i32> {
    match dump {
        Some(name) => {
            let text = builtin::text(name).ok_or_else(|| {
                anyhow::anyhow!(
                    "no built-in scenario named `{name}` (built-in: {})",
                    builtin::names()
                )
            })?;
            say!("{}", text.trim_end());
        }
        None => {
            for (name, _) in builtin::BUILTIN {
                let sc = builtin::scenario(name)?;
                say!(
                    "{name:<24} {}, {}, {}: {}",
                    plural(sc.uavs(), "UAV"),
                    plural(sc.world().obstacles.len(), "obstacle"),
                    sc.scheme(),
                    sc.description()
                );
            }
        }
    }
    Ok(0)
}
