//! Files the binary writes: atomically (a temporary file renamed into place),
//! and checked for writability before a simulation starts.

use anyhow::{Context, Result};
use std::fs;
use std::path::{Path, PathBuf};

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Fails early, before any simulation, if `path` cannot be written.
pub fn check_writable(path: &Path) -> Result<()> {
    let tmp = temp_path(path);
    fs::write(&tmp, b"").with_context(|| format!("cannot write {}", path.display()))?;
    fs::remove_file(&tmp).ok();
    if path.is_dir() {
        anyhow::bail!("cannot write {}: it is a directory", path.display());
    }
    Ok(())
}

/// Writes `text` to `path` through a temporary file and a rename, so a crash
/// never leaves a half-written file under the real name.
pub fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = temp_path(path);
    fs::write(&tmp, text).with_context(|| format!("cannot write {}", path.display()))?;
    fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
