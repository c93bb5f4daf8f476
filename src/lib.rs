//! hydro: acausal simulation of hydraulic, mechanical and control circuits
//! (the SimHydraulics 1 block library, rebuilt as a compiler and a solver).
//!
//! This facade re-exports the crates: [`units`] (unit registry), [`core`]
//! (runtime: circuits, solver, results), [`lib`] (the blocks) and the
//! `component!`, `partial!` and `function!` macros. `use hydro::prelude::*;` brings what
//! a circuit needs.

pub use hydro_core as core;
pub use hydro_lib as lib;
pub use hydro_macros::{component, domain, function, partial};
pub use hydro_units as units;

pub mod model;
#[cfg(feature = "parquet")]
pub mod parquet;
pub mod reference;
pub mod sweep;

/// What a circuit program needs.
pub mod prelude {
    pub use hydro_core::network::{Circuit, SimOptions, simulate};
    pub use hydro_core::signal::{Signal, Source};
    pub use hydro_lib::foundation::domains::*;
    pub use hydro_lib::foundation::electrical::{elements::*, sources::*};
    pub use hydro_lib::foundation::hydraulic::elements::*;
    pub use hydro_lib::foundation::hydraulic::sensors_and_sources::*;
    pub use hydro_lib::foundation::hydraulic::utilities::*;
    pub use hydro_lib::foundation::mechanical::{
        mechanisms::*, rotational_elements::*, sensors_and_sources::*, translational_elements::*,
    };
    pub use hydro_lib::foundation::physical_signals::{
        functions::*, linear_operators::*, lookup_tables::*, nonlinear_operators::*,
    };
    pub use hydro_lib::simhydraulics::accumulators::*;
    pub use hydro_lib::simhydraulics::hydraulic_cylinders::*;
    pub use hydro_lib::simhydraulics::local_hydraulic_resistances::*;
    pub use hydro_lib::simhydraulics::pipelines::*;
    pub use hydro_lib::simhydraulics::pumps_and_motors::*;
    pub use hydro_lib::simhydraulics::utilities::*;
    pub use hydro_lib::simhydraulics::valves::{
        directional_valves::*, flow_control_valves::*, pressure_control_valves::*,
        valve_actuators::*,
    };
    pub use hydro_lib::utilities::*;
}

/// The README's code blocks, compiled and run as doctests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
