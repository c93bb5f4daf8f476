use hydro_macros::{component, partial};
use hydro::lib::foundation::domains::Hydraulic;

include!("law.in");

component! {
    // `r` is inherited; a new default is a modifier, not a second declaration
    pub R extends Law {
        parameters { r: 1e9 "Pa*s/m^3" }
        equations { A.p - B.p == r * q; }
    }
}

fn main() {}
