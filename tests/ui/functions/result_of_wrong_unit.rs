use hydro_macros::{component, function};
use hydro::lib::foundation::domains::Hydraulic;

function! {
    /// Declared as a flow, computes a pressure.
    fn wrong(p: "Pa") -> "m^3/s" {
        2.0 * p
    }
}

component! {
    pub R {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { q == wrong(A.p - B.p); }
    }
}

fn main() {}
