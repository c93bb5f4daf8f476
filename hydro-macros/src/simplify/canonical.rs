//! Canonical operand order for `+` and `*`: numbers first, then by id.

use super::Rewrite;
use crate::ir::{Arena, Id, Node};

fn key(arena: &Arena, id: Id) -> (bool, Id) {
    (arena.as_num(id).is_none(), id)
}

pub(crate) fn order(arena: &mut Arena, n: Node) -> Rewrite {
    match n {
        Node::Add(a, b) if key(arena, b) < key(arena, a) => Rewrite::Next(Node::Add(b, a)),
        Node::Mul(a, b) if key(arena, b) < key(arena, a) => Rewrite::Next(Node::Mul(b, a)),
        n => Rewrite::Next(n),
    }
}
