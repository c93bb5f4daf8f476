//! Mistakes in a circuit file, each with its line and column.

use std::fmt;
use std::ops::Range;

/// One mistake, at a place in the file.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Line, from 1 (0: the file as a whole).
    pub line: usize,
    /// Column, from 1 (in characters).
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// Every mistake found in a file, in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostics {
    /// The file's name as the messages show it.
    pub file: String,
    /// The mistakes.
    pub list: Vec<Diagnostic>,
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, d) in self.list.iter().enumerate() {
            if k > 0 {
                writeln!(f)?;
            }
            if d.line == 0 {
                write!(f, "{}: {}", self.file, d.message)?;
            } else {
                write!(f, "{}:{}:{}: {}", self.file, d.line, d.column, d.message)?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

/// Collects diagnostics against one source text.
pub(crate) struct Sink<'a> {
    text: &'a str,
    pub(crate) list: Vec<Diagnostic>,
}

impl<'a> Sink<'a> {
    pub(crate) fn new(text: &'a str) -> Self {
        Sink {
            text,
            list: Vec::new(),
        }
    }

    /// A mistake at byte range `span` (None: the whole file).
    pub(crate) fn at(&mut self, span: Option<&Range<usize>>, message: impl Into<String>) {
        let (line, column) = match span {
            Some(s) => line_column(self.text, s.start),
            None => (0, 0),
        };
        self.list.push(Diagnostic {
            line,
            column,
            message: message.into(),
        });
    }

    /// The mistakes collected so far, in file order (the sink is then empty).
    pub(crate) fn finish(&mut self, file: &str) -> Result<(), Diagnostics> {
        if self.list.is_empty() {
            return Ok(());
        }
        let mut list = std::mem::take(&mut self.list);
        list.sort_by_key(|d| (d.line, d.column));
        list.dedup();
        Err(Diagnostics {
            file: file.to_string(),
            list,
        })
    }
}

/// Line and column (from 1, columns in characters) of byte `offset`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..text.floor_char_boundary(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::line_column;

    #[test]
    fn lines_and_columns_count_from_one() {
        let t = "a = 1\nbé = 2\n";
        assert_eq!(line_column(t, 0), (1, 1));
        assert_eq!(line_column(t, 6), (2, 1));
        // the column counts characters, not bytes
        assert_eq!(line_column(t, 9), (2, 3));
    }
}
