//! Physical Signals/Functions.

mod ps_add;
mod ps_divide;
mod ps_gain;
mod ps_product;
mod ps_subtract;

pub use ps_add::{PsAdd, PsAddPorts};
pub use ps_divide::{PsDivide, PsDividePorts};
pub use ps_gain::{PsGain, PsGainPorts};
pub use ps_product::{PsProduct, PsProductPorts};
pub use ps_subtract::{PsSubtract, PsSubtractPorts};
