//! Templates shared by the translational and rotational elements, sensors
//! and sources: the two domains have the same laws with other variables
//! (v, f | w, t) and units, so each law is written once here and each block
//! file instantiates it with its manual name, units and defaults (as
//! Modelica's partial classes do). Sign conventions, per the manual: R → C
//! is the positive direction of two-port elements; a one-port inertia's
//! positive direction is from its port to the reference. Every argument
//! is named at the call (`breakaway: 25.0, coulomb: 20.0`), in the order
//! the template lists them. The two flanges of a two-port element, rod R
//! and case C, are the partials `TranslationalFlanges` and
//! `RotationalFlanges`, which the templates extend (`flanges:`).

use hydro_macros::partial;

partial! {
    /// The flanges of a translational two-port element: rod R and case C
    /// (R → C positive).
    pub(crate) TranslationalFlanges {
        nodes {
            /// Rod port.
            R: Translational,
            /// Case port.
            C: Translational,
        }
    }
}

partial! {
    /// The flanges of a rotational two-port element: rod R and case C
    /// (R → C positive).
    pub(crate) RotationalFlanges {
        nodes {
            /// Rod port.
            R: Rotational,
            /// Case port.
            C: Rotational,
        }
    }
}

/// `effort = k·x`, `dx/dt = across_R − across_C`, `x(0) = x0`; effort R → C.
macro_rules! spring {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, position_unit: $disp:literal, stiffness: $k:literal, stiffness_unit: $kunit:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                parameters {
                    /// Spring rate.
                    k: $k $kunit,
                    /// Initial deformation.
                    x0: 0.0 $disp,
                }
                checks { k > 0.0; }
                variables {
                    /// Force or torque from R to C.
                    $through: 0.0 $effort,
                    /// Deformation.
                    x: x0 $disp high,
                }
                branches { $through: R.$through -> C.$through; }
                equations {
                    der(x) == R.$across - C.$across;
                    $through == k * x;
                }
            }
        }
    };
}

/// `effort = d·(across_R − across_C)`; effort R → C.
macro_rules! damper {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, damping: $d:literal, damping_unit: $dunit:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                parameters {
                    /// Damping coefficient.
                    d: $d $dunit,
                }
                checks { d >= 0.0; }
                variables {
                    /// Force or torque from R to C.
                    $through: 0.0 $effort,
                }
                branches { $through: R.$through -> C.$through; }
                equations {
                    $through == d * (R.$across - C.$across);
                }
            }
        }
    };
}

/// Double-sided stop in the continuous penetration form (errata): effort
/// K·(δ − g) + D·(across_R − across_C) beyond a bound, 0 between, δ a state.
macro_rules! hard_stop {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, position_unit: $disp:literal, bound: $bound:literal, stiffness: $k:literal, stiffness_unit: $kunit:literal, damping: $d:literal, damping_unit: $dunit:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                parameters {
                    /// Upper bound g_p.
                    upper: $bound $disp,
                    /// Lower bound g_n.
                    lower: -$bound $disp,
                    /// Contact stiffness at upper bound.
                    k_upper: $k $kunit,
                    /// Contact stiffness at lower bound.
                    k_lower: $k $kunit,
                    /// Contact damping at upper bound.
                    d_upper: $d $dunit,
                    /// Contact damping at lower bound.
                    d_lower: $d $dunit,
                }
                checks {
                    upper > lower;
                    k_upper > 0.0;
                    k_lower > 0.0;
                    d_upper >= 0.0;
                    d_lower >= 0.0;
                }
                variables {
                    /// Contact force or torque from R to C.
                    $through: 0.0 $effort,
                    /// Relative displacement R − C from the initial position.
                    delta: 0.0 $disp high,
                }
                branches { $through: R.$through -> C.$through; }
                intermediates {
                    rel = R.$across - C.$across;
                }
                equations {
                    der(delta) == rel;
                    $through == if delta > upper {
                        k_upper * (delta - upper) + d_upper * rel
                    } else if delta < lower {
                        k_lower * (delta - lower) + d_lower * rel
                    } else {
                        0.0
                    };
                }
            }
        }
    };
}

/// `effort = m·d(across)/dt` at one port; the hidden initial velocity is honoured.
macro_rules! inertia {
    (doc: $doc:literal, name: $ty:ident, port: $port:ident, domain: $domain:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, speed_unit: $speed:literal, parameter: $param:ident, value: $m:literal, value_unit: $munit:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty {
                nodes {
                    /// The port.
                    $port: $domain,
                }
                parameters {
                    /// Mass or inertia.
                    $param: $m $munit,
                    /// Initial velocity (hidden in the manual's dialog).
                    v0: 0.0 $speed,
                }
                checks { $param > 0.0; }
                variables {
                    /// Inertia force or torque.
                    $through: 0.0 $effort,
                    /// Velocity.
                    $across: v0 $speed high,
                }
                branches { $through: $port.$through -> *; }
                equations {
                    $across == $port.$across;
                    $through == $param * der($across);
                }
            }
        }
    };
}

/// `across_R − across_C = S`; the effort through the source adapts (R → C).
macro_rules! velocity_source {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, speed_unit: $speed:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                inputs {
                    /// Relative velocity R − C.
                    S: $speed,
                }
                variables {
                    /// Force or torque through the source, from R to C.
                    $through: 0.0 $effort,
                }
                branches { $through: R.$through -> C.$through; }
                equations {
                    R.$across - C.$across == S;
                }
            }
        }
    };
}

/// Effort `S` acting from C to R, whatever the motion.
macro_rules! effort_source {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, through: $through:ident, effort_unit: $effort:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                inputs {
                    /// Force or torque from C to R.
                    S: $effort,
                }
                variables {
                    /// Force or torque through the source, from C to R.
                    $through: 0.0 $effort,
                }
                branches { $through: C.$through -> R.$through; }
                equations {
                    $through == S;
                }
            }
        }
    };
}

/// Relative velocity and position R − C as signals; draws no effort.
macro_rules! motion_sensor {
    (doc: $doc:literal, name: $ty:ident, domain: $domain:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, speed_output: $speed_out:ident, position_output: $pos_out:ident, speed_unit: $speed:literal, position_unit: $disp:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty {
                nodes {
                    /// Rod port (positive probe).
                    R: $domain,
                    /// Case port.
                    C: $domain,
                }
                outputs {
                    /// Relative velocity.
                    $speed_out: $speed,
                    /// Relative position (the state).
                    $pos_out: $disp,
                }
                parameters {
                    /// Initial position.
                    x0: 0.0 $disp,
                }
                variables {
                    /// Effort through the sensor (zero).
                    $through: 0.0 $effort,
                    /// Relative position.
                    $pos_out: x0 $disp high,
                }
                branches { $through: R.$through -> C.$through; }
                equations {
                    $through == 0.0;
                    $speed_out == R.$across - C.$across;
                    der($pos_out) == R.$across - C.$across;
                }
            }
        }
    };
}

/// The effort through the sensor (R → C) as a signal; no relative motion.
macro_rules! effort_sensor {
    (doc: $doc:literal, name: $ty:ident, domain: $domain:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, output: $out:ident) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty {
                nodes {
                    /// Rod port (positive probe).
                    R: $domain,
                    /// Case port.
                    C: $domain,
                }
                outputs {
                    /// Force or torque from R to C.
                    $out: $effort,
                }
                variables {
                    /// Effort through the sensor.
                    $through: 0.0 $effort,
                }
                branches { $through: R.$through -> C.$through; }
                equations {
                    R.$across == C.$across;
                    $out == $through;
                }
            }
        }
    };
}

/// Stribeck friction (errata): linear through zero below the threshold
/// velocity (the slope making it continuous there), Coulomb plus an
/// exponentially decaying breakaway excess plus viscous above; the switch
/// |v| = v_th is an event.
macro_rules! friction {
    (doc: $doc:literal, name: $ty:ident, flanges: $flanges:ident, across: $across:ident, through: $through:ident, effort_unit: $effort:literal, speed_unit: $speed:literal, breakaway: $brk:literal, coulomb: $coul:literal, viscous: $visc:literal, viscous_unit: $viscunit:literal, cv: $cv:literal, cv_unit: $cvunit:literal, v_th: $vth:literal) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty extends $flanges {
                parameters {
                    /// Breakaway friction.
                    breakaway: $brk $effort,
                    /// Coulomb friction.
                    coulomb: $coul $effort,
                    /// Viscous friction coefficient.
                    viscous: $visc $viscunit,
                    /// Transition approximation coefficient c_v.
                    cv: $cv $cvunit,
                    /// Linear region velocity threshold.
                    v_th: $vth $speed,
                }
                checks {
                    coulomb > 0.0 && coulomb <= breakaway;
                    viscous >= 0.0;
                    cv > 0.0;
                    v_th > 0.0;
                }
                variables {
                    /// Friction force or torque from R to C.
                    $through: 0.0 $effort,
                }
                branches { $through: R.$through -> C.$through; }
                intermediates {
                    rel = R.$across - C.$across;
                    at_threshold = viscous * v_th + coulomb + (breakaway - coulomb) * exp(-cv * v_th);
                }
                equations {
                    $through == if abs(rel) <= v_th {
                        rel * at_threshold / v_th
                    } else {
                        viscous * rel + sign(rel) * (coulomb + (breakaway - coulomb) * exp(-cv * abs(rel)))
                    };
                }
            }
        }
    };
}

pub(crate) use {
    damper, effort_sensor, effort_source, friction, hard_stop, inertia, motion_sensor, spring,
    velocity_source,
};
