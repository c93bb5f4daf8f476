//! The `hydro` command: `hydro blocks [--json]` lists the block library.
//! Help goes to stdout (exit 0), a usage error to stderr (exit 2); a
//! closed pipe (`hydro blocks | head`) ends the listing quietly.

use std::io::Write;

use hydro::core::component::ParamDefault;
use hydro::lib::catalog::catalog;

const USAGE: &str = "usage: hydro blocks [--json]\n\n\
    blocks         the block library: name and library path of every block\n\
    blocks --json  the same with ports and parameters, as JSON\n";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let code = match args.first().map(String::as_str) {
        Some("-h" | "--help" | "help") => emit(USAGE),
        Some("blocks") if args[1..].iter().all(|a| a == "--json") => emit(&blocks(args.len() > 1)),
        _ => {
            eprint!("{USAGE}");
            2
        }
    };
    std::process::exit(code);
}

/// Writes `text` to stdout: exit code 0, also when the reader has gone
/// away (a closed pipe), 1 on another write error.
fn emit(text: &str) -> i32 {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            eprintln!("hydro: {e}");
            1
        }
    }
}

/// The listing: aligned names and library paths, or JSON.
fn blocks(json: bool) -> String {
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
                serde_json::json!({"name": p.name, "doc": p.doc, "default": default, "unit": p.unit, "options": p.options})
            })
            .collect();
        out.push(serde_json::json!({"name": name, "library": path, "type": info.name, "ports": ports, "parameters": params}));
    }
    serde_json::to_string_pretty(&serde_json::json!({"blocks": out})).unwrap_or_default() + "\n"
}
