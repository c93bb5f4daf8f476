//! Foundation/Physical Signals.

pub mod functions;
pub mod linear_operators;
pub mod lookup_tables;
pub mod nonlinear_operators;
