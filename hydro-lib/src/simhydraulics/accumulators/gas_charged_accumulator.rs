//! Gas-Charged Accumulator (SimHydraulics/Accumulators).
//!
//! ```text
//! V_F = k_s·(p + p_a)                                     p ≤ p_pr
//! V_F = V_pr + V_A·(1 − ((p_pr + p_a)/(p + p_a))^(1/k))   p > p_pr
//! q = dV_F/dt = dV_F/dp·dp/dt,   V_pr = k_s·(p_pr + p_a),   k_s = 1e-13 m³/Pa
//! ```
//! Interpretations (errata): absolute pressures in the gas law and a tiny
//! capacitance k_s below the preload so the inlet never loses compliance;
//! the initial volume sets the initial pressure by inverting the law, as a
//! high-priority start value (the default 0 gives −p_a, absolute vacuum at
//! the inlet, as in the source; the errata's alternative of a free start is
//! not adopted). The preload threshold is a zero-crossing event.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Gas-Charged Accumulator: fluid stored against a gas precharge.
    pub GasChargedAccumulator {
        nodes {
            /// Accumulator inlet.
            A: Hydraulic,
        }
        parameters {
            /// Accumulator capacity V_A.
            capacity: 0.008 "m^3",
            /// Preload pressure p_pr.
            p_preload: 1e6 "Pa",
            /// Specific heat ratio k.
            k: 1.4,
            /// Initial volume of fluid.
            v_init: 0.0 "m^3",
            /// Capacitance below the preload (internal in the manual: 1e-13 m³/Pa).
            ks: 1e-13 "m^3/Pa",
        }
        checks {
            capacity > 0.0;
            p_preload > 0.0;
            k >= 1.0 && k < 2.0;
            ks > 0.0;
            v_init >= 0.0 && v_init < capacity;
        }
        variables {
            /// Flow rate into the accumulator.
            q: 0.0 "m^3/s",
            /// Inlet gauge pressure.
            p: if v_init <= ks * (p_preload + P_ATM) {
                v_init / ks - P_ATM
            } else {
                (p_preload + P_ATM) * (1.0 - (v_init - ks * (p_preload + P_ATM)) / capacity)^(-k) - P_ATM
            } "Pa" high,
            /// Fluid volume.
            volume: 0.0 "m^3",
        }
        branches { q: A.q -> *; }
        intermediates {
            v_pr = ks * (p_preload + P_ATM);
            ratio = (p_preload + P_ATM) / (p + P_ATM);
        }
        equations {
            p == A.p;
            volume == if p <= p_preload { ks * (p + P_ATM) } else { v_pr + capacity * (1.0 - ratio^(1.0 / k)) };
            q == if p <= p_preload { ks } else { capacity / k * ratio^(1.0 / k) / (p + P_ATM) } * der(p);
        }
    }
}
