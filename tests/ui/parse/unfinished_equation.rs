use hydro_macros::component;

// the error points at the section's closing brace, not the whole invocation
component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == q *
        }
    }
}

fn main() {}
