//! Bipartite matching by augmenting paths (Kuhn's algorithm), shared by the
//! structural checks, index reduction, dummy-derivative selection and the
//! choice of states that carry high-priority start values.

/// The columns one search for an augmenting path has visited, cleared for
/// the next search in O(1): each search has its own number, and a column
/// is visited when it holds the current one (a fresh `vec![false; n]` for
/// each row made the structural checks of a 2000-segment line's 12,008
/// unknowns quadratic: 6e8 instructions of zeroing).
pub(crate) struct Visited {
    seen: Vec<u32>,
    search: u32,
}

impl Visited {
    /// Marks for `n` columns.
    pub(crate) fn new(n: usize) -> Self {
        Visited {
            seen: vec![0; n],
            search: 0,
        }
    }

    /// A new search: every column unvisited.
    fn begin(&mut self) {
        if self.search == u32::MAX {
            self.seen.iter_mut().for_each(|s| *s = 0);
            self.search = 0;
        }
        self.search += 1;
    }

    /// Marks column `c` visited; whether it was not yet.
    fn visit(&mut self, c: usize) -> bool {
        let fresh = self.seen[c] != self.search;
        self.seen[c] = self.search;
        fresh
    }
}

/// Looks for an augmenting path from row `r`: `adj[r]` lists the columns row
/// `r` may take, `match_col[c]` is the row holding column `c` (or
/// `usize::MAX`), `visited` has a mark per column. On success the matching
/// grows by row `r`.
pub(crate) fn augment(
    r: usize,
    adj: &[Vec<usize>],
    match_col: &mut [usize],
    visited: &mut Visited,
) -> bool {
    visited.begin();
    search(r, adj, match_col, visited)
}

/// [`augment`]'s depth-first search within one search's marks.
fn search(r: usize, adj: &[Vec<usize>], match_col: &mut [usize], visited: &mut Visited) -> bool {
    for &c in &adj[r] {
        if !visited.visit(c) {
            continue;
        }
        if match_col[c] == usize::MAX || search(match_col[c], adj, match_col, visited) {
            match_col[c] = r;
            return true;
        }
    }
    false
}
