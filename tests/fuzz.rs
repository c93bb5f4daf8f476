//! Random circuits from the catalog, seeded: every one must build and run
//! to a result or a structured error, never a panic or a hang.
//!
//! Each case takes one to five blocks with the manual's defaults, plus a
//! fluid and the three references, connects every node to a random node
//! of its domain and every signal input to a random output or a source
//! (constants from 0 to 1e7, negative, a sine), then simulates 0.01 to
//! 0.2 s within 5,000 steps. CI runs 5,000 cases (a fifth of a second); more with
//! `HYDRO_FUZZ_CASES=100000 cargo test --release --test fuzz`
//! (`HYDRO_FUZZ_SEED` picks the first seed).

use std::panic::{AssertUnwindSafe, catch_unwind};

use hydro::core::component::{BlockId, Domain, Input, Output};
use hydro::core::network::{Circuit, SimOptions, simulate};
use hydro::core::signal::{Signal, Source};
use hydro::lib::catalog::{Entry, catalog};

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

/// One random circuit; what it ended with (a panic is caught by the caller).
fn case(entries: &[Entry], seed: u64) -> String {
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut c = Circuit::new();
    let by_name = |name: &str| {
        entries
            .iter()
            .find(|e| e.name == name)
            .and_then(|e| e.make)
            .expect("a block of the catalog")
    };
    let mut blocks: Vec<(BlockId, &'static hydro::core::component::ComponentInfo)> = Vec::new();
    let makeable: Vec<&Entry> = entries.iter().filter(|e| e.make.is_some()).collect();
    let count = 1 + rng.below(5);
    for k in 0..count {
        let entry = makeable[rng.below(makeable.len())];
        let b = (entry.make.expect("filtered"))();
        let info = b.info();
        blocks.push((c.add_dyn(&format!("b{k}"), b), info));
    }
    let random = blocks.len();
    // a reference for each domain the blocks use, a fluid for hydraulics
    let used = |d: Domain| {
        blocks
            .iter()
            .any(|(_, i)| i.nodes.iter().any(|n| n.domain == d))
    };
    let mut support = Vec::new();
    if used(Domain::Hydraulic) {
        support.extend(["Hydraulic Fluid", "Hydraulic Reference"]);
    }
    if used(Domain::Translational) {
        support.push("Mechanical Translational Reference");
    }
    if used(Domain::Rotational) {
        support.push("Mechanical Rotational Reference");
    }
    for name in support {
        let b = by_name(name)();
        let info = b.info();
        blocks.push((c.add_dyn(name, b), info));
    }
    // every node to a random node of its domain (of a random block for
    // the references and the fluid, which must join the circuit)
    let nodes: Vec<(usize, BlockId, usize, Domain)> = blocks
        .iter()
        .enumerate()
        .flat_map(|(i, (id, info))| {
            info.nodes
                .iter()
                .enumerate()
                .map(move |(k, n)| (i, *id, k, n.domain))
        })
        .collect();
    for &(i, id, k, domain) in &nodes {
        let same: Vec<&(usize, BlockId, usize, Domain)> = nodes
            .iter()
            .filter(|(j, b, m, d)| {
                *d == domain && (*b, *m) != (id, k) && (i < random || *j < random)
            })
            .collect();
        if let Some(&&(_, b, m, _)) = same.get(rng.below(same.len())) {
            c.connect_nodes(id, k, b, m).expect("same domain");
        }
    }
    // every signal input to a random output, or to a new source
    let outputs: Vec<Output> = blocks
        .iter()
        .flat_map(|(id, info)| {
            info.outputs.iter().map(move |o| Output {
                block: *id,
                var: o.var,
            })
        })
        .collect();
    let inputs: Vec<Input> = blocks
        .iter()
        .flat_map(|(id, info)| (0..info.inputs.len()).map(move |index| Input { block: *id, index }))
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
            c.add(&format!("s{k}"), Source::new(signal)).Y
        };
        c.connect_signal(from, input);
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
    let mut panics = Vec::new();
    let (mut built, mut ran) = (0, 0);
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for seed in first..first + count {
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
