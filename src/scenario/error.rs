//! Why a scenario was rejected ([`ScenarioError`]), and finding the line of
//! the rejected key in the file's text.

/// Why a scenario was rejected: where, which key, what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The text is not TOML of the scenario's shape (the message names the line).
    #[error("{source_name}: {message}")]
    Parse {
        /// File name or built-in name.
        source_name: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A value is out of range or inconsistent.
    #[error("{source_name}{}: `{key}`: {message}", .line.map(|l| format!(":{l}")).unwrap_or_default())]
    Invalid {
        /// File name or built-in name.
        source_name: String,
        /// Line of the key in the file, where it is written there.
        line: Option<usize>,
        /// Dotted key, e.g. `swarm.speed_mps` or `obstacles[2].vertices`.
        key: String,
        /// What is wrong, and what is allowed.
        message: String,
    },
    /// No built-in scenario of that name.
    #[error("no scenario file or built-in scenario named `{name}` (built-in: {known})")]
    Unknown {
        /// What was asked for.
        name: String,
        /// The built-in names, comma separated.
        known: String,
    },
}

impl ScenarioError {
    /// The dotted key an `Invalid` error names.
    pub fn key(&self) -> Option<&str> {
        match self {
            ScenarioError::Invalid { key, .. } => Some(key),
            _ => None,
        }
    }

    /// What an `Invalid` error says is wrong (without the file and key).
    pub fn message(&self) -> String {
        match self {
            ScenarioError::Invalid { message, .. } | ScenarioError::Parse { message, .. } => {
                message.clone()
            }
            other => other.to_string(),
        }
    }

    /// Adds the line of the rejected key, found in the file's `text`, to an `Invalid` error.
    pub fn with_line_from(self, text: &str) -> Self {
        match self {
            ScenarioError::Invalid {
                source_name,
                line: None,
                key,
                message,
            } => {
                let line = locate(text, &key);
                ScenarioError::Invalid {
                    source_name,
                    line,
                    key,
                    message,
                }
            }
            other => other,
        }
    }
}

/// The 1-based line where a dotted key (`swarm.speed_mps`, `obstacles[2].vertices`,
/// `schedule.composite_s[1]`) is set in TOML text, if it is written there.
fn locate(text: &str, key: &str) -> Option<usize> {
    let strip_index = |s: &str| s.split('[').next().unwrap_or(s).to_string();
    let parts: Vec<&str> = key.split('.').collect();
    let (section, name) = match parts.as_slice() {
        // `obstacles[2]`: the table itself.
        [table] if table.contains('[') => (Some(*table), String::new()),
        [name] => (None, strip_index(name)),
        [section, name, ..] => (Some(*section), strip_index(name)),
        [] => return None,
    };
    // `obstacles[2]` is the third `[[obstacles]]` table.
    let (table, nth) = match section {
        Some(sec) if sec.contains('[') => {
            let t = strip_index(sec);
            let n = sec
                .split('[')
                .nth(1)?
                .trim_end_matches(']')
                .parse::<usize>()
                .ok()?;
            (Some(t), n)
        }
        Some(sec) => (Some(sec.to_string()), 0),
        None => (None, 0),
    };
    let mut current: Option<String> = None;
    let mut seen = 0usize;
    let mut in_target = table.is_none();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.starts_with('[') {
            let header = l.trim_matches(|c| c == '[' || c == ']').trim().to_string();
            let array = l.starts_with("[[");
            if current.as_deref() == Some(header.as_str()) && array {
                seen += 1;
            } else {
                seen = 0;
            }
            current = Some(header);
            in_target = table.as_deref() == current.as_deref() && seen == nth;
            if in_target && table.is_some() && name.is_empty() {
                return Some(i + 1);
            }
            continue;
        }
        if !in_target {
            continue;
        }
        let Some((k, _)) = l.split_once('=') else {
            continue;
        };
        if k.trim() == name {
            return Some(i + 1);
        }
    }
    // The key is not written (a default, or the whole section): point at the section.
    let table = table?;
    text.lines()
        .position(|l| l.trim().trim_matches(|c| c == '[' || c == ']').trim() == table)
        .map(|i| i + 1)
}

/// Folds the TOML crate's multi-line report (with its source excerpt) into a short message.
pub(super) fn one_paragraph(msg: &str) -> String {
    let mut lines = msg.lines().filter(|l| !l.trim().is_empty());
    let head = lines.next().unwrap_or("").trim().to_string();
    let tail: Vec<&str> = lines
        .filter(|l| !l.trim_start().starts_with('|') && !l.contains('^'))
        .filter(|l| !l.trim_start().starts_with(char::is_numeric))
        .map(str::trim)
        .collect();
    if tail.is_empty() {
        head
    } else {
        format!("{head}: {}", tail.join(" "))
    }
}
