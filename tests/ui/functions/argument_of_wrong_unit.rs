use hydro_macros::{component, function};

include!("law.in");

component! {
    pub R {
        nodes { A: hydraulic, B: hydraulic }
        parameters { k: 1e-6 "m^3/s/Pa", x: 1.0 "m" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        // a length where the law wants a pressure
        equations { q == linear(x, k); }
    }
}

fn main() {}
