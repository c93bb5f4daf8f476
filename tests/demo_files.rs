//! Every demo shipped as a circuit file (`models/NAME.toml`) gives, bit
//! for bit, the results of the demo's Rust circuit (`examples/NAME.rs`):
//! same blocks, parameters, connections and run options.

use std::path::Path;

use hydro::core::network::simulate;
use hydro::model::ModelFile;

#[allow(dead_code)]
#[path = "../examples/demo_speed.rs"]
mod demos;

#[test]
fn demo_files_give_the_rust_demos_results() {
    let mut checked = Vec::new();
    for (name, t1, run) in demos::DEMOS {
        let path = format!("models/{name}.toml");
        if !Path::new(&path).exists() {
            continue;
        }
        let model = ModelFile::open(Path::new(&path)).unwrap_or_else(|d| panic!("{d}"));
        assert_eq!(model.options.t1, *t1, "{name}: stop time");
        let file = simulate(model.network().unwrap(), &model.options)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let rust = run().unwrap();
        assert_eq!(file.names(), rust.names(), "{name}: unknowns");
        assert_eq!(file.time, rust.time, "{name}: output times");
        for n in rust.names() {
            assert_eq!(file.get(n), rust.get(n), "{name}: {n}");
        }
        assert_eq!(file.stats, rust.stats, "{name}: solver counters");
        // what the file records exists
        for r in &model.record {
            assert!(file.get(r).is_some(), "{name}: record `{r}`");
        }
        checked.push(*name);
    }
    assert_eq!(
        checked.len(),
        std::fs::read_dir("models").unwrap().count() - 1,
        "{checked:?}"
    );
}
