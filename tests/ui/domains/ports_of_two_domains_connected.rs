use hydro::prelude::*;
use hydro_macros::{component, domain};

domain! {
    /// The thermal domain.
    pub Thermal {
        across T: "K",
        through Q: "W",
    }
}

component! {
    /// A heat path.
    pub Wall {
        nodes { A: Thermal, B: Thermal }
        parameters { r: 0.5 "K/W" }
        variables { q: 0.0 "W" }
        branches { q: A.Q -> B.Q; }
        equations { A.T - B.T == r * q; }
    }
}

fn main() {
    let mut c = Circuit::new();
    let wall = c.add("wall", Wall::default());
    let tube = c.add("tube", LinearHydraulicResistance::default());
    c.connect(wall.A, tube.A);
}
