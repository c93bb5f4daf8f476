//! Numbers with units inside equations, intermediates and checks, in the
//! three written forms: `(1.0, "s")`, `{1.0, "s"}` and `1.0 "s"`.

use hydro::component;
use hydro::prelude::*;

component! {
    /// A pressure source whose level rises as 2 bar per second, from 1 bar
    /// at t = 0 (0.5 s earlier it was zero), in series with a resistance:
    /// every constant carries its unit.
    pub Ramped {
        nodes { A: Hydraulic, B: Hydraulic }
        parameters {
            /// Linear resistance.
            r: 1e10 "Pa*s/m^3",
        }
        checks { r > (1e6, "Pa*s/m^3"); }
        variables {
            /// Flow A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        intermediates {
            dp = (time + {0.5, "s"}) * 2 "bar/s";
        }
        equations {
            A.p - B.p == dp - r * q + (0.0, "Pa");
        }
    }
}

#[test]
fn literal_units_convert_to_si_and_are_dimension_checked() {
    let mut c = Circuit::new();
    let block = c.add("ramp", Ramped::default());
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    let ground = c.add("ground", HydraulicReference);
    c.connect(block.A, ground.A);
    c.connect(block.B, ground.A);
    c.connect(fluid.A, block.A);
    let opts = SimOptions {
        t1: 1.5,
        output_step: Some(0.25),
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    // both ends grounded: q = dp / r = 2e5 Pa/s · (t + 0.5 s) / 1e10
    let q = r.get("ramp.q").unwrap();
    for (t, q) in r.time.iter().zip(&q) {
        let expected = 2e5 * (t + 0.5) / 1e10;
        assert!(
            (q - expected).abs() < 1e-9 * expected,
            "t = {t}: {q} vs {expected}"
        );
    }
    // the check's bound is in the parameter's unit
    let mut c = Circuit::new();
    let block = c.add("ramp", Ramped::default().r(1e5));
    let ground = c.add("ground", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect(block.A, ground.A);
    c.connect(block.B, ground.A);
    c.connect(fluid.A, block.A);
    let e = c.build().err().unwrap().to_string();
    assert!(e.contains("r > (1e6, \"Pa*s/m^3\")"), "{e}");
}
