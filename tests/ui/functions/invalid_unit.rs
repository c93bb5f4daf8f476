use hydro_macros::function;

function! {
    /// `Pa^0.5`: the unit syntax has integer powers.
    fn root_law(p: "Pa", k: "m^3/s/Pa^0.5") -> "m^3/s" {
        k * sqrt(abs(p)) * sign(p)
    }
}

fn main() {}
