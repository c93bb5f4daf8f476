//! The library as data: every block with its manual name, library path and
//! a constructor with the manual's defaults. `hydro blocks --json` prints it,
//! and the tests iterate over it.

use hydro_core::component::{Block, ComponentInfo};

use crate::foundation::hydraulic::{elements::*, sensors_and_sources::*, utilities::*};
use crate::foundation::mechanical::{
    mechanisms::*, rotational_elements::*, sensors_and_sources::*, translational_elements::*,
};
use crate::foundation::physical_signals::{
    functions::*, linear_operators::*, lookup_tables::*, nonlinear_operators::*,
};
use crate::simhydraulics::accumulators::*;
use crate::simhydraulics::hydraulic_cylinders::*;
use crate::simhydraulics::local_hydraulic_resistances::*;
use crate::simhydraulics::pipelines::*;
use crate::simhydraulics::pumps_and_motors::*;
use crate::simhydraulics::utilities::*;
use crate::simhydraulics::valves::{
    directional_valves::*, flow_control_valves::*, pressure_control_valves::*, valve_actuators::*,
};
use crate::utilities::*;

/// One block of the catalog.
pub struct Entry {
    /// The manual's block name.
    pub name: &'static str,
    /// The manual's library path.
    pub library: &'static str,
    /// Ports, parameters (SI defaults, units, options) and equations.
    pub info: &'static ComponentInfo,
    /// A block with the manual's defaults; `None` for a composite (added with `Circuit::add`).
    pub make: Option<fn() -> Box<dyn Block>>,
}

macro_rules! entries {
    ($($kind:ident $name:literal, $lib:literal, $ty:expr;)*) => {
        vec![$(entries!(@ $kind $name, $lib, $ty)),*]
    };
    (@ block $name:literal, $lib:literal, $ty:expr) => {
        Entry { name: $name, library: $lib, info: Block::info(&$ty), make: Some(|| Box::new($ty)) }
    };
    (@ composite $name:literal, $lib:literal, $info:expr) => {
        Entry { name: $name, library: $lib, info: $info, make: None }
    };
}

/// Every block of the library, in the manual's order of libraries.
pub fn catalog() -> Vec<Entry> {
    entries![
        block "Annular Orifice", "Foundation/Hydraulic/Hydraulic Elements", AnnularOrifice::default();
        block "Constant Volume Chamber", "Foundation/Hydraulic/Hydraulic Elements", ConstantVolumeChamber::default();
        block "Fixed Orifice", "Foundation/Hydraulic/Hydraulic Elements", FixedOrifice::default();
        block "Fluid Inertia", "Foundation/Hydraulic/Hydraulic Elements", FluidInertia::default();
        block "Hydraulic Reference", "Foundation/Hydraulic/Hydraulic Elements", HydraulicReference;
        block "Linear Hydraulic Resistance", "Foundation/Hydraulic/Hydraulic Elements", LinearHydraulicResistance::default();
        block "Orifice with Variable Area Round Holes", "Foundation/Hydraulic/Hydraulic Elements", OrificeWithVariableAreaRoundHoles::default();
        block "Orifice with Variable Area Slot", "Foundation/Hydraulic/Hydraulic Elements", OrificeWithVariableAreaSlot::default();
        block "Pressure Compensator", "Foundation/Hydraulic/Hydraulic Elements", PressureCompensator::default();
        block "Resistive Tube", "Foundation/Hydraulic/Hydraulic Elements", ResistiveTube::default();
        block "Translational Hydro-Mechanical Converter", "Foundation/Hydraulic/Hydraulic Elements", TranslationalHydroMechanicalConverter::default();
        block "Variable Orifice", "Foundation/Hydraulic/Hydraulic Elements", VariableOrifice::default();
        block "Variable Volume Chamber", "Foundation/Hydraulic/Hydraulic Elements", VariableVolumeChamber::default();
        block "Ideal Hydraulic Flow Rate Sensor", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicFlowRateSensor::default();
        block "Ideal Hydraulic Flow Rate Source", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicFlowRateSource::default();
        block "Ideal Hydraulic Pressure Sensor", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicPressureSensor::default();
        block "Ideal Hydraulic Pressure Source", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicPressureSource::default();
        block "Custom Hydraulic Fluid", "Foundation/Hydraulic/Hydraulic Utilities", CustomHydraulicFluid::default();
        block "Ideal Angular Velocity Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealAngularVelocitySource::default();
        block "Ideal Force Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealForceSensor::default();
        block "Ideal Force Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealForceSource::default();
        block "Ideal Rotational Motion Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealRotationalMotionSensor::default();
        block "Ideal Torque Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTorqueSensor::default();
        block "Ideal Torque Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTorqueSource::default();
        block "Ideal Translational Motion Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTranslationalMotionSensor::default();
        block "Ideal Translational Velocity Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTranslationalVelocitySource::default();
        block "Gear Box", "Foundation/Mechanical/Mechanisms", GearBox::default();
        block "Lever", "Foundation/Mechanical/Mechanisms", Lever::default();
        block "Wheel and Axle", "Foundation/Mechanical/Mechanisms", WheelAndAxle::default();
        block "Inertia", "Foundation/Mechanical/Rotational Elements", Inertia::default();
        block "Mechanical Rotational Reference", "Foundation/Mechanical/Rotational Elements", MechanicalRotationalReference;
        block "Rotational Damper", "Foundation/Mechanical/Rotational Elements", RotationalDamper::default();
        block "Rotational Friction", "Foundation/Mechanical/Rotational Elements", RotationalFriction::default();
        block "Rotational Hard Stop", "Foundation/Mechanical/Rotational Elements", RotationalHardStop::default();
        block "Rotational Spring", "Foundation/Mechanical/Rotational Elements", RotationalSpring::default();
        block "Mass", "Foundation/Mechanical/Translational Elements", Mass::default();
        block "Mechanical Translational Reference", "Foundation/Mechanical/Translational Elements", MechanicalTranslationalReference;
        block "Translational Damper", "Foundation/Mechanical/Translational Elements", TranslationalDamper::default();
        block "Translational Friction", "Foundation/Mechanical/Translational Elements", TranslationalFriction::default();
        block "Translational Hard Stop", "Foundation/Mechanical/Translational Elements", TranslationalHardStop::default();
        block "Translational Spring", "Foundation/Mechanical/Translational Elements", TranslationalSpring::default();
        block "PS Add", "Foundation/Physical Signals/Functions", PsAdd::default();
        block "PS Divide", "Foundation/Physical Signals/Functions", PsDivide::default();
        block "PS Gain", "Foundation/Physical Signals/Functions", PsGain::default();
        block "PS Product", "Foundation/Physical Signals/Functions", PsProduct::default();
        block "PS Subtract", "Foundation/Physical Signals/Functions", PsSubtract::default();
        block "PS Integrator", "Foundation/Physical Signals/Linear Operators", PsIntegrator::default();
        block "PS Lookup Table (1D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable1d::default();
        block "PS Lookup Table (2D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable2d::default();
        block "PS Dead Zone", "Foundation/Physical Signals/Nonlinear Operators", PsDeadZone::default();
        block "PS Saturation", "Foundation/Physical Signals/Nonlinear Operators", PsSaturation::default();
        block "Gas-Charged Accumulator", "SimHydraulics/Accumulators", GasChargedAccumulator::default();
        block "Spring-Loaded Accumulator", "SimHydraulics/Accumulators", SpringLoadedAccumulator::default();
        block "Cylinder Friction", "SimHydraulics/Hydraulic Cylinders", CylinderFriction::default();
        composite "Double-Acting Hydraulic Cylinder", "SimHydraulics/Hydraulic Cylinders", DoubleActingHydraulicCylinder::info();
        composite "Single-Acting Hydraulic Cylinder", "SimHydraulics/Hydraulic Cylinders", SingleActingHydraulicCylinder::info();
        block "Hydraulic Fluid", "SimHydraulics/Hydraulic Utilities", HydraulicFluid::default();
        block "Reservoir", "SimHydraulics/Hydraulic Utilities", Reservoir::default();
        composite "Elbow", "SimHydraulics/Local Hydraulic Resistances", Elbow::info();
        composite "Gradual Area Change", "SimHydraulics/Local Hydraulic Resistances", GradualAreaChange::info();
        block "Local Resistance", "SimHydraulics/Local Hydraulic Resistances", LocalResistance::default();
        composite "Pipe Bend", "SimHydraulics/Local Hydraulic Resistances", PipeBend::info();
        composite "Sudden Area Change", "SimHydraulics/Local Hydraulic Resistances", SuddenAreaChange::info();
        composite "T-junction", "SimHydraulics/Local Hydraulic Resistances", TJunction::info();
        composite "Hydraulic Pipeline", "SimHydraulics/Pipelines", HydraulicPipeline::info();
        composite "Segmented Pipeline", "SimHydraulics/Pipelines", SegmentedPipeline::info();
        block "Fixed-Displacement Pump", "SimHydraulics/Pumps and Motors", FixedDisplacementPump::default();
        block "Hydraulic Motor", "SimHydraulics/Pumps and Motors", HydraulicMotor::default();
        block "Variable-Displacement Motor", "SimHydraulics/Pumps and Motors", VariableDisplacementMotor::default();
        block "Variable-Displacement Pressure-Compensated Pump", "SimHydraulics/Pumps and Motors", VariableDisplacementPressureCompensatedPump::default();
        block "Variable-Displacement Pump", "SimHydraulics/Pumps and Motors", VariableDisplacementPump::default();
        composite "2-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", TwoWayDirectionalValve::info();
        composite "3-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", ThreeWayDirectionalValve::info();
        composite "4-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", FourWayDirectionalValve::info();
        block "Check Valve", "SimHydraulics/Valves/Directional Valves", CheckValve::default();
        block "Pilot-Operated Check Valve", "SimHydraulics/Valves/Directional Valves", PilotOperatedCheckValve::default();
        block "Shuttle Valve", "SimHydraulics/Valves/Directional Valves", ShuttleValve::default();
        block "Ball Valve", "SimHydraulics/Valves/Flow Control Valves", BallValve::default();
        block "Needle Valve", "SimHydraulics/Valves/Flow Control Valves", NeedleValve::default();
        block "Poppet Valve", "SimHydraulics/Valves/Flow Control Valves", PoppetValve::default();
        composite "Pressure-Compensated Flow Control Valve", "SimHydraulics/Valves/Flow Control Valves", PressureCompensatedFlowControlValve::info();
        composite "Pressure Reducing Valve", "SimHydraulics/Valves/Pressure Control Valves", PressureReducingValve::info();
        block "Pressure Relief Valve", "SimHydraulics/Valves/Pressure Control Valves", PressureReliefValve::default();
        block "2-Position Valve Actuator", "SimHydraulics/Valves/Valve Actuators", TwoPositionValveActuator::default();
        composite "3-Position Valve Actuator", "SimHydraulics/Valves/Valve Actuators", ThreePositionValveActuator::info();
        block "Proportional and Servo-Valve Actuator", "SimHydraulics/Valves/Valve Actuators", ProportionalAndServoValveActuator::default();
        composite "Connection Port", "Utilities", ConnectionPort::info();
        block "PS-Simulink Converter", "Utilities", PsSimulinkConverter::default();
        block "Simulink-PS Converter", "Utilities", SimulinkPsConverter::default();
        block "Solver Configuration", "Utilities", SolverConfiguration::default();
    ]
}
