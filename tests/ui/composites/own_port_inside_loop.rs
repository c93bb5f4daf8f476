use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

include!("tube_part.in");

component! {
    pub Chain {
        nodes { A: Hydraulic, B: Hydraulic }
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
