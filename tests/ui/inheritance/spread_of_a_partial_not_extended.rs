use hydro_macros::{component, partial};
use hydro::lib::foundation::domains::Hydraulic;

include!("law.in");

component! {
    pub R extends Law {
        equations { A.p - B.p == r * q; }
    }
}

partial! {
    /// Parameters only.
    Coefficient {
        parameters { r: 1e10 "Pa*s/m^3" }
    }
}

component! {
    // `..Law` names a partial this composite does not extend
    pub Pair extends Coefficient {
        nodes { A: Hydraulic, B: Hydraulic }
        components { one: R { ..Law } }
        connections { connect(A, one.A); connect(one.B, B); }
    }
}

fn main() {}
