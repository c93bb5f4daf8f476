use hydro_macros::{component, function};
use hydro::lib::foundation::domains::Hydraulic;

function! {
    /// `mu` is no property of the loop fluid.
    fn viscous(q: "m^3/s") -> "Pa" {
        fluid { mu }
        mu * q
    }
}

component! {
    pub R {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { A.p - B.p == viscous(q); }
    }
}

fn main() {}
