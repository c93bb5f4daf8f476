//! Physical Signals/Functions.

mod ps_add;
mod ps_divide;
mod ps_gain;
mod ps_product;
mod ps_subtract;

pub use ps_add::*;
pub use ps_divide::*;
pub use ps_gain::*;
pub use ps_product::*;
pub use ps_subtract::*;
