//! 3-Way Directional Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! P → A: h = x_PA0 + x;   A → T: h = x_AT0 − x
//! each orifice: the Variable Orifice law of the valve's parameterization
//! ```
//! A composite. Two Variable Orifices (errata): P → A with orientation +1 and initial
//! opening x_PA0, A → T with orientation −1 and x_AT0; both with the valve's
//! parameterization.
//! The default flow table's positive exponents are read as lost minus signs
//! (errata: proposed, unverified; our choice). Orifices: `name.orifice_pa`, `name.orifice_at`.

use super::spool_valve::spool_valve;
use crate::foundation::domains::Hydraulic;
use crate::foundation::hydraulic::elements::VariableOrifice;

spool_valve! {
    doc "3-Way Directional Valve: directional valve built of variable orifices.",
    name ThreeWayDirectionalValve,
    nodes { "Pressure supply." P, "Return to tank." T, "Actuator port A." A }
    orifices {
        "Orifice P-A initial opening." orifice_pa: P -> A, orientation "Opens in positive direction", opening x0_pa;
        "Orifice A-T initial opening." orifice_at: A -> T, orientation "Opens in negative direction", opening x0_at;
    }
}
