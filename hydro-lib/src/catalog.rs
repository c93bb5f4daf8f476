//! The library as data: every block with its manual name, library path and
//! a constructor with the manual's defaults. `hydro blocks --json` prints it,
//! and the tests iterate over it.

use hydro_core::component::Block;

use crate::foundation::hydraulic::{elements::*, sensors::*, sources::*, utilities::*};
use crate::foundation::physical_signals::{
    functions::*, linear_operators::*, lookup_tables::*, nonlinear_operators::*,
};
use crate::simhydraulics::utilities::*;
use crate::utilities::*;

/// One block of the catalog.
pub struct Entry {
    /// The manual's block name.
    pub name: &'static str,
    /// The manual's library path.
    pub library: &'static str,
    /// A block with the manual's defaults.
    pub make: fn() -> Box<dyn Block>,
}

macro_rules! entries {
    ($($name:literal, $lib:literal, $ty:expr;)*) => {
        vec![$(Entry { name: $name, library: $lib, make: || Box::new($ty) }),*]
    };
}

/// Every block of the library, in the manual's order of libraries.
pub fn catalog() -> Vec<Entry> {
    entries![
        "Constant Volume Chamber", "Foundation/Hydraulic/Hydraulic Elements", ConstantVolumeChamber::default();
        "Fixed Orifice", "Foundation/Hydraulic/Hydraulic Elements", FixedOrifice::default();
        "Linear Hydraulic Resistance", "Foundation/Hydraulic/Hydraulic Elements", LinearHydraulicResistance::default();
        "Ideal Hydraulic Pressure Sensor", "Foundation/Hydraulic/Hydraulic Sensors", IdealHydraulicPressureSensor::default();
        "Ideal Hydraulic Pressure Source", "Foundation/Hydraulic/Hydraulic Sources", IdealHydraulicPressureSource::default();
        "Custom Hydraulic Fluid", "Foundation/Hydraulic/Hydraulic Utilities", CustomHydraulicFluid::default();
        "Hydraulic Reference", "Foundation/Hydraulic/Hydraulic Utilities", HydraulicReference;
        "PS Add", "Foundation/Physical Signals/Functions", PsAdd::default();
        "PS Divide", "Foundation/Physical Signals/Functions", PsDivide::default();
        "PS Gain", "Foundation/Physical Signals/Functions", PsGain::default();
        "PS Product", "Foundation/Physical Signals/Functions", PsProduct::default();
        "PS Subtract", "Foundation/Physical Signals/Functions", PsSubtract::default();
        "PS Integrator", "Foundation/Physical Signals/Linear Operators", PsIntegrator::default();
        "PS Lookup Table (1D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable1d::default();
        "PS Lookup Table (2D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable2d::default();
        "PS Dead Zone", "Foundation/Physical Signals/Nonlinear Operators", PsDeadZone::default();
        "PS Saturation", "Foundation/Physical Signals/Nonlinear Operators", PsSaturation::default();
        "Hydraulic Fluid", "SimHydraulics/Hydraulic Utilities", HydraulicFluid::default();
        "Solver Configuration", "Utilities", SolverConfiguration::default();
    ]
}
