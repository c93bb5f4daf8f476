//! The Wheel and Axle demo against the analytic step response of the
//! reflected second-order system: m_eff = m + J/r², a force T/r, spring k
//! and damper c; and the kinematics v = r·ω throughout.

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
    let w = r.get("shaft_sensor.W").unwrap();
    let v = r.get("load_sensor.V").unwrap();
    for (wk, vk) in w.iter().zip(&v) {
        assert!((vk - demo::RADIUS * wk).abs() < 1e-9);
    }
}
