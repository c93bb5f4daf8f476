//! 4-Way Directional Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! P → A: h = x_PA0 + x;  P → B: h = x_PB0 − x;  A → T: h = x_AT0 − x;  B → T: h = x_BT0 + x
//! each orifice: the Variable Orifice law of the valve's parameterization
//! ```
//! A composite. Four Variable Orifices (errata): P → A (+1, x_PA0), P → B (−1, x_PB0),
//! A → T (−1, x_AT0), B → T (+1, x_BT0). The manual's default pressure table
//! lost one value; it is [−5e6, −2e6, 2e6, 5e6] Pa (errata).
//! The default flow table's positive exponents are read as lost minus signs
//! (errata: proposed, unverified; our choice). Orifices: `name.orifice_pa`, `name.orifice_pb`, `name.orifice_at`, `name.orifice_bt`.

use super::spool_valve::spool_valve;
use crate::foundation::domains::Hydraulic;
use crate::foundation::hydraulic::elements::VariableOrifice;

spool_valve! {
    doc "4-Way Directional Valve: directional valve built of variable orifices.",
    name FourWayDirectionalValve,
    nodes {
        "Pressure supply." P,
        "Return to tank." T,
        "Actuator port A." A,
        "Actuator port B." B,
    }
    orifices {
        "Orifice P-A initial opening." orifice_pa: P -> A, orientation "Opens in positive direction", opening x0_pa;
        "Orifice P-B initial opening." orifice_pb: P -> B, orientation "Opens in negative direction", opening x0_pb;
        "Orifice A-T initial opening." orifice_at: A -> T, orientation "Opens in negative direction", opening x0_at;
        "Orifice B-T initial opening." orifice_bt: B -> T, orientation "Opens in positive direction", opening x0_bt;
    }
}
