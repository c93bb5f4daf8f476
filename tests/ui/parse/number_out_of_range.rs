use hydro_macros::component;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { r: 1e400 "Pa*s/m^3" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == r * q * 1e309;
        }
    }
}

fn main() {}
