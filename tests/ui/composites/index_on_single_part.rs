use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

include!("tube_part.in");

component! {
    pub Chain {
        nodes { A: Hydraulic, B: Hydraulic }
        components { first: Tube { } }
        connections {
            connect(A, first[0].A);
            connect(B, first.B);
        }
    }
}

fn main() {}
