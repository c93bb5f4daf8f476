//! Local hydraulic resistances in circuits: q = √(2A²·p/(K·ρ)) for the loss
//! coefficient each block's formula gives, evaluated by hand.

mod common;

use hydro::prelude::*;

fn flow_through<A: hydro::core::network::Addable>(
    block: A,
    dp: f64,
    ports: impl Fn(
        &A::Ports,
    ) -> (
        hydro::core::component::Port<hydro::lib::foundation::domains::Hydraulic>,
        hydro::core::component::Port<hydro::lib::foundation::domains::Hydraulic>,
    ),
    flow: &str,
) -> f64 {
    let mut c = Circuit::new();
    let s = c.add("dp", Source::new(Signal::Constant(dp)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let b = c.add("r", block);
    let (a, bb) = ports(&b);
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, a);
    c.connect(bb, tank.A);
    c.connect(fluid.A, src.P);
    let r = common::run(c, 1e-3);
    *r.get(flow).unwrap().last().unwrap()
}

fn quadratic(area: f64, k: f64, dp: f64) -> f64 {
    (2.0 * area * area * dp.abs() / (k * 850.0)).sqrt() * dp.signum()
}

#[test]
fn local_resistance_uses_direct_and_reverse_coefficients() {
    let r = || LocalResistance::default().k_direct(2.0).k_reverse(3.0);
    assert!(
        (flow_through(r(), 1e5, |p| (p.A, p.B), "r.q") / quadratic(1e-4, 2.0, 1e5) - 1.0).abs()
            < 1e-9
    );
    assert!(
        (flow_through(r(), -1e5, |p| (p.A, p.B), "r.q") / quadratic(1e-4, 3.0, -1e5) - 1.0).abs()
            < 1e-9
    );
}

#[test]
fn sudden_and_gradual_area_changes_follow_their_formulas() {
    let a_s = std::f64::consts::PI * 0.01f64.powi(2) / 4.0;
    let ratio = 0.25f64; // (d_s/d_l)²
    let k_se = (1.0 - ratio).powi(2);
    let q = flow_through(
        SuddenAreaChange::default(),
        1e5,
        |p| (p.A, p.B),
        "r.resistance.q",
    );
    assert!(
        (q / quadratic(a_s, k_se, 1e5) - 1.0).abs() < 1e-9,
        "expansion"
    );
    let k_sc = 0.5 * (1.0 - ratio).powf(0.75);
    let q = flow_through(
        SuddenAreaChange::default(),
        -1e5,
        |p| (p.A, p.B),
        "r.resistance.q",
    );
    assert!(
        (q / quadratic(a_s, k_sc, -1e5) - 1.0).abs() < 1e-9,
        "contraction"
    );
    // gradual, 30° cone: K_GE = 2.6·sin(15°)·K_SE
    let k_ge = 2.6 * 15f64.to_radians().sin() * k_se;
    let q = flow_through(
        GradualAreaChange::default(),
        1e5,
        |p| (p.A, p.B),
        "r.resistance.q",
    );
    assert!(
        (q / quadratic(a_s, k_ge, 1e5) - 1.0).abs() < 1e-9,
        "gradual expansion"
    );
}

#[test]
fn elbow_has_the_crane_loss_coefficient() {
    // smooth 90° elbow of 10 mm: K = 30·0.029·0.978057 ≈ 0.8509
    let a = std::f64::consts::PI * 0.01f64.powi(2) / 4.0;
    let k = 30.0 * 0.029 * (90.0 * (0.0142 - 3.703e-5 * 90.0));
    let q = flow_through(Elbow::default(), 2e5, |p| (p.A, p.B), "r.resistance.q");
    assert!((q / quadratic(a, k, 2e5) - 1.0).abs() < 1e-9);
}

#[test]
fn pipe_bend_adds_the_arc_friction_in_series() {
    // the same flow passes the tube and the curvature loss; their drops add to the total
    let mut c = Circuit::new();
    let q = c.add("q", Source::new(Signal::Constant(2e-4)));
    let src = c.add("src", IdealHydraulicFlowRateSource::default());
    let bend = c.add("bend", PipeBend::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(q.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, bend.A);
    c.connect(bend.B, tank.A);
    c.connect(fluid.A, bend.A);
    let r = common::run(c, 1e-3);
    let last = |n: &str| *r.get(n).unwrap().last().unwrap();
    let a = std::f64::consts::PI * 0.01f64.powi(2) / 4.0;
    let k = 0.029 * 14.0 * (90.0 * (0.0142 - 3.703e-5 * 90.0));
    let curvature = k * 850.0 / (2.0 * a * a) * 2e-4 * 2e-4;
    let total = last("bend.A.p");
    let tube = total - last("bend.bend.A.p");
    assert!((last("bend.bend.A.p") - curvature).abs() < 1e-6 * curvature);
    assert!(tube > 0.0 && tube < total);
}
