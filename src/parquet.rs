//! Parquet output (the `parquet` cargo feature): columnar files that
//! pandas, polars, DuckDB and Spark read. A run's file holds `time` and its
//! recorded signals; a sweep's holds `run` and the varied parameters too,
//! one row group per run. Column names carry the unit as the CSV's do
//! (`orifice.q [m^3/s]`); values are SI doubles.

use std::fs::File;
use std::path::Path;
use std::sync::Arc;

use hydro_core::results::Results;
use parquet::basic::{Repetition, Type as Physical};
use parquet::data_type::{DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

/// Writes runs to one Parquet file.
pub struct Writer {
    inner: SerializedFileWriter<File>,
    /// Whether the file has the `run` column and parameters (a sweep's).
    sweep: bool,
    lead: usize,
    signals: Vec<String>,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

impl Writer {
    /// A file at `path` with the columns `run` and `lead` (a sweep's
    /// parameters; `None` for a single run), `time`, then `signals` of
    /// `units`.
    pub fn create(
        path: &Path,
        lead: Option<&[&str]>,
        signals: &[&str],
        units: &[&str],
    ) -> Result<Writer, String> {
        let column = |name: &str, t: Physical| {
            Type::primitive_type_builder(name, t)
                .with_repetition(Repetition::REQUIRED)
                .build()
                .map(Arc::new)
                .map_err(err)
        };
        let mut fields = Vec::new();
        if let Some(lead) = lead {
            fields.push(column("run", Physical::INT64)?);
            for l in lead {
                fields.push(column(l, Physical::DOUBLE)?);
            }
        }
        fields.push(column("time [s]", Physical::DOUBLE)?);
        for (s, u) in signals.iter().zip(units) {
            fields.push(column(&format!("{s} [{u}]"), Physical::DOUBLE)?);
        }
        let schema = Type::group_type_builder("hydro")
            .with_fields(fields)
            .build()
            .map_err(err)?;
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let props = Arc::new(WriterProperties::builder().build());
        Ok(Writer {
            inner: SerializedFileWriter::new(file, Arc::new(schema), props).map_err(err)?,
            sweep: lead.is_some(),
            lead: lead.map_or(0, <[&str]>::len),
            signals: signals.iter().map(|s| s.to_string()).collect(),
        })
    }

    /// Appends one run (a row group): its number and parameter values (a
    /// sweep's; ignored, and `&[]`, for a single run) and its series.
    pub fn write(&mut self, run: usize, lead: &[f64], r: &Results) -> Result<(), String> {
        let n = r.time.len();
        let mut doubles: Vec<Vec<f64>> = lead.iter().map(|v| vec![*v; n]).collect();
        doubles.push(r.time.clone());
        for s in &self.signals {
            doubles.push(r.series(s)?);
        }
        if doubles.len() != self.lead + 1 + self.signals.len() {
            return Err(format!(
                "{} values for {} parameters",
                lead.len(),
                self.lead
            ));
        }
        let mut group = self.inner.next_row_group().map_err(err)?;
        if self.sweep {
            let mut col = group.next_column().map_err(err)?.ok_or("no column `run`")?;
            col.typed::<Int64Type>()
                .write_batch(&vec![run as i64; n], None, None)
                .map_err(err)?;
            col.close().map_err(err)?;
        }
        for values in &doubles {
            let mut col = group.next_column().map_err(err)?.ok_or("too few columns")?;
            col.typed::<DoubleType>()
                .write_batch(values, None, None)
                .map_err(err)?;
            col.close().map_err(err)?;
        }
        group.close().map_err(err)?;
        Ok(())
    }

    /// Writes the footer.
    pub fn finish(self) -> Result<(), String> {
        self.inner.close().map(|_| ()).map_err(err)
    }
}
