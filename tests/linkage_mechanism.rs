//! The linkage demo against the manual's lever kinematics (small angles):
//! fulcrum at A: v_C = K_BC·v_B; summing: v_C = K_AC·v_A + K_BC·v_B;
//! fulcrum at C: v_A = −(l_AC/l_BC)·v_B; and the power balance: what the
//! two inputs deliver, the load damper dissipates (ideal levers).

#[allow(dead_code)]
#[path = "../examples/linkage_mechanism.rs"]
mod demo;

#[test]
fn output_speed_and_power_follow_the_lever_laws() {
    let r = demo::run(2.0).unwrap();
    let v = r.get("output_sensor.V").unwrap();
    let (f1, f2) = (r.get("input1.f").unwrap(), r.get("input2.f").unwrap());
    let v1s = r.get("input1_speed.Y").unwrap();
    for (k, t) in r.time.iter().enumerate() {
        // the source signal (outputs interpolate between steps)
        assert!((v1s[k] - demo::input1(*t)).abs() < 1e-5);
        let v1 = v1s[k];
        // L_1: 0.1/(0.1 + 0.3) = 0.25; L_2: 0.5 and 0.5; L_3: −0.3/0.1; L_4: 0.5
        let by_hand = 0.5 * (-3.0) * (0.5 * 0.25 * v1 + 0.5 * demo::INPUT2);
        // the sine source is interpolated between steps
        assert!(
            (v[k] - by_hand).abs() < 1e-5,
            "t {t}: {} vs {by_hand}",
            v[k]
        );
        // the sources' forces run from R to C inside them: −f·v is delivered
        let delivered = -(f1[k] * v1 + f2[k] * demo::INPUT2);
        let dissipated = demo::LOAD_DAMPING * v[k] * v[k];
        assert!(
            (delivered - dissipated).abs() < 1e-6,
            "t {t}: {delivered} vs {dissipated}"
        );
    }
    let x = r.get("output_sensor.P").unwrap();
    // whole periods of the sine: only input 2's drift is left (to the
    // integration's tolerance, rtol 1e-4 by default)
    assert!((x[x.len() - 1] / (-0.75 * demo::INPUT2 * 2.0) - 1.0).abs() < 1e-3);
}
