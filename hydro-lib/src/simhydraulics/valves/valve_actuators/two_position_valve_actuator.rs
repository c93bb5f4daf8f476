//! 2-Position Valve Actuator (SimHydraulics/Valves/Valve Actuators).
//!
//! ```text
//! switch on when I rises to ≥ 0.5·U_nom, off when it falls below
//! x = x_from + (x_to − x_from)·f(u),   u = (t − t₀)/T
//! f(u) = 0 (u < ⅓),  ⅓·(3u − 1)² (u < ⅔),  ⅓ + ⅔·(3u − 2) (u < 1),  1 after
//! T = t_on·|x_s − x_from|/x_s (on) or t_off·|x_from|/x_s (off);   O = or·x
//! ```
//! The motion profile (the manual's figure is lost) follows the errata's
//! proposal (unverified; our choice): a dwell of a third of the switching
//! time, a third of constant acceleration, a third at the reached speed,
//! with continuous velocity; an interrupted transition starts from where the
//! pin is, its time scaled by the distance left ("proportionally
//! decreased"). The switch time, the start point, the target and the
//! duration are discrete variables set by the event action; the phase
//! boundaries are zero-crossing events in time. Initial position
//! "Retracted" (0, default) or "Extended" (x_s). The input is acted on from
//! the start: the event action runs at t0 for the side the input is on, so
//! an actuator started extended with no signal retracts over t_off (the
//! manual's 2-Position Valve Actuator demo).

use hydro_macros::{component, partial};

partial! {
    /// The push-pin's output, stroke and timing, which the 2- and
    /// 3-Position Valve Actuators share, with the manual's constraints.
    pub(crate) ActuatorTiming {
        outputs {
            /// Push-pin displacement.
            O: "m",
        }
        parameters {
            /// Push-pin stroke x_s.
            stroke: 0.01 "m",
            /// Switching-on time.
            t_on: 0.1 "s",
            /// Switching-off time.
            t_off: 0.1 "s",
            /// Nominal signal value U_nom.
            u_nom: 24.0,
        }
        checks {
            stroke > 0.0;
            t_on > 0.0;
            t_off > 0.0;
            u_nom > 0.0;
        }
    }
}

component! {
    /// 2-Position Valve Actuator: push-pin driven between two positions by a control signal.
    pub TwoPositionValveActuator extends ActuatorTiming {
        inputs {
            /// Control signal (e.g. a voltage, in the unit of U_nom).
            I,
        }
        parameters {
            /// Initial position.
            initial: "Retracted" in ["Extended", "Retracted"],
            /// Actuator orientation.
            orientation: "Acts in positive direction" in ["Acts in positive direction", "Acts in negative direction"],
        }
        discrete {
            /// Time the current transition started.
            t_start: -1e9 "s",
            /// Position the current transition started from.
            x_from: if initial == "Extended" { stroke } else { 0.0 } "m",
            /// Position the current transition goes to.
            x_to: if initial == "Extended" { stroke } else { 0.0 } "m",
            /// Duration of the current transition.
            duration: 1.0 "s",
        }
        intermediates {
            u = (time - t_start) / duration;
            f = if u < 1.0 / 3.0 {
                0.0
            } else if u < 2.0 / 3.0 {
                (3.0 * u - 1.0)^2 / 3.0
            } else if u < 1.0 {
                1.0 / 3.0 + 2.0 / 3.0 * (3.0 * u - 2.0)
            } else {
                1.0
            };
            x = x_from + (x_to - x_from) * f;
            or = if orientation == "Acts in positive direction" { 1.0 } else { -1.0 };
        }
        equations {
            O == or * x;
        }
        events {
            when I >= 0.5 * u_nom {
                x_from = x;
                x_to = stroke;
                t_start = time;
                duration = max(t_on * abs(stroke - x) / stroke, 1e-9 * t_on);
            } else {
                x_from = x;
                x_to = 0.0;
                t_start = time;
                duration = max(t_off * abs(x) / stroke, 1e-9 * t_off);
            }
        }
    }
}
