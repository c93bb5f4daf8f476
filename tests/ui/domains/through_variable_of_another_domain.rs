use hydro_macros::{component, domain};

domain! {
    /// The thermal domain.
    pub Thermal {
        across T: "K",
        through Q: "W",
    }
}

component! {
    /// A heat path that reaches its ports' flow by the hydraulic name.
    pub Wall {
        nodes { A: Thermal, B: Thermal }
        parameters { r: 0.5 "K/W" }
        variables { q: 0.0 "W" }
        branches { q: A.q -> B.Q; }
        equations { A.T - B.T == r * q; }
    }
}

fn main() {}
