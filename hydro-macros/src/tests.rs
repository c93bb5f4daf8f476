//! Unit tests of the compiler stages: differentiation against finite
//! differences on random expression trees, and simplification identities.

use crate::diff::{Differ, Var};
use crate::ir::{Arena, Cond, Env, Func, Id, Node, eval};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn unit(&mut self) -> f64 {
        (self.next() % 1_000_000) as f64 / 1_000_000.0
    }
}

/// A random tree over y0, y1, yp0 and time, whose values stay in the functions' domains
/// (arguments of log and sqrt are kept positive with exp and squares).
fn tree(a: &mut Arena, r: &mut Rng, depth: u32) -> Id {
    if depth == 0 || r.next().is_multiple_of(4) {
        return match r.next() % 5 {
            0 => a.intern(Node::Y(0)),
            1 => a.intern(Node::Y(1)),
            2 => a.intern(Node::Yp(0)),
            3 => a.intern(Node::Time),
            _ => a.num(0.5 + r.unit()),
        };
    }
    let x = tree(a, r, depth - 1);
    let y = tree(a, r, depth - 1);
    match r.next() % 14 {
        0 => a.sum(x, y),
        1 => a.sub(x, y),
        2 => a.mul(x, y),
        3 => {
            let e = a.f1(Func::Exp, y);
            a.div(x, e)
        }
        4 => {
            let e = a.f1(Func::Exp, x);
            let p = a.num(1.5);
            a.pow(e, p)
        }
        5 => a.f1(Func::Sin, x),
        6 => a.f1(Func::Cos, x),
        7 => {
            let e = a.f1(Func::Exp, x);
            a.f1(Func::Log, e)
        }
        8 => {
            let two = a.num(2.0);
            let sq = a.pow(x, two);
            let one = a.num(1.0);
            let s = a.sum(sq, one);
            a.f1(Func::Sqrt, s)
        }
        9 => a.f1(Func::Atan, x),
        10 => a.f1(Func::Tanh, x),
        11 => a.add(Node::Atan2(x, y)),
        12 => a.add(Node::Le(x, y, x, y)),
        _ => a.add(Node::Select(Cond::Mode(0), x, y)),
    }
}

/// Evaluates `f` at time `t`, slots `y` and derivatives `yp`.
fn eval_at(a: &Arena, f: Id, modes: &[bool], t: f64, y: &[f64], yp: &[f64]) -> f64 {
    let e = Env {
        params: &[],
        fluid: [0.0; 4],
        t,
        y,
        yp,
        modes,
        enums: &[],
    };
    eval(a, f, &e)
}

/// A point (t, y0, y1, yp0) moved by `h` along the variable `v`.
fn moved(p: [f64; 4], v: Var, h: f64) -> [f64; 4] {
    let mut q = p;
    match v {
        Var::T => q[0] += h,
        Var::Y(i) => q[1 + i as usize] += h,
        Var::Yp(_) => q[3] += h,
    }
    q
}

#[test]
fn derivatives_of_random_trees_match_finite_differences() {
    let mut r = Rng(0x2545f4914f6cdd1d);
    for _ in 0..300 {
        let mut a = Arena::default();
        let f = tree(&mut a, &mut r, 4);
        let mut d = Differ::default();
        let vars = [Var::Y(0), Var::Y(1), Var::Yp(0), Var::T];
        let ders: Vec<Id> = vars.iter().map(|v| d.d(&mut a, f, *v)).collect();
        for mode in [false, true] {
            let p = [r.unit(), r.unit() - 0.5, r.unit() - 0.5, r.unit() - 0.5];
            let modes = [mode];
            let at = |f: Id, p: [f64; 4]| eval_at(&a, f, &modes, p[0], &p[1..3], &p[3..]);
            for (k, v) in vars.iter().enumerate() {
                let h = 1e-6;
                let (p1, p2) = (moved(p, *v, h), moved(p, *v, -h));
                let fd = (at(f, p1) - at(f, p2)) / (2.0 * h);
                let exact = at(ders[k], p);
                // skip points within h of a min/max kink
                if (fd - exact).abs() > 1e-5 * (1.0 + exact.abs()) {
                    let kink = (at(ders[k], p1) - at(ders[k], p2)).abs() > 1e-3;
                    assert!(kink, "d/d{v:?} = {exact}, finite difference {fd}");
                }
            }
        }
    }
}

#[test]
fn time_derivatives_of_random_trees_follow_the_trajectory() {
    // d/dt f(t, y(t)) along y(t) = y + t·v equals Σ ∂f/∂y_j·v_j + ∂f/∂t,
    // with the velocities v in the derivative slots
    let mut r = Rng(0x9e3779b97f4a7c15);
    let mut checked = 0;
    while checked < 200 {
        let mut a = Arena::default();
        let f = tree(&mut a, &mut r, 4);
        let mut d = Differ::default();
        let dyp = d.d(&mut a, f, Var::Yp(0));
        if !a.is_zero(dyp) {
            continue;
        }
        checked += 1;
        let dt = d.time_derivative(&mut a, f, 2);
        let modes = [r.next().is_multiple_of(2)];
        let (t, y, v) = (
            r.unit(),
            [r.unit() - 0.5, r.unit() - 0.5],
            [r.unit() - 0.5, r.unit() - 0.5],
        );
        let along = |s: f64| {
            let ys = [y[0] + s * v[0], y[1] + s * v[1]];
            eval_at(&a, f, &modes, t + s, &ys, &[0.0])
        };
        let h = 1e-6;
        let fd = (along(h) - along(-h)) / (2.0 * h);
        let exact = eval_at(&a, dt, &modes, t, &y, &v);
        let kink = (along(2.0 * h) - 2.0 * along(0.0) + along(-2.0 * h)).abs() > 1e-9;
        assert!(
            kink || (fd - exact).abs() <= 1e-5 * (1.0 + exact.abs()),
            "dt = {exact}, finite difference {fd}"
        );
    }
}

#[test]
fn simplification_folds_and_shares() {
    let mut a = Arena::default();
    let x = a.intern(Node::Y(0));
    let y = a.intern(Node::Y(1));
    let zero = a.num(0.0);
    let one = a.num(1.0);
    assert_eq!(a.sum(x, zero), x);
    assert_eq!(a.mul(one, x), x);
    assert_eq!(a.mul(x, zero), zero);
    let two = a.num(2.0);
    let three = a.num(3.0);
    let six = a_mul(&mut a, two, three);
    assert_eq!(a.as_num(six), Some(6.0));
    assert_eq!(a.sum(x, y), a.sum(y, x));
    let nx = a.neg(x);
    assert_eq!(a.neg(nx), x);
    let rel = crate::ir::Rel::Ge;
    assert!(rel.holds(1.0, 1.0));
}

fn a_mul(a: &mut Arena, x: Id, y: Id) -> Id {
    a.mul(x, y)
}

fn eval_ast(e: &crate::ast::Expr) -> f64 {
    use crate::ast::{BinOp, Expr};
    match e {
        Expr::Num(v, _) | Expr::Quantity(v, _, _) => *v,
        Expr::Paren(x) => eval_ast(x),
        Expr::Neg(x, _) => -eval_ast(x),
        Expr::Binary(op, l, r, _) => {
            let (a, b) = (eval_ast(l), eval_ast(r));
            match op {
                BinOp::Add => a + b,
                BinOp::Sub => a - b,
                BinOp::Mul => a * b,
                BinOp::Div => a / b,
                BinOp::Pow => a.powf(b),
                _ => f64::NAN,
            }
        }
        _ => f64::NAN,
    }
}

#[test]
fn power_binds_as_in_mathematics() {
    let cases = [
        ("2.0 * 3.0 ^ 2.0 - 1.0", 17.0),
        ("1.0 - 2.0 ^ 2.0 * 3.0", -11.0),
        ("6.0 * 2.0 ^ 2.0 / 8.0 * 4.0 + 1.0", 13.0),
        ("-2.0 ^ 2.0", -4.0),
        ("2.0 ^ 3.0 ^ 2.0", 512.0),
        ("(2.0 + 1.0) ^ 2.0", 9.0),
        ("2.0 ^ -1.0 + 1.0", 1.5),
        ("-3.0 * 2.0 + 1.0", -5.0),
        ("4.0 - -2.0 ^ 2.0", 8.0),
        ("2.0 * (1.0 - 3.0 ^ 2.0) ^ 2.0", 128.0),
    ];
    for (src, want) in cases {
        let e: syn::Expr = syn::parse_str(src).unwrap();
        let got = eval_ast(&crate::parse::convert(&e).unwrap());
        assert_eq!(got, want, "{src}");
    }
}

/// The fixture whose every stage is pinned: a node pair with a branch, a
/// signal input, scalar and enumerated parameters, an intermediate, a
/// state with `der`, explicit time, and an equation-level `if` (an event).
fn stage_fixture() -> crate::ast::ComponentDef {
    syn::parse_quote! {
        @domain [Hydraulic { across p: "Pa", through q: "m^3/s", fluid }]
        /// Stage fixture: a first-order opening driving a piecewise conductance.
        pub StageFixture {
            nodes {
                /// Inlet.
                A: Hydraulic,
                /// Outlet.
                B: Hydraulic,
            }
            inputs {
                /// Commanded opening.
                S: "m",
            }
            parameters {
                /// Conductance per opening.
                k: 1e-6 "m^2/Pa/s",
                /// Time constant.
                tau: 0.1 "s",
                /// Dither frequency.
                w: 50.0 "1/s",
                /// Reverse flow.
                reverse: "Halved" in ["Halved", "Blocked"],
            }
            variables {
                /// Flow from A to B.
                q: 0.0 "m^3/s",
                /// Opening.
                x: 0.0 "m" high,
            }
            branches { q: A.q -> B.q; }
            intermediates { p = A.p - B.p; }
            equations {
                tau * der(x) == S * (1.0 + 0.01 * sin(w * time)) - x;
                if p > 0.0 {
                    q == k * x * p;
                } else {
                    q == k * x * p * (if reverse == "Halved" { 0.5 } else { 0.0 });
                }
            }
        }
    }
}

/// A block with a continuous switch (`no_event`), whose generated code
/// has the fused `residual_crossings` besides `residual` and
/// `zero_crossings`.
#[test]
fn a_continuous_switchs_generated_code_is_pinned() {
    let def: crate::ast::ComponentDef = syn::parse_quote! {
        @domain [Hydraulic { across p: "Pa", through q: "m^3/s", fluid }]
        /// Continuous fixture: a conductance whose pressure saturates.
        pub ContinuousFixture {
            nodes {
                /// Inlet.
                A: Hydraulic,
                /// Outlet.
                B: Hydraulic,
            }
            parameters {
                /// Conductance.
                k: 1e-6 "m^3/s/Pa",
                /// Saturation pressure.
                p_max: 1e6 "Pa",
            }
            variables {
                /// Flow from A to B.
                q: 0.0 "m^3/s",
            }
            branches { q: A.q -> B.q; }
            intermediates {
                p = A.p - B.p;
                p_sat = if no_event(p > p_max) { p_max } else { p };
            }
            equations {
                q == k * p_sat * sqrt(1.0 + p * p / (p_max * p_max));
            }
        }
    };
    insta::assert_snapshot!("continuous_generated", generated(&def));
}

/// The Rust that `def` generates, formatted.
fn generated(def: &crate::ast::ComponentDef) -> String {
    let model = crate::lower::Lowerer::new(def)
        .lower()
        .expect("the fixture lowers");
    let tokens = crate::codegen::generate(model).expect("the fixture generates");
    let file: syn::File = syn::parse2(tokens).expect("generated code parses");
    prettyplease::unparse(&file)
}

#[test]
fn every_stage_of_the_fixture_is_pinned() {
    use std::fmt::Write;
    let def = stage_fixture();
    let mut model = crate::lower::Lowerer::new(&def)
        .lower()
        .expect("the fixture lowers");
    // lowered (and simplified on construction): residuals, relations, start values
    let mut lowered = String::new();
    let _ = writeln!(lowered, "slots: {}", model.names.slots.join(", "));
    for (k, (g, rel)) in model.relations.iter().enumerate() {
        let _ = writeln!(
            lowered,
            "relation {k}: {} {} 0",
            crate::ir::print(&model.arena, *g, &model.names),
            rel.symbol()
        );
    }
    for (i, r) in model.residuals.iter().enumerate() {
        let _ = writeln!(
            lowered,
            "r{i} = {}",
            crate::ir::print(&model.arena, *r, &model.names)
        );
    }
    for (k, s) in model.starts.iter().enumerate() {
        let _ = writeln!(
            lowered,
            "start {k} = {}",
            crate::ir::print(&model.arena, *s, &model.names)
        );
    }
    insta::assert_snapshot!("stage_1_lowered", lowered);
    // differentiated: the Jacobian and the time derivatives
    let derivs = crate::codegen::derivatives(&mut model);
    insta::assert_snapshot!(
        "stage_2_derivatives",
        crate::text::derivatives_text(&model, &derivs)
    );
    // generated Rust
    insta::assert_snapshot!("stage_3_generated", generated(&def));
}
