//! Parameter sweeps: a grid of runs of one circuit file, in parallel, and
//! slices of it (`--shard K/N`) for a batch scheduler's array jobs.
//!
//! Runs are numbered over the whole grid (the last axis varies fastest),
//! so every shard writes rows with the same run numbers that the whole
//! sweep would, and [`merge`] puts the shards back together.

use std::ops::Range;

use hydro_core::network::simulate;
use hydro_core::results::Results;
use rayon::prelude::*;

use crate::model::{ModelFile, apply_setting};

/// One varied parameter: `block.param=start:stop:count`, evenly spaced
/// (`count` = 1 gives `start`).
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// `block.param`.
    pub target: String,
    /// The values, in the parameter's unit when `unit` is given, else SI.
    pub values: Vec<f64>,
    /// The unit of the values (`start:stop:count unit`), if any.
    pub unit: Option<String>,
}

impl Axis {
    /// Parses `block.param=start:stop:count`, optionally followed by a unit
    /// (`valve.area=0.1:1:10 cm^2`).
    pub fn parse(text: &str) -> Result<Axis, String> {
        let bad = || format!("`{text}` is not block.param=start:stop:count [unit]");
        let (target, range) = text.split_once('=').ok_or_else(bad)?;
        let (range, unit) = match range.trim().split_once(char::is_whitespace) {
            Some((r, u)) => (r, Some(u.trim().to_string())),
            None => (range.trim(), None),
        };
        let parts: Vec<&str> = range.split(':').collect();
        let [start, stop, count] = parts[..] else {
            return Err(bad());
        };
        let (start, stop): (f64, f64) = (
            start.parse().map_err(|_| bad())?,
            stop.parse().map_err(|_| bad())?,
        );
        let count: usize = count.parse().map_err(|_| bad())?;
        if count == 0 || !start.is_finite() || !stop.is_finite() {
            return Err(format!(
                "`{text}`: the count is at least 1 and the bounds are finite"
            ));
        }
        if !target.contains('.') {
            return Err(bad());
        }
        // evenly spaced, rounded to 12 significant digits so that a grid
        // point reads as written (0.15, not 0.15000000000000002)
        let values = (0..count)
            .map(|k| {
                if count == 1 {
                    start
                } else {
                    let v = start + (stop - start) * k as f64 / (count - 1) as f64;
                    format!("{v:.11e}").parse().unwrap_or(v)
                }
            })
            .collect();
        Ok(Axis {
            target: target.trim().to_string(),
            values,
            unit,
        })
    }

    fn setting(&self, k: usize) -> String {
        match &self.unit {
            Some(u) => format!("{}={} {u}", self.target, self.values[k]),
            None => format!("{}={}", self.target, self.values[k]),
        }
    }
}

/// The grid of a sweep: every combination of the axes' values.
#[derive(Clone, Debug)]
pub struct Grid {
    /// The axes, the last varying fastest.
    pub axes: Vec<Axis>,
}

impl Grid {
    /// Number of runs.
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Whether the grid has no runs (never: an empty list of axes is one run).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The index of each axis's value in run `run`.
    pub fn point(&self, mut run: usize) -> Vec<usize> {
        let mut idx = vec![0; self.axes.len()];
        for (i, a) in self.axes.iter().enumerate().rev() {
            idx[i] = run % a.values.len();
            run /= a.values.len();
        }
        idx
    }

    /// The runs of shard `k` of `n` (from 1): contiguous, as even as can be.
    pub fn shard(&self, k: usize, n: usize) -> Result<Range<usize>, String> {
        if n == 0 || k == 0 || k > n {
            return Err(format!("shard {k}/{n}: K runs from 1 to N"));
        }
        let len = self.len();
        Ok((k - 1) * len / n..k * len / n)
    }
}

/// Parses `K/N`.
pub fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("`{text}` is not K/N (shard K of N, from 1)");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    Ok((
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    ))
}

/// One run of a sweep: its number, the axes' values, and what it gave.
pub struct Run {
    /// The run's number in the whole grid.
    pub index: usize,
    /// The value of each axis.
    pub values: Vec<f64>,
    /// The results, or why the run failed (with what it computed, if anything).
    pub outcome: Result<Results, (String, Option<Box<Results>>)>,
}

/// Runs `runs` of `grid` on `model` with `jobs` threads (0: one per core),
/// calling `progress` after each run with the number done.
pub fn run(
    model: &ModelFile,
    grid: &Grid,
    runs: Range<usize>,
    jobs: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Run>, String> {
    // every setting is checked once before anything runs
    for a in &grid.axes {
        let mut m = model.clone();
        apply_setting(&mut m, &a.setting(0))?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| e.to_string())?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let one = |index: usize| {
        let point = grid.point(index);
        let mut m = model.clone();
        let values: Vec<f64> = grid
            .axes
            .iter()
            .zip(&point)
            .map(|(a, &k)| a.values[k])
            .collect();
        let outcome = grid
            .axes
            .iter()
            .zip(&point)
            .try_for_each(|(a, &k)| apply_setting(&mut m, &a.setting(k)))
            .and_then(|()| m.network().map_err(|d| d.to_string()))
            .map_err(|e| (e, None))
            .and_then(|net| {
                simulate(net, &m.options).map_err(|e| (e.to_string(), Some(e.partial)))
            });
        progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
        Run {
            index,
            values,
            outcome,
        }
    };
    Ok(pool.install(|| runs.into_par_iter().map(one).collect()))
}

/// Merges sweep CSVs (shards' outputs) into one: the headers must agree;
/// rows are ordered by run (the first column) and a run found in two
/// inputs is refused. Returns the merged text and the runs it holds.
pub fn merge(inputs: &[(String, String)]) -> Result<(String, usize), String> {
    let mut header: Option<csv::StringRecord> = None;
    let mut rows: Vec<(usize, usize, csv::StringRecord)> = Vec::new();
    let mut owner: std::collections::BTreeMap<usize, &str> = Default::default();
    for (k, (name, text)) in inputs.iter().enumerate() {
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let h = r.headers().map_err(|e| format!("{name}: {e}"))?.clone();
        if h.get(0) != Some("run") {
            return Err(format!("{name}: the first column is not `run`"));
        }
        match &header {
            None => header = Some(h),
            Some(h0) if *h0 != h => {
                return Err(format!(
                    "{name}: its columns differ from those of {}",
                    inputs[0].0
                ));
            }
            Some(_) => {}
        }
        let mut seen = std::collections::BTreeSet::new();
        for rec in r.records() {
            let rec = rec.map_err(|e| format!("{name}: {e}"))?;
            let run: usize = rec
                .get(0)
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| format!("{name}: a row's run is not a number"))?;
            if seen.insert(run)
                && let Some(other) = owner.insert(run, name)
            {
                return Err(format!("run {run} is in both {other} and {name}"));
            }
            rows.push((run, k, rec));
        }
    }
    rows.sort_by_key(|(run, k, _)| (*run, *k));
    let mut w = csv::Writer::from_writer(Vec::new());
    if let Some(h) = &header {
        w.write_record(h).map_err(|e| e.to_string())?;
    }
    for (_, _, rec) in &rows {
        w.write_record(rec).map_err(|e| e.to_string())?;
    }
    let text =
        String::from_utf8(w.into_inner().map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    Ok((text, owner.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_read_as_written_and_grids_number_the_last_axis_fastest() {
        let a = Axis::parse("controller.gain=0.05:0.2:4").unwrap();
        assert_eq!(a.values, [0.05, 0.1, 0.15, 0.2]);
        let b = Axis::parse("orifice.area=1:2:2 cm^2").unwrap();
        assert_eq!(
            (b.values.clone(), b.unit.as_deref()),
            (vec![1.0, 2.0], Some("cm^2"))
        );
        let g = Grid { axes: vec![a, b] };
        assert_eq!(g.len(), 8);
        assert_eq!(g.point(3), [1, 1]);
        // shards cover the grid once, in order
        let parts: Vec<_> = (1..=3).map(|k| g.shard(k, 3).unwrap()).collect();
        assert_eq!(parts, [0..2, 2..5, 5..8]);
        for bad in ["gain=1:2:3", "a.b=1:2", "a.b=1:x:3", "a.b=1:2:0", "a.b"] {
            assert!(Axis::parse(bad).is_err(), "{bad}");
        }
        assert!(g.shard(4, 3).is_err() && g.shard(0, 3).is_err());
        assert_eq!(parse_shard("2/5").unwrap(), (2, 5));
        assert!(parse_shard("2-5").is_err());
    }
}
