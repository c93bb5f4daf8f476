//! Variable Orifice in all three parameterisations, against the manual's
//! equations (with the errata's saturation and floor) evaluated by hand.

mod common;

use hydro::prelude::*;

fn flow(orifice: VariableOrifice, x: f64, dp: f64) -> f64 {
    let mut c = Circuit::new();
    let s = c.add("x", Source::new(Signal::Constant(x)));
    let p = c.add("dp", Source::new(Signal::Constant(dp)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let o = c.add("orifice", orifice);
    let f = c.add("fluid", CustomHydraulicFluid::default());
    let g = c.add("g", HydraulicReference);
    c.connect_signal(p.Y, src.S);
    c.connect_signal(s.Y, o.S);
    c.connect(src.P, o.A);
    c.connect(o.B, g.A);
    c.connect(src.T, g.A);
    c.connect(f.A, o.A);
    let r = common::run(c, 1e-3);
    *r.get("orifice.q").unwrap().last().unwrap()
}

fn turbulent(area: f64, dp: f64) -> f64 {
    0.7 * area * (2.0 / 850.0 * dp.abs()).sqrt() * dp.signum()
}

/// Laminar branch of the orifice law (below p_cr).
fn laminar(area: f64, dp: f64) -> f64 {
    let dh = (4.0 * area / std::f64::consts::PI).sqrt();
    2.0 * 0.7f64.powi(2) / 12.0 * area * dh / (1.8e-5 * 850.0) * dp
}

#[test]
fn maximum_area_and_opening_is_linear_then_saturates() {
    let o = VariableOrifice::default;
    let half = flow(o(), 2.5e-4, 1e6);
    assert!(
        (half / turbulent(2.5e-5 + 1e-12, 1e6) - 1.0).abs() < 1e-9,
        "{half}"
    );
    let beyond = flow(o(), 2e-3, 1e6);
    assert!(
        (beyond / turbulent(5e-5 + 1e-12, 1e6) - 1.0).abs() < 1e-9,
        "saturated at h_max"
    );
    let closed = flow(o(), -1e-3, 1e6);
    // the leakage area's critical pressure (about 3e7 Pa) puts it in the laminar regime
    assert!(
        (closed / laminar(1e-12, 1e6) - 1.0).abs() < 1e-9,
        "leakage only: {closed}"
    );
    // orientation and initial opening: h = x0 - x
    let neg = flow(
        o().orientation("Opens in negative direction").x0(3e-4),
        0.5e-4,
        -2e6,
    );
    assert!((neg / turbulent(2.5e-5 + 1e-12, -2e6) - 1.0).abs() < 1e-9);
}

#[test]
fn area_table_is_interpolated_and_floored() {
    let o = || VariableOrifice::default().parameterization("By area vs. opening table");
    let at_node = flow(o(), 5e-3, 1e6);
    assert!((at_node / turbulent(1e-5, 1e6) - 1.0).abs() < 1e-9);
    let between = flow(o(), 10e-3, 1e6);
    assert!((between / turbulent(1.01e-5, 1e6) - 1.0).abs() < 1e-9);
}

#[test]
fn pressure_flow_characteristic_is_a_2d_lookup() {
    let o = || VariableOrifice::default().parameterization("By pressure-flow characteristic");
    assert!((flow(o(), 5e-3, 2e6) - 1e-3).abs() < 1e-12);
    // bilinear between (5e-3, 15e-3) × (2e6, 5e6)
    let q = flow(o(), 10e-3, 3.5e6);
    let want = 0.25 * (1e-3 + 2.4e-3 + 1.06e-3 + 2.47e-3);
    assert!((q - want).abs() < 1e-12, "{q} vs {want}");
}
