//! The module graph of a crate read from its sources' text, for the tests
//! that check the shape of the code (no cycles; a ladder of rungs).
//!
//! A node is a source file. `crate::a::b::Item` is an edge to the file of the
//! longest module prefix (`a/b.rs`), or, when `Item` is something `a/b`
//! re-exports with `pub use child::Item`, to the child's file. `super::` and
//! `self::` resolve from the file's own module. Test modules (`tests.rs`
//! files and the `#[cfg(test)]` tail of a file) and comments are left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A crate's source files by module path (`["world", "index"]`).
pub struct Crate {
    /// Its files by module path.
    pub files: BTreeMap<Vec<String>, PathBuf>,
}

impl Crate {
    /// Reads the crate whose root file is `root/root_file`.
    pub fn read(root: &Path, root_file: &str) -> Self {
        let mut files = BTreeMap::new();
        files.insert(Vec::new(), root.join(root_file));
        let mut stack = vec![root.to_path_buf()];
        while let Some(dir) = stack.pop() {
            for entry in std::fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                let rel: Vec<String> = path
                    .strip_prefix(root)
                    .unwrap()
                    .iter()
                    .map(|c| c.to_string_lossy().into_owned())
                    .collect();
                if path.is_dir() {
                    if rel[0] != "bin" {
                        stack.push(path);
                    }
                    continue;
                }
                let name = rel.last().unwrap().clone();
                if !name.ends_with(".rs")
                    || name == "tests.rs"
                    || rel.len() == 1 && name == root_file
                {
                    continue;
                }
                let mut module = rel.clone();
                let stem = name.trim_end_matches(".rs").to_string();
                if stem == "mod" {
                    module.pop();
                } else {
                    *module.last_mut().unwrap() = stem;
                }
                files.insert(module, path);
            }
        }
        Self { files }
    }

    /// The file a path of segments names, from the file of module `from`.
    fn resolve(&self, from: &[String], segments: &[String]) -> Option<Vec<String>> {
        let mut base: Vec<String> = Vec::new();
        let mut rest = segments;
        match rest.first().map(String::as_str) {
            Some("crate") => rest = &rest[1..],
            Some("super") => {
                base = from.to_vec();
                while rest.first().map(String::as_str) == Some("super") {
                    base.pop();
                    rest = &rest[1..];
                }
            }
            Some("self") => {
                base = from.to_vec();
                rest = &rest[1..];
            }
            _ => return None,
        }
        let mut module = base.clone();
        let mut used = 0;
        for (k, seg) in rest.iter().enumerate() {
            let mut next = module.clone();
            next.push(seg.clone());
            if self.files.contains_key(&next) {
                module = next;
                used = k + 1;
            } else {
                break;
            }
        }
        // `a::Item` re-exported by `a` from a child: the child's file.
        if let Some(item) = rest.get(used)
            && let Some(child) = self.reexport(&module, item)
        {
            return Some(child);
        }
        Some(module)
    }

    /// The child module that `module` re-exports `item` from (`pub use child::{.., item, ..}`).
    fn reexport(&self, module: &[String], item: &str) -> Option<Vec<String>> {
        let text = code(self.files.get(module)?);
        for stmt in text.split(';') {
            let stmt = stmt.trim();
            let Some(rest) = stmt.strip_prefix("pub use ") else {
                continue;
            };
            for path in expand(rest) {
                let segs: Vec<&str> = path.split("::").map(str::trim).collect();
                let name = segs
                    .last()
                    .map(|s| s.split(" as ").last().unwrap_or(s).trim());
                if name == Some(item) && segs.len() >= 2 {
                    let mut child = module.to_vec();
                    child.push(segs[0].to_string());
                    if self.files.contains_key(&child) {
                        return Some(child);
                    }
                }
            }
        }
        None
    }

    /// Every module each file refers to.
    /// Each module's imports of the crate's other modules.
    pub fn graph(&self) -> Graph {
        let mut g = BTreeMap::new();
        for (module, path) in &self.files {
            let text = code(path);
            let mut out = BTreeSet::new();
            for reference in references(&text) {
                let segs: Vec<String> = reference
                    .split("::")
                    .map(|s| s.trim().to_string())
                    .collect();
                if let Some(target) = self.resolve(module, &segs)
                    && &target != module
                    && !module.starts_with(&target)
                {
                    out.insert(target);
                }
            }
            g.insert(module.clone(), out);
        }
        g
    }
}

/// A file's code: comments and the `#[cfg(test)]` tail removed.
/// A source file's code: its comments and test modules left out.
pub fn code(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => &text,
    };
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// `a::{b, c::{d, e}}` → `a::b`, `a::c::d`, `a::c::e`.
fn expand(path: &str) -> Vec<String> {
    let path = path.trim();
    let Some(open) = path.find('{') else {
        return vec![path.to_string()];
    };
    let prefix = &path[..open];
    let inner = &path[open + 1..path.rfind('}').unwrap_or(path.len())];
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (i, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&inner[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&inner[start..]);
    parts
        .into_iter()
        .filter(|p| !p.trim().is_empty())
        .flat_map(|p| expand(&format!("{prefix}{}", p.trim())))
        .collect()
}

/// Every `crate::…`, `super::…` and `self::…` path in the code, brace groups expanded.
fn references(text: &str) -> Vec<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    for start in ["crate::", "super::", "self::"] {
        let mut from = 0;
        while let Some(i) = text[from..].find(start) {
            let at = from + i;
            from = at + start.len();
            if at > 0
                && (bytes[at - 1].is_ascii_alphanumeric()
                    || bytes[at - 1] == b'_'
                    || bytes[at - 1] == b':')
            {
                continue;
            }
            // The path: identifiers and `::`, with one brace group (nested) at the end.
            let mut end = at;
            let mut depth = 0;
            for (k, c) in text[at..].char_indices() {
                let ok = c.is_alphanumeric()
                    || c == '_'
                    || c == ':'
                    || c == '*'
                    || (depth > 0 && (c == ',' || c == ' ' || c == '\n'))
                    || c == '{'
                    || (c == '}' && depth > 0);
                if !ok {
                    break;
                }
                if c == '{' {
                    depth += 1;
                } else if c == '}' {
                    depth -= 1;
                }
                end = at + k + c.len_utf8();
                if depth == 0 && c == '}' {
                    break;
                }
            }
            out.extend(
                expand(&text[at..end])
                    .into_iter()
                    .map(|p| p.trim_end_matches("::*").trim_end_matches(':').to_string()),
            );
        }
    }
    out
}

/// Each module's imports, by module path.
pub type Graph = BTreeMap<Vec<String>, BTreeSet<Vec<String>>>;

/// Tarjan's strongly connected components, keeping those of more than one module.
struct Tarjan<'a> {
    g: &'a Graph,
    index: BTreeMap<&'a Vec<String>, usize>,
    low: BTreeMap<&'a Vec<String>, usize>,
    stack: Vec<&'a Vec<String>>,
    found: Vec<Vec<String>>,
}

impl<'a> Tarjan<'a> {
    fn visit(&mut self, v: &'a Vec<String>) {
        let n = self.index.len();
        self.index.insert(v, n);
        self.low.insert(v, n);
        self.stack.push(v);
        for w in &self.g[v] {
            if !self.g.contains_key(w) {
                continue;
            }
            if !self.index.contains_key(w) {
                self.visit(w);
                let lw = self.low[w];
                let lv = self.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if self.stack.contains(&w) {
                let iw = self.index[w];
                let lv = self.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if self.low[v] == self.index[v] {
            let mut scc = Vec::new();
            while let Some(w) = self.stack.pop() {
                scc.push(w.join("/"));
                if w == v {
                    break;
                }
            }
            if scc.len() > 1 {
                self.found.push(scc);
            }
        }
    }
}

/// The cycles of a graph, each as the list of its modules.
pub fn cycles(g: &Graph) -> Vec<Vec<String>> {
    let mut t = Tarjan {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        found: Vec::new(),
    };
    for v in g.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.found
}

/// Asserts that the module graph `g` of `what` was read (more than `min`
/// modules) and has no cycle.
pub fn assert_no_cycles(g: &Graph, min: usize, what: &str) {
    assert!(g.len() > min, "found only {} modules", g.len());
    let found = cycles(g);
    assert!(found.is_empty(), "module cycles in {what}: {found:?}");
}

/// The imports of a rung of `ladder` above its own (or of a module off it).
pub fn above_rung(g: &Graph, ladder: &[&str]) -> Vec<String> {
    let rung = |m: &[String]| {
        m.first()
            .and_then(|top| ladder.iter().position(|r| r == top))
    };
    let mut wrong = Vec::new();
    for (from, targets) in g {
        let Some(r) = rung(from) else { continue };
        for to in targets {
            match rung(to) {
                Some(t) if t <= r => {}
                _ => wrong.push(format!("{} imports {}", from.join("/"), to.join("/"))),
            }
        }
    }
    wrong
}
