//! Circuit files: a circuit, its run options and what to record, in TOML,
//! built without recompiling.
//!
//! ```toml
//! [simulation]
//! t1 = "0.1 s"
//! output_step = "1 ms"
//! record = ["orifice.q", "orifice.A.p"]
//!
//! [blocks.step]
//! signal = "step"
//! time = "10 ms"
//! after = "50 bar"
//!
//! [blocks.source]
//! block = "Ideal Hydraulic Pressure Source"
//!
//! [blocks.orifice]
//! block = "Fixed Orifice"
//! area = "0.5 cm^2"
//!
//! [blocks.fluid]
//! block = "Custom Hydraulic Fluid"
//!
//! [blocks.ground]
//! block = "Hydraulic Reference"
//!
//! [connections]
//! "step.Y" = "source.S"
//! "source.P" = "orifice.A"
//! "ground.A" = ["orifice.B", "source.T", "fluid.A"]
//! ```
//!
//! - `[blocks.NAME]` is one block: `block` is its name in the manual (any
//!   case); the other keys are its parameters by their Rust names (`hydro
//!   block NAME` lists them), as a number (SI), a string with a unit
//!   (`"0.5 cm^2"`), an option (`"By maximum area and opening"`, any case), a
//!   vector or matrix (numbers, SI), or `{ values = [...], unit = "mm" }`.
//! - `signal = KIND` instead of `block` is a signal source (Simulink's
//!   sources): `constant` (value), `step` (time, before, after), `ramp`
//!   (slope, start, offset), `sine` (amplitude, frequency in Hz, phase,
//!   bias), `pulse` (amplitude, period, width in % of the period, delay),
//!   `repeating` (times, values), `table` (times, values, method `Linear`,
//!   `Cubic` or `Spline`, extrapolation `From last 2 points` or `From last
//!   point`, as the PS Lookup Table's). Omitted values take Simulink's
//!   defaults. Its output is `Y`.
//! - `[connections]`: `"a.P" = "b.Q"` or `"a.P" = ["b.Q", "c.R"]` joins
//!   ports; `nets = [["a.P", "b.Q", ...], ...]` at the top of the file does
//!   the same. A signal output goes to a signal input.
//! - `[simulation]`: `t0`, `t1`, `rtol`, `atol`, `max_step`, `output_step`,
//!   `max_steps`, `linear_solver` (`auto`, `dense`, `sparse`), `error_test`
//!   (`equation scaled`, `all`, `differential`), `first_step` (`searched`,
//!   `ida`), `order_rise` (`nearly constant`, `ida`), `matrix_age` (steps,
//!   0 for no limit), `max_order` (1 to 5),
//!   and `record`, the signals
//!   a run writes (all when omitted).
//!
//! Every mistake is reported at once, with its line, column and, for a
//! misspelt name, the nearest right one.

mod diagnostic;
mod signal;

use std::ops::Range;

use hydro_core::dae::linalg::Choice;
use hydro_core::dae::{ErrorTest, FirstStep, OrderRise};
use hydro_core::network::{AnyPort, BuildError, Circuit, Item, MAX_ORDER, Network, SimOptions};
use hydro_core::param::{Quantity, Rows, Value, Values, nearest};
use hydro_core::signal::Source;
use hydro_lib::catalog::catalog;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use diagnostic::Sink;
pub use diagnostic::{Diagnostic, Diagnostics};

type Span = Range<usize>;

/// What one `[blocks.NAME]` table makes.
#[derive(Clone, Debug)]
enum Kind {
    /// A library block or composite by its manual name.
    Library(fn() -> Box<dyn Item>),
    /// A signal source of one of [`signal::KINDS`].
    Signal(&'static signal::Kind),
}

#[derive(Clone, Debug)]
struct Param {
    name: String,
    key: Span,
    span: Span,
    value: Value,
}

#[derive(Clone, Debug)]
struct BlockSpec {
    name: String,
    span: Span,
    kind: Kind,
    params: Vec<Param>,
}

#[derive(Clone, Debug)]
struct PortRef {
    text: String,
    span: Span,
}

/// A circuit file, read and checked: build its circuit as often as needed
/// (a sweep builds one per run), with parameters changed by [`ModelFile::set`].
#[derive(Clone, Debug)]
pub struct ModelFile {
    file: String,
    text: String,
    blocks: Vec<BlockSpec>,
    nets: Vec<Vec<PortRef>>,
    /// The run options of `[simulation]`.
    pub options: SimOptions,
    /// The signals to record (`[simulation] record`); empty: all.
    pub record: Vec<String>,
    record_spans: Vec<Span>,
    /// Blocks whose table is wrong: connections to them are not reported again.
    broken: Vec<String>,
}

impl ModelFile {
    /// Reads the file at `path`.
    pub fn open(path: &std::path::Path) -> Result<ModelFile, Diagnostics> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Diagnostics {
            file: file.clone(),
            list: vec![Diagnostic {
                line: 0,
                column: 0,
                message: format!("cannot read the file: {e}"),
            }],
        })?;
        ModelFile::parse(&file, &text)
    }

    /// Parses and checks `text` (named `file` in messages): its structure,
    /// every block, parameter, port and connection, and the circuit's own
    /// checks (unconnected ports, fluids, structural singularity).
    pub fn parse(file: &str, text: &str) -> Result<ModelFile, Diagnostics> {
        let mut sink = Sink::new(text);
        let (root, errors) = DeTable::parse_recoverable(text);
        for e in &errors {
            sink.at(e.span().as_ref(), e.message());
        }
        let mut model = ModelFile {
            file: file.to_string(),
            text: text.to_string(),
            blocks: Vec::new(),
            nets: Vec::new(),
            options: SimOptions::default(),
            record: Vec::new(),
            record_spans: Vec::new(),
            broken: Vec::new(),
        };
        if !errors.is_empty() {
            sink.finish(file)?;
        }
        model.read(root.get_ref(), &mut sink);
        // the circuit's own mistakes (values, ports, connections) are
        // reported with those of the file's structure; it is assembled
        // (and its records checked) only when the file is otherwise right,
        // so that a broken block's ports are not reported again
        match model.circuit() {
            Err(d) => sink.list.extend(d.list),
            Ok(c) if sink.list.is_empty() => match model.build(c) {
                Ok(net) => model.check_record(&net, &mut sink),
                Err(d) => sink.list.extend(d.list),
            },
            Ok(_) => {}
        }
        sink.finish(file)?;
        Ok(model)
    }

    /// The recorded signals exist in `net`.
    fn check_record(&self, net: &Network, sink: &mut Sink) {
        let aliases = net.port_aliases();
        let known: Vec<&str> = net
            .names()
            .iter()
            .map(String::as_str)
            .chain(aliases.iter().map(|(n, _)| n.as_str()))
            .collect();
        for (name, span) in self.record.iter().zip(&self.record_spans) {
            if !known.contains(&name.as_str()) {
                sink.at(Some(span), no_such("signal", name, known.iter().copied()));
            }
        }
    }

    fn read(&mut self, root: &DeTable, sink: &mut Sink) {
        const SECTIONS: &[&str] = &["simulation", "blocks", "connections", "nets"];
        for (k, v) in root.iter() {
            match k.get_ref().as_ref() {
                "simulation" => self.read_simulation(v, sink),
                "blocks" => match v.get_ref() {
                    DeValue::Table(t) => {
                        for (name, b) in t.iter() {
                            self.read_block(name, b, sink);
                        }
                    }
                    _ => sink.at(Some(&v.span()), "`blocks` is a table of blocks"),
                },
                "connections" => self.read_connections(v, sink),
                "nets" => self.read_nets(v, sink),
                other => unknown(sink, &k.span(), "section", other, SECTIONS),
            }
        }
        if self.blocks.is_empty() {
            sink.at(None, "the file has no blocks (`[blocks.NAME]` tables)");
        }
    }

    fn read_block(
        &mut self,
        name: &Spanned<std::borrow::Cow<str>>,
        b: &Spanned<DeValue>,
        sink: &mut Sink,
    ) {
        let before = sink.list.len();
        self.read_block_table(name, b, sink);
        if sink.list.len() > before {
            self.broken.push(name.get_ref().to_string());
        }
    }

    fn read_block_table(
        &mut self,
        name: &Spanned<std::borrow::Cow<str>>,
        b: &Spanned<DeValue>,
        sink: &mut Sink,
    ) {
        let span = name.span();
        let name = name.get_ref().to_string();
        let DeValue::Table(t) = b.get_ref() else {
            sink.at(
                Some(&b.span()),
                format!("block `{name}` is a table (`[blocks.{name}]`)"),
            );
            return;
        };
        if name.is_empty() || name.contains('.') {
            sink.at(
                Some(&span),
                format!("block name `{name}` must be non-empty and without `.`"),
            );
            return;
        }
        let text_of = |key: &str| {
            t.get(key).map(|v| match v.get_ref() {
                DeValue::String(s) => Ok((s.to_string(), v.span())),
                _ => Err(v.span()),
            })
        };
        let kind = match (text_of("block"), text_of("signal")) {
            (Some(_), Some(_)) => {
                sink.at(
                    Some(&span),
                    format!("block `{name}` has both `block` and `signal`"),
                );
                return;
            }
            (Some(Ok((manual, s))), None) => match library_block(&manual) {
                Ok(k) => k,
                Err(m) => {
                    sink.at(Some(&s), m);
                    return;
                }
            },
            (None, Some(Ok((kind, s)))) => match signal::kind(&kind) {
                Ok(k) => Kind::Signal(k),
                Err(m) => {
                    sink.at(Some(&s), m);
                    return;
                }
            },
            (Some(Err(s)), _) | (_, Some(Err(s))) => {
                sink.at(Some(&s), "expects the name as a string");
                return;
            }
            (None, None) => {
                sink.at(
                    Some(&span),
                    format!(
                        "block `{name}` needs `block = \"<manual name>\"` or `signal = \"<kind>\"`"
                    ),
                );
                return;
            }
        };
        let mut params = Vec::new();
        for (k, v) in t.iter() {
            let key = k.get_ref().as_ref();
            if key == "block" || key == "signal" {
                continue;
            }
            match value_of(v) {
                Ok(value) => params.push(Param {
                    name: key.to_string(),
                    key: k.span(),
                    span: v.span(),
                    value,
                }),
                Err(m) => sink.at(Some(&v.span()), format!("`{key}`: {m}")),
            }
        }
        if self.blocks.iter().any(|b| b.name == name) {
            sink.at(Some(&span), format!("two blocks are named `{name}`"));
            return;
        }
        self.blocks.push(BlockSpec {
            name,
            span,
            kind,
            params,
        });
    }

    fn read_connections(&mut self, v: &Spanned<DeValue>, sink: &mut Sink) {
        let DeValue::Table(t) = v.get_ref() else {
            sink.at(
                Some(&v.span()),
                "`connections` is a table: \"a.P\" = \"b.Q\"",
            );
            return;
        };
        for (k, others) in t.iter() {
            let mut net = vec![PortRef {
                text: k.get_ref().to_string(),
                span: k.span(),
            }];
            match others.get_ref() {
                DeValue::String(s) => net.push(PortRef {
                    text: s.to_string(),
                    span: others.span(),
                }),
                DeValue::Array(a) => {
                    for p in a.iter() {
                        match port_ref(p) {
                            Some(r) => net.push(r),
                            None => sink.at(Some(&p.span()), "expects a port name \"block.PORT\""),
                        }
                    }
                }
                _ => sink.at(
                    Some(&others.span()),
                    "expects a port name or a list of port names",
                ),
            }
            self.nets.push(net);
        }
    }

    fn read_nets(&mut self, v: &Spanned<DeValue>, sink: &mut Sink) {
        let DeValue::Array(nets) = v.get_ref() else {
            sink.at(Some(&v.span()), "`nets` is a list of lists of port names");
            return;
        };
        for n in nets.iter() {
            let DeValue::Array(ports) = n.get_ref() else {
                sink.at(Some(&n.span()), "a net is a list of port names");
                continue;
            };
            let mut net = Vec::new();
            for p in ports.iter() {
                match port_ref(p) {
                    Some(r) => net.push(r),
                    None => sink.at(Some(&p.span()), "expects a port name \"block.PORT\""),
                }
            }
            if net.len() < 2 {
                sink.at(Some(&n.span()), "a net joins at least two ports");
            }
            self.nets.push(net);
        }
    }

    fn read_simulation(&mut self, v: &Spanned<DeValue>, sink: &mut Sink) {
        const KEYS: &[&str] = &[
            "t0",
            "t1",
            "rtol",
            "atol",
            "max_step",
            "output_step",
            "max_steps",
            "linear_solver",
            "error_test",
            "first_step",
            "order_rise",
            "matrix_age",
            "max_order",
            "record",
        ];
        let DeValue::Table(t) = v.get_ref() else {
            sink.at(Some(&v.span()), "`simulation` is a table");
            return;
        };
        for (k, v) in t.iter() {
            let key = k.get_ref().as_ref();
            if key == "record" {
                match v.get_ref() {
                    DeValue::Array(a) => {
                        for s in a.iter() {
                            match s.get_ref() {
                                DeValue::String(n) => {
                                    self.record.push(n.to_string());
                                    self.record_spans.push(s.span());
                                }
                                _ => sink.at(Some(&s.span()), "expects a signal name"),
                            }
                        }
                    }
                    _ => sink.at(Some(&v.span()), "`record` is a list of signal names"),
                }
                continue;
            }
            if !KEYS.contains(&key) {
                unknown(sink, &k.span(), "simulation option", key, KEYS);
                continue;
            }
            let set = value_of(v).and_then(|value| self.set_option(key, &value));
            if let Err(m) = set {
                sink.at(Some(&v.span()), format!("`{key}`: {m}"));
            }
        }
        if let Err(m) = self.options.validate() {
            // at the value of the option the message names first, where
            // the file sets one; else at the table
            let named = |k: &str| m.find(&format!("`{k}`"));
            let at = t
                .iter()
                .filter_map(|(k, value)| named(k.get_ref().as_ref()).map(|i| (i, value)))
                .min_by_key(|(i, _)| *i)
                .map_or_else(|| v.span(), |(_, value)| value.span());
            sink.at(Some(&at), m);
        }
    }

    /// Sets run option `key` (a `[simulation]` key other than `record`).
    pub fn set_option(&mut self, key: &str, value: &Value) -> Result<(), String> {
        let o = &mut self.options;
        let time = |v: &Value| v.scalar()?.to_si("s");
        match key {
            "t0" => o.t0 = time(value)?,
            "t1" => o.t1 = time(value)?,
            "rtol" => o.rtol = value.scalar()?.to_si("1")?,
            "atol" => o.atol = value.scalar()?.to_si("1")?,
            "max_step" => o.max_step = time(value)?,
            "output_step" => o.output_step = Some(time(value)?),
            "max_steps" => {
                o.max_steps = usize::try_from(value.integer()?)
                    .map_err(|_| "expects a positive whole number".to_string())?
            }
            "linear_solver" => {
                o.linear_solver = [Choice::Auto, Choice::Dense, Choice::Sparse]
                    [value.option(&["auto", "dense", "sparse"])?]
            }
            "error_test" => {
                o.error_test = [
                    ErrorTest::EquationScaled,
                    ErrorTest::All,
                    ErrorTest::Differential,
                ][value.option(&["equation scaled", "all", "differential"])?]
            }
            "first_step" => {
                o.first_step =
                    [FirstStep::Searched, FirstStep::Ida][value.option(&["searched", "ida"])?]
            }
            "order_rise" => {
                o.order_rise = [OrderRise::NearlyConstant, OrderRise::Ida]
                    [value.option(&["nearly constant", "ida"])?]
            }
            // 0 is IDA's rule: no age limit
            "matrix_age" => {
                let steps = usize::try_from(value.integer()?)
                    .map_err(|_| "expects a whole number of steps (0: no limit)".to_string())?;
                o.matrix_age = (steps > 0).then_some(steps);
            }
            "max_order" => {
                o.max_order = usize::try_from(value.integer()?)
                    .map_err(|_| format!("expects a whole number from 1 to {MAX_ORDER}"))?
            }
            _ => return Err(format!("no simulation option `{key}`")),
        }
        Ok(())
    }

    /// Sets parameter `param` of block `block` (what `hydro run --set
    /// block.param=value` does); checked when the circuit is built.
    pub fn set(&mut self, block: &str, param: &str, value: Value) -> Result<(), String> {
        let Some(k) = self.blocks.iter().position(|b| b.name == block) else {
            return Err(no_such("block", block, self.block_names()));
        };
        let b = &mut self.blocks[k];
        match b.params.iter_mut().find(|p| p.name == param) {
            Some(p) => p.value = value,
            None => b.params.push(Param {
                name: param.to_string(),
                key: b.span.clone(),
                span: b.span.clone(),
                value,
            }),
        }
        Ok(())
    }

    /// The circuit the file describes, built afresh.
    pub fn circuit(&self) -> Result<Circuit, Diagnostics> {
        let mut sink = Sink::new(&self.text);
        let mut c = Circuit::new();
        let mut ports: Vec<(String, Vec<(&'static str, AnyPort)>)> = Vec::new();
        for b in &self.blocks {
            let list = match &b.kind {
                Kind::Library(make) => {
                    let mut item = make();
                    for p in &b.params {
                        if let Err(m) = item.set(&p.name, &p.value) {
                            let at = if m.starts_with("no parameter") {
                                &p.key
                            } else {
                                &p.span
                            };
                            sink.at(Some(at), format!("block `{}`: `{}`: {m}", b.name, p.name));
                        }
                    }
                    item.add_boxed(&mut c, &b.name)
                }
                Kind::Signal(kind) => match kind.signal(&b.params) {
                    Ok(sig) => {
                        let ports = c.add(&b.name, Source::new(sig));
                        hydro_core::network::PortList::port_list(&ports)
                    }
                    Err((k, m)) => {
                        let at = b.params.get(k).map_or(&b.span, |p| &p.span);
                        sink.at(Some(at), format!("block `{}`: {m}", b.name));
                        continue;
                    }
                },
            };
            ports.push((b.name.clone(), list));
        }
        for net in &self.nets {
            let resolved: Vec<Option<AnyPort>> = net
                .iter()
                .map(|r| {
                    let block = r.text.rsplit_once('.').map_or("", |(b, _)| b);
                    if self.broken.iter().any(|b| b == block) {
                        return None;
                    }
                    resolve(&ports, r, &mut sink)
                })
                .collect();
            // the hub: a net's signal output (it feeds every input of the
            // net), else its first port
            let pairs: Vec<(&PortRef, AnyPort)> = net
                .iter()
                .zip(&resolved)
                .filter_map(|(r, p)| p.map(|p| (r, p)))
                .collect();
            let hub = pairs
                .iter()
                .position(|(_, p)| matches!(p, AnyPort::Output(_)))
                .unwrap_or(0);
            let Some(&(r0, p0)) = pairs.get(hub) else {
                continue;
            };
            for (k, &(r, p)) in pairs.iter().enumerate() {
                if k == hub {
                    continue;
                }
                if let Err(e) = c.connect_any(p0, p, (&r0.text, &r.text)) {
                    sink.at(Some(&r.span), e.to_string());
                }
            }
        }
        sink.finish(&self.file)?;
        Ok(c)
    }

    /// The network the file describes: its circuit, built and checked;
    /// a block's refusal is reported at the parameter it names.
    pub fn network(&self) -> Result<Network, Diagnostics> {
        self.build(self.circuit()?)
    }

    /// Builds `c`, this file's circuit, with its errors put in the file.
    fn build(&self, c: Circuit) -> Result<Network, Diagnostics> {
        c.build().map_err(|e| {
            let mut sink = Sink::new(&self.text);
            self.locate(&e, &mut sink);
            match sink.finish(&self.file) {
                Err(d) => d,
                Ok(()) => Diagnostics {
                    file: self.file.clone(),
                    list: vec![Diagnostic {
                        line: 0,
                        column: 0,
                        message: e.to_string(),
                    }],
                },
            }
        })
    }

    /// Puts a build error where it belongs in the file.
    fn locate(&self, e: &BuildError, sink: &mut Sink) {
        // the block a dotted name (`cyl.chamber_A`, `orifice.B`) starts with
        let block_of = |name: &str| {
            self.blocks
                .iter()
                .filter(|b| name == b.name || name.starts_with(&format!("{}.", b.name)))
                .max_by_key(|b| b.name.len())
        };
        match e {
            BuildError::Several(list) => {
                for one in list {
                    self.locate(one, sink);
                }
            }
            BuildError::Parameters { block, errors } => {
                let b = block_of(block);
                for pe in errors {
                    let at = b.and_then(|b| b.params.iter().find(|p| p.name == pe.param));
                    let span = at.map(|p| &p.span).or(b.map(|b| &b.span));
                    sink.at(span, format!("block `{block}`: {pe}"));
                }
            }
            BuildError::UnconnectedPort(p) | BuildError::UnconnectedInput(p) => {
                sink.at(block_of(p).map(|b| &b.span), e.to_string())
            }
            BuildError::DuplicateName(n) => sink.at(block_of(n).map(|b| &b.span), e.to_string()),
            _ => sink.at(None, e.to_string()),
        }
    }

    /// The blocks' names, in file order.
    pub fn block_names(&self) -> Vec<&str> {
        self.blocks.iter().map(|b| b.name.as_str()).collect()
    }
}

fn port_ref(v: &Spanned<DeValue>) -> Option<PortRef> {
    match v.get_ref() {
        DeValue::String(s) => Some(PortRef {
            text: s.to_string(),
            span: v.span(),
        }),
        _ => None,
    }
}

/// `block.PORT` among the added blocks' ports.
fn resolve(
    ports: &[(String, Vec<(&'static str, AnyPort)>)],
    r: &PortRef,
    sink: &mut Sink,
) -> Option<AnyPort> {
    let Some((block, port)) = r.text.rsplit_once('.') else {
        sink.at(
            Some(&r.span),
            format!("`{}` is not a port name \"block.PORT\"", r.text),
        );
        return None;
    };
    let Some((_, list)) = ports.iter().find(|(n, _)| n == block) else {
        sink.at(
            Some(&r.span),
            no_such("block", block, ports.iter().map(|(n, _)| n.as_str())),
        );
        return None;
    };
    match list.iter().find(|(n, _)| *n == port) {
        Some((_, p)) => Some(*p),
        None => {
            let names = list.iter().map(|(n, _)| *n);
            sink.at(
                Some(&r.span),
                format!("block `{block}`: {}", no_such("port", port, names)),
            );
            None
        }
    }
}

/// A library block by its manual name, in any case.
fn library_block(name: &str) -> Result<Kind, String> {
    let entries = catalog();
    let found = entries
        .iter()
        .find(|e| e.name.eq_ignore_ascii_case(name.trim()));
    match found {
        Some(e) => match e.item {
            Some(make) => Ok(Kind::Library(make)),
            None => Err(format!(
                "`{}` declares a port of a composite written in Rust; a circuit file has no subsystems",
                e.name
            )),
        },
        None => Err(no_such("block type", name, entries.iter().map(|e| e.name))
            + " (`hydro blocks` lists them)"),
    }
}

/// "no KIND `name`; did you mean `x`?" (or the list when nothing is near).
fn no_such<'a>(what: &str, name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    let all: Vec<&str> = candidates.into_iter().collect();
    match nearest(name, all.iter().copied()) {
        Some(n) => format!("no {what} `{name}`; did you mean `{n}`?"),
        None if all.len() <= 12 => format!("no {what} `{name}`; there are {}", all.join(", ")),
        None => format!("no {what} `{name}`"),
    }
}

fn unknown(sink: &mut Sink, span: &Span, what: &str, name: &str, known: &[&str]) {
    sink.at(Some(span), no_such(what, name, known.iter().copied()));
}

fn number(v: &DeValue) -> Option<f64> {
    match v {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .ok()
            .map(|i| i as f64),
        DeValue::Float(f) => f.as_str().replace('_', "").parse().ok(),
        _ => None,
    }
}

fn numbers(a: &[Spanned<DeValue>]) -> Option<Vec<f64>> {
    a.iter().map(|v| number(v.get_ref())).collect()
}

/// A TOML value as a parameter value.
fn value_of(v: &Spanned<DeValue>) -> Result<Value, String> {
    let with_unit = |unit: Option<String>, inner: &DeValue| -> Result<Value, String> {
        Ok(match inner {
            DeValue::Array(a) => match numbers(a) {
                Some(values) => Value::Vector(Values { values, unit }),
                None => {
                    let rows: Option<Vec<Vec<f64>>> = a
                        .iter()
                        .map(|r| match r.get_ref() {
                            DeValue::Array(r) => numbers(r),
                            _ => None,
                        })
                        .collect();
                    Value::Matrix(Rows {
                        rows: rows.ok_or("a vector or matrix holds numbers only (with its unit as { values = [...], unit = \"mm\" })")?,
                        unit,
                    })
                }
            },
            other => match number(other) {
                Some(value) => Value::Scalar(Quantity { value, unit }),
                None => return Err("expects a number, a vector or a matrix".into()),
            },
        })
    };
    match v.get_ref() {
        DeValue::String(s) => Ok(Value::Text(s.to_string())),
        DeValue::Boolean(b) => Ok(Value::Text(b.to_string())),
        DeValue::Datetime(_) => Err("a date is not a parameter value".into()),
        DeValue::Table(t) => {
            let unit = match t.get("unit").map(|u| u.get_ref()) {
                Some(DeValue::String(u)) => Some(u.to_string()),
                None => None,
                Some(_) => return Err("`unit` is a string".into()),
            };
            if let Some(k) = t
                .keys()
                .find(|k| !["unit", "value", "values"].contains(&k.get_ref().as_ref()))
            {
                return Err(format!(
                    "unexpected key `{}` (a value with a unit is {{ values = [...], unit = \"mm\" }})",
                    k.get_ref()
                ));
            }
            let inner = t
                .get("values")
                .or_else(|| t.get("value"))
                .ok_or("a value with a unit is { value = 1.5, unit = \"mm\" } or { values = [...], unit = \"mm\" }")?;
            with_unit(unit, inner.get_ref())
        }
        other => with_unit(None, other),
    }
}

/// A value written on the command line (`--set block.param=VALUE`): a TOML
/// value (`1e-3`, `[1, 2, 3]`, `{ values = [1, 2], unit = "mm" }`), or else
/// text (`0.5 cm^2`, an option such as `By maximum area and opening`).
pub fn parse_value(text: &str) -> Value {
    match DeValue::parse(text) {
        Ok(v) => value_of(&v).unwrap_or_else(|_| Value::Text(text.trim().to_string())),
        Err(_) => Value::Text(text.trim().to_string()),
    }
}

/// Applies `block.param=value` (or `simulation.option=value`) to `model`.
pub fn apply_setting(model: &mut ModelFile, setting: &str) -> Result<(), String> {
    let (target, value) = setting
        .split_once('=')
        .ok_or_else(|| format!("`{setting}` is not block.param=value"))?;
    let (block, param) = target
        .trim()
        .rsplit_once('.')
        .ok_or_else(|| format!("`{target}` is not block.param"))?;
    let value = parse_value(value);
    if block == "simulation" && !model.block_names().contains(&"simulation") {
        return model
            .set_option(param, &value)
            .map_err(|m| format!("`{target}`: {m}"));
    }
    model.set(block, param, value)
}
