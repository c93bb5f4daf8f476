use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { area: 1e-4 "m^2", spec: "X" in ["X", "Y"], xs: [0.0, 1.0] }
        fluid { rho }
        variables { q: 0.0 "m^3/s", f: 0.0 "N" }
        branches { q: A.q -> B.q; f: A.q -> *; }
        equations {
            A.p - B.p == rho * q * q / area^2; f == 0.0;
        }
        
    }
}

fn main() {}
