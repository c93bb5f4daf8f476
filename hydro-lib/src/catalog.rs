//! The library as data: every block with its manual name, library path and
//! a constructor with the manual's defaults. `hydro blocks --json` prints it,
//! and the tests iterate over it.

use hydro_core::component::{Block, ComponentInfo};
use hydro_core::network::Item;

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
    /// The block or composite with the manual's defaults, configured by
    /// parameter name and added from a box (model files); `None` for the
    /// Connection Port, which only declares a composite's port.
    pub item: Option<fn() -> Box<dyn Item>>,
}

macro_rules! entries {
    ($($kind:ident $name:literal, $lib:literal, $ty:ident;)*) => {
        vec![$(entries!(@ $kind $name, $lib, $ty)),*]
    };
    (@ block $name:literal, $lib:literal, $ty:ident) => {
        Entry { name: $name, library: $lib, info: Block::info(&$ty::default()), make: Some(|| Box::new($ty::default())), item: Some(|| Box::new($ty::default())) }
    };
    (@ composite $name:literal, $lib:literal, $ty:ident) => {
        Entry { name: $name, library: $lib, info: $ty::info(), make: None, item: Some(|| Box::new($ty::default())) }
    };
    (@ declaration $name:literal, $lib:literal, $ty:ident) => {
        Entry { name: $name, library: $lib, info: $ty::info(), make: None, item: None }
    };
}

/// Every block of the library, in the manual's order of libraries.
pub fn catalog() -> Vec<Entry> {
    entries![
        block "Annular Orifice", "Foundation/Hydraulic/Hydraulic Elements", AnnularOrifice;
        block "Constant Volume Chamber", "Foundation/Hydraulic/Hydraulic Elements", ConstantVolumeChamber;
        block "Fixed Orifice", "Foundation/Hydraulic/Hydraulic Elements", FixedOrifice;
        block "Fluid Inertia", "Foundation/Hydraulic/Hydraulic Elements", FluidInertia;
        block "Hydraulic Reference", "Foundation/Hydraulic/Hydraulic Elements", HydraulicReference;
        block "Linear Hydraulic Resistance", "Foundation/Hydraulic/Hydraulic Elements", LinearHydraulicResistance;
        block "Orifice with Variable Area Round Holes", "Foundation/Hydraulic/Hydraulic Elements", OrificeWithVariableAreaRoundHoles;
        block "Orifice with Variable Area Slot", "Foundation/Hydraulic/Hydraulic Elements", OrificeWithVariableAreaSlot;
        block "Pressure Compensator", "Foundation/Hydraulic/Hydraulic Elements", PressureCompensator;
        block "Resistive Tube", "Foundation/Hydraulic/Hydraulic Elements", ResistiveTube;
        block "Translational Hydro-Mechanical Converter", "Foundation/Hydraulic/Hydraulic Elements", TranslationalHydroMechanicalConverter;
        block "Variable Orifice", "Foundation/Hydraulic/Hydraulic Elements", VariableOrifice;
        block "Variable Volume Chamber", "Foundation/Hydraulic/Hydraulic Elements", VariableVolumeChamber;
        block "Ideal Hydraulic Flow Rate Sensor", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicFlowRateSensor;
        block "Ideal Hydraulic Flow Rate Source", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicFlowRateSource;
        block "Ideal Hydraulic Pressure Sensor", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicPressureSensor;
        block "Ideal Hydraulic Pressure Source", "Foundation/Hydraulic/Hydraulic Sensors and Sources", IdealHydraulicPressureSource;
        block "Custom Hydraulic Fluid", "Foundation/Hydraulic/Hydraulic Utilities", CustomHydraulicFluid;
        block "Ideal Angular Velocity Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealAngularVelocitySource;
        block "Ideal Force Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealForceSensor;
        block "Ideal Force Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealForceSource;
        block "Ideal Rotational Motion Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealRotationalMotionSensor;
        block "Ideal Torque Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTorqueSensor;
        block "Ideal Torque Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTorqueSource;
        block "Ideal Translational Motion Sensor", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTranslationalMotionSensor;
        block "Ideal Translational Velocity Source", "Foundation/Mechanical/Mechanical Sensors and Sources", IdealTranslationalVelocitySource;
        block "Gear Box", "Foundation/Mechanical/Mechanisms", GearBox;
        block "Lever", "Foundation/Mechanical/Mechanisms", Lever;
        block "Wheel and Axle", "Foundation/Mechanical/Mechanisms", WheelAndAxle;
        block "Inertia", "Foundation/Mechanical/Rotational Elements", Inertia;
        block "Mechanical Rotational Reference", "Foundation/Mechanical/Rotational Elements", MechanicalRotationalReference;
        block "Rotational Damper", "Foundation/Mechanical/Rotational Elements", RotationalDamper;
        block "Rotational Friction", "Foundation/Mechanical/Rotational Elements", RotationalFriction;
        block "Rotational Hard Stop", "Foundation/Mechanical/Rotational Elements", RotationalHardStop;
        block "Rotational Spring", "Foundation/Mechanical/Rotational Elements", RotationalSpring;
        block "Mass", "Foundation/Mechanical/Translational Elements", Mass;
        block "Mechanical Translational Reference", "Foundation/Mechanical/Translational Elements", MechanicalTranslationalReference;
        block "Translational Damper", "Foundation/Mechanical/Translational Elements", TranslationalDamper;
        block "Translational Friction", "Foundation/Mechanical/Translational Elements", TranslationalFriction;
        block "Translational Hard Stop", "Foundation/Mechanical/Translational Elements", TranslationalHardStop;
        block "Translational Spring", "Foundation/Mechanical/Translational Elements", TranslationalSpring;
        block "PS Add", "Foundation/Physical Signals/Functions", PsAdd;
        block "PS Divide", "Foundation/Physical Signals/Functions", PsDivide;
        block "PS Gain", "Foundation/Physical Signals/Functions", PsGain;
        block "PS Product", "Foundation/Physical Signals/Functions", PsProduct;
        block "PS Subtract", "Foundation/Physical Signals/Functions", PsSubtract;
        block "PS Integrator", "Foundation/Physical Signals/Linear Operators", PsIntegrator;
        block "PS Lookup Table (1D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable1d;
        block "PS Lookup Table (2D)", "Foundation/Physical Signals/Lookup Tables", PsLookupTable2d;
        block "PS Dead Zone", "Foundation/Physical Signals/Nonlinear Operators", PsDeadZone;
        block "PS Saturation", "Foundation/Physical Signals/Nonlinear Operators", PsSaturation;
        block "Gas-Charged Accumulator", "SimHydraulics/Accumulators", GasChargedAccumulator;
        block "Spring-Loaded Accumulator", "SimHydraulics/Accumulators", SpringLoadedAccumulator;
        block "Cylinder Friction", "SimHydraulics/Hydraulic Cylinders", CylinderFriction;
        composite "Double-Acting Hydraulic Cylinder", "SimHydraulics/Hydraulic Cylinders", DoubleActingHydraulicCylinder;
        composite "Single-Acting Hydraulic Cylinder", "SimHydraulics/Hydraulic Cylinders", SingleActingHydraulicCylinder;
        block "Hydraulic Fluid", "SimHydraulics/Hydraulic Utilities", HydraulicFluid;
        block "Reservoir", "SimHydraulics/Hydraulic Utilities", Reservoir;
        composite "Elbow", "SimHydraulics/Local Hydraulic Resistances", Elbow;
        composite "Gradual Area Change", "SimHydraulics/Local Hydraulic Resistances", GradualAreaChange;
        block "Local Resistance", "SimHydraulics/Local Hydraulic Resistances", LocalResistance;
        composite "Pipe Bend", "SimHydraulics/Local Hydraulic Resistances", PipeBend;
        composite "Sudden Area Change", "SimHydraulics/Local Hydraulic Resistances", SuddenAreaChange;
        composite "T-junction", "SimHydraulics/Local Hydraulic Resistances", TJunction;
        composite "Hydraulic Pipeline", "SimHydraulics/Pipelines", HydraulicPipeline;
        composite "Segmented Pipeline", "SimHydraulics/Pipelines", SegmentedPipeline;
        block "Fixed-Displacement Pump", "SimHydraulics/Pumps and Motors", FixedDisplacementPump;
        block "Hydraulic Motor", "SimHydraulics/Pumps and Motors", HydraulicMotor;
        block "Variable-Displacement Motor", "SimHydraulics/Pumps and Motors", VariableDisplacementMotor;
        block "Variable-Displacement Pressure-Compensated Pump", "SimHydraulics/Pumps and Motors", VariableDisplacementPressureCompensatedPump;
        block "Variable-Displacement Pump", "SimHydraulics/Pumps and Motors", VariableDisplacementPump;
        composite "2-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", TwoWayDirectionalValve;
        composite "3-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", ThreeWayDirectionalValve;
        composite "4-Way Directional Valve", "SimHydraulics/Valves/Directional Valves", FourWayDirectionalValve;
        block "Check Valve", "SimHydraulics/Valves/Directional Valves", CheckValve;
        block "Pilot-Operated Check Valve", "SimHydraulics/Valves/Directional Valves", PilotOperatedCheckValve;
        block "Shuttle Valve", "SimHydraulics/Valves/Directional Valves", ShuttleValve;
        block "Ball Valve", "SimHydraulics/Valves/Flow Control Valves", BallValve;
        block "Needle Valve", "SimHydraulics/Valves/Flow Control Valves", NeedleValve;
        block "Poppet Valve", "SimHydraulics/Valves/Flow Control Valves", PoppetValve;
        composite "Pressure-Compensated Flow Control Valve", "SimHydraulics/Valves/Flow Control Valves", PressureCompensatedFlowControlValve;
        composite "Pressure Reducing Valve", "SimHydraulics/Valves/Pressure Control Valves", PressureReducingValve;
        block "Pressure Relief Valve", "SimHydraulics/Valves/Pressure Control Valves", PressureReliefValve;
        block "2-Position Valve Actuator", "SimHydraulics/Valves/Valve Actuators", TwoPositionValveActuator;
        composite "3-Position Valve Actuator", "SimHydraulics/Valves/Valve Actuators", ThreePositionValveActuator;
        block "Proportional and Servo-Valve Actuator", "SimHydraulics/Valves/Valve Actuators", ProportionalAndServoValveActuator;
        declaration "Connection Port", "Utilities", ConnectionPort;
        block "PS-Simulink Converter", "Utilities", PsSimulinkConverter;
        block "Simulink-PS Converter", "Utilities", SimulinkPsConverter;
        block "Solver Configuration", "Utilities", SolverConfiguration;
    ]
}
