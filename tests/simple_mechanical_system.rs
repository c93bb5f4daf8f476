//! The Wheel and Axle demo against the analytic step response of the
//! reflected second-order system: m_eff = m + J/r², a force T/r, spring k
//! and damper c; and the kinematics v = r·ω throughout, to the run's
//! tolerance.

mod common;
#[allow(dead_code)]
#[path = "../examples/simple_mechanical_system.rs"]
mod demo;

use common::at;

#[test]
fn load_follows_the_reflected_second_order_step_response() {
    let r = demo::run(1.0).unwrap();
    let m = demo::MASS + demo::INERTIA / demo::RADIUS.powi(2);
    let (k, c) = (demo::SPRING, demo::DAMPING);
    let x_ss = demo::TORQUE / demo::RADIUS / k;
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let exact = |tau: f64| {
        x_ss * (1.0
            - (-zeta * wn * tau).exp()
                * ((wd * tau).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * tau).sin()))
    };
    for t in [0.05, 0.15, 0.2, 0.3, 0.5, 0.8, 1.0] {
        let x = at(&r, "load_sensor.P", t);
        let by_hand = if t < 0.1 { 0.0 } else { exact(t - 0.1) };
        assert!((x - by_hand).abs() < 1e-6, "t {t}: {x} vs {by_hand}");
    }
    // v = r·ω is an equation the corrector solves, so it holds to the
    // run's tolerance, not to round-off: a correction with a stale matrix
    // is scaled by 2/(1 + cj/cj_old) (IDA's rule), which leaves a linear
    // equation part of its predictor residual, and the interpolated
    // outputs carry that of the steps around them. Measured at this
    // rtol 1e-7: 1.0e-10 with IDA's first-step rule, 1.1e-9 with the
    // searched one (the default); IDA's rule gives 1.8e-9 at rtol
    // 1.2e-7. The bound: ten times the tolerance on the velocity's
    // scale, 5e-7.
    let w = r.get("shaft_sensor.W").unwrap();
    let v = r.get("load_sensor.V").unwrap();
    let opts = demo::options(1.0);
    let vmax = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let bound = 10.0 * (opts.rtol * vmax + opts.atol);
    for (wk, vk) in w.iter().zip(&v) {
        let off = vk - demo::RADIUS * wk;
        assert!(off.abs() < bound, "v {vk} ω {wk}: v − r·ω = {off:e}");
    }
}
