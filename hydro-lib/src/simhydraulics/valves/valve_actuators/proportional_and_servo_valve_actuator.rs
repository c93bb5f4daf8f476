//! Proportional and Servo-Valve Actuator (SimHydraulics/Valves/Valve Actuators).
//!
//! ```text
//! e = I − O,   u = sat(e, −S, S),   dx₁/dt = K·u,   τ·dO/dt = x₁ − O
//! ```
//! i.e. O(s) = K/(s·(τs + 1))·u(s) in a unity-feedback loop (errata: the
//! block diagram is lost). K is the integrator gain (1/s; 377 ≈ 2π·60), the
//! lag has unit static gain; the output speed is limited to K·S by the
//! saturation of the error. Both states start at 0. Ports unlabeled in the
//! manual: I, O. The saturation is continuous: its limits are `no_event`
//! conditions.

use hydro_macros::component;

component! {
    /// Proportional and Servo-Valve Actuator: spool position following a command.
    pub ProportionalAndServoValveActuator {
        inputs {
            /// Commanded position.
            I: "m",
        }
        outputs {
            /// Spool position (the state).
            O: "m",
        }
        parameters {
            /// Gain K.
            gain: 377.0 "1/s",
            /// Time constant τ.
            tau: 0.002 "s",
            /// Saturation S (of the error).
            saturation: 0.3 "m",
        }
        checks {
            gain > 0.0;
            tau > 0.0;
            saturation > 0.0;
        }
        variables {
            /// Integrator state x₁.
            x1: 0.0 "m" high,
            /// Output.
            O: 0.0 "m" high,
        }
        intermediates {
            e = I - O;
            u = if no_event(e > saturation) { saturation } else if no_event(e < -saturation) { -saturation } else { e };
        }
        equations {
            der(x1) == gain * u;
            tau * der(O) == x1 - O;
        }
    }
}
