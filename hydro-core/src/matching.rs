//! Bipartite matching by augmenting paths (Kuhn's algorithm), shared by the
//! structural checks, index reduction, dummy-derivative selection and the
//! choice of states that carry high-priority start values.

/// Looks for an augmenting path from row `r`: `adj[r]` lists the columns row
/// `r` may take, `match_col[c]` is the row holding column `c` (or
/// `usize::MAX`), `seen` marks the columns visited in this search (all
/// false on entry). On success the matching grows by row `r`.
pub(crate) fn augment(
    r: usize,
    adj: &[Vec<usize>],
    match_col: &mut [usize],
    seen: &mut [bool],
) -> bool {
    for &c in &adj[r] {
        if seen[c] {
            continue;
        }
        seen[c] = true;
        if match_col[c] == usize::MAX || augment(match_col[c], adj, match_col, seen) {
            match_col[c] = r;
            return true;
        }
    }
    false
}
