use hydro_macros::component;

component! {
    pub T {
        nodes { A: hydraulic, B: hydraulic }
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
