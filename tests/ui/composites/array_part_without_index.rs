use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

include!("tube_part.in");

component! {
    pub Chain {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { n: int 2 }
        components { tube[i in 0..n]: Tube { } }
        connections {
            connect(A, tube.A);
            connect(B, tube[n - 1].B);
        }
    }
}

fn main() {}
