//! Simulation results: time series addressed by hierarchical name, CSV export.

use std::fmt::Write;

use crate::dae::Stats;
use crate::network::Network;

/// Time series of every unknown, and every port's across variable by alias.
#[derive(Clone, Debug, Default)]
pub struct Results {
    /// Output times \[s\].
    pub time: Vec<f64>,
    names: Vec<String>,
    units: Vec<String>,
    data: Vec<Vec<f64>>,
    aliases: Vec<(String, Option<usize>)>,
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
            data: vec![Vec::new(); net.names().len()],
            aliases: net.port_aliases(),
            stats: Stats::default(),
            warnings: Vec::new(),
        }
    }

    pub(crate) fn push(&mut self, t: f64, y: &[f64]) {
        self.time.push(t);
        for (d, v) in self.data.iter_mut().zip(y) {
            d.push(*v);
        }
    }

    /// Names of the recorded unknowns.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The series of `name` (`block.var` or `block.PORT.p`): SI values at [`Results::time`].
    pub fn get(&self, name: &str) -> Option<Vec<f64>> {
        if let Some(i) = self.names.iter().position(|n| n == name) {
            return Some(self.data[i].clone());
        }
        self.aliases
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, u)| match u {
                Some(i) => self.data[*i].clone(),
                None => vec![0.0; self.time.len()],
            })
    }

    /// The series of `name` converted to `unit`.
    pub fn get_in(&self, name: &str, unit: &str) -> Result<Vec<f64>, String> {
        let v = self
            .get(name)
            .ok_or_else(|| format!("no signal `{name}`"))?;
        let si = self.unit_of(name).unwrap_or("1");
        let reg = hydro_units::default_registry();
        let from = reg.parse(si).map_err(|e| e.to_string())?;
        let to = reg.parse(unit).map_err(|e| e.to_string())?;
        if !from.dim.compatible(to.dim) {
            return Err(format!("cannot convert `{si}` to `{unit}`"));
        }
        Ok(v.iter().map(|x| to.from_si(from.to_si(*x))).collect())
    }

    /// The SI unit of `name`.
    pub fn unit_of(&self, name: &str) -> Option<&str> {
        if let Some(i) = self.names.iter().position(|n| n == name) {
            return Some(&self.units[i]);
        }
        // an alias shares its unknown's unit; one without an unknown is a
        // grounded node's across variable
        let (n, target) = self.aliases.iter().find(|(n, _)| n == name)?;
        if let Some(i) = target {
            return Some(&self.units[*i]);
        }
        Some(match n.rsplit('.').next().unwrap_or("") {
            "p" => "Pa",
            "v" => "m/s",
            "w" => "rad/s",
            _ => "1",
        })
    }

    /// CSV of the chosen signals (time first), header `name \[unit\]`.
    pub fn to_csv(&self, signals: &[&str]) -> Result<String, String> {
        let cols: Vec<Vec<f64>> = signals
            .iter()
            .map(|s| self.get(s).ok_or_else(|| format!("no signal `{s}`")))
            .collect::<Result<_, _>>()?;
        let mut out = String::from("time [s]");
        for s in signals {
            let _ = write!(out, ",{s} [{}]", self.unit_of(s).unwrap_or("1"));
        }
        out.push('\n');
        for (k, t) in self.time.iter().enumerate() {
            let _ = write!(out, "{t:e}");
            for c in &cols {
                let _ = write!(out, ",{:e}", c[k]);
            }
            out.push('\n');
        }
        Ok(out)
    }
}
