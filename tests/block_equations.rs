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
        discrete: &[],
        fluid: &fluid,
    };
    let mut r = vec![0.0; b.info().variables.len()];
    b.residual(&e, &mut r);
    r
}

/// The residuals vanish at the state, to round-off relative to each
/// equation's own scale: the sum of its terms' sizes |∂r/∂y·y| + |∂r/∂y'·y'|.
fn check(b: &mut dyn Block, y: &[f64], yp: &[f64], modes: &[bool], what: &str) {
    let r = residual(b, y, yp, modes);
    let info = b.info();
    let fluid = FluidProps::default();
    let e = Eval {
        t: 0.0,
        y,
        yp,
        modes,
        discrete: &[],
        fluid: &fluid,
    };
    let (mut jy, mut jyp) = (vec![0.0; info.jac_y.len()], vec![0.0; info.jac_yp.len()]);
    b.jacobian(&e, &mut jy, &mut jyp);
    let mut scale = vec![0.0f64; r.len()];
    for ((i, j), v) in info.jac_y.iter().zip(&jy) {
        scale[*i as usize] += (v * y[*j as usize]).abs();
    }
    for ((i, j), v) in info.jac_yp.iter().zip(&jyp) {
        scale[*i as usize] += (v * yp[*j as usize]).abs();
    }
    for (i, v) in r.iter().enumerate() {
        assert!(
            v.abs() <= 1e-12 * scale[i].max(1e-300),
            "{what}: residual {i} = {v} (scale {})",
            scale[i]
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
    check(
        &mut b,
        &[p, q, p, 0.0],
        &[0.0, 0.0, dpdt, 0.0],
        &[],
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
    check(
        &mut b,
        &[p, q, p, dd],
        &[0.0, 0.0, dpdt, ddd],
        &[],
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
    check(
        &mut b,
        &[p, x, q, p],
        &[0.0, 0.0, 0.0, dpdt],
        &[true],
        "growing",
    );
    let mut shrinking = VariableVolumeChamber::default().orientation("Decreases at positive");
    let q2 = (1e-4 - 5e-4 * x) / e * dpdt;
    check(
        &mut shrinking,
        &[p, x, q2, p],
        &[0.0, 0.0, 0.0, dpdt],
        &[true],
        "shrinking",
    );
    // below the 1e-6 m³ floor (mode off): the floor volume
    let q3 = 1e-6 / e * dpdt;
    check(
        &mut shrinking,
        &[p, 0.5, q3, p],
        &[0.0, 0.0, 0.0, dpdt],
        &[false],
        "floored",
    );
}

#[test]
fn converter_transmits_p_a_and_consumes_a_v() {
    // slots A.p, R.v, C.v, q, f
    let (p, vr, vc, area) = (3e6, 0.2, -0.05, 5e-4);
    let mut pos = TranslationalHydroMechanicalConverter::default();
    check(
        &mut pos,
        &[p, vr, vc, area * (vr - vc), area * p],
        &[0.0; 5],
        &[],
        "positive",
    );
    let mut neg =
        TranslationalHydroMechanicalConverter::default().orientation("Acts in negative direction");
    check(
        &mut neg,
        &[p, vr, vc, -area * (vr - vc), -area * p],
        &[0.0; 5],
        &[],
        "negative",
    );
}

#[test]
fn hard_stop_force_at_a_penetration_and_velocity() {
    // slots R.v, C.v, f, delta; modes [δ > g_p, δ < g_n]
    let (vr, vc) = (0.3, 0.1);
    let mut b = TranslationalHardStop::default();
    let up = 1e7 * (0.006 - 0.005) + 150.0 * (vr - vc);
    check(
        &mut b,
        &[vr, vc, up, 0.006],
        &[0.0, 0.0, 0.0, vr - vc],
        &[true, false],
        "upper",
    );
    let low = 1e7 * (-0.007 + 0.005) + 150.0 * (vr - vc);
    check(
        &mut b,
        &[vr, vc, low, -0.007],
        &[0.0, 0.0, 0.0, vr - vc],
        &[false, true],
        "lower",
    );
    check(
        &mut b,
        &[vr, vc, 0.0, 0.001],
        &[0.0, 0.0, 0.0, vr - vc],
        &[false, false],
        "free",
    );
}

#[test]
fn mechanical_elements_follow_their_laws() {
    // mass: slots M.v, f, v
    let mut m = Mass::default().mass(3.0);
    check(
        &mut m,
        &[2.0, 3.0 * 0.5, 2.0],
        &[0.0, 0.0, 0.5],
        &[],
        "mass",
    );
    // spring: slots R.v, C.v, f, x
    let mut k = TranslationalSpring::default();
    check(
        &mut k,
        &[1.0, 0.25, 1000.0 * 0.01, 0.01],
        &[0.0, 0.0, 0.0, 0.75],
        &[],
        "spring",
    );
    // damper: slots R.v, C.v, f
    let mut d = TranslationalDamper::default();
    check(&mut d, &[1.0, 0.25, 100.0 * 0.75], &[0.0; 3], &[], "damper");
    // force source: slots R.v, C.v, S, f
    let mut fs = IdealForceSource::default();
    check(
        &mut fs,
        &[0.0, 0.0, 42.0, 42.0],
        &[0.0; 4],
        &[],
        "force source",
    );
    // velocity source: slots R.v, C.v, S, f
    let mut vs = IdealTranslationalVelocitySource::default();
    check(
        &mut vs,
        &[1.5, 0.5, 1.0, 7.0],
        &[0.0; 4],
        &[],
        "velocity source",
    );
    // motion sensor: slots R.v, C.v, f, P, V
    let mut ms = IdealTranslationalMotionSensor::default();
    check(
        &mut ms,
        &[1.5, 0.5, 0.0, 0.3, 1.0],
        &[0.0, 0.0, 0.0, 1.0, 0.0],
        &[],
        "motion sensor",
    );
    // force sensor: slots R.v, C.v, f, F
    let mut f = IdealForceSensor::default();
    check(
        &mut f,
        &[0.5, 0.5, 12.0, 12.0],
        &[0.0; 4],
        &[],
        "force sensor",
    );
}

#[test]
fn hydraulic_sources_and_sensors_follow_their_laws() {
    // pressure source: slots P.p, T.p, S, q
    let mut ps = IdealHydraulicPressureSource::default();
    check(
        &mut ps,
        &[5e6, 1e5, 4.9e6, 1e-3],
        &[0.0; 4],
        &[],
        "pressure source",
    );
    // flow source: slots T.p, P.p, S, q
    let mut fs = IdealHydraulicFlowRateSource::default();
    check(
        &mut fs,
        &[0.0, 3e6, 2e-4, 2e-4],
        &[0.0; 4],
        &[],
        "flow source",
    );
    // pressure sensor: slots A.p, B.p, q, P
    let mut pse = IdealHydraulicPressureSensor::default();
    check(
        &mut pse,
        &[3e6, 1e6, 0.0, 2e6],
        &[0.0; 4],
        &[],
        "pressure sensor",
    );
    // flow sensor: slots A.p, B.p, q, Q
    let mut fse = IdealHydraulicFlowRateSensor::default();
    check(
        &mut fse,
        &[2e6, 2e6, 1e-4, 1e-4],
        &[0.0; 4],
        &[],
        "flow sensor",
    );
    // linear resistance: slots A.p, B.p, q
    let mut lr = LinearHydraulicResistance::default();
    check(
        &mut lr,
        &[2e6, 1e6, 1e6 / 1e10],
        &[0.0; 3],
        &[],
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

#[test]
fn resistive_tube_is_hagen_poiseuille_when_laminar_and_haaland_when_turbulent() {
    // slots A.p, B.p, q; modes [Re <= Re_L, Re < Re_T]
    let (rho, nu, d, l) = (850.0, 1.8e-5, 0.01, 6.0);
    let area = std::f64::consts::PI * d * d / 4.0;
    let mut b = ResistiveTube::default();
    let q = 1e-5; // Re = 70
    let p = 128.0 * nu * rho * l * q / (std::f64::consts::PI * d.powi(4));
    check(&mut b, &[p, 0.0, q], &[0.0; 3], &[true, true], "laminar");
    let q = 2e-3; // Re ≈ 14 000
    let re = q * d / (area * nu);
    let f = (-1.8 * (6.9 / re + (1.5e-5 / (3.7 * d)).powf(1.11)).log10()).powi(-2);
    let p = f * l / d * rho / (2.0 * area * area) * q * q;
    check(
        &mut b,
        &[p, 0.0, q],
        &[0.0; 3],
        &[false, false],
        "turbulent",
    );
}

#[test]
fn fluid_inertia_and_annular_orifice_follow_their_laws() {
    // fluid inertia: slots A.p, B.p, q
    let mut fi = FluidInertia::default();
    let dqdt = 1e-3;
    check(
        &mut fi,
        &[850.0 * 1.0 / 8e-5 * dqdt, 0.0, 0.0],
        &[0.0, 0.0, dqdt],
        &[],
        "inertia",
    );
    // annular orifice: slots A.p, B.p, S, q
    let (big_r, r, e, l0, x) = (0.01, 0.0098, 1e-4, 0.003, 0.001);
    let eps = e / (big_r - r);
    let p = 2e6;
    let q = std::f64::consts::PI * big_r * (big_r - r).powi(3) * (1.0 + 1.5 * eps * eps) * p
        / (6.0 * 1.8e-5 * 850.0 * (l0 + x));
    let mut ao = AnnularOrifice::default().eccentricity(e);
    check(&mut ao, &[p, 0.0, x, q], &[0.0; 4], &[], "annular");
}

#[test]
fn round_holes_and_slot_open_as_their_geometry() {
    // half-open round holes: θ = π, A = z·d0²/8·π (half of the full area)
    let (d0, z, p): (f64, f64, f64) = (5e-3, 6.0, 1e6);
    let a_half = z * d0 * d0 / 8.0 * std::f64::consts::PI + 1e-15;
    let q = 0.6 * a_half * (2.0 / 850.0 * p).sqrt();
    let mut rh = OrificeWithVariableAreaRoundHoles::default();
    // modes: [h <= 0, h < d0, |p| >= p_cr]
    check(
        &mut rh,
        &[p, 0.0, d0 / 2.0, q],
        &[0.0; 4],
        &[false, true, true],
        "round holes",
    );
    let a_full = z * std::f64::consts::PI * d0 * d0 / 4.0 + 1e-15;
    let q = 0.6 * a_full * (2.0 / 850.0 * p).sqrt();
    check(
        &mut rh,
        &[p, 0.0, 2.0 * d0, q],
        &[0.0; 4],
        &[false, false, true],
        "fully open",
    );
    // slot: A = b·h + leak
    let mut slot = OrificeWithVariableAreaSlot::default();
    let a = 1e-2 * 1e-3 + 1e-12;
    let q = 0.7 * a * (2.0 / 850.0 * p).sqrt();
    check(
        &mut slot,
        &[p, 0.0, 1e-3, q],
        &[0.0; 4],
        &[true, true],
        "slot",
    );
}

#[test]
fn friction_is_continuous_at_the_threshold_and_stribeck_beyond() {
    // translational friction: slots R.v, C.v, f; mode [|v| <= v_th]
    let (fb, fc, f, cv, vth) = (25.0f64, 20.0f64, 100.0f64, 10.0f64, 1e-4f64);
    let at = f * vth + fc + (fb - fc) * (-cv * vth).exp();
    let mut b = TranslationalFriction::default();
    check(
        &mut b,
        &[0.5e-4, 0.0, 0.5e-4 * at / vth],
        &[0.0; 3],
        &[true],
        "linear region",
    );
    let v = 0.05;
    let force = f * v + fc + (fb - fc) * (-cv * v).exp();
    check(&mut b, &[v, 0.0, force], &[0.0; 3], &[false], "sliding");
    check(
        &mut b,
        &[0.0, v, -force],
        &[0.0; 3],
        &[false],
        "sliding backwards",
    );
    // continuity: both laws agree at v_th
    let sliding_at_vth = f * vth + fc + (fb - fc) * (-cv * vth).exp();
    assert!((sliding_at_vth - at).abs() < 1e-12);
}

#[test]
fn cylinder_friction_grows_with_both_chamber_pressures() {
    // slots A.p, B.p, R.v, C.v, f, q_a, q_b; mode [|v| <= v_th]
    let (pa, pb, v) = (3e6, -1e5, 0.02);
    let fc = 10.0 + 1e-6 * (pa + 0.0); // negative gauge pressure at B does not count
    let force = 100.0 * v + fc * 1.0;
    let mut b = CylinderFriction::default();
    check(
        &mut b,
        &[pa, pb, v, 0.0, force, 0.0, 0.0],
        &[0.0; 7],
        &[false],
        "cylinder friction",
    );
}

#[test]
fn accumulators_store_per_their_laws() {
    // gas: slots A.p, q, p, volume; mode [p <= p_preload]
    let (va, ppr, k, pa) = (0.008f64, 1e6f64, 1.4f64, 101325.0f64);
    let p = 2e6;
    let ratio = (ppr + pa) / (p + pa);
    let vol = 1e-13 * (ppr + pa) + va * (1.0 - ratio.powf(1.0 / k));
    let dpdt = 1e5;
    let q = va / k * ratio.powf(1.0 / k) / (p + pa) * dpdt;
    let mut gas = GasChargedAccumulator::default();
    check(
        &mut gas,
        &[p, q, p, vol],
        &[0.0, 0.0, dpdt, 0.0],
        &[false],
        "gas-charged",
    );
    // spring: slots A.p, q, p, volume; modes [p <= p_pr, p < p_max]
    let kk = 0.008 / 2e6;
    let vol = 1e-6 * kk * 1e6 + kk * (2e6 - 1e6);
    let mut spring = SpringLoadedAccumulator::default();
    check(
        &mut spring,
        &[2e6, kk * dpdt, 2e6, vol],
        &[0.0, 0.0, dpdt, 0.0],
        &[false, true],
        "spring-loaded",
    );
}

#[test]
fn reservoir_fills_from_both_lines() {
    // slots P.p, R.p, q_p, q_r, V; return line turbulent (mode [|p| >= p_cr] on)
    let (pr, q_p, dvdt_extra) = (2e4f64, -1e-3f64, 0.0f64);
    let a = std::f64::consts::PI * 0.02f64.powi(2) / 4.0;
    let q_r = a * (2.0 / 850.0 * pr).sqrt();
    let mut b = Reservoir::default();
    check(
        &mut b,
        &[0.0, pr, q_p, q_r, 0.02],
        &[0.0, 0.0, 0.0, 0.0, q_p + q_r + dvdt_extra],
        &[true],
        "reservoir",
    );
}
