//! 2-Way Directional Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! q = orifice law through a Variable Orifice A → B, opening h = x₀ + x
//! each orifice: the Variable Orifice law of the valve's parameterization
//! ```
//! A composite. One Variable Orifice from A to B, orientation +1 (errata); the valve is
//! open for positive S beyond the initial opening. The manual's "P" port in
//! the description is A.
//! The default flow table's positive exponents are read as lost minus signs
//! (errata: proposed, unverified; our choice). Orifices: `name.orifice`.

use super::spool_valve::spool_valve;
use crate::foundation::domains::Hydraulic;
use crate::foundation::hydraulic::elements::VariableOrifice;

spool_valve! {
    doc "2-Way Directional Valve: directional valve built of variable orifices.",
    name TwoWayDirectionalValve,
    nodes { "Inlet." A, "Outlet." B }
    orifices {
        "Initial opening." orifice: A -> B, orientation "Opens in positive direction", opening x0;
    }
}
