//! Parquet output (`--features parquet`): the same numbers as the CSV,
//! read back with the parquet crate's reader.
#![cfg(feature = "parquet")]

use std::process::Command;

use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::RowAccessor;

fn hydro(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_run_and_a_sweep_as_parquet_hold_the_csv_numbers() {
    let dir = std::env::temp_dir().join(format!("hydro-parquet-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (pq, csv_path) = (dir.join("r.parquet"), dir.join("r.csv"));
    let file = "models/first_circuit.toml";
    hydro(&["run", file, "--out", pq.to_str().unwrap()]);
    hydro(&["run", file, "--out", csv_path.to_str().unwrap()]);
    let reader = SerializedFileReader::new(std::fs::File::open(&pq).unwrap()).unwrap();
    let schema = reader.metadata().file_metadata().schema_descr();
    let names: Vec<&str> = schema.columns().iter().map(|c| c.name()).collect();
    assert_eq!(names, ["time [s]", "orifice.q [m^3/s]", "orifice.A.p [Pa]"]);
    let rows: Vec<Vec<f64>> = reader
        .get_row_iter(None)
        .unwrap()
        .map(|r| {
            let r = r.unwrap();
            (0..3).map(|i| r.get_double(i).unwrap()).collect()
        })
        .collect();
    let mut csv = csv::Reader::from_path(&csv_path).unwrap();
    let from_csv: Vec<Vec<f64>> = csv
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), from_csv.len());
    for (a, b) in rows.iter().zip(&from_csv) {
        for (x, y) in a.iter().zip(b) {
            // the CSV prints shortest round-trip decimals: the same doubles
            assert_eq!(x, y);
        }
    }
    // a sweep: one row group a run, with its number and parameter
    let sweep = dir.join("s.parquet");
    hydro(&[
        "sweep",
        file,
        "--vary",
        "orifice.area=0.2:1:3 cm^2",
        "--out",
        sweep.to_str().unwrap(),
    ]);
    let reader = SerializedFileReader::new(std::fs::File::open(&sweep).unwrap()).unwrap();
    assert_eq!(reader.num_row_groups(), 3);
    let names: Vec<String> = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    assert_eq!(names[..3], ["run", "orifice.area", "time [s]"]);
    let runs: Vec<(i64, f64)> = reader
        .get_row_iter(None)
        .unwrap()
        .map(|r| {
            let r = r.unwrap();
            (r.get_long(0).unwrap(), r.get_double(1).unwrap())
        })
        .collect();
    assert_eq!(runs.len(), 3 * rows.len());
    assert_eq!(runs[0], (0, 0.2));
    assert_eq!(runs[runs.len() - 1], (2, 1.0));
}
