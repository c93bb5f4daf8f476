//! Spring-Loaded Accumulator (SimHydraulics/Accumulators).
//!
//! ```text
//! V_F = k_a·p                                p ≤ p_pr
//! V_F = V_pr + k·(p − p_pr)                  p_pr < p < p_max
//! V_F = V_pr + V_max + k_a·(p − p_max)       p ≥ p_max
//! k = V_max/(p_max − p_pr),   k_a = 1e-6·k,   V_pr = k_a·p_pr,   q = dV_F/dp·dp/dt
//! ```
//! Interpretations (errata): a small capacitance k_a outside the spring's
//! range keeps the inlet compliant; the initial fluid volume sets the
//! initial pressure by inverting the law (high priority). Both thresholds
//! are zero-crossing events (V_F continuous).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Spring-Loaded Accumulator: fluid stored against a preloaded spring.
    pub SpringLoadedAccumulator {
        nodes {
            /// Accumulator inlet.
            A: Hydraulic,
        }
        parameters {
            /// Accumulator capacity V_max.
            capacity: 0.008 "m^3",
            /// Preload pressure p_pr.
            p_preload: 1e6 "Pa",
            /// Accumulator maximum pressure p_max.
            p_max: 3e6 "Pa",
            /// Initial fluid volume.
            v_init: 0.0 "m^3",
        }
        checks {
            capacity > 0.0;
            p_preload > 0.0;
            p_max > p_preload;
            v_init >= 0.0 && v_init <= capacity;
        }
        variables {
            /// Flow rate into the accumulator.
            q: 0.0 "m^3/s",
            /// Inlet gauge pressure.
            p: if v_init <= 1e-6 * capacity / (p_max - p_preload) * p_preload {
                v_init / (1e-6 * capacity / (p_max - p_preload))
            } else {
                p_preload + (v_init - 1e-6 * capacity / (p_max - p_preload) * p_preload) / (capacity / (p_max - p_preload))
            } "Pa" high,
            /// Fluid volume.
            volume: 0.0 "m^3",
        }
        branches { q: A.q -> *; }
        intermediates {
            kk = capacity / (p_max - p_preload);
            ka = 1e-6 * kk;
            v_pr = ka * p_preload;
        }
        equations {
            p == A.p;
            volume == if p <= p_preload {
                ka * p
            } else if p < p_max {
                v_pr + kk * (p - p_preload)
            } else {
                v_pr + capacity + ka * (p - p_max)
            };
            q == if p <= p_preload { ka } else if p < p_max { kk } else { ka } * der(p);
        }
    }
}
