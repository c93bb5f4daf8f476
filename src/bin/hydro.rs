//! The `hydro` command: `hydro blocks [--json]` lists the block library.

use hydro::core::component::ParamDefault;
use hydro::lib::catalog::catalog;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) != Some("blocks") {
        eprintln!("usage: hydro blocks [--json]");
        std::process::exit(2);
    }
    let json = args.iter().any(|a| a == "--json");
    let mut out = Vec::new();
    for entry in catalog() {
        let (name, path) = (entry.name, entry.library);
        let info = entry.info;
        if !json {
            println!("{name:<34} {path}");
            continue;
        }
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
                serde_json::json!({"name": p.name, "doc": p.doc, "default": default, "unit": p.unit, "options": p.options})
            })
            .collect();
        out.push(serde_json::json!({"name": name, "library": path, "type": info.name, "ports": ports, "parameters": params}));
    }
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({"blocks": out})).unwrap_or_default()
        );
    }
}
