use hydro_macros::{component, partial};
use hydro::lib::foundation::domains::Hydraulic;

include!("law.in");

component! {
    // a number cannot become an option
    pub R extends Law(r: "high" in ["high", "low"]) {
        equations { A.p - B.p == q; }
    }
}

fn main() {}
