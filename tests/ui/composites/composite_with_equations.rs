use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

component! {
    pub Part {
        nodes { A: Hydraulic }
        inputs { S: "Pa" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> *; }
        equations { A.p == S; }
    }
}

component! {
    pub Whole {
        nodes { A: Hydraulic, B: Hydraulic }
        inputs { U: "Pa" }
        parameters { gain: 2.0 }
        components {
            first: Part { },
            second: Part { },
        }
        connections {
            connect(A, first.A); connect(B, second.A); connect(U, first.S);
        }
        variables { x: 0.0 "m" } equations { x == 0.0; }
    }
}

fn main() {}
