use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

include!("tube_part.in");

component! {
    pub Chain {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { n: int 2, scale: 1.5 }
        components { tube[i in 0..n]: Tube { } }
        connections {
            connect(A, tube[0].A);
            for i in 1..n { connect(tube[i - 1].B, tube[i * scale].A); }
            connect(B, tube[n - 1].B);
        }
    }
}

fn main() {}
