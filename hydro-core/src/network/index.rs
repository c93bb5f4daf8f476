//! Structural index reduction: Pantelides' algorithm and dummy derivatives.
//!
//! In: the incidence of the network's equations on its unknowns, each
//! occurrence of order 0 (y_j) or 1 (y'_j). [`pantelides`] finds how often
//! each equation must be differentiated (c_i) and the highest derivative of
//! each unknown that then appears (a_j), such that the highest-order
//! equations can be matched to the highest derivatives (Pantelides 1988,
//! the augmenting-path form). [`select_dummies`] then picks, for the
//! equations differentiated once, as many derivatives as there are such
//! equations whose block of the Jacobian is nonsingular (Mattsson and
//! Söderlind 1993): those *dummy derivatives* become algebraic unknowns of
//! their own, and their unknowns lose their state.
//!
//! hydro reduces circuits whose reduction needs first derivatives only
//! (c_i ≤ 1 and a_j ≤ 1: index two, as every ideal source imposing a state
//! in a velocity-based mechanical or pressure-based hydraulic network);
//! anything more is reported with the equations and unknowns involved.

use std::collections::HashMap;

use crate::matching::{Visited, augment};

/// What index reduction did to a circuit, by name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IndexReduction {
    /// The equations differentiated once (their derivatives are appended).
    pub differentiated: Vec<String>,
    /// The dummy derivatives: unknowns `der(name)` of their own, whose
    /// `name` is no longer a state.
    pub dummy_derivatives: Vec<String>,
}

/// The structure of F(t, y, y') = 0: for each equation, the unknowns it
/// contains and the order (0: y_j, 1: y'_j) of each occurrence.
pub(crate) struct Incidence {
    /// Occurrences (unknown, order) per equation.
    pub eqs: Vec<Vec<(usize, u32)>>,
    /// Number of unknowns.
    pub n_vars: usize,
}

/// The result of Pantelides' algorithm.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct Orders {
    /// How often each equation is differentiated (c_i).
    pub equations: Vec<u32>,
    /// The highest derivative of each unknown in the differentiated system (a_j).
    pub unknowns: Vec<u32>,
}

/// Why Pantelides' algorithm stopped.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct TooDeep {
    /// The equations being differentiated when the limit was passed.
    pub equations: Vec<usize>,
    /// The unknowns whose derivatives they call for.
    pub unknowns: Vec<usize>,
}

struct State<'a> {
    inc: &'a Incidence,
    /// Equation nodes: (original equation, times differentiated).
    nodes: Vec<(usize, u32)>,
    /// Highest derivative of each unknown.
    a: Vec<u32>,
    /// Assignment of a highest derivative (unknown, order) to an equation node.
    assign: HashMap<(usize, u32), usize>,
    eq_colour: Vec<bool>,
    var_colour: HashMap<(usize, u32), bool>,
}

impl State<'_> {
    /// The highest derivatives (unknown, order) that equation node `e` contains.
    fn highest(&self, e: usize) -> Vec<(usize, u32)> {
        let (i, c) = self.nodes[e];
        self.inc.eqs[i]
            .iter()
            .map(|&(j, s)| (j, s + c))
            .filter(|&(j, k)| k == self.a[j])
            .collect()
    }

    fn augment(&mut self, e: usize) -> bool {
        self.eq_colour[e] = true;
        let vars = self.highest(e);
        for &v in &vars {
            if let std::collections::hash_map::Entry::Vacant(slot) = self.assign.entry(v) {
                slot.insert(e);
                return true;
            }
        }
        for v in vars {
            if self.var_colour.get(&v).copied().unwrap_or(false) {
                continue;
            }
            self.var_colour.insert(v, true);
            let owner = self.assign[&v];
            if self.augment(owner) {
                self.assign.insert(v, e);
                return true;
            }
        }
        false
    }
}

/// Pantelides' algorithm: each equation is matched to a highest derivative
/// of an unknown; where no augmenting path exists, every equation on the
/// searched paths is differentiated and every unknown on them gains a
/// derivative, and the search is repeated from the differentiated equation.
/// Stops with [`TooDeep`] when an equation would be differentiated more than
/// `max_order` times or an unknown's derivative would pass `max_order`.
pub(crate) fn pantelides(inc: &Incidence, max_order: u32) -> Result<Orders, TooDeep> {
    let n_eq = inc.eqs.len();
    let mut a = vec![0; inc.n_vars];
    for occ in &inc.eqs {
        for &(j, s) in occ {
            a[j] = a[j].max(s);
        }
    }
    let mut st = State {
        inc,
        nodes: (0..n_eq).map(|i| (i, 0)).collect(),
        a,
        assign: HashMap::new(),
        eq_colour: Vec::new(),
        var_colour: HashMap::new(),
    };
    // the current (highest) node of each original equation
    let mut top: Vec<usize> = (0..n_eq).collect();
    for k in 0..n_eq {
        let mut e = top[k];
        loop {
            st.eq_colour = vec![false; st.nodes.len()];
            st.var_colour.clear();
            if st.augment(e) {
                break;
            }
            let coloured_eqs: Vec<usize> =
                (0..st.nodes.len()).filter(|&x| st.eq_colour[x]).collect();
            let coloured_vars: Vec<(usize, u32)> = st
                .var_colour
                .iter()
                .filter(|(_, c)| **c)
                .map(|(v, _)| *v)
                .collect();
            let deeper = coloured_eqs.iter().any(|&x| st.nodes[x].1 + 1 > max_order)
                || coloured_vars.iter().any(|&(_, o)| o + 1 > max_order);
            if deeper {
                let mut equations: Vec<usize> =
                    coloured_eqs.iter().map(|&x| st.nodes[x].0).collect();
                equations.sort_unstable();
                equations.dedup();
                let mut unknowns: Vec<usize> = coloured_vars.iter().map(|v| v.0).collect();
                unknowns.extend(st.highest(e).iter().map(|v| v.0));
                unknowns.sort_unstable();
                unknowns.dedup();
                return Err(TooDeep {
                    equations,
                    unknowns,
                });
            }
            for &(j, o) in &coloured_vars {
                st.a[j] = o + 1;
            }
            let mut derivative = HashMap::new();
            for &x in &coloured_eqs {
                let (i, c) = st.nodes[x];
                st.nodes.push((i, c + 1));
                let new = st.nodes.len() - 1;
                derivative.insert(x, new);
                top[i] = new;
            }
            for &(j, o) in &coloured_vars {
                let owner = st.assign[&(j, o)];
                st.assign.insert((j, o + 1), derivative[&owner]);
            }
            e = derivative[&e];
        }
    }
    Ok(Orders {
        equations: top.iter().map(|&x| st.nodes[x].1).collect(),
        unknowns: st.a,
    })
}

/// Dummy derivatives for equations differentiated once: `h` holds, row by
/// row, the derivatives of the differentiated equations with respect to the
/// candidate derivatives (`h[r][c]`, c indexing `candidates`). Chooses one
/// candidate per row such that the chosen columns are nonsingular:
/// Gaussian elimination with complete pivoting, largest pivot first, ties
/// going to the columns `prefer` marks (unknowns that were algebraic: their
/// derivatives are dummies before any state's). A row that elimination
/// leaves numerically zero (a coefficient zero at the start point only)
/// takes a structurally possible column (`pattern`) by matching. None when
/// no selection exists.
pub(crate) fn select_dummies(
    h: &[Vec<f64>],
    pattern: &[Vec<bool>],
    prefer: &[bool],
) -> Option<Vec<usize>> {
    let rows = h.len();
    let cols = prefer.len();
    let mut m: Vec<Vec<f64>> = h.to_vec();
    let mut row_done = vec![false; rows];
    let mut col_used = vec![false; cols];
    let mut chosen = vec![usize::MAX; rows];
    let scale = h
        .iter()
        .flatten()
        .fold(0.0f64, |s, v| s.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    for _ in 0..rows {
        let mut best: Option<(usize, usize, f64)> = None;
        for (r, row) in m.iter().enumerate() {
            if row_done[r] {
                continue;
            }
            for c in (0..cols).filter(|&c| !col_used[c]) {
                let v = row[c].abs();
                let better = match best {
                    None => true,
                    Some((_, bc, bv)) => {
                        v > bv * (1.0 + 1e-12)
                            || (v >= bv * (1.0 - 1e-12) && prefer[c] && !prefer[bc])
                    }
                };
                if better {
                    best = Some((r, c, v));
                }
            }
        }
        let Some((r, c, v)) = best else { break };
        if v <= 1e-12 * scale {
            break;
        }
        row_done[r] = true;
        col_used[c] = true;
        chosen[r] = c;
        let pivot = m[r][c];
        let prow = m[r].clone();
        for (r2, row) in m.iter_mut().enumerate() {
            if row_done[r2] {
                continue;
            }
            let f = row[c] / pivot;
            if f != 0.0 {
                for (x, p) in row.iter_mut().zip(&prow) {
                    *x -= f * p;
                }
            }
        }
    }
    // rows left: structural matching on the columns elimination left free
    let adj: Vec<Vec<usize>> = (0..rows)
        .map(|r| {
            if row_done[r] {
                return Vec::new();
            }
            (0..cols)
                .filter(|&c| pattern[r][c] && !col_used[c])
                .collect()
        })
        .collect();
    let mut match_col = vec![usize::MAX; cols];
    let mut visited = Visited::new(cols);
    for r in (0..rows).filter(|&r| !row_done[r]) {
        if !augment(r, &adj, &mut match_col, &mut visited) {
            return None;
        }
    }
    for (c, &r) in match_col.iter().enumerate() {
        if r != usize::MAX {
            chosen[r] = c;
        }
    }
    Some(chosen)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An ideal velocity source on a mass: v − S = 0 (0), S − f(t) = 0 (1),
    /// m·v' − f_m = 0 (2), f_s + f_m = 0 (3); unknowns v, S, f_m, f_s.
    fn source_on_mass() -> Incidence {
        Incidence {
            eqs: vec![
                vec![(0, 0), (1, 0)],
                vec![(1, 0)],
                vec![(0, 1), (2, 0)],
                vec![(3, 0), (2, 0)],
            ],
            n_vars: 4,
        }
    }

    #[test]
    fn the_source_and_its_signal_are_differentiated_once() {
        let o = pantelides(&source_on_mass(), 1).unwrap();
        assert_eq!(o.equations, vec![1, 1, 0, 0]);
        assert_eq!(o.unknowns, vec![1, 1, 0, 0]);
    }

    #[test]
    fn an_index_one_system_is_left_alone() {
        // a damper instead of the mass: d·v − f_m = 0
        let mut inc = source_on_mass();
        inc.eqs[2] = vec![(0, 0), (2, 0)];
        let o = pantelides(&inc, 1).unwrap();
        assert_eq!(o.equations, vec![0; 4]);
        assert_eq!(o.unknowns, vec![0; 4]);
    }

    #[test]
    fn a_position_constraint_on_a_mass_is_index_three() {
        // x' − v = 0 (0), m·v' − f = 0 (1), x − g(t) = 0 (2); unknowns x, v, f
        let inc = Incidence {
            eqs: vec![vec![(0, 1), (1, 0)], vec![(1, 1), (2, 0)], vec![(0, 0)]],
            n_vars: 3,
        };
        let o = pantelides(&inc, 3).unwrap();
        assert_eq!(o.equations, vec![1, 0, 2]);
        assert_eq!(o.unknowns, vec![2, 1, 0]);
        let deep = pantelides(&inc, 1).unwrap_err();
        assert!(
            deep.equations.contains(&2) && deep.unknowns.contains(&0),
            "{deep:?}"
        );
    }

    #[test]
    fn dummies_are_chosen_where_the_block_is_nonsingular() {
        // rows: d/dt(v − S) = v' − S', d/dt(S − f) = S'; columns v', S'
        let h = vec![vec![1.0, -1.0], vec![0.0, 1.0]];
        let pat = vec![vec![true, true], vec![false, true]];
        let mut chosen = select_dummies(&h, &pat, &[false, true]).unwrap();
        chosen.sort_unstable();
        assert_eq!(chosen, vec![0, 1]);
        // a gear w2 − r·w1: the larger coefficient's derivative is the dummy
        let h = vec![vec![-3.0, 1.0]];
        let pat = vec![vec![true, true]];
        assert_eq!(select_dummies(&h, &pat, &[false, false]).unwrap(), vec![0]);
        // a coefficient zero at the start point: the structure decides
        let h = vec![vec![0.0, 0.0]];
        assert!(select_dummies(&h, &pat, &[false, false]).is_some());
        let none = vec![vec![false, false]];
        assert_eq!(select_dummies(&h, &none, &[false, false]), None);
    }
}
