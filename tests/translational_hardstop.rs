//! The hard-stop demo: the second mass follows the first only across the
//! gap, so x₁ − x₂ is bounded by the stop's bounds (±5 mm) plus the contact
//! penetration (force / stiffness, here under 0.01 mm), and reaches both.

#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod demo;

#[test]
fn relative_displacement_spans_the_gap_and_no_more() {
    let r = demo::run(4.0).unwrap();
    let x1 = r.get("sensor1.P").unwrap();
    let x2 = r.get("sensor2.P").unwrap();
    let rel: Vec<f64> = x1.iter().zip(&x2).map(|(a, b)| a - b).collect();
    let max = rel.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = rel.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!((max - 0.005).abs() < 1e-4, "max x1 - x2 = {max}");
    assert!((min + 0.005).abs() < 1e-4, "min x1 - x2 = {min}");
    // the stop's own state is the same relative displacement
    let delta = r.get("stop.delta").unwrap();
    for (d, q) in delta.iter().zip(&rel) {
        assert!((d - q).abs() < 1e-6);
    }
    // the driven mass follows the velocity source exactly: x1 = 0.1/π·(1 − cos πt)
    for (t, x) in r.time.iter().zip(&x1) {
        let exact = 0.1 / std::f64::consts::PI * (1.0 - (std::f64::consts::PI * t).cos());
        assert!((x - exact).abs() < 1e-5, "t {t}: x1 {x} vs {exact}");
    }
}
