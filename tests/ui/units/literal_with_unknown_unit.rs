use hydro_macros::component;

component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == 2.0 "barr";
        }
    }
}

fn main() {}
