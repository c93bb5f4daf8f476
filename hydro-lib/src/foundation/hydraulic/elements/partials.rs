//! Partial components the hydraulic elements and valves extend: what the
//! manual says once for a family of blocks (ports, flow variable, the
//! orifice law's coefficients and their constraints), said once here.
//! They are public: a block written outside the library may extend them
//! (with `Hydraulic` in scope where it does, since an inherited port's
//! domain is named where the extending block is written).

use hydro_macros::partial;

partial! {
    /// Two hydraulic ports, A (inlet) and B (outlet), and the flow rate q
    /// from A to B through the element, positive from A to B (the
    /// manual's positive direction for every two-port element).
    pub FlowPath {
        nodes {
            /// Inlet.
            A: Hydraulic,
            /// Outlet.
            B: Hydraulic,
        }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
    }
}

partial! {
    /// The sharp-edged orifice law's coefficients (Fixed Orifice page):
    /// the flow discharge coefficient and the critical Reynolds number of
    /// the laminar-turbulent transition, both positive.
    pub OrificeCoefficients {
        parameters {
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Critical Reynolds number.
            re_cr: 12.0,
        }
        checks {
            cd > 0.0;
            re_cr > 0.0;
        }
    }
}

partial! {
    /// The coefficients of an orifice whose opening a control member sets:
    /// those of the orifice law and the leakage area left when it is closed
    /// (positive, which keeps the law's Jacobian regular at zero opening).
    pub VariableOrificeCoefficients extends OrificeCoefficients {
        parameters {
            /// Leakage area.
            area_leak: 1e-12 "m^2",
        }
        checks {
            area_leak > 0.0;
        }
    }
}

partial! {
    /// The maximum passage area of a valve that a pressure opens (the
    /// check, relief and compensating valves), above its leakage area.
    pub MaximumPassage {
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
        }
        checks {
            area_max > area_leak;
        }
    }
}

partial! {
    /// The setting of a pressure-regulating valve: the pressure at which it
    /// starts to act and the range over which its passage goes from one end
    /// to the other.
    pub PressureSetting {
        parameters {
            /// Valve pressure setting.
            p_set: 50e5 "Pa",
            /// Valve regulation range.
            p_reg: 5e5 "Pa",
        }
        checks {
            p_reg > 0.0;
        }
    }
}
