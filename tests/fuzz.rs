//! Random circuits from the catalog, seeded: every one must build and run
//! to a result or a structured error, never a panic or a hang.
//!
//! Each case takes one to five blocks or composites of the catalog, in
//! one case out of two with a third of their parameters changed at random
//! (to values at or past their bounds: zero, negative, huge, not a number,
//! tables cut short or reversed, words that are no option), plus a
//! fluid and the three references, connects every node to a random node
//! of its domain and every signal input to a random output or a source
//! (constants from 0 to 1e7, negative, a sine), then simulates 0.01 to
//! 0.2 s within 5,000 steps; a case past 30 s ends the run as a hang,
//! naming its seed. CI runs 5,000 cases (about a second); more with
//! `HYDRO_FUZZ_CASES=100000 cargo test --release --test fuzz`
//! (`HYDRO_FUZZ_SEED` picks the first seed). A second test sets every
//! parameter of every block and composite to each of its bounds, one at
//! a time, in a circuit wired at random around it.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use hydro::core::component::domain::DomainType;
use hydro::core::component::{Domain, ParamDefault, ParamInfo};
use hydro::core::network::{AnyPort, Circuit, SimOptions, simulate};
use hydro::core::param::{Rows, Value};
use hydro::core::signal::{Signal, Source};
use hydro::lib::catalog::{Entry, catalog};
use hydro::lib::foundation::domains::{Hydraulic, Rotational, Translational};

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

const VALUES: [f64; 9] = [0.0, 1.0, -1.0, 1e-3, 0.5, 1e6, -1e6, 1e7, 2e-4];

/// Most a case may take: one that runs longer hangs (a circuit of five
/// blocks within 5,000 steps takes milliseconds).
const CASE_LIMIT: Duration = Duration::from_secs(30);

/// The start time of "no case running".
const DONE: u64 = u64::MAX;

/// Ends the test process, naming the seed, when a case runs past
/// [`CASE_LIMIT`]: a hang fails the run instead of stalling it.
struct Watchdog {
    /// The seed running and when it started (ms since the watchdog's start).
    current: Arc<(AtomicU64, AtomicU64)>,
    epoch: Instant,
}

impl Watchdog {
    fn start() -> Self {
        let current = Arc::new((AtomicU64::new(0), AtomicU64::new(0)));
        let epoch = Instant::now();
        let seen = Arc::clone(&current);
        std::thread::spawn(move || {
            loop {
                std::thread::sleep(Duration::from_secs(1));
                let (seed, at) = (
                    seen.0.load(Ordering::Relaxed),
                    seen.1.load(Ordering::Relaxed),
                );
                let running = (epoch.elapsed().as_millis() as u64).saturating_sub(at);
                if at != DONE && running > CASE_LIMIT.as_millis() as u64 {
                    eprintln!("fuzz: seed {seed} runs past {CASE_LIMIT:?}: a hang");
                    std::process::exit(1);
                }
            }
        });
        Watchdog { current, epoch }
    }

    /// Every case has ended.
    fn done(&self) {
        self.current.1.store(DONE, Ordering::Relaxed);
    }

    fn started(&self, seed: u64) {
        self.current.0.store(seed, Ordering::Relaxed);
        self.current
            .1
            .store(self.epoch.elapsed().as_millis() as u64, Ordering::Relaxed);
    }
}

/// The values of parameter `p` at or past the bounds a block may refuse:
/// its default, zero, negative, tiny, huge, not a number, infinite;
/// tables reversed, cut short, negated or emptied; every option and a
/// word that is none.
fn bounds(p: &ParamInfo) -> Vec<Value> {
    let scalar = |v: f64| Value::Scalar(v.into());
    match p.default {
        ParamDefault::Scalar(d) => [
            d,
            -d,
            0.0,
            d * 1e3,
            d * 1e-3,
            1e300,
            f64::NAN,
            f64::INFINITY,
        ]
        .map(scalar)
        .to_vec(),
        ParamDefault::Integer(n) => [n, 0, -1, 2 * n, 1000, i64::MAX]
            .map(|n| scalar(n as f64))
            .to_vec(),
        ParamDefault::Option(_) => p
            .options
            .iter()
            .chain(&["Nonsense"])
            .map(|w| Value::Text(w.to_string()))
            .collect(),
        ParamDefault::Vector(v) => {
            let changed = |f: fn(&mut Vec<f64>)| {
                let mut v = v.to_vec();
                f(&mut v);
                Value::Vector(v.into())
            };
            vec![
                changed(|_| {}),
                changed(|v| v.reverse()),
                changed(|v| v.truncate(1)),
                changed(|v| v.iter_mut().for_each(|x| *x = -*x)),
                changed(|v| v.clear()),
            ]
        }
        ParamDefault::Matrix(m) => {
            let changed = |f: fn(&mut Vec<Vec<f64>>)| {
                let mut rows: Vec<Vec<f64>> = m.iter().map(|r| r.to_vec()).collect();
                f(&mut rows);
                Value::Matrix(Rows { rows, unit: None })
            };
            vec![
                changed(|_| {}),
                changed(|r| {
                    r.pop();
                }),
                changed(|r| r.iter_mut().for_each(|r| r.truncate(1))),
                changed(|r| r.iter_mut().flatten().for_each(|x| *x = f64::NAN)),
            ]
        }
    }
}

/// A random value for parameter `p`, from its [`bounds`].
fn random_value(p: &ParamInfo, rng: &mut Rng) -> Value {
    let mut all = bounds(p);
    let k = rng.below(all.len());
    all.swap_remove(k)
}

/// Adds catalog block `entry` (a composite adds its parts) under `name`,
/// its parameters changed at random in one case out of two (a value the
/// block refuses is a structured error, at `set` or at build); returns its
/// ports.
fn add(c: &mut Circuit, entry: &Entry, name: &str, rng: &mut Rng) -> Vec<(&'static str, AnyPort)> {
    let mut item = (entry.item.expect("filtered"))();
    if rng.below(2) == 0 {
        for p in item.parameter_infos() {
            if rng.below(3) == 0 {
                let _ = item.set(p.name, &random_value(p, rng));
            }
        }
    }
    item.add_boxed(c, name)
}

/// One random circuit; what it ended with (a panic is caught by the caller).
fn case(entries: &[Entry], seed: u64) -> String {
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut c = Circuit::new();
    let addable: Vec<&Entry> = entries.iter().filter(|e| e.item.is_some()).collect();
    let mut ports: Vec<Vec<(&'static str, AnyPort)>> = Vec::new();
    for k in 0..1 + rng.below(5) {
        let entry = addable[rng.below(addable.len())];
        ports.push(add(&mut c, entry, &format!("b{k}"), &mut rng));
    }
    wire_and_run(entries, c, ports, &mut rng)
}

/// Completes a circuit of blocks with `ports` (references, a fluid, random
/// connections by domain, sources for the inputs), builds and runs it;
/// what it ended with.
fn wire_and_run(
    entries: &[Entry],
    mut c: Circuit,
    mut ports: Vec<Vec<(&'static str, AnyPort)>>,
    rng: &mut Rng,
) -> String {
    let by_name = |name: &str| {
        entries
            .iter()
            .find(|e| e.name == name)
            .expect("a block of the catalog")
    };
    let random = ports.len();
    // a reference for each domain the blocks use, a fluid for hydraulics
    let used = |d: Domain| {
        ports
            .iter()
            .flatten()
            .any(|(_, p)| matches!(p, AnyPort::Node { domain, .. } if *domain == d))
    };
    let mut support = Vec::new();
    if used(Hydraulic::DOMAIN) {
        support.extend(["Hydraulic Fluid", "Hydraulic Reference"]);
    }
    if used(Translational::DOMAIN) {
        support.push("Mechanical Translational Reference");
    }
    if used(Rotational::DOMAIN) {
        support.push("Mechanical Rotational Reference");
    }
    for name in support {
        let item = (by_name(name).item.expect("a support block"))();
        ports.push(item.add_boxed(&mut c, name));
    }
    // every node to a random node of its domain (of a random block for
    // the references and the fluid, which must join the circuit)
    let nodes: Vec<(usize, AnyPort, Domain)> = ports
        .iter()
        .enumerate()
        .flat_map(|(i, list)| {
            list.iter().filter_map(move |(_, p)| match p {
                AnyPort::Node { domain, .. } => Some((i, *p, *domain)),
                _ => None,
            })
        })
        .collect();
    for &(i, port, domain) in &nodes {
        let same: Vec<&(usize, AnyPort, Domain)> = nodes
            .iter()
            .filter(|(j, p, d)| *d == domain && *p != port && (i < random || *j < random))
            .collect();
        if let Some(&&(_, other, _)) = same.get(rng.below(same.len())) {
            c.connect_any(port, other, ("a", "b")).expect("same domain");
        }
    }
    // every signal input to a random output, or to a new source
    let outputs: Vec<AnyPort> = ports
        .iter()
        .flatten()
        .filter(|(_, p)| matches!(p, AnyPort::Output(_)))
        .map(|(_, p)| *p)
        .collect();
    let inputs: Vec<AnyPort> = ports
        .iter()
        .flatten()
        .filter(|(_, p)| matches!(p, AnyPort::Input(_)))
        .map(|(_, p)| *p)
        .collect();
    for (k, input) in inputs.into_iter().enumerate() {
        let from = if !outputs.is_empty() && rng.below(3) == 0 {
            outputs[rng.below(outputs.len())]
        } else {
            let signal = if rng.below(4) == 0 {
                Signal::Sine {
                    amplitude: VALUES[rng.below(VALUES.len())],
                    frequency: 10.0,
                    phase: 0.0,
                    bias: VALUES[rng.below(VALUES.len())],
                }
            } else {
                Signal::Constant(VALUES[rng.below(VALUES.len())])
            };
            c.add(&format!("s{k}"), Source::new(signal)).Y.into()
        };
        c.connect_any(from, input, ("a", "b"))
            .expect("an output to an input");
    }
    let net = match c.build() {
        Ok(n) => n,
        Err(e) => return format!("build: {e}"),
    };
    let opts = SimOptions {
        t1: [0.01, 0.05, 0.2][rng.below(3)],
        max_steps: 5_000,
        ..SimOptions::default()
    };
    match simulate(net, &opts) {
        Ok(r) => format!("ran: {} steps", r.stats.steps),
        Err(e) => format!("stopped: {}", e.reason),
    }
}

#[test]
fn every_parameter_at_each_bound_gives_a_result_or_an_error() {
    // every parameter of every block and composite at each of its bounds,
    // one at a time, in a circuit wired at random around it
    let entries = catalog();
    let watchdog = Watchdog::start();
    let (mut cases, mut panics) = (0u64, Vec::new());
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for entry in entries.iter().filter(|e| e.item.is_some()) {
        let infos = (entry.item.expect("filtered"))().parameter_infos();
        for p in infos {
            for (k, value) in bounds(p).into_iter().enumerate() {
                cases += 1;
                watchdog.started(cases);
                let run = || {
                    let mut rng = Rng(cases.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
                    let mut item = (entry.item.expect("filtered"))();
                    let _ = item.set(p.name, &value);
                    let mut c = Circuit::new();
                    let ports = vec![item.add_boxed(&mut c, "b0")];
                    wire_and_run(&entries, c, ports, &mut rng)
                };
                if catch_unwind(AssertUnwindSafe(run)).is_err() {
                    panics.push(format!("{}.{} at bound {k}", entry.name, p.name));
                }
            }
        }
    }
    watchdog.done();
    std::panic::set_hook(quiet);
    eprintln!("fuzz: {cases} parameter bounds");
    assert!(cases > 1000, "{cases} cases");
    assert!(
        panics.is_empty(),
        "{} panics:\n{}",
        panics.len(),
        panics.join("\n")
    );
}

#[test]
fn random_circuits_give_a_result_or_an_error_never_a_panic() {
    let count: u64 = std::env::var("HYDRO_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5000);
    let first: u64 = std::env::var("HYDRO_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let entries = catalog();
    let watchdog = Watchdog::start();
    let mut panics = Vec::new();
    let (mut built, mut ran) = (0, 0);
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for seed in first..first + count {
        watchdog.started(seed);
        match catch_unwind(AssertUnwindSafe(|| case(&entries, seed))) {
            Ok(outcome) => {
                built += usize::from(!outcome.starts_with("build"));
                ran += usize::from(outcome.starts_with("ran"));
            }
            Err(p) => {
                let msg = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                panics.push(format!("seed {seed}: {msg}"));
            }
        }
    }
    watchdog.done();
    std::panic::set_hook(quiet);
    eprintln!("fuzz: {count} cases from seed {first}: {built} built, {ran} ran to their end");
    assert!(
        panics.is_empty(),
        "{} panics:\n{}",
        panics.len(),
        panics.join("\n")
    );
    // the generator must reach the solver, not only the builder's checks
    assert!(
        built * 10 > count as usize && ran > 0,
        "built {built}, ran {ran} of {count}"
    );
}
