use hydro_macros::component;

component! {
    pub T {
        nodes { A: hydraulic, B: hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            // a pressure drop cannot equal a length
            A.p - B.p == (1.0, "mm");
        }
    }
}

fn main() {}
