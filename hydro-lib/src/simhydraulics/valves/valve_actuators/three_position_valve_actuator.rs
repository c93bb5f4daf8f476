//! 3-Position Valve Actuator (SimHydraulics/Valves/Valve Actuators).
//!
//! A composite, after the errata: two 2-Position Valve Actuators, one
//! driven by input A acting in the positive direction and one by input B
//! acting in the negative direction (same stroke, times and nominal
//! signal); their outputs are added into O. Both inputs active at once
//! give the sum (≈ 0 when both are fully energised): the manual's "one
//! signal at a time" is a usage rule. Initial position: "Neutral" (both
//! retracted, default), "Extended positive" (the A half extended, +x_s),
//! "Extended negative" (the B half extended, −x_s). Parts: `name.half_a`,
//! `name.half_b`, `name.sum`.

use hydro_macros::component;

use super::TwoPositionValveActuator;
use super::two_position_valve_actuator::ActuatorTiming;
use crate::foundation::physical_signals::functions::PsAdd;

component! {
    /// 3-Position Valve Actuator: push-pin driven to a neutral or either extended position.
    pub ThreePositionValveActuator extends ActuatorTiming {
        inputs {
            /// Control signal for the positive position.
            A,
            /// Control signal for the negative position.
            B,
        }
        parameters {
            /// Initial position.
            initial: "Neutral" in ["Extended positive", "Extended negative", "Neutral"],
        }
        components {
            half_a: TwoPositionValveActuator {
                initial: if initial == "Extended positive" { "Extended" } else { "Retracted" },
                orientation: "Acts in positive direction",
                ..ActuatorTiming,
            },
            half_b: TwoPositionValveActuator {
                initial: if initial == "Extended negative" { "Extended" } else { "Retracted" },
                orientation: "Acts in negative direction",
                ..ActuatorTiming,
            },
            sum: PsAdd {},
        }
        connections {
            connect(A, half_a.I);
            connect(B, half_b.I);
            connect(half_a.O, sum.I1);
            connect(half_b.O, sum.I2);
            connect(O, sum.O);
        }
    }
}
