//! Each block's equations against the manual's, evaluated by hand: the test
//! builds a state that satisfies the manual's equations (computed here,
//! independently of the generated code) and checks that the block's
//! residuals vanish there, in each mode; and that a state violating them
//! does not.

use hydro::core::component::{Block, Eval};
use hydro::core::fluid::{FluidProps, mixture_bulk_modulus};
use hydro::prelude::*;

fn residual(b: &mut dyn Block, y: &[f64], yp: &[f64], modes: &[bool]) -> Vec<f64> {
    b.prepare().unwrap();
    let fluid = FluidProps::default();
    let e = Eval {
        t: 0.0,
        y,
        yp,
        modes,
        fluid: &fluid,
    };
    let mut r = vec![0.0; b.info().variables.len()];
    b.residual(&e, &mut r);
    r
}

fn assert_zero(r: &[f64], what: &str) {
    for (i, v) in r.iter().enumerate() {
        assert!(
            v.abs() < 1e-9 * (1.0 + v.abs()),
            "{what}: residual {i} = {v}"
        );
    }
}

#[test]
fn constant_volume_chamber_rise_rate_is_q_e_over_v() {
    // slots A.p, q, p, dd: rigid, by volume: dp/dt = q·E/V
    let (p, q) = (2e6, 1e-5);
    let (e, _) = mixture_bulk_modulus(8e8, 0.005, p, 1.4);
    let dpdt = q * e / 1e-4;
    let mut b = ConstantVolumeChamber::default();
    assert_zero(
        &residual(&mut b, &[p, q, p, 0.0], &[0.0, 0.0, dpdt, 0.0], &[]),
        "chamber",
    );
    let wrong = residual(&mut b, &[p, q, p, 0.0], &[0.0, 0.0, 2.0 * dpdt, 0.0], &[]);
    assert!(wrong[2].abs() > 1e-7);
}

#[test]
fn compliant_chamber_lags_its_diameter() {
    // τ·dΔd/dt + Δd = K_p·p;  q = V/E·dp/dt + π·d·L/2·(1 + p/E)·dΔd/dt
    let (p, dd, dpdt) = (1e6, 1e-7, 3e6);
    let (kp, tau, d0, l) = (1.2e-12, 0.01, 0.01, 1.0);
    let ddd = (kp * p - dd) / tau;
    let (e, _) = mixture_bulk_modulus(8e8, 0.005, p, 1.4);
    let d = d0 + dd;
    let v = std::f64::consts::PI * d * d / 4.0 * l;
    let q = v / e * dpdt + std::f64::consts::PI * d * l / 2.0 * (1.0 + p / e) * ddd;
    let mut b = ConstantVolumeChamber::default()
        .spec("By length and diameter")
        .wall("Compliant");
    assert_zero(
        &residual(&mut b, &[p, q, p, dd], &[0.0, 0.0, dpdt, ddd], &[]),
        "compliant chamber",
    );
}

#[test]
fn variable_volume_chamber_uses_the_moving_volume() {
    // slots A.p, P(x), q, p
    let (p, x, dpdt) = (5e5, 0.02, 1e6);
    let (e, _) = mixture_bulk_modulus(8e8, 0.005, p, 1.4);
    let q = (1e-4 + 5e-4 * x) / e * dpdt;
    let mut b = VariableVolumeChamber::default();
    assert_zero(
        &residual(&mut b, &[p, x, q, p], &[0.0, 0.0, 0.0, dpdt], &[true]),
        "growing",
    );
    let mut shrinking = VariableVolumeChamber::default().orientation("Decreases at positive");
    let q2 = (1e-4 - 5e-4 * x) / e * dpdt;
    assert_zero(
        &residual(
            &mut shrinking,
            &[p, x, q2, p],
            &[0.0, 0.0, 0.0, dpdt],
            &[true],
        ),
        "shrinking",
    );
    // below the 1e-6 m³ floor (mode off): the floor volume
    let q3 = 1e-6 / e * dpdt;
    assert_zero(
        &residual(
            &mut shrinking,
            &[p, 0.5, q3, p],
            &[0.0, 0.0, 0.0, dpdt],
            &[false],
        ),
        "floored",
    );
}

#[test]
fn converter_transmits_p_a_and_consumes_a_v() {
    // slots A.p, R.v, C.v, q, f
    let (p, vr, vc, area) = (3e6, 0.2, -0.05, 5e-4);
    let mut pos = TranslationalHydroMechanicalConverter::default();
    assert_zero(
        &residual(
            &mut pos,
            &[p, vr, vc, area * (vr - vc), area * p],
            &[0.0; 5],
            &[],
        ),
        "positive",
    );
    let mut neg =
        TranslationalHydroMechanicalConverter::default().orientation("Acts in negative direction");
    assert_zero(
        &residual(
            &mut neg,
            &[p, vr, vc, -area * (vr - vc), -area * p],
            &[0.0; 5],
            &[],
        ),
        "negative",
    );
}

#[test]
fn hard_stop_force_at_a_penetration_and_velocity() {
    // slots R.v, C.v, f, delta; modes [δ > g_p, δ < g_n]
    let (vr, vc) = (0.3, 0.1);
    let mut b = TranslationalHardStop::default();
    let up = 1e7 * (0.006 - 0.005) + 150.0 * (vr - vc);
    assert_zero(
        &residual(
            &mut b,
            &[vr, vc, up, 0.006],
            &[0.0, 0.0, 0.0, vr - vc],
            &[true, false],
        ),
        "upper",
    );
    let low = 1e7 * (-0.007 + 0.005) + 150.0 * (vr - vc);
    assert_zero(
        &residual(
            &mut b,
            &[vr, vc, low, -0.007],
            &[0.0, 0.0, 0.0, vr - vc],
            &[false, true],
        ),
        "lower",
    );
    assert_zero(
        &residual(
            &mut b,
            &[vr, vc, 0.0, 0.001],
            &[0.0, 0.0, 0.0, vr - vc],
            &[false, false],
        ),
        "free",
    );
}

#[test]
fn mechanical_elements_follow_their_laws() {
    // mass: slots M.v, f, v
    let mut m = Mass::default().mass(3.0);
    assert_zero(
        &residual(&mut m, &[2.0, 3.0 * 0.5, 2.0], &[0.0, 0.0, 0.5], &[]),
        "mass",
    );
    // spring: slots R.v, C.v, f, x
    let mut k = TranslationalSpring::default();
    assert_zero(
        &residual(
            &mut k,
            &[1.0, 0.25, 1000.0 * 0.01, 0.01],
            &[0.0, 0.0, 0.0, 0.75],
            &[],
        ),
        "spring",
    );
    // damper: slots R.v, C.v, f
    let mut d = TranslationalDamper::default();
    assert_zero(
        &residual(&mut d, &[1.0, 0.25, 100.0 * 0.75], &[0.0; 3], &[]),
        "damper",
    );
    // force source: slots R.v, C.v, S, f
    let mut fs = IdealForceSource::default();
    assert_zero(
        &residual(&mut fs, &[0.0, 0.0, 42.0, 42.0], &[0.0; 4], &[]),
        "force source",
    );
    // velocity source: slots R.v, C.v, S, f
    let mut vs = IdealTranslationalVelocitySource::default();
    assert_zero(
        &residual(&mut vs, &[1.5, 0.5, 1.0, 7.0], &[0.0; 4], &[]),
        "velocity source",
    );
    // motion sensor: slots R.v, C.v, f, P, V
    let mut ms = IdealTranslationalMotionSensor::default();
    assert_zero(
        &residual(
            &mut ms,
            &[1.5, 0.5, 0.0, 0.3, 1.0],
            &[0.0, 0.0, 0.0, 1.0, 0.0],
            &[],
        ),
        "motion sensor",
    );
    // force sensor: slots R.v, C.v, f, F
    let mut f = IdealForceSensor::default();
    assert_zero(
        &residual(&mut f, &[0.5, 0.5, 12.0, 12.0], &[0.0; 4], &[]),
        "force sensor",
    );
}

#[test]
fn hydraulic_sources_and_sensors_follow_their_laws() {
    // pressure source: slots P.p, T.p, S, q
    let mut ps = IdealHydraulicPressureSource::default();
    assert_zero(
        &residual(&mut ps, &[5e6, 1e5, 4.9e6, 1e-3], &[0.0; 4], &[]),
        "pressure source",
    );
    // flow source: slots T.p, P.p, S, q
    let mut fs = IdealHydraulicFlowRateSource::default();
    assert_zero(
        &residual(&mut fs, &[0.0, 3e6, 2e-4, 2e-4], &[0.0; 4], &[]),
        "flow source",
    );
    // pressure sensor: slots A.p, B.p, q, P
    let mut pse = IdealHydraulicPressureSensor::default();
    assert_zero(
        &residual(&mut pse, &[3e6, 1e6, 0.0, 2e6], &[0.0; 4], &[]),
        "pressure sensor",
    );
    // flow sensor: slots A.p, B.p, q, Q
    let mut fse = IdealHydraulicFlowRateSensor::default();
    assert_zero(
        &residual(&mut fse, &[2e6, 2e6, 1e-4, 1e-4], &[0.0; 4], &[]),
        "flow sensor",
    );
    // linear resistance: slots A.p, B.p, q
    let mut lr = LinearHydraulicResistance::default();
    assert_zero(
        &residual(&mut lr, &[2e6, 1e6, 1e6 / 1e10], &[0.0; 3], &[]),
        "linear resistance",
    );
}

#[test]
fn bad_parameters_name_block_and_parameter() {
    let cases: Vec<(Box<dyn Block>, &str)> = vec![
        (
            Box::new(TranslationalHardStop::default().upper(-0.01)),
            "upper",
        ),
        (Box::new(Mass::default().mass(0.0)), "mass"),
        (Box::new(TranslationalSpring::default().k(-1.0)), "k"),
        (Box::new(VariableVolumeChamber::default().n(2.5)), "n"),
        (
            Box::new(ConstantVolumeChamber::default().volume(-1.0)),
            "volume",
        ),
        (
            Box::new(PsLookupTable1d::default().x([1.0, 0.5, 2.0, 3.0, 4.0])),
            "x",
        ),
        (Box::new(PsLookupTable1d::default().y([1.0, 2.0])), "x"),
        (
            Box::new(VariableOrifice::default().area_leak(0.0)),
            "area_leak",
        ),
        (
            Box::new(LinearHydraulicResistance::default().resistance((1.0, "m"))),
            "resistance",
        ),
    ];
    for (mut b, param) in cases {
        let errors = b.prepare().expect_err(b.info().name);
        assert_eq!(errors[0].param, param, "{}: {:?}", b.info().name, errors);
    }
}
