use hydro_macros::component;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { area: 1e-4 "m^2", spec: "X" in ["X", "Y"], xs: [0.0, 1.0] }
        fluid { rho }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            if q > 0.0 { A.p - B.p == q * 1e9; }
        }
        
    }
}

fn main() {}
