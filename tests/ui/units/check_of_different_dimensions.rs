use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { resistance: 1e10 "Pa*s/m^3", area: 1e-4 "m^2" }
        checks { resistance > area; }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == resistance * q;
        }
    }
}

fn main() {}
