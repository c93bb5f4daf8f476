use hydro_macros::component;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { area: 1e-4 "m^2", spec: "X" in ["X", "Y"], xs: [0.0, 1.0] }
        fluid { rho }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == if q > 0.0 { rho * q * q / area^2 };
        }
        
    }
}

fn main() {}
