use hydro_macros::component;
use hydro::lib::foundation::domains::Hydraulic;

// every option becomes a variant of the parameter's enum: two options
// that differ only in punctuation or case would be one variant
component! {
    pub T {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters { r: 1e9 "Pa*s/m^3", shape: "Non-circular" in ["Circular", "Non-circular", "Non circular"] }
        variables { q: 0.0 "m^3/s" }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == r * q;
        }
    }
}

fn main() {}
