use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            // a pressure drop cannot equal a length
            A.p - B.p == (1.0, "mm");
        }
    }
}

fn main() {}
