use hydro_macros::component;

include!("tube_part.in");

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
