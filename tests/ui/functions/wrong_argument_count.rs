use hydro_macros::{component, function};

include!("law.in");

component! {
    pub R {
        nodes { A: hydraulic, B: hydraulic }
        parameters { k: 1e-6 "m^3/s/Pa" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { q == linear(A.p - B.p); }
    }
}

fn main() {}
