//! Malformed declarations, seeded: every `component!` of the block library
//! is mutated token by token (a token deleted, doubled, swapped with its
//! neighbour or replaced by another of the declaration's or by one of
//! [`POOL`]; a group deleted or doubled) and expanded. The macro must never
//! panic, and every error it reports must point into the declaration (a
//! span with a place, not the call site's), so that rustc shows the user
//! where the mistake is. Mutations the lexer rejects (unbalanced
//! delimiters) are left out, as rustc rejects them before the macro runs.
//!
//! CI expands [`CASES`] mutants; more with
//! `HYDRO_MACRO_FUZZ_CASES=100000 cargo test --release -p hydro-macros fuzz`
//! (`HYDRO_MACRO_FUZZ_SEED` picks the first seed).

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::str::FromStr;

use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};

/// Mutants expanded in CI.
const CASES: u64 = 400;

/// Tokens a mistaken declaration is likely to contain, beside its own.
const POOL: &[&str] = &[
    "\"m^3/s\"",
    "\"furlong\"",
    "\"1\"",
    "\"Pa\"",
    "0.0",
    "-1.0",
    "1e400",
    "7",
    "der",
    "time",
    "if",
    "else",
    "when",
    "no_event",
    "abs",
    "interp1",
    "x",
    "q",
    "A",
    "==",
    "<",
    ">=",
    ";",
    ",",
    ":",
    "->",
    ".",
    "$",
    "in",
    "high",
    "{}",
    "()",
    "[]",
];

/// xorshift64*: a small seeded generator, so that a failing case can be replayed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A token stream flattened to text pieces: leaves and delimiters.
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    /// An identifier, literal or punctuation mark (joint: no space after it).
    Leaf(String, bool),
    Open(Delimiter),
    Close(Delimiter),
}

fn flatten(ts: TokenStream, out: &mut Vec<Piece>) {
    for tt in ts {
        match tt {
            TokenTree::Group(g) => {
                out.push(Piece::Open(g.delimiter()));
                flatten(g.stream(), out);
                out.push(Piece::Close(g.delimiter()));
            }
            TokenTree::Punct(p) => out.push(Piece::Leaf(
                p.as_char().to_string(),
                p.spacing() == Spacing::Joint,
            )),
            other => out.push(Piece::Leaf(other.to_string(), false)),
        }
    }
}

fn render(pieces: &[Piece]) -> String {
    let mut s = String::new();
    for p in pieces {
        match p {
            Piece::Leaf(t, joint) => {
                s.push_str(t);
                if !joint {
                    s.push(' ');
                }
            }
            Piece::Open(d) | Piece::Close(d) => {
                let (open, close) = match d {
                    Delimiter::Brace => ("{", "}"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::None => ("", ""),
                };
                s.push_str(if matches!(p, Piece::Open(_)) {
                    open
                } else {
                    close
                });
                s.push(' ');
            }
        }
    }
    s
}

/// The index of the piece closing the group opened at `i`.
fn group_end(pieces: &[Piece], i: usize) -> usize {
    let mut depth = 0;
    for (j, p) in pieces.iter().enumerate().skip(i) {
        match p {
            Piece::Open(_) => depth += 1,
            Piece::Close(_) => {
                depth -= 1;
                if depth == 0 {
                    return j;
                }
            }
            Piece::Leaf(..) => {}
        }
    }
    pieces.len() - 1
}

/// One random mutation of `pieces`.
fn mutate(pieces: &mut Vec<Piece>, rng: &mut Rng) {
    let i = rng.below(pieces.len());
    let leaf = |rng: &mut Rng, pieces: &[Piece]| -> Piece {
        if rng.below(2) == 0 {
            let t = POOL[rng.below(POOL.len())];
            Piece::Leaf(t.to_string(), false)
        } else {
            let leaves: Vec<&Piece> = pieces
                .iter()
                .filter(|p| matches!(p, Piece::Leaf(..)))
                .collect();
            leaves[rng.below(leaves.len())].clone()
        }
    };
    match rng.below(6) {
        0 => {
            pieces.remove(i);
        }
        1 => {
            let p = pieces[i].clone();
            pieces.insert(i, p);
        }
        2 if i + 1 < pieces.len() => pieces.swap(i, i + 1),
        3 => {
            let p = leaf(rng, pieces);
            pieces.insert(i, p);
        }
        4 if matches!(pieces[i], Piece::Open(_)) => {
            let end = group_end(pieces, i);
            if rng.below(2) == 0 {
                pieces.drain(i..=end);
            } else {
                let g: Vec<Piece> = pieces[i..=end].to_vec();
                pieces.splice(i..i, g);
            }
        }
        _ => {
            if matches!(pieces[i], Piece::Leaf(..)) {
                pieces[i] = leaf(rng, pieces);
            } else {
                pieces.remove(i);
            }
        }
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("the block library's sources are readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The bodies of the top-level `name! { .. }` invocations of a source file.
fn declarations(source: &str, name: &str) -> Vec<TokenStream> {
    let Ok(ts) = TokenStream::from_str(source) else {
        return Vec::new();
    };
    let tts: Vec<TokenTree> = ts.into_iter().collect();
    tts.windows(3)
        .filter_map(|w| match w {
            [
                TokenTree::Ident(i),
                TokenTree::Punct(p),
                TokenTree::Group(g),
            ] if i == name && p.as_char() == '!' && g.delimiter() == Delimiter::Brace => {
                Some(g.stream())
            }
            _ => None,
        })
        .collect()
}

/// Every block library declaration.
fn corpus() -> Vec<(String, Vec<Piece>)> {
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join("../hydro-lib/src");
    let mut files = Vec::new();
    rust_files(&lib, &mut files);
    let mut out = Vec::new();
    for f in files {
        let source = std::fs::read_to_string(&f).expect("a library source is readable");
        for (k, d) in declarations(&source, "component").into_iter().enumerate() {
            let mut pieces = Vec::new();
            flatten(d, &mut pieces);
            out.push((format!("{}#{k}", f.display()), pieces));
        }
    }
    out
}

/// The block library's domains as their macros hand them to a component
/// (`@domain [..]`), read from its `domain!` declarations.
fn library_domains() -> TokenStream {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../hydro-lib/src/foundation/domains.rs");
    let source = std::fs::read_to_string(path).expect("the library's domains are readable");
    declarations(&source, "domain")
        .into_iter()
        .map(|d| {
            crate::domain::declaration(d)
                .expect("a library domain parses")
                .2
                .handed()
        })
        .collect()
}

/// Expands a declaration as the library's sources do, with the library's
/// domains handed in.
fn expand(
    source: &str,
) -> Result<TokenStream, (syn::Error, Option<Box<crate::ast::ComponentDef>>)> {
    let mut input = library_domains();
    input.extend(TokenStream::from_str(source).expect("a declaration that lexes"));
    crate::try_expand(input)
}

/// Expands one mutant: None if it is accepted or refused with errors that
/// all have a place; otherwise what went wrong.
fn check(source: &str) -> Option<String> {
    if TokenStream::from_str(source).is_err() {
        return None;
    }
    match catch_unwind(AssertUnwindSafe(|| expand(source))) {
        Err(panic) => Some(format!(
            "panicked: {}",
            panic
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| panic.downcast_ref::<&str>().copied())
                .unwrap_or("?")
        )),
        Ok(Ok(_)) => None,
        Ok(Err((errors, def))) => {
            if let Some(def) = def
                && catch_unwind(AssertUnwindSafe(|| crate::fallback::stub(&def))).is_err()
            {
                return Some("the fallback stub panicked".into());
            }
            errors
                .into_iter()
                .find(|e| e.span().byte_range().is_empty())
                .map(|e| format!("error without a place: {e}"))
        }
    }
}

#[test]
fn the_library_declarations_are_the_corpus() {
    let corpus = corpus();
    assert!(corpus.len() >= 50, "{} declarations found", corpus.len());
    // unmutated, every declaration expands
    for (name, pieces) in &corpus {
        let source = render(pieces);
        assert!(
            expand(&source).is_ok(),
            "{name} does not expand once rendered"
        );
    }
}

#[test]
fn malformed_declarations_give_located_errors_never_a_panic() {
    let corpus = corpus();
    let cases: u64 = std::env::var("HYDRO_MACRO_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    let first: u64 = std::env::var("HYDRO_MACRO_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    // a panic is caught and reported, not printed by the default hook
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut failures = Vec::new();
    let (mut refused, mut lexed) = (0, 0);
    for seed in first..first + cases {
        let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
        let (name, pieces) = &corpus[rng.below(corpus.len())];
        let mut mutant = pieces.clone();
        for _ in 0..1 + rng.below(3) {
            if !mutant.is_empty() {
                mutate(&mut mutant, &mut rng);
            }
        }
        let source = render(&mutant);
        // an empty invocation has no place but the call site
        if mutant.is_empty() || TokenStream::from_str(&source).is_err() {
            continue;
        }
        lexed += 1;
        if let Some(what) = check(&source) {
            failures.push(format!("seed {seed} ({name}): {what}\n  {source}"));
        } else if expand(&source).is_err() {
            refused += 1;
        }
    }
    std::panic::set_hook(hook);
    assert!(
        failures.is_empty(),
        "{} of {lexed} mutants:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // the mutations do reach the checks: most mutants are refused
    assert!(
        refused * 2 > lexed,
        "only {refused} of {lexed} mutants refused"
    );
}

#[test]
fn a_stray_semicolon_says_nothing_and_an_overflowing_number_is_refused_in_place() {
    let declaration = |equation: &str| {
        format!(
            "pub T {{ nodes {{ A: Hydraulic, B: Hydraulic }} parameters {{ r: 1e9 \"Pa*s/m^3\" }} \
             variables {{ q: 0.0 \"m^3/s\" }} branches {{ q: A.q -> B.q; }} equations {{ {equation} }} }}"
        )
    };
    assert!(expand(&declaration("A.p - B.p == r * q;;")).is_ok());
    let Err((e, _)) = expand(&declaration("A.p - B.p == r * q * 1e999;")) else {
        panic!("1e999 accepted")
    };
    assert_eq!(e.to_string(), "number out of range of f64");
    assert!(!e.span().byte_range().is_empty());
}
