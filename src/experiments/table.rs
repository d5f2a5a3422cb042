//! One table, two forms: Markdown for people (`| a | b |`, numbers aligned
//! right) and CSV for scripts (the csv crate quotes what needs it).

/// A table of text cells under a header.
#[derive(Debug, Clone, Default)]
pub struct Table {
    header: Vec<String>,
    /// Per column: aligned right (numbers) or left.
    right: Vec<bool>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column names; a name ending in `>` is a numeric
    /// column, aligned right in Markdown (the `>` is not part of the name).
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header
                .iter()
                .map(|h| h.trim_end_matches('>').to_string())
                .collect(),
            right: header.iter().map(|h| h.ends_with('>')).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row (as many cells as columns).
    pub fn row<I, S>(&mut self, cells: I)
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let row: Vec<String> = cells.into_iter().map(Into::into).collect();
        debug_assert_eq!(row.len(), self.header.len(), "a row of {row:?}");
        self.rows.push(row);
    }

    /// The rows so far.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// No rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The table in Markdown, with a trailing newline.
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let rule: Vec<String> = self
            .right
            .iter()
            .map(|&r| if r { "---:" } else { "---" }.to_string())
            .collect();
        let mut s = line(&self.header) + &format!("|{}|\n", rule.join("|"));
        for row in &self.rows {
            s += &line(row);
        }
        s
    }

    /// The table as CSV, header first.
    pub fn csv(&self) -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        for record in std::iter::once(&self.header).chain(&self.rows) {
            w.write_record(record).expect("a CSV record in memory");
        }
        let bytes = w.into_inner().expect("a CSV table in memory");
        String::from_utf8(bytes).expect("CSV of UTF-8 cells")
    }
}

#[cfg(test)]
mod tests {
    use super::Table;

    #[test]
    fn markdown_and_csv_of_one_table() {
        let mut t = Table::new(&["scheme", "coverage>"]);
        t.row(["to-and-fro", "0.5"]);
        t.row(["a, b", "1"]);
        assert_eq!(
            t.markdown(),
            "| scheme | coverage |\n|---|---:|\n| to-and-fro | 0.5 |\n| a, b | 1 |\n"
        );
        assert_eq!(t.csv(), "scheme,coverage\nto-and-fro,0.5\n\"a, b\",1\n");
    }
}
