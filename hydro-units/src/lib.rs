//! The unit registry of hydro.
//!
//! A dependency-free library used twice: by the `component!` macro at
//! expansion time (to convert parameter defaults to SI and to check the
//! dimensions of every equation) and by the runtime (parameter setters,
//! signal converters, results output). Both see the same definitions.
//!
//! The registry follows the semantics of the manual's commands:
//! [`Registry::add_dimension`] (`pm_adddimension`), [`Registry::add_unit`]
//! (`pm_addunit`, a unit defined as `conversion * expression`) and
//! [`Registry::units`] (`pm_getunits`). The default registry holds the 53
//! units the manual lists, SI prefixes on the units where they are
//! unambiguous, and the affine temperatures `degC` and `degF`.
//!
//! Architecture decision: angle (`rad`) is a dimension of its own, so that a
//! registry listing shows it, but it is *compatible with dimensionless*: a
//! conversion or a dimension check ignores its exponent, as Modelica does
//! (`rpm` converts to `1/s`, a torque `N*m` equals `Pa*m^3/rad`).

mod parse;
mod registry;

pub use registry::{
    ANGLE, Dimension, MAX_DIMS, Registry, Unit, UnitError, UnitInfo, default_registry,
    edit_distance,
};

/// Converts `value`, given in unit expression `unit`, to SI with the default registry.
pub fn to_si(value: f64, unit: &str) -> Result<f64, UnitError> {
    Ok(default_registry().parse(unit)?.to_si(value))
}

/// Converts `value` from unit expression `from` to `to` with the default registry.
pub fn convert(value: f64, from: &str, to: &str) -> Result<f64, UnitError> {
    default_registry().convert(value, from, to)
}
