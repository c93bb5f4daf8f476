//! The `hydro` command on circuit files: run, plot, sweep, shards and
//! merge, exit codes.

use std::path::PathBuf;
use std::process::{Command, Output};

fn hydro(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(args)
        .output()
        .unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hydro-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn run_writes_the_recorded_signals_and_a_plot() {
    let dir = scratch("run");
    let csv = dir.join("r.csv");
    let out = hydro(&[
        "run",
        "models/first_circuit.toml",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        "orifice.q",
        "--unit",
        "lpm",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut r = csv::Reader::from_path(&csv).unwrap();
    assert_eq!(
        r.headers().unwrap().iter().collect::<Vec<_>>(),
        ["time [s]", "orifice.q [m^3/s]", "orifice.A.p [Pa]"]
    );
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    // every 1 ms to 0.1 s, and both sides of the step at 10 ms
    assert_eq!(rows.len(), 102);
    // 50 bar across the orifice at the end: q = Cd·A·sqrt(2Δp/ρ), turbulent
    let last = &rows[101];
    let (q, p): (f64, f64) = (last[1].parse().unwrap(), last[2].parse().unwrap());
    assert!((p - 5e6).abs() < 1.0, "{p}");
    let expected = 0.7 * 0.5e-4 * (2.0 * 5e6 / 850.0f64).sqrt();
    assert!((q - expected).abs() < 1e-6 * expected, "{q} vs {expected}");
    assert!(std::fs::metadata(dir.join("r.png")).unwrap().len() > 1000);
    // the whole results as JSON read back into Results
    let json = dir.join("r.json");
    let out = hydro(&[
        "run",
        "models/first_circuit.toml",
        "--out",
        json.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let r: hydro::core::results::Results =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let q_json = r.get("orifice.q").unwrap();
    assert_eq!(q_json.len(), 102);
    assert!((q_json[101] - q).abs() <= 1e-12 * q);
    assert_eq!(r.unit_of("orifice.A.p"), Some("Pa"));
    assert!(r.stats.steps > 0);
}

#[test]
fn a_sweep_in_shards_merges_into_the_whole_sweep() {
    let dir = scratch("sweep");
    let file = "models/first_circuit.toml";
    let vary = [
        "--vary",
        "orifice.area=0.2:1:5 cm^2",
        "--vary",
        "step.after=10:50:2 bar",
    ];
    let all = dir.join("all.csv");
    let png = dir.join("sweep.png");
    let mut args = vec![
        "sweep",
        file,
        "--out",
        all.to_str().unwrap(),
        "--jobs",
        "2",
        "--plot",
        "orifice.q",
        "--unit",
        "lpm",
        "--plot-file",
        png.to_str().unwrap(),
    ];
    args.extend(vary);
    let whole = hydro(&args);
    assert!(whole.status.success(), "{}", text(&whole.stderr));
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    // the summary: one row a run, the last axis fastest
    let summary = text(&whole.stdout);
    let mut r = csv::Reader::from_reader(summary.as_bytes());
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 10);
    assert_eq!(
        rows[3].iter().take(3).collect::<Vec<_>>(),
        ["3", "0.4", "50"]
    );
    // the final flow is proportional to the area at one pressure
    let q = |k: usize| rows[k][5].parse::<f64>().unwrap();
    assert!((q(9) / q(1) - 5.0).abs() < 1e-6, "{} {}", q(9), q(1));
    // ... and to the square root of the pressure at one area
    assert!(
        (q(1) / q(0) - 5f64.sqrt()).abs() < 1e-6,
        "{} {}",
        q(1),
        q(0)
    );
    let mut shards = Vec::new();
    for k in 1..=3 {
        let out = dir.join(format!("s{k}.csv"));
        let shard = format!("{k}/3");
        let mut args = vec![
            "sweep",
            file,
            "--out",
            out.to_str().unwrap(),
            "--shard",
            &shard,
        ];
        args.extend(vary);
        let run = hydro(&args);
        assert!(run.status.success(), "{}", text(&run.stderr));
        shards.push(out);
    }
    let merged = dir.join("merged.csv");
    let mut args = vec!["merge", merged.to_str().unwrap()];
    // in any order
    args.extend(shards.iter().rev().map(|p| p.to_str().unwrap()));
    let m = hydro(&args);
    assert!(m.status.success(), "{}", text(&m.stderr));
    assert!(text(&m.stdout).contains("10 runs from 3 files"));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&all).unwrap()
    );
    // a shard given twice is refused
    let twice = hydro(&[
        "merge",
        merged.to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[0].to_str().unwrap(),
    ]);
    assert_eq!(twice.status.code(), Some(2));
    assert!(
        text(&twice.stderr).contains("is in both"),
        "{}",
        text(&twice.stderr)
    );
}

#[test]
fn exit_codes_say_what_failed() {
    let dir = scratch("codes");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[blocks.o]\nblock = \"Fixed Orifise\"\n").unwrap();
    let check = hydro(&["check", bad.to_str().unwrap()]);
    assert_eq!(check.status.code(), Some(3));
    assert!(
        text(&check.stderr)
            .contains("bad.toml:2:9: no block type `Fixed Orifise`; did you mean `Fixed Orifice`?"),
        "{}",
        text(&check.stderr)
    );
    let ok = hydro(&["check", "models/first_circuit.toml"]);
    assert!(ok.status.success());
    assert!(text(&ok.stdout).contains("5 blocks"));
    // a misspelt parameter on the command line
    let set = hydro(&[
        "run",
        "models/first_circuit.toml",
        "--set",
        "orifice.aera=1",
    ]);
    assert_eq!(set.status.code(), Some(3));
    assert!(
        text(&set.stderr).contains("did you mean `area`"),
        "{}",
        text(&set.stderr)
    );
    let usage = hydro(&["run", "models/first_circuit.toml", "--set", "nonsense"]);
    assert_eq!(usage.status.code(), Some(2));
    // a run that fails still writes what it computed
    let failed = hydro(&[
        "run",
        "models/first_circuit.toml",
        "--set",
        "simulation.max_steps=1",
    ]);
    assert_eq!(failed.status.code(), Some(1), "{}", text(&failed.stderr));
    assert!(text(&failed.stdout).starts_with("time [s],orifice.q"));
    assert!(text(&failed.stdout).lines().count() > 1);
}
