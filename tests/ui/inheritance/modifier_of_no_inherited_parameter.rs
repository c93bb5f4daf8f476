use hydro_macros::{component, partial};
use hydro::lib::foundation::domains::Hydraulic;

include!("law.in");

component! {
    // `area` is no parameter of Law
    pub R extends Law(area: 1e-4 "m^2") {
        equations { A.p - B.p == r * q; }
    }
}

fn main() {}
