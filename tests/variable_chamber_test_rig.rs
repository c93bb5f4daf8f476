//! The variable chamber rig against the quasi-static orifice balance, which
//! holds exactly where a chamber pressure is extremal (dp/dt = 0 removes the
//! compressibility flow): C·√(p_s − p) − C·√p = ±A·v, with C = C_D·a·√(2/ρ).

#[allow(dead_code)]
#[path = "../examples/variable_chamber_test_rig.rs"]
mod rig;

#[test]
fn extremal_pressures_satisfy_the_orifice_balance() {
    let r = rig::run(2.0).unwrap();
    let rho = hydro::core::fluid::stock_fluid("Skydrol LD-4")
        .unwrap()
        .properties(75.0, 0.005)
        .unwrap()
        .rho;
    let c = 0.7 * 1e-6 * (2.0 / rho).sqrt();
    let v = r.get("sensor.V").unwrap();
    for (name, sign) in [("top.p", 1.0), ("bottom.p", -1.0)] {
        let p = r.get(name).unwrap();
        for k in 1..p.len() - 1 {
            let extremal = (p[k] - p[k - 1]) * (p[k + 1] - p[k]) < 0.0 && r.time[k] > 0.1;
            if extremal {
                let lhs = c * (rig::P_S - p[k]).sqrt() - c * p[k].sqrt();
                let rhs = sign * 5e-4 * v[k];
                // the sampled extremum is within one output step (2 ms) of the true one
                assert!(
                    (lhs - rhs).abs() < 0.02 * 5e-6,
                    "{name} at t = {}: {lhs} vs {rhs}",
                    r.time[k]
                );
            }
        }
    }
    // opposite orientations mirror the pressures about half the supply
    let (top, bottom) = (r.get("top.p").unwrap(), r.get("bottom.p").unwrap());
    for (a, b) in top.iter().zip(&bottom) {
        assert!((a + b - rig::P_S).abs() < 0.01 * rig::P_S);
    }
}
