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

/// A random tree over y0, y1, yp0, whose values stay in the functions' domains
/// (arguments of log and sqrt are kept positive with exp and squares).
fn tree(a: &mut Arena, r: &mut Rng, depth: u32) -> Id {
    if depth == 0 || r.next().is_multiple_of(4) {
        return match r.next() % 4 {
            0 => a.intern(Node::Y(0)),
            1 => a.intern(Node::Y(1)),
            2 => a.intern(Node::Yp(0)),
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

#[test]
fn derivatives_of_random_trees_match_finite_differences() {
    let mut r = Rng(0x2545f4914f6cdd1d);
    for _ in 0..300 {
        let mut a = Arena::default();
        let f = tree(&mut a, &mut r, 4);
        let mut d = Differ::default();
        let vars = [Var::Y(0), Var::Y(1), Var::Yp(0)];
        let ders: Vec<Id> = vars.iter().map(|v| d.d(&mut a, f, *v)).collect();
        for mode in [false, true] {
            let y = [r.unit() - 0.5, r.unit() - 0.5];
            let yp = [r.unit() - 0.5];
            let modes = [mode];
            let env = |y: &[f64], yp: &[f64]| {
                let e = Env {
                    params: &[],
                    fluid: [0.0; 4],
                    t: 0.0,
                    y,
                    yp,
                    modes: &modes,
                    enums: &[],
                };
                eval(&a, f, &e)
            };
            for (k, v) in vars.iter().enumerate() {
                let h = 1e-6;
                let (mut y1, mut y2, mut p1, mut p2) = (y, y, yp, yp);
                match v {
                    Var::Y(i) => {
                        y1[*i as usize] += h;
                        y2[*i as usize] -= h;
                    }
                    Var::Yp(i) => {
                        p1[*i as usize] += h;
                        p2[*i as usize] -= h;
                    }
                }
                let fd = (env(&y1, &p1) - env(&y2, &p2)) / (2.0 * h);
                let e = Env {
                    params: &[],
                    fluid: [0.0; 4],
                    t: 0.0,
                    y: &y,
                    yp: &yp,
                    modes: &modes,
                    enums: &[],
                };
                let exact = eval(&a, ders[k], &e);
                // skip points within h of a min/max kink
                if (fd - exact).abs() > 1e-5 * (1.0 + exact.abs()) {
                    let e2 = Env {
                        params: &[],
                        fluid: [0.0; 4],
                        t: 0.0,
                        y: &y1,
                        yp: &p1,
                        modes: &modes,
                        enums: &[],
                    };
                    let e3 = Env {
                        params: &[],
                        fluid: [0.0; 4],
                        t: 0.0,
                        y: &y2,
                        yp: &p2,
                        modes: &modes,
                        enums: &[],
                    };
                    let kink = (eval(&a, ders[k], &e2) - eval(&a, ders[k], &e3)).abs() > 1e-3;
                    assert!(kink, "d/d{v:?} = {exact}, finite difference {fd}");
                }
            }
        }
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
        Expr::Num(v, _) => *v,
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
