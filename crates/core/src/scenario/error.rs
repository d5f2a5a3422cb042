//! Why a scenario was rejected ([`ScenarioError`]), and the line of the
//! rejected key in the file's text (from the TOML parser's spans).

/// Why a scenario was rejected: where, which key, what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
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

impl ScenarioError {
    /// The TOML parser's error on `text`, as `Invalid` naming the key and
    /// line where the rejected value is written (an unknown name, a wrong
    /// type), or as `Parse` where no key holds it (broken syntax).
    pub(super) fn from_toml(e: &toml::de::Error, text: &str, source_name: &str) -> Self {
        let written = e.span().and_then(|span| key_at(text, span.start));
        match written {
            Some((key, offset)) => ScenarioError::Invalid {
                source_name: source_name.into(),
                line: Some(text[..offset.min(text.len())].matches('\n').count() + 1),
                key,
                message: e.message().trim().to_string(),
            },
            None => ScenarioError::Parse {
                source_name: source_name.into(),
                message: one_paragraph(&e.to_string()),
            },
        }
    }
}

/// The dotted key (`swarm.speed_mps`, `obstacles[2].vertices`) whose value
/// holds byte `at` of TOML `text`, and the offset of that value's key (or
/// array item).
fn key_at(text: &str, at: usize) -> Option<(String, usize)> {
    use toml::de::{DeTable, DeValue};
    type Spanned<'a> = toml::Spanned<DeValue<'a>>;
    let holds = |v: &Spanned| {
        let span = v.span();
        span.start <= at && at < span.end.max(span.start + 1)
    };
    // `key` names `v`, written at `offset`. Tables and arrays are searched
    // whatever their span (a `[table]` header's span is the header alone).
    fn visit(
        v: &Spanned,
        key: String,
        offset: usize,
        holds: &dyn Fn(&Spanned) -> bool,
    ) -> Option<(String, usize)> {
        match v.get_ref() {
            DeValue::Table(t) => t
                .iter()
                .find_map(|(k, v)| {
                    let name = k.get_ref().to_string();
                    let key = if key.is_empty() {
                        name
                    } else {
                        format!("{key}.{name}")
                    };
                    visit(v, key, k.span().start, holds)
                })
                .or_else(|| holds(v).then(|| (key.clone(), offset))),
            DeValue::Array(items) => items
                .iter()
                .enumerate()
                .find_map(|(i, x)| visit(x, format!("{key}[{i}]"), x.span().start, holds))
                .or_else(|| holds(v).then(|| (key.clone(), offset))),
            _ => holds(v).then_some((key, offset)),
        }
    }
    let root = DeTable::parse(text).ok()?;
    let table = root.get_ref();
    table
        .iter()
        .find_map(|(k, v)| visit(v, k.get_ref().to_string(), k.span().start, &holds))
}

/// The 1-based line where a dotted key (`swarm.speed_mps`, `obstacles[2].vertices`,
/// `schedule.composite_s[1]`) is set in TOML text, from the parser's own spans:
/// the key's line, or, where the key is not written (a default), the line of
/// the nearest table above it that is.
fn locate(text: &str, key: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let root = DeTable::parse(text).ok()?;
    let mut table: &DeTable = root.get_ref();
    let mut at: Option<usize> = None;
    'segments: for segment in key.split('.') {
        let mut parts = segment.split('[');
        let name = parts.next()?;
        let Some((k, mut value)) = table.iter().find(|(k, _)| k.get_ref().as_ref() == name) else {
            break;
        };
        at = Some(k.span().start);
        for index in parts {
            let i: usize = index.trim_end_matches(']').parse().ok()?;
            let DeValue::Array(items) = value.get_ref() else {
                break 'segments;
            };
            let Some(item) = items.get(i) else {
                break 'segments;
            };
            value = item;
            at = Some(item.span().start);
        }
        match value.get_ref() {
            DeValue::Table(t) => table = t,
            _ => break,
        }
    }
    at.map(|offset| text[..offset.min(text.len())].matches('\n').count() + 1)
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

/// A JSON error's text without serde_json's ` at line L column C` (a
/// place in text the caller never wrote: a dict's `json.dumps`).
pub(super) fn without_position(e: &serde_json::Error) -> String {
    let text = e.to_string();
    let tail = format!(" at line {} column {}", e.line(), e.column());
    one_paragraph(text.strip_suffix(&tail).unwrap_or(&text))
}

/// A dict's error at the key where it happened: `Invalid` naming the dotted
/// key (`swarm.speed_mps`, `obstacles[0].vertices`), with a hint when an
/// unknown key is a known one without its unit.
pub(super) fn at_json_path(
    e: &serde_path_to_error::Error<serde_json::Error>,
    source_name: &str,
) -> ScenarioError {
    let mut message = without_position(e.inner());
    let path = e.path().to_string();
    if let Some(hint) = unit_hint(&message) {
        message.push_str(&hint);
    }
    if path.is_empty() || path == "." {
        return ScenarioError::Parse {
            source_name: source_name.into(),
            message,
        };
    }
    ScenarioError::Invalid {
        source_name: source_name.into(),
        line: None,
        key: path,
        message,
    }
}

/// For serde's ``unknown field `x`, expected one of `a`, `x_s`, …``: the
/// hint ``: did you mean `x_s`?`` when a key of the list is `x` and a unit.
fn unit_hint(message: &str) -> Option<String> {
    let rest = message.strip_prefix("unknown field `")?;
    let (name, expected) = rest.split_once('`')?;
    expected
        .split('`')
        .skip(1)
        .step_by(2)
        .find(|k| {
            k.strip_prefix(name)
                .and_then(|u| u.strip_prefix('_'))
                .is_some_and(|u| ["s", "m", "mps", "deg", "m2", "mps2", "per_s"].contains(&u))
        })
        .map(|k| format!(": did you mean `{k}`?"))
}
