//! The `hydro` command: the block library, and circuit files checked, run
//! and swept without recompiling.
//!
//! Help goes to stdout (exit 0); exit codes: 0 done, 1 a simulation failed
//! (what it computed is still written), 2 a usage error, 3 mistakes in the
//! circuit file, 4 an output that cannot be written. A closed pipe (`hydro
//! blocks | head`) ends the output quietly.

mod listing;
mod run;

use std::io::Write;
use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// Acausal simulation of hydraulic, mechanical and control circuits.
#[derive(Parser)]
#[command(name = "hydro", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The block library: name and library path of every block.
    Blocks {
        /// Ports and parameters too, as JSON.
        #[arg(long)]
        json: bool,
    },
    /// One block by its manual name (any case): ports, parameters with
    /// defaults (SI), options and equations.
    Block {
        /// The block's name in the manual, e.g. Fixed Orifice.
        #[arg(required = true, num_args = 1..)]
        name: Vec<String>,
    },
    /// Checks a circuit file: every mistake, with its line and column.
    Check {
        /// The circuit file (TOML).
        file: PathBuf,
    },
    /// Runs a circuit file and writes its results.
    Run {
        /// The circuit file (TOML).
        file: PathBuf,
        #[command(flatten)]
        settings: run::Settings,
        /// Where to write the results: CSV (the recorded signals), or with
        /// the extension .json every series, alias and counter (serde);
        /// CSV on standard output when omitted.
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        plot: run::PlotArgs,
    },
    /// Runs a circuit file over a grid of parameter values, in parallel.
    Sweep {
        /// The circuit file (TOML).
        file: PathBuf,
        /// A varied parameter: block.param=start:stop:count [unit]; axes combine as a grid.
        #[arg(long, required = true)]
        vary: Vec<String>,
        #[command(flatten)]
        settings: run::Settings,
        /// Threads (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Only slice K of N of the grid (K from 1), for array jobs of a batch scheduler.
        #[arg(long)]
        shard: Option<String>,
        /// Where to write every run's time series (CSV or Parquet, a `run`
        /// column and the varied parameters first).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        plot: run::PlotArgs,
    },
    /// Merges the CSVs of a sweep's shards (ordered by run, duplicates refused).
    Merge {
        /// The merged file.
        out: PathBuf,
        /// The shards' files.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
    },
}

fn main() {
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Blocks { json } => emit(&listing::blocks(json)),
        Command::Block { name } => match listing::block(&name.join(" ")) {
            Ok(text) => emit(&text),
            Err(e) => fail(run::Failure::Usage(e)),
        },
        Command::Check { file } => run::check(&file).map_or_else(fail, |t| emit(&t)),
        Command::Run {
            file,
            settings,
            out,
            plot,
        } => run::run(&file, &settings, out.as_deref(), &plot).map_or_else(fail, |t| emit(&t)),
        Command::Sweep {
            file,
            vary,
            settings,
            jobs,
            shard,
            out,
            plot,
        } => run::sweep(
            &file,
            &vary,
            &settings,
            jobs,
            shard.as_deref(),
            out.as_deref(),
            &plot,
        )
        .map_or_else(fail, |t| emit(&t)),
        Command::Merge { out, inputs } => run::merge(&out, &inputs).map_or_else(fail, |t| emit(&t)),
    };
    std::process::exit(code);
}

/// Reports a failure on stderr; its exit code.
fn fail(f: run::Failure) -> i32 {
    let (code, text) = match f {
        run::Failure::Simulation(e) => (1, e),
        run::Failure::Usage(e) => (2, e),
        run::Failure::Model(e) => (3, e),
        run::Failure::Output(e) => (4, e),
    };
    eprintln!("hydro: {text}");
    code
}

/// Writes `text` to stdout: exit code 0, also when the reader has gone
/// away (a closed pipe), 4 on another write error.
fn emit(text: &str) -> i32 {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            eprintln!("hydro: {e}");
            4
        }
    }
}
