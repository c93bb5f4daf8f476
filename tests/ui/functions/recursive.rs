use hydro_macros::function;

function! {
    /// Inlined, so it may not call itself.
    fn forever(x) {
        forever(x) + 1.0
    }
}

fn main() {}
