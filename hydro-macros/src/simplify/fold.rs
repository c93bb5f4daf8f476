//! Constant folding: an operator whose operands are all numbers becomes a number.

use super::Rewrite;
use crate::ir::{Arena, Node, children};

pub(crate) fn fold(arena: &mut Arena, n: Node) -> Rewrite {
    let kids = children(&n);
    let foldable = !kids.is_empty()
        && kids.iter().all(|k| arena.as_num(*k).is_some())
        && !matches!(n, Node::Select(..) | Node::Table1(..) | Node::Table2(..));
    if !foldable {
        return Rewrite::Next(n);
    }
    let v = |i| arena.as_num(i).unwrap_or(f64::NAN);
    let value = match &n {
        Node::Neg(a) => -v(*a),
        Node::Add(a, b) => v(*a) + v(*b),
        Node::Mul(a, b) => v(*a) * v(*b),
        Node::Div(a, b) => v(*a) / v(*b),
        Node::Pow(a, b) => v(*a).powf(v(*b)),
        Node::F1(f, a) => f.apply(v(*a)),
        Node::Atan2(a, b) => v(*a).atan2(v(*b)),
        Node::Le(p, q, x, y) => {
            if v(*p) <= v(*q) {
                v(*x)
            } else {
                v(*y)
            }
        }
        _ => return Rewrite::Next(n),
    };
    if value.is_finite() {
        Rewrite::Done(arena.num(value))
    } else {
        // keep 1/0 and sqrt(-1) visible rather than baking in inf/NaN
        Rewrite::Next(n)
    }
}
