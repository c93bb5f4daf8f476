//! Simplification passes, applied to every node as it is built.
//!
//! The pass order, readable here in one function: fold constants, then apply
//! algebraic identities, then order the operands of commutative operators
//! (so that `a + b` and `b + a` intern to one node: the arena's hash-consing
//! then shares them, which is the common-subexpression elimination).

mod canonical;
mod fold;
mod identities;

use crate::ir::{Arena, Id, Node};

/// What a pass does with a node.
pub(crate) enum Rewrite {
    /// The node is replaced by an existing one.
    Done(Id),
    /// The (possibly changed) node goes on to the next pass.
    Next(Node),
}

/// Runs the passes over `n` and interns the result.
pub(crate) fn rewrite(arena: &mut Arena, n: Node) -> Id {
    let mut n = n;
    for pass in [fold::fold, identities::identities, canonical::order] {
        match pass(arena, n) {
            Rewrite::Done(id) => return id,
            Rewrite::Next(m) => n = m,
        }
    }
    arena.intern(n)
}
