use hydro_macros::{component, partial};

include!("law.in");

component! {
    pub R extends Law {
        equations { A.p - B.p == r * q; }
    }
}

partial! {
    /// A partial holds members, not parts.
    Pair {
        nodes { A: hydraulic, B: hydraulic }
        components { one: R {} }
        connections { connect(A, one.A); connect(one.B, B); }
    }
}

fn main() {}
