//! Single-Acting Hydraulic Cylinder (a composite) in a circuit: pressure
//! through a resistance pushes the rod against a spring; checked against
//! the static balance p·A = k·x and, above the stroke, against the cap's
//! contact (k·s + K_c·(x − s) = p·A).

use hydro::core::network::BuildError;
use hydro::prelude::*;

fn push(p: f64) -> (f64, f64) {
    let mut c = Circuit::new();
    let s = c.add(
        "p",
        Source::new(Signal::Step {
            time: 0.01,
            before: 0.0,
            after: p,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let r = c.add("line", LinearHydraulicResistance::default().resistance(1e9));
    let cyl = c.add("cyl", SingleActingHydraulicCylinder::default());
    let spring = c.add("spring", TranslationalSpring::default().k(1e4));
    let damper = c.add("damper", TranslationalDamper::default().d(2e3));
    let mass = c.add("load", Mass::default().mass(5.0));
    let frame = c.add("frame", MechanicalTranslationalReference);
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, r.A);
    c.connect(r.B, cyl.A);
    c.connect(fluid.A, cyl.A);
    c.connect(cyl.C, frame.R);
    c.connect(cyl.R, mass.M);
    c.connect(mass.M, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(mass.M, damper.R);
    c.connect(damper.C, frame.R);
    let res = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 8.0,
            rtol: 1e-7,
            atol: 1e-10,
            ..SimOptions::default()
        },
    )
    .unwrap();
    let last = |n: &str| *res.get(n).unwrap().last().unwrap();
    (last("spring.x"), last("cyl.sensor.P"))
}

#[test]
fn cylinder_balances_pressure_against_spring() {
    let (x, out) = push(1e5);
    let exact = 1e5 * 1e-3 / 1e4;
    assert!((x / exact - 1.0).abs() < 1e-4, "x {x} vs {exact}");
    assert!((out - x).abs() < 1e-9, "the output is the rod displacement");
}

#[test]
fn cylinder_stops_at_its_stroke() {
    let (x, _) = push(2e6);
    // k·s + K_c·(x − s) = p·A  →  x = s + (p·A − k·s)/K_c
    let exact = 0.1 + (2e6 * 1e-3 - 1e4 * 0.1) / 1e6;
    assert!((x - exact).abs() < 1e-5, "x {x} vs {exact}");
}

#[test]
fn cylinder_parameters_are_checked() {
    let mut c = Circuit::new();
    c.add("cyl", SingleActingHydraulicCylinder::default().x0(0.2));
    match c.build() {
        Err(BuildError::Parameters { block, errors }) => {
            assert_eq!(block, "cyl");
            assert_eq!(errors[0].param, "x0");
        }
        other => panic!("expected a parameter error, got {:?}", other.err()),
    }
}

#[test]
fn double_acting_cylinder_balances_both_chambers() {
    // A at 2e6 Pa, B at 1e6 Pa: net force p_A·A_A − p_B·A_B against a spring of 1e5 N/m
    let mut c = Circuit::new();
    let pa = c.add("pa", Source::new(Signal::Constant(2e6)));
    let pb = c.add("pb", Source::new(Signal::Constant(1e6)));
    let sa = c.add("sa", IdealHydraulicPressureSource::default());
    let sb = c.add("sb", IdealHydraulicPressureSource::default());
    let la = c.add("la", LinearHydraulicResistance::default().resistance(1e9));
    let lb = c.add("lb", LinearHydraulicResistance::default().resistance(1e9));
    let cyl = c.add("cyl", DoubleActingHydraulicCylinder::default().x0(0.05));
    let spring = c.add("spring", TranslationalSpring::default().k(1e5));
    let damper = c.add("damper", TranslationalDamper::default().d(5e3));
    let frame = c.add("frame", MechanicalTranslationalReference);
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(pa.Y, sa.S);
    c.connect_signal(pb.Y, sb.S);
    c.connect(sa.T, tank.A);
    c.connect(sb.T, tank.A);
    c.connect(sa.P, la.A);
    c.connect(sb.P, lb.A);
    c.connect(la.B, cyl.A);
    c.connect(lb.B, cyl.B);
    c.connect(fluid.A, cyl.A);
    c.connect(cyl.C, frame.R);
    c.connect(cyl.R, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(cyl.R, damper.R);
    c.connect(damper.C, frame.R);
    let r = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 5.0,
            rtol: 1e-7,
            atol: 1e-10,
            ..SimOptions::default()
        },
    )
    .unwrap();
    let x = *r.get("spring.x").unwrap().last().unwrap();
    let exact = (2e6 * 1e-3 - 1e6 * 5e-5) / 1e5;
    assert!((x / exact - 1.0).abs() < 1e-4, "x {x} vs {exact}");
    // the chambers see their supply pressures at rest
    assert!((r.get("cyl.chamber_a.p").unwrap().last().unwrap() - 2e6).abs() < 10.0);
}
