use hydro_macros::component;

component! {
    // no partial `Missing` is declared
    pub R extends Missing {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { A.p - B.p == q; }
    }
}

fn main() {}
