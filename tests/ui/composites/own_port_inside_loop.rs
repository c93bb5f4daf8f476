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
        parameters { n: int 2 }
        components { tube[i in 0..n]: Tube { } }
        connections {
            for i in 0..1 { connect(A, tube[i].A); }
            for i in 1..n { connect(tube[i - 1].B, tube[i].A); }
            connect(B, tube[n - 1].B);
        }
    }
}

fn main() {}
