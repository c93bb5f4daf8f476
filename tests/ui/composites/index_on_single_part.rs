use hydro_macros::component;

component! {
    pub Tube {
        nodes { A: hydraulic, B: hydraulic }
        parameters { r: 1e9 "Pa*s/m^3" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations { A.p - B.p == r * q; }
    }
}

component! {
    pub Chain {
        nodes { A: hydraulic, B: hydraulic }
        components { first: Tube { } }
        connections {
            connect(A, first[0].A);
            connect(B, first.B);
        }
    }
}

fn main() {}
