use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

include!("tube_part.in");

component! {
    pub Line {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { length: 5.0 "m", resistance: 1e10 "Pa*s/m^3" }
        // a length where the tube wants a resistance; the second part's
        // resistance per length times a length is right
        components {
            wrong: Tube { r: length },
            right: Tube { r: resistance / length * (2.0, "m") }
        }
        connections {
            connect(A, wrong.A);
            connect(wrong.B, right.A);
            connect(right.B, B);
        }
    }
}

fn main() {}
