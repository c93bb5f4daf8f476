//! Simulation results: time series addressed by hierarchical name, CSV export.

use std::collections::HashMap;

use crate::dae::Stats;
use crate::network::Network;

/// Time series of every unknown, and every port's across variable by alias.
/// With the `serde` feature (on in the `hydro` crate) it serialises whole:
/// times, names, SI units, series, aliases, counters and warnings.
#[derive(Clone, Debug, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Results {
    /// Output times \[s\].
    pub time: Vec<f64>,
    names: Vec<String>,
    units: Vec<String>,
    /// Every output point's unknowns, row after row (one row per time):
    /// recording a point is one copy, whatever the circuit's size. It
    /// serialises column by column (one series per unknown).
    #[cfg_attr(feature = "serde", serde(with = "columns", rename = "data"))]
    rows: Rows,
    aliases: Vec<(String, Option<usize>)>,
    /// Every name and alias → the column of its series (`None`: a grounded
    /// node's across variable), built at the first lookup: a search of the
    /// names for each made writing all 12,008 series of a 2000-segment line
    /// cost 2.1e9 instructions.
    #[cfg_attr(feature = "serde", serde(skip))]
    lookup: std::sync::OnceLock<HashMap<String, Option<usize>>>,
    /// Solver counters.
    pub stats: Stats,
    /// What the run could not honour (a high-priority start value that the
    /// circuit's constraints override), as Simscape's diagnostics warn.
    pub warnings: Vec<String>,
}

impl Results {
    pub(crate) fn new(net: &Network) -> Self {
        Results {
            time: Vec::new(),
            names: net.names().to_vec(),
            units: net.units().iter().map(|u| u.to_string()).collect(),
            rows: Rows {
                width: net.names().len(),
                values: Vec::new(),
            },
            aliases: net.port_aliases(),
            lookup: std::sync::OnceLock::new(),
            stats: Stats::default(),
            warnings: net.warnings().to_vec(),
        }
    }

    pub(crate) fn push(&mut self, t: f64, y: &[f64]) {
        self.time.push(t);
        self.rows.values.extend_from_slice(&y[..self.rows.width]);
    }

    /// The series of unknown `i`.
    fn column(&self, i: usize) -> Vec<f64> {
        self.rows.column(i)
    }

    /// For each unknown of `columns`, the first output point where its
    /// value meets `past` and the value there, in one pass over the rows
    /// (a run that records every step of a large circuit holds millions
    /// of values).
    pub(crate) fn first_where(
        &self,
        columns: &[usize],
        past: impl Fn(f64) -> bool,
    ) -> Vec<Option<(usize, f64)>> {
        let mut first = vec![None; columns.len()];
        let mut left = columns.len();
        for (k, row) in self
            .rows
            .values
            .chunks_exact(self.rows.width.max(1))
            .enumerate()
        {
            if left == 0 {
                break;
            }
            for (f, &i) in first.iter_mut().zip(columns) {
                if f.is_none() && past(row[i]) {
                    *f = Some((k, row[i]));
                    left -= 1;
                }
            }
        }
        first
    }

    /// Names of the recorded unknowns.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The SI units of [`Results::names`], in their order.
    pub fn units(&self) -> &[String] {
        &self.units
    }

    /// Every name [`Results::get`] accepts: the unknowns, then the ports'
    /// aliases (`orifice.A.p`), each once.
    pub fn signals(&self) -> Vec<&str> {
        let mut all: Vec<&str> = self.names.iter().map(String::as_str).collect();
        for (a, _) in &self.aliases {
            if !all.contains(&a.as_str()) {
                all.push(a);
            }
        }
        all
    }

    /// "no signal `name`", with the nearest name when one is close.
    fn missing(&self, name: &str) -> String {
        match crate::param::nearest(name, self.signals()) {
            Some(n) => format!("no signal `{name}`; did you mean `{n}`?"),
            None => format!("no signal `{name}`"),
        }
    }

    /// The series of `name`, or an error with the nearest name.
    pub fn series(&self, name: &str) -> Result<Vec<f64>, String> {
        self.get(name).ok_or_else(|| self.missing(name))
    }

    /// Where the series of `name` is: `Some(Some(i))` in column `i`,
    /// `Some(None)` a grounded node's across variable (zero), `None` no
    /// such name. A name of an unknown comes before an alias.
    fn locate(&self, name: &str) -> Option<Option<usize>> {
        self.lookup
            .get_or_init(|| {
                let mut map = HashMap::with_capacity(self.names.len() + self.aliases.len());
                for (i, n) in self.names.iter().enumerate() {
                    map.entry(n.clone()).or_insert(Some(i));
                }
                for (n, target) in &self.aliases {
                    map.entry(n.clone()).or_insert(*target);
                }
                map
            })
            .get(name)
            .copied()
    }

    /// The series of `name` (`block.var` or `block.PORT.p`): SI values at [`Results::time`].
    pub fn get(&self, name: &str) -> Option<Vec<f64>> {
        self.locate(name).map(|at| match at {
            Some(i) => self.column(i),
            None => vec![0.0; self.time.len()],
        })
    }

    /// The series of `name` converted to `unit`. A signal without a unit
    /// of its own (a signal source's, unit `1`) holds SI values of whatever
    /// it stands for, so it converts to any unit as SI of that unit's
    /// dimension (a position command in m shows in mm).
    pub fn get_in(&self, name: &str, unit: &str) -> Result<Vec<f64>, String> {
        let v = self.series(name)?;
        let si = self.unit_of(name).unwrap_or("1");
        let reg = hydro_units::default_registry();
        let to = reg.parse(unit).map_err(|e| e.to_string())?;
        if si == "1" {
            return Ok(v.iter().map(|x| to.from_si(*x)).collect());
        }
        let from = reg.parse(si).map_err(|e| e.to_string())?;
        if !from.dim.compatible(to.dim) {
            return Err(format!("cannot convert `{si}` to `{unit}`"));
        }
        Ok(v.iter().map(|x| to.from_si(from.to_si(*x))).collect())
    }

    /// The SI unit of `name`.
    pub fn unit_of(&self, name: &str) -> Option<&str> {
        // an alias shares its unknown's unit; one without an unknown is a
        // grounded node's across variable
        if let Some(i) = self.locate(name)? {
            return Some(&self.units[i]);
        }
        Some(match name.rsplit('.').next().unwrap_or("") {
            "p" => "Pa",
            "v" => "m/s",
            "w" => "rad/s",
            _ => "1",
        })
    }

    /// Plots `signals` against time in one panel, in `unit` (each in its
    /// SI unit when `None`), to `path` (PNG or SVG by its extension).
    pub fn plot(
        &self,
        path: &std::path::Path,
        signals: &[&str],
        unit: Option<&str>,
    ) -> Result<(), String> {
        let series: Vec<Vec<f64>> = signals
            .iter()
            .map(|s| match unit {
                Some(u) => self.get_in(s, u),
                None => self.series(s),
            })
            .collect::<Result<_, _>>()?;
        let units: Vec<&str> = signals
            .iter()
            .map(|s| unit.or(self.unit_of(s)).unwrap_or("1"))
            .collect();
        let y_label = match units.first() {
            Some(u) if units.iter().all(|v| v == u) => format!("[{u}]"),
            _ => "SI".to_string(),
        };
        let labels: Vec<String> = signals
            .iter()
            .zip(&units)
            .map(|(s, u)| format!("{s} [{u}]"))
            .collect();
        let panel = crate::plot::Panel {
            title: "",
            x_label: "time [s]",
            y_label: &y_label,
            series: labels
                .iter()
                .zip(&series)
                .map(|(l, y)| crate::plot::Series::new(l, &self.time, y))
                .collect(),
        };
        crate::plot::plot(path, &[panel])
    }

    /// CSV of the chosen signals (time first), header `name [unit]`,
    /// written by a CSV writer (a label with a comma or quote is quoted).
    pub fn to_csv(&self, signals: &[&str]) -> Result<String, String> {
        let mut w = csv::Writer::from_writer(Vec::new());
        self.write_csv(&mut w, signals, &[], true)?;
        String::from_utf8(w.into_inner().map_err(|e| e.to_string())?).map_err(|e| e.to_string())
    }

    /// Writes the chosen signals to `w`, each row led by the `lead`
    /// columns (name, value): a sweep's run index and parameters; the
    /// header first when `header` is set.
    pub fn write_csv<W: std::io::Write>(
        &self,
        w: &mut csv::Writer<W>,
        signals: &[&str],
        lead: &[(&str, String)],
        header: bool,
    ) -> Result<(), String> {
        let cols: Vec<Vec<f64>> = signals
            .iter()
            .map(|s| self.series(s))
            .collect::<Result<_, _>>()?;
        let err = |e: csv::Error| e.to_string();
        if header {
            let mut header: Vec<String> = lead.iter().map(|(n, _)| n.to_string()).collect();
            header.push("time [s]".into());
            for s in signals {
                header.push(format!("{s} [{}]", self.unit_of(s).unwrap_or("1")));
            }
            w.write_record(&header).map_err(err)?;
        }
        let mut row: Vec<String> = Vec::with_capacity(lead.len() + 1 + cols.len());
        for (k, t) in self.time.iter().enumerate() {
            row.clear();
            row.extend(lead.iter().map(|(_, v)| v.clone()));
            row.push(format!("{t:e}"));
            for c in &cols {
                row.push(format!("{:e}", c[k]));
            }
            w.write_record(&row).map_err(err)?;
        }
        Ok(())
    }
}

/// Recorded values, row-major: `width` unknowns per output point.
#[derive(Clone, Debug, Default, PartialEq)]
struct Rows {
    width: usize,
    values: Vec<f64>,
}

impl Rows {
    fn column(&self, i: usize) -> Vec<f64> {
        self.values
            .iter()
            .skip(i)
            .step_by(self.width.max(1))
            .copied()
            .collect()
    }
}

/// The serialised form of [`Rows`]: one series per unknown.
#[cfg(feature = "serde")]
mod columns {
    use super::Rows;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub(super) fn serialize<S: Serializer>(rows: &Rows, s: S) -> Result<S::Ok, S::Error> {
        let columns: Vec<Vec<f64>> = (0..rows.width).map(|i| rows.column(i)).collect();
        columns.serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Rows, D::Error> {
        let columns = Vec::<Vec<f64>>::deserialize(d)?;
        let len = columns.first().map_or(0, Vec::len);
        if columns.iter().any(|c| c.len() != len) {
            return Err(serde::de::Error::custom("series of unequal lengths"));
        }
        let values = (0..len)
            .flat_map(|j| columns.iter().map(move |c| c[j]))
            .collect();
        Ok(Rows {
            width: columns.len(),
            values,
        })
    }
}
