//! The block reference: one page per block of the catalog (its manual name
//! and library, ports, parameters with defaults, units and options, the
//! equations, and the interpretation the block makes), as `hydro block
//! NAME` prints it and `docs/blocks/` keeps it.

use std::fmt::Write;

use hydro_lib::catalog::Entry;

/// The file name of a block's page: its manual name in lowercase, words
/// joined by `_` (`PS Lookup Table (1D)` → `ps_lookup_table_1d.md`).
pub fn page_file(name: &str) -> String {
    let mut s = String::new();
    for word in name
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
    {
        if !s.is_empty() {
            s.push('_');
        }
        s.push_str(&word.to_ascii_lowercase());
    }
    s + ".md"
}

/// An SI unit expression as an engineer reads it (`Pa`, not `m^-1*kg*s^-2`).
fn readable(unit: &str) -> String {
    let reg = hydro_units::default_registry();
    reg.parse(unit)
        .map(|u| reg.describe(u.dim))
        .unwrap_or_else(|_| unit.to_string())
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// The page of `entry` (Markdown); `notes` is the block's interpretation
/// (its module documentation), empty when not known.
pub fn page(entry: &Entry, notes: &str) -> String {
    let info = entry.info;
    let mut out = format!("# {}\n\n", entry.name);
    let _ = writeln!(out, "Library: {}. Rust: `{}`", entry.library, info.name);
    if entry.item.is_some() {
        let _ = writeln!(out, "(circuit files: `block = \"{}\"`).", entry.name);
    }
    let _ = writeln!(out, "\n{}", info.doc.trim());
    let ports: Vec<String> = info
        .nodes
        .iter()
        .map(|n| format!("| `{}` | {} | {} |", n.name, n.domain.name(), cell(n.doc)))
        .chain(info.inputs.iter().map(|s| {
            format!(
                "| `{}` | signal in [{}] | {} |",
                s.name,
                s.unit,
                cell(s.doc)
            )
        }))
        .chain(info.outputs.iter().map(|s| {
            format!(
                "| `{}` | signal out [{}] | {} |",
                s.name,
                s.unit,
                cell(s.doc)
            )
        }))
        .collect();
    if !ports.is_empty() {
        out += "\n## Ports\n\n| port | kind | description |\n|---|---|---|\n";
        for p in ports {
            out += &p;
            out.push('\n');
        }
    }
    if !info.parameters.is_empty() {
        out += "\n## Parameters\n\n| name | default | SI unit | options | description |\n|---|---|---|---|---|\n";
        for p in info.parameters {
            let options = p
                .options
                .iter()
                .map(|o| format!("\"{o}\""))
                .collect::<Vec<_>>()
                .join(", ");
            let _ = writeln!(
                out,
                "| `{}` | {} | {} | {} | {} |",
                p.name,
                cell(p.declared),
                readable(p.unit),
                cell(&options),
                cell(p.doc.lines().next().unwrap_or(""))
            );
        }
    }
    let text = info.equations_text;
    if entry.make.is_none() {
        if !text.is_empty() {
            let _ = write!(out, "\n## Structure\n\nA {text}");
        }
    } else if !text.is_empty() {
        // the residuals and the relations of the modes, not their derivatives
        out += "\n## Equations (residuals r = 0; modes as relations)\n\n```text\n";
        for line in text.lines() {
            if !line.starts_with(' ') && !line.starts_with("dt ") && !line.starts_with("slots") {
                out += line;
                out.push('\n');
            }
        }
        out += "```\n";
    }
    if !notes.trim().is_empty() {
        let _ = write!(
            out,
            "\n## Notes: the law and its interpretation\n\n{}\n",
            notes.trim()
        );
        if notes.contains("errata") {
            out += "\n\"errata §N\" refers to [docs/errata.md](../errata.md).\n";
        }
    }
    out
}

/// The reference's index: every block by library, linked to its page.
pub fn index(entries: &[Entry]) -> String {
    let mut out = String::from(
        "# Block reference\n\nOne page per block of the manual, generated from the catalog \
         (`cargo test --test block_reference` checks that the pages are up to date; \
         `HYDRO_UPDATE_REFERENCE=1` rewrites them). `hydro block NAME` prints the same page.\n\n\
         A page's equations are those the compiler generated, printed for review: each \
         residual `r0, r1, ...` is zero, `mode0, mode1, ...` are the relations of the \
         switches (`(no event)`: a continuous law's switch, taken without locating it); \
         a name defined on a line of its own stands for its expression in the lines after \
         it: an intermediate of the declaration by its name, a parameter-only \
         subexpression (computed once) as `c1, c2, ...`, another shared one as \
         `w1, w2, ...`. The default options are shown in full, then what each other \
         combination of options changes, under `with name = \"option\":`.\n",
    );
    let mut library = "";
    for e in entries {
        if e.library != library {
            library = e.library;
            let _ = write!(out, "\n## {library}\n\n");
        }
        let _ = writeln!(out, "- [{}]({})", e.name, page_file(e.name));
    }
    out
}
