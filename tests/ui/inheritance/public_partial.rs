use hydro_macros::partial;

partial! {
    /// Visible outside its crate: not supported.
    pub Law {
        parameters { r: 1e10 "Pa*s/m^3" }
    }
}

fn main() {}
