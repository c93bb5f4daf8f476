use hydro_macros::{component, function};
use hydro::lib::foundation::domains::Hydraulic;

function! {
    /// `k` is the caller's parameter: a function sees only its arguments.
    fn law(p: "Pa") -> "m^3/s" {
        k * p
    }
}

component! {
    pub R {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { k: 1e-10 "m^3/s/Pa" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { q == law(A.p - B.p); }
    }
}

fn main() {}
