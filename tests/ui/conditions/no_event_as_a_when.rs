use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

component! {
    pub T {
        nodes { A: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        discrete { n: 0.0 "1" }
        branches { q: A.q -> *; }
        equations {
            q == if no_event(A.p > 1e5, A.p < 2e5) { 0.0 } else { 0.0 };
        }
        events {
            when no_event(A.p > 1e5) { n = n + 1.0; }
        }
    }
}

fn main() {}
