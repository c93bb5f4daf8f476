//! `hydro check`, `run`, `sweep` and `merge`: circuit files at work.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use hydro::core::network::simulate_observed;
use hydro::core::plot::{Panel, Series};
use hydro::core::results::Results;
use hydro::model::{ModelFile, apply_setting};
use hydro::sweep::{Axis, Grid, Run, merge as merge_csv, parse_shard, run as run_grid};

/// What went wrong, by exit code.
pub(crate) enum Failure {
    /// A simulation failed (exit 1).
    Simulation(String),
    /// The command line is wrong (exit 2).
    Usage(String),
    /// The circuit file has mistakes (exit 3).
    Model(String),
    /// An output cannot be written (exit 4).
    Output(String),
}

/// Changes to the file's values from the command line.
#[derive(clap::Args)]
pub(crate) struct Settings {
    /// A parameter or run option: block.param=value (e.g. orifice.area=0.5 cm^2,
    /// simulation.rtol=1e-6); repeatable.
    #[arg(long = "set", value_name = "BLOCK.PARAM=VALUE")]
    set: Vec<String>,
    /// Stop time [s] (overrides the file's).
    #[arg(long)]
    t1: Option<f64>,
}

/// An output file's format, by its extension.
#[derive(Clone, Copy, PartialEq)]
enum Format {
    Csv,
    Json,
    Parquet,
}

impl Format {
    /// Whether this build can write the format, for a sweep or one run
    /// (asked before anything runs).
    fn refused(self, sweep: bool) -> Result<(), Failure> {
        match self {
            Format::Json if sweep => Err(Failure::Usage(
                "a sweep writes CSV or Parquet, not JSON".into(),
            )),
            #[cfg(not(feature = "parquet"))]
            Format::Parquet => Err(Failure::Usage(
                "this hydro was built without Parquet (build it with `--features parquet`)".into(),
            )),
            _ => Ok(()),
        }
    }

    fn of(p: &Path) -> Format {
        let ext = p.extension().and_then(|x| x.to_str()).unwrap_or("");
        match ext.to_ascii_lowercase().as_str() {
            "json" => Format::Json,
            "parquet" => Format::Parquet,
            _ => Format::Csv,
        }
    }
}

/// A table of runs being written: CSV (in memory, written at the end:
/// the writer, the path, whether the header is still to come, the lead
/// columns) or Parquet.
enum Table {
    Csv(csv::Writer<Vec<u8>>, PathBuf, bool, Vec<String>),
    #[cfg(feature = "parquet")]
    Parquet(hydro::parquet::Writer),
}

impl Table {
    /// A table at `path` for a sweep (`lead`: the varied parameters) or
    /// one run (`None`); `first` gives the signals' units.
    fn create(
        path: &Path,
        format: Format,
        lead: Option<&[&str]>,
        names: &[&str],
        first: &Results,
    ) -> Result<Table, Failure> {
        make_parent(path)?;
        match format {
            #[cfg(feature = "parquet")]
            Format::Parquet => {
                let units: Vec<&str> = names
                    .iter()
                    .map(|n| first.unit_of(n).unwrap_or("1"))
                    .collect();
                hydro::parquet::Writer::create(path, lead, names, &units)
                    .map(Table::Parquet)
                    .map_err(Failure::Output)
            }
            #[cfg(not(feature = "parquet"))]
            Format::Parquet => {
                let _ = (first, names);
                Err(Format::Parquet.refused(true).unwrap_err())
            }
            Format::Json => Err(Format::Json.refused(true).unwrap_err()),
            Format::Csv => {
                let lead = lead.map_or(Vec::new(), |l| {
                    std::iter::once("run")
                        .chain(l.iter().copied())
                        .map(String::from)
                        .collect()
                });
                Ok(Table::Csv(
                    csv::Writer::from_writer(Vec::new()),
                    path.to_path_buf(),
                    true,
                    lead,
                ))
            }
        }
    }

    /// Appends run `index` with its parameter `values`.
    fn add(
        &mut self,
        index: usize,
        values: &[f64],
        r: &Results,
        names: &[&str],
    ) -> Result<(), Failure> {
        match self {
            Table::Csv(w, _, header, lead) => {
                let cells =
                    std::iter::once(index.to_string()).chain(values.iter().map(|v| v.to_string()));
                let lead: Vec<(&str, String)> =
                    lead.iter().map(String::as_str).zip(cells).collect();
                r.write_csv(w, names, &lead, *header)
                    .map_err(Failure::Usage)?;
                *header = false;
                Ok(())
            }
            #[cfg(feature = "parquet")]
            Table::Parquet(w) => w.write(index, values, r).map_err(Failure::Output),
        }
    }

    fn finish(self) -> Result<(), Failure> {
        match self {
            Table::Csv(w, path, ..) => write(
                &path,
                &w.into_inner().map_err(|e| Failure::Output(e.to_string()))?,
            ),
            #[cfg(feature = "parquet")]
            Table::Parquet(w) => w.finish().map_err(Failure::Output),
        }
    }
}

/// `[=====     ]`, `done` of `total`.
fn bar_text(done: usize, total: usize) -> String {
    let filled = (30 * done / total.max(1)).min(30);
    format!("[{}{}]", "=".repeat(filled), " ".repeat(30 - filled))
}

/// What to plot.
#[derive(clap::Args)]
pub(crate) struct PlotArgs {
    /// Signals to plot, comma-separated (e.g. orifice.q,chamber.A.p); a
    /// sweep draws one curve a run.
    #[arg(long, value_delimiter = ',')]
    plot: Vec<String>,
    /// The unit the plotted signals are shown in (e.g. MPa, lpm).
    #[arg(long, requires = "plot")]
    unit: Option<String>,
    /// The plot's file (PNG or SVG); by default the results' file, or
    /// the circuit file, with the extension .png.
    #[arg(long, requires = "plot")]
    plot_file: Option<PathBuf>,
}

impl PlotArgs {
    /// The plot's path, its directory made; `None` when nothing is plotted.
    fn path(&self, out: Option<&Path>, file: &Path) -> Result<Option<PathBuf>, Failure> {
        if self.plot.is_empty() {
            return Ok(None);
        }
        let path = self
            .plot_file
            .clone()
            .unwrap_or_else(|| out.unwrap_or(file).with_extension("png"));
        make_parent(&path)?;
        Ok(Some(path))
    }
}

/// The file with the command line's settings, checked.
fn load(file: &Path, settings: &Settings) -> Result<ModelFile, Failure> {
    let mut model = ModelFile::open(file).map_err(|d| Failure::Model(d.to_string()))?;
    for s in &settings.set {
        apply_setting(&mut model, s).map_err(|m| Failure::Usage(format!("--set {s}: {m}")))?;
    }
    if let Some(t1) = settings.t1 {
        model.options.t1 = t1;
    }
    model
        .options
        .validate()
        .map_err(|m| Failure::Usage(m.to_string()))?;
    Ok(model)
}

pub(crate) fn check(file: &Path) -> Result<String, Failure> {
    let model = ModelFile::open(file).map_err(|d| Failure::Model(d.to_string()))?;
    let net = model.network().map_err(|d| Failure::Model(d.to_string()))?;
    Ok(format!(
        "{}: {} blocks, {} unknowns: ok\n",
        file.display(),
        model.block_names().len(),
        net.names().len()
    ))
}

/// The signals a run writes: the file's `record`, else every unknown.
fn recorded<'a>(model: &'a ModelFile, r: &'a Results) -> Vec<&'a str> {
    if model.record.is_empty() {
        r.names().iter().map(String::as_str).collect()
    } else {
        model.record.iter().map(String::as_str).collect()
    }
}

/// Makes the directory `path` goes in.
fn make_parent(path: &Path) -> Result<(), Failure> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => std::fs::create_dir_all(dir)
            .map_err(|e| Failure::Output(format!("{}: {e}", dir.display()))),
        None => Ok(()),
    }
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    make_parent(path)?;
    std::fs::write(path, bytes).map_err(|e| Failure::Output(format!("{}: {e}", path.display())))
}

pub(crate) fn run(
    file: &Path,
    settings: &Settings,
    out: Option<&Path>,
    plot: &PlotArgs,
) -> Result<String, Failure> {
    if let Some(p) = out {
        Format::of(p).refused(false)?;
    }
    let model = load(file, settings)?;
    let net = model.network().map_err(|d| Failure::Model(d.to_string()))?;
    // a progress bar on stderr when it is a terminal, redrawn at most
    // every 1 % of the interval
    let (t0, t1) = (model.options.t0, model.options.t1);
    let bar = std::io::stderr().is_terminal();
    let mut shown = -1i64;
    let mut progress = |t: f64| {
        let pct = ((t - t0) / (t1 - t0) * 100.0) as i64;
        if bar && pct > shown {
            shown = pct;
            eprint!("\r{} {pct} %", bar_text(pct as usize, 100));
        }
    };
    let outcome = simulate_observed(net, &model.options, &mut progress);
    if bar {
        eprintln!("\r{} 100 %", bar_text(100, 100));
    }
    let (results, failure) = match outcome {
        Ok(r) => (r, None),
        Err(e) => (*e.partial.clone(), Some(e.to_string())),
    };
    for w in &results.warnings {
        eprintln!("hydro: warning: {w}");
    }
    let names = recorded(&model, &results);
    let csv = results.to_csv(&names).map_err(Failure::Usage)?;
    let s = &results.stats;
    eprintln!(
        "{}: t = {:.6} s in {} steps, {} events{}",
        file.display(),
        results.time.last().copied().unwrap_or(model.options.t0),
        s.steps,
        s.roots,
        out.map(|p| format!("; wrote {}", p.display()))
            .unwrap_or_default()
    );
    let stdout = match out.map(|p| (p, Format::of(p))) {
        Some((p, Format::Json)) => {
            let json =
                serde_json::to_string(&results).map_err(|e| Failure::Output(e.to_string()))?;
            write(p, json.as_bytes())?;
            String::new()
        }
        Some((p, Format::Parquet)) => {
            let mut w = Table::create(p, Format::Parquet, None, &names, &results)?;
            w.add(0, &[], &results, &names)?;
            w.finish()?;
            String::new()
        }
        Some((p, Format::Csv)) => {
            write(p, csv.as_bytes())?;
            String::new()
        }
        None => csv,
    };
    if let Some(path) = plot.path(out, file)? {
        let names: Vec<&str> = plot.plot.iter().map(String::as_str).collect();
        results
            .plot(&path, &names, plot.unit.as_deref())
            .map_err(Failure::Usage)?;
        eprintln!("plotted {} in {}", names.join(", "), path.display());
    }
    match failure {
        None => Ok(stdout),
        Some(reason) => {
            // what the run computed is written before the failure is reported
            let _ = std::io::stdout().write_all(stdout.as_bytes());
            Err(Failure::Simulation(reason))
        }
    }
}

pub(crate) fn sweep(
    file: &Path,
    vary: &[String],
    settings: &Settings,
    jobs: usize,
    shard: Option<&str>,
    out: Option<&Path>,
    plot: &PlotArgs,
) -> Result<String, Failure> {
    if let Some(p) = out {
        Format::of(p).refused(true)?;
    }
    let model = load(file, settings)?;
    // what the settings changed is checked before any run, as the file was
    model.network().map_err(|d| Failure::Model(d.to_string()))?;
    let axes: Vec<Axis> = vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<_, _>>()
        .map_err(Failure::Usage)?;
    let grid = Grid { axes };
    let runs = match shard {
        Some(s) => {
            let (k, n) = parse_shard(s).map_err(Failure::Usage)?;
            grid.shard(k, n).map_err(Failure::Usage)?
        }
        None => 0..grid.len(),
    };
    let total = runs.len();
    let bar = std::io::stderr().is_terminal();
    let progress = move |done: usize| {
        if bar {
            eprint!("\r{} {done}/{total} runs", bar_text(done, total));
        }
    };
    let results = run_grid(&model, &grid, runs, jobs, &progress).map_err(Failure::Usage)?;
    if bar {
        eprintln!();
    }
    // the summary (stdout): one row per run, its values, status and final values
    let axis_names: Vec<&str> = grid.axes.iter().map(|a| a.target.as_str()).collect();
    let mut summary = csv::Writer::from_writer(Vec::new());
    let mut long: Option<Table> = None;
    let mut header_done = false;
    let mut failed = 0;
    let csv_err = |e: csv::Error| Failure::Output(e.to_string());
    for run in &results {
        let lead: Vec<(&str, String)> = std::iter::once(("run", run.index.to_string()))
            .chain(
                axis_names
                    .iter()
                    .zip(&run.values)
                    .map(|(n, v)| (*n, v.to_string())),
            )
            .collect();
        let (r, status) = match &run.outcome {
            Ok(r) => (Some(r), "ok".to_string()),
            Err((reason, partial)) => {
                failed += 1;
                (partial.as_deref(), format!("failed: {reason}"))
            }
        };
        let names: Vec<&str> = match r {
            Some(r) => recorded(&model, r),
            None => model.record.iter().map(String::as_str).collect(),
        };
        if !header_done {
            let mut h: Vec<String> = lead.iter().map(|(n, _)| n.to_string()).collect();
            h.extend(["status".into(), "steps".into()]);
            h.extend(names.iter().map(|n| format!("{n} at t1")));
            summary.write_record(&h).map_err(csv_err)?;
        }
        let mut row: Vec<String> = lead.iter().map(|(_, v)| v.clone()).collect();
        row.push(status);
        row.push(r.map_or(0, |r| r.stats.steps).to_string());
        for n in &names {
            let last = r.and_then(|r| r.get(n)).and_then(|v| v.last().copied());
            row.push(last.map(|v| format!("{v:e}")).unwrap_or_default());
        }
        summary.write_record(&row).map_err(csv_err)?;
        if let (Some(r), Some(p)) = (r, out) {
            if long.is_none() {
                long = Some(Table::create(
                    p,
                    Format::of(p),
                    Some(&axis_names),
                    &names,
                    r,
                )?);
            }
            if let Some(t) = long.as_mut() {
                t.add(run.index, &run.values, r, &names)?;
            }
        }
        header_done = true;
    }
    if let Some(t) = long {
        t.finish()?;
    }
    if let Some(path) = plot.path(out, file)? {
        plot_sweep(&path, &results, &grid, plot)?;
        eprintln!("plotted {} in {}", plot.plot.join(", "), path.display());
    }
    eprintln!(
        "{}: {} runs, {failed} failed{}",
        file.display(),
        results.len(),
        out.map(|p| format!("; wrote {}", p.display()))
            .unwrap_or_default()
    );
    let text = String::from_utf8(
        summary
            .into_inner()
            .map_err(|e| Failure::Output(e.to_string()))?,
    )
    .map_err(|e| Failure::Output(e.to_string()))?;
    if failed > 0 {
        let _ = std::io::stdout().write_all(text.as_bytes());
        return Err(Failure::Simulation(format!(
            "{failed} of {} runs failed",
            results.len()
        )));
    }
    Ok(text)
}

/// One panel a signal, one curve a run (labelled with its values).
fn plot_sweep(path: &Path, runs: &[Run], grid: &Grid, plot: &PlotArgs) -> Result<(), Failure> {
    let ok: Vec<(&Run, &Results)> = runs
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().map(|res| (r, res)))
        .collect();
    let mut labels = Vec::new();
    let mut data = Vec::new();
    for s in &plot.plot {
        for (run, r) in &ok {
            let y = match plot.unit.as_deref() {
                Some(u) => r.get_in(s, u),
                None => r.series(s),
            }
            .map_err(Failure::Usage)?;
            let values: Vec<String> = grid
                .axes
                .iter()
                .zip(&run.values)
                .map(|(a, v)| format!("{}={v}", a.target))
                .collect();
            labels.push(values.join(", "));
            data.push(y);
        }
    }
    let y_labels: Vec<String> = plot
        .plot
        .iter()
        .map(|s| {
            let unit = plot
                .unit
                .as_deref()
                .or(ok.first().and_then(|(_, r)| r.unit_of(s)))
                .unwrap_or("1");
            format!("{s} [{unit}]")
        })
        .collect();
    let panels: Vec<Panel> = plot
        .plot
        .iter()
        .enumerate()
        .map(|(k, s)| Panel {
            title: s,
            x_label: "time [s]",
            y_label: &y_labels[k],
            series: (0..ok.len())
                .map(|j| {
                    let i = k * ok.len() + j;
                    Series::new(&labels[i], &ok[j].1.time, &data[i])
                })
                .collect(),
        })
        .collect();
    hydro::core::plot::plot(path, &panels).map_err(Failure::Output)
}

pub(crate) fn merge(out: &Path, inputs: &[PathBuf]) -> Result<String, Failure> {
    let texts: Vec<(String, String)> = inputs
        .iter()
        .map(|p| {
            std::fs::read_to_string(p)
                .map(|t| (p.display().to_string(), t))
                .map_err(|e| Failure::Usage(format!("{}: {e}", p.display())))
        })
        .collect::<Result<_, _>>()?;
    let (text, runs) = merge_csv(&texts).map_err(Failure::Usage)?;
    write(out, text.as_bytes())?;
    Ok(format!(
        "{}: {runs} runs from {} files\n",
        out.display(),
        inputs.len()
    ))
}
