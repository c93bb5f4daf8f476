//! Alias elimination: equations `a − b = 0` between two unknowns are solved
//! at assembly instead of by Newton's method.
//!
//! Blocks declare such equations (`Block::alias_equations`: a chamber's
//! pressure and its port's, a mass's velocity and its port's, a source's
//! output and its input). The unknowns they tie form classes; each class
//! keeps one unknown, its representative, and every slot that read another
//! member reads it; a class tied to a grounded node is zero. The alias
//! equations leave the system. An eliminated unknown stays addressable by
//! name in the results (an alias of its representative).
//!
//! The representative is a differential member if there is one (the state
//! is kept), else a member with a unit (not a bare signal), else the first.
//! Start values: a member's high-priority start value wins over low ones,
//! the first high one over later ones. An alias equation whose two sides
//! are already one class (a loop of aliases) or both grounded is kept, so
//! that the structural check reports it as before.

use std::collections::HashSet;

use crate::component::Block;

use super::assemble::Slot;

/// What alias elimination did to the unknowns of a circuit.
pub(crate) struct Aliasing {
    /// For every unknown of the circuit as drawn, what it became.
    pub map: Vec<Slot>,
    /// The unknowns kept, in order (old indices).
    pub kept: Vec<usize>,
    /// Block equations solved by elimination: (block, equation).
    pub dropped: HashSet<(usize, usize)>,
}

/// Finds the alias classes of the `n` unknowns read through `slots`.
pub(crate) fn eliminate(
    blocks: &[(String, Box<dyn Block>)],
    slots: &[Vec<Slot>],
    units: &[String],
    n: usize,
) -> Aliasing {
    // element n stands for zero (a grounded node)
    let mut parent: Vec<usize> = (0..=n).collect();
    let find = |parent: &mut Vec<usize>, mut x: usize| {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    };
    let element = |s: Slot| match s {
        Slot::Zero => n,
        Slot::Unknown(u) => u,
    };
    let mut dropped = HashSet::new();
    for (bi, (_, b)) in blocks.iter().enumerate() {
        for &(eq, sa, sb) in b.alias_equations() {
            let (a, b) = (
                element(slots[bi][sa as usize]),
                element(slots[bi][sb as usize]),
            );
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra == rb {
                continue;
            }
            // zero stays its class's root
            if ra == n {
                parent[rb] = ra;
            } else {
                parent[ra] = rb;
            }
            dropped.insert((bi, eq as usize));
        }
    }
    // differential unknowns: a block reads their derivative
    let mut differential = vec![false; n];
    for (bi, (_, b)) in blocks.iter().enumerate() {
        for &(_, s) in b.info().jac_yp {
            if let Slot::Unknown(u) = slots[bi][s as usize] {
                differential[u] = true;
            }
        }
    }
    let roots: Vec<usize> = (0..n).map(|u| find(&mut parent, u)).collect();
    let better = |u: usize, v: usize| {
        let key = |x: usize| (differential[x], units[x] != "1");
        key(u) > key(v)
    };
    let mut rep = vec![usize::MAX; n + 1];
    for u in 0..n {
        let r = roots[u];
        if rep[r] == usize::MAX || better(u, rep[r]) {
            rep[r] = u;
        }
    }
    let kept: Vec<usize> = (0..n)
        .filter(|&u| roots[u] != n && rep[roots[u]] == u)
        .collect();
    let mut new_index = vec![usize::MAX; n];
    for (k, &u) in kept.iter().enumerate() {
        new_index[u] = k;
    }
    let map = (0..n)
        .map(|u| match roots[u] {
            r if r == n => Slot::Zero,
            r => Slot::Unknown(new_index[rep[r]]),
        })
        .collect();
    Aliasing { map, kept, dropped }
}
