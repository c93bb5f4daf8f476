//! Foundation/Electrical/Electrical Elements.

pub mod capacitor;
pub mod electrical_reference;
pub mod inductor;
pub mod resistor;

pub use capacitor::*;
pub use electrical_reference::*;
pub use inductor::*;
pub use resistor::*;
