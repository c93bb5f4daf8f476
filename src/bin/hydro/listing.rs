//! `hydro blocks [--json]` lists the block library, `hydro block NAME`
//! shows one block (ports, parameters with their defaults and units,
//! options, equations).

use hydro::core::component::ParamDefault;
use hydro::lib::catalog::catalog;
use hydro::reference::{page, page_file};
use hydro::units::edit_distance;

/// One block by its manual name, case-insensitive; a wrong name gets the
/// closest names of the library.
pub(crate) fn block(name: &str) -> Result<String, String> {
    let entries = catalog();
    let Some(entry) = entries.iter().find(|e| e.name.eq_ignore_ascii_case(name)) else {
        let wanted = name.to_lowercase();
        let mut near: Vec<(usize, &str)> = entries
            .iter()
            .map(|e| (edit_distance(&wanted, &e.name.to_lowercase()), e.name))
            .collect();
        near.sort();
        let names: Vec<&str> = near.iter().take(3).map(|(_, n)| *n).collect();
        return Err(format!(
            "no block `{name}`; did you mean {}? (`hydro blocks` lists them all)",
            names.join(", ")
        ));
    };
    Ok(page(entry, "")
        + &format!(
            "\nInterpretation and notes: docs/blocks/{} in the repository.\n",
            page_file(entry.name)
        ))
}

/// The listing: aligned names and library paths, or JSON.
pub(crate) fn blocks(json: bool) -> String {
    let entries = catalog();
    if !json {
        let width = entries.iter().map(|e| e.name.len()).max().unwrap_or(0);
        return entries
            .iter()
            .map(|e| format!("{:<width$}  {}\n", e.name, e.library))
            .collect();
    }
    let mut out = Vec::new();
    for entry in entries {
        let (name, path) = (entry.name, entry.library);
        let info = entry.info;
        let mut ports: Vec<serde_json::Value> = info
            .nodes
            .iter()
            .map(|n| serde_json::json!({"name": n.name, "domain": n.domain.name()}))
            .collect();
        ports.extend(
            info.inputs.iter().map(
                |s| serde_json::json!({"name": s.name, "domain": "signal_in", "unit": s.unit}),
            ),
        );
        ports.extend(
            info.outputs.iter().map(
                |s| serde_json::json!({"name": s.name, "domain": "signal_out", "unit": s.unit}),
            ),
        );
        let params: Vec<serde_json::Value> = info
            .parameters
            .iter()
            .map(|p| {
                let default = match p.default {
                    ParamDefault::Scalar(v) => serde_json::json!(v),
                    ParamDefault::Integer(v) => serde_json::json!(v),
                    ParamDefault::Vector(v) => serde_json::json!(v),
                    ParamDefault::Matrix(m) => serde_json::json!(m),
                    ParamDefault::Option(o) => serde_json::json!(o),
                };
                serde_json::json!({"name": p.name, "doc": p.doc, "default": default, "unit": p.unit, "declared": p.declared, "options": p.options})
            })
            .collect();
        out.push(serde_json::json!({"name": name, "library": path, "type": info.name, "ports": ports, "parameters": params}));
    }
    serde_json::to_string_pretty(&serde_json::json!({"blocks": out})).unwrap_or_default() + "\n"
}
