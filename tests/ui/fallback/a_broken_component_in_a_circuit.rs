use hydro::prelude::*;
use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

// One mistake in the declaration (the sides of the equation differ in
// dimension): the circuit that uses the component, its setter and its
// ports, gives no error of its own.
component! {
    pub Broken {
        nodes { A: Hydraulic, B: Hydraulic }
        inputs { S }
        outputs { Y: "1" }
        parameters { r: 1e10 "Pa*s/m^3" }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == r;
            Y == S;
        }
    }
}

fn main() {
    let mut c = Circuit::new();
    let b = c.add("b", Broken::default().r(2e10));
    let t = c.add("tank", HydraulicReference::default());
    c.connect(b.A, t.A);
    c.connect(b.B, t.A);
    c.connect_signal(b.Y, b.S);
}
