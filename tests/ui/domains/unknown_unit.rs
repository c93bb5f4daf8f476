use hydro_macros::domain;

domain! {
    /// A domain whose across variable has a unit the registry does not know.
    pub Thermal {
        across T: "kelvins",
        through Q: "W",
    }
}

fn main() {}
