use hydro_macros::domain;

domain! {
    /// A domain whose through variable takes the across variable's name.
    pub Thermal {
        across T: "K",
        through T: "W",
    }
}

fn main() {}
