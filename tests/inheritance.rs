//! Inheritance in the DSL: partial components (`partial!`), components
//! that extend them (`extends`, with new defaults for inherited
//! parameters), partials that extend partials, several bases, and
//! composites passing a partial's parameters to their parts (`..Base`).
//! Checked against Ohm's law for linear resistances, q = Δp / r.

use hydro::core::component::Port;
use hydro::lib::foundation::domains::Hydraulic;
use hydro::lib::foundation::hydraulic::elements::partials::{FlowPath, OrificeCoefficients};
use hydro::lib::foundation::hydraulic::laws::orifice_flow;
use hydro::prelude::*;
use hydro::{component, partial};

partial! {
    /// Two hydraulic ports with one flow through, A to B, and the pressure drop.
    TwoPort {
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
        intermediates { p = A.p - B.p; }
    }
}

partial! {
    /// A linear law's coefficient, with the manual's kind of constraint.
    Law {
        parameters {
            /// Resistance.
            r: 1e10 "Pa*s/m^3",
        }
        checks { r > 0.0; }
    }
}

partial! {
    /// A linear resistance without its equation: both partials above.
    LinearTwoPort extends TwoPort, Law {}
}

component! {
    /// A linear resistance, p = r·q.
    pub Resistance extends LinearTwoPort {
        equations { p == r * q; }
    }
}

component! {
    /// The same law with a tenth of the resistance by default.
    pub LowResistance extends LinearTwoPort(
        /// Resistance, low.
        r: 1e9 "Pa*s/m^3",
    ) {
        equations { p == r * q; }
    }
}

component! {
    /// Two resistances in series, r and 2·r: the first takes the law's
    /// parameters as they are (`..Law`), the second overrides one.
    pub Series extends Law {
        nodes {
            /// Inlet.
            A: Hydraulic,
            /// Outlet.
            B: Hydraulic,
        }
        components {
            first: Resistance { ..Law },
            second: Resistance { r: 2.0 * r, ..Law },
        }
        connections {
            connect(A, first.A);
            connect(first.B, second.A);
            connect(second.B, B);
        }
    }
}

component! {
    /// A fixed orifice written outside the library, from the library's
    /// public partials and its orifice law.
    pub UserOrifice extends FlowPath, OrificeCoefficients(cd: 0.6) {
        parameters {
            /// Orifice area.
            area: 1e-5 "m^2",
        }
        equations { q == orifice_flow(area, A.p - B.p, cd, re_cr); }
    }
}

/// The steady flow through a two-port between a 1 bar source and tank:
/// `add` puts the block in the circuit and gives its ports and the name
/// of its flow variable.
fn flow(add: impl FnOnce(&mut Circuit) -> (Port<Hydraulic>, Port<Hydraulic>, String)) -> f64 {
    let mut c = Circuit::new();
    let s = c.add("s", Source::new(Signal::Constant(1e5)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    let (a, b, q) = add(&mut c);
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, a);
    c.connect(b, tank.A);
    c.connect(fluid.A, tank.A);
    let opts = SimOptions {
        t1: 0.1,
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    *r.get(&q).unwrap().last().unwrap()
}

#[test]
fn a_component_inherits_ports_variables_branches_intermediates_and_parameters() {
    let q = flow(|c| {
        let b = c.add("r", Resistance::default());
        (b.A, b.B, "r.q".into())
    });
    assert!((q - 1e5 / 1e10).abs() < 1e-12 * 1e-5, "{q}");
    let q = flow(|c| {
        let b = c.add("r", Resistance::default().r((2e10, "Pa*s/m^3")));
        (b.A, b.B, "r.q".into())
    });
    assert!((q - 1e5 / 2e10).abs() < 1e-12 * 1e-5, "{q}");
}

#[test]
fn another_crate_extends_the_librarys_partials_and_calls_its_laws() {
    // turbulent at 1 bar: q = C_D A sqrt(2/rho |p|), rho = 850 kg/m^3
    let q = flow(|c| {
        let b = c.add("o", UserOrifice::default());
        (b.A, b.B, "o.q".into())
    });
    let exact = 0.6 * 1e-5 * (2.0 / 850.0 * 1e5_f64).sqrt();
    assert!((q - exact).abs() < 1e-9 * exact, "{q} against {exact}");
    // the library's own Fixed Orifice, written from the same members, agrees
    let lib = flow(|c| {
        let b = c.add("o", FixedOrifice::default().area((1e-5, "m^2")).cd(0.6));
        (b.A, b.B, "o.q".into())
    });
    assert!((q - lib).abs() < 1e-12 * exact, "{q} against {lib}");
}

#[test]
fn a_modifier_gives_an_inherited_parameter_a_new_default() {
    let q = flow(|c| {
        let b = c.add("r", LowResistance::default());
        (b.A, b.B, "r.q".into())
    });
    assert!((q - 1e5 / 1e9).abs() < 1e-12 * 1e-4, "{q}");
    let names: Vec<&str> = LowResistance::PARAM_DIMS.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["r"]);
}

#[test]
fn a_composite_passes_a_partials_parameters_to_its_parts() {
    // r + 2·r in series
    let q = flow(|c| {
        let b = c.add("line", Series::default().r((1e9, "Pa*s/m^3")));
        (b.A, b.B, "line.first.q".into())
    });
    assert!((q - 1e5 / 3e9).abs() < 1e-9 * 1e5 / 3e9, "{q}");
}

#[test]
fn inherited_checks_apply() {
    let mut c = Circuit::new();
    let b = c.add("r", Resistance::default().r(-1.0));
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect(b.A, tank.A);
    c.connect(b.B, tank.A);
    c.connect(fluid.A, tank.A);
    let e = c.build().err().unwrap().to_string();
    assert!(e.contains("r > 0"), "{e}");
}

partial! {
    /// A dimensionless factor.
    Factor {
        parameters {
            /// Factor.
            k: 1.0,
        }
    }
}

component! {
    /// A resistance k·r: the bases' parameters in the order `extends` names them.
    pub Scaled extends TwoPort, Factor, Law {
        equations { p == k * r * q; }
    }
}

#[test]
fn parameters_follow_the_order_of_the_extends_list() {
    let names: Vec<&str> = Scaled::PARAM_DIMS.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["k", "r"]);
    let q = flow(|c| {
        let b = c.add("r", Scaled::default().k(4.0));
        (b.A, b.B, "r.q".into())
    });
    assert!((q - 1e5 / 4e10).abs() < 1e-12 * 1e-5, "{q}");
}
