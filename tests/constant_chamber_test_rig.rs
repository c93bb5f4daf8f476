//! The constant chamber test rig against its analytic rigid, air-free solution.

#[allow(dead_code)]
#[path = "../examples/constant_chamber_test_rig.rs"]
mod rig;

#[test]
fn rigid_air_free_chamber_follows_first_order_solution() {
    let r = rig::run(false, 0.0).unwrap();
    let p = r.get("chamber.p").unwrap();
    let mut worst: f64 = 0.0;
    for (t, v) in r.time.iter().zip(&p) {
        worst = worst.max((v - rig::analytic(*t)).abs());
    }
    // rtol 1e-6 on a 2.5 MPa signal
    assert!(worst < 50.0, "largest deviation {worst} Pa");
}

#[test]
fn entrained_air_slows_the_pressure_rise() {
    let stiff = rig::run(false, 0.0).unwrap();
    let soft = rig::run(false, 0.005).unwrap();
    let k = stiff.time.iter().position(|t| *t >= 0.05).unwrap();
    let (a, b) = (
        stiff.get("chamber.p").unwrap()[k],
        soft.get("chamber.p").unwrap()[k],
    );
    assert!(b < 0.5 * a, "air {b} vs rigid {a}");
    // both reach the divider value p_s/2 in the end
    let last = stiff.time.len() - 1;
    assert!((soft.get("chamber.p").unwrap()[last] - 2.5e6).abs() < 0.05e6);
}

#[test]
fn compliant_wall_stores_more_fluid_than_rigid() {
    let rigid = rig::run(false, 0.0).unwrap();
    let compliant = rig::run(true, 0.0).unwrap();
    let k = rigid.time.iter().position(|t| *t >= 0.05).unwrap();
    assert!(compliant.get("chamber.p").unwrap()[k] < rigid.get("chamber.p").unwrap()[k]);
    assert!(compliant.get("chamber.dd").unwrap()[k] > 0.0);
}
