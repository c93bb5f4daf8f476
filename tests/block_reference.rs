//! The block reference in `docs/blocks` is the catalog's: one page per
//! block, with the interpretation its source file states; regenerate with
//! `HYDRO_UPDATE_REFERENCE=1 cargo test --release --test block_reference`.

use std::path::{Path, PathBuf};

use hydro::lib::catalog::catalog;
use hydro::reference::{index, page, page_file};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module documentation of the block's file, after its title line
/// (`//! Fixed Orifice (Foundation/Hydraulic/Hydraulic Elements).`).
fn notes(files: &[(PathBuf, String)], name: &str) -> String {
    let title = format!("//! {name} (");
    let (_, text) = files
        .iter()
        .find(|(_, t)| t.starts_with(&title))
        .unwrap_or_else(|| panic!("no source file of `{name}`"));
    text.lines()
        .skip(1)
        .take_while(|l| l.starts_with("//!"))
        .map(|l| {
            l.strip_prefix("//! ")
                .unwrap_or(l.trim_start_matches("//!"))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_reference_pages_are_up_to_date() {
    let mut paths = Vec::new();
    sources(Path::new("hydro-lib/src"), &mut paths);
    let files: Vec<(PathBuf, String)> = paths
        .into_iter()
        .map(|p| {
            let t = std::fs::read_to_string(&p).unwrap();
            (p, t)
        })
        .collect();
    let entries = catalog();
    let dir = Path::new("docs/blocks");
    let update = std::env::var_os("HYDRO_UPDATE_REFERENCE").is_some();
    let mut expected = vec![("README.md".to_string(), index(&entries))];
    for e in &entries {
        expected.push((page_file(e.name), page(e, &notes(&files, e.name))));
    }
    if update {
        let _ = std::fs::remove_dir_all(dir);
        std::fs::create_dir_all(dir).unwrap();
        for (f, text) in &expected {
            std::fs::write(dir.join(f), text).unwrap();
        }
    }
    let mut stale = Vec::new();
    for (f, text) in &expected {
        if std::fs::read_to_string(dir.join(f)).ok().as_deref() != Some(text.as_str()) {
            stale.push(f.clone());
        }
    }
    let on_disk = std::fs::read_dir(dir).map_or(0, |d| d.count());
    assert!(
        stale.is_empty() && on_disk == expected.len(),
        "docs/blocks is out of date ({} stale: {}; {on_disk} files for {} pages); \
         regenerate with HYDRO_UPDATE_REFERENCE=1 cargo test --release --test block_reference",
        stale.len(),
        stale.join(", "),
        expected.len()
    );
}
