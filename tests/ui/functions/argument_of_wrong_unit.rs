use hydro_macros::{component, function};
use hydro::lib::foundation::domains::Hydraulic;

include!("law.in");

component! {
    pub R {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { k: 1e-6 "m^3/s/Pa", x: 1.0 "m" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        // a length where the law wants a pressure
        equations { q == linear(x, k); }
    }
}

fn main() {}
