//! The stick-slip demo: the load sticks to the source until the spring
//! torque reaches the breakaway torque, slips, and is caught again, with the
//! torques the manual's friction law gives, evaluated by hand.

#[allow(dead_code)]
#[path = "../examples/rot_system_stick_slip.rs"]
mod demo;

#[test]
fn load_sticks_breaks_loose_at_the_breakaway_torque_and_slips() {
    let r = demo::run(4.0).unwrap();
    let w_drive = r.get("drive_sensor.W").unwrap();
    let w_load = r.get("load_sensor.W").unwrap();
    let angle = r.get("load_sensor.A").unwrap();
    let t_spring = r.get("spring.t").unwrap();
    let t_friction = r.get("friction.t").unwrap();
    // the spring torque is k·φ throughout
    for (k, phi) in angle.iter().enumerate() {
        assert!(
            (t_spring[k] - demo::SPRING * phi).abs() < 1e-6,
            "spring law at {k}"
        );
    }
    // the friction torque never exceeds its breakaway value 25 N·m (its
    // largest: T(ω_th) = f·ω_th + T_C + (T_brk − T_C)·e^(−c_v·ω_th))
    let t_th = 0.001 * 1e-4 + 20.0 + 5.0 * (-10.0f64 * 1e-4).exp();
    assert!(t_friction.iter().all(|t| t.abs() <= t_th + 1e-9));
    // sticking: the load moves with the source and the spring winds up to
    // the breakaway torque, then the load slips back (its speed reverses)
    let peak = t_spring.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert!(peak > 24.9 && peak < 25.5, "peak spring torque {peak}");
    let mut slips = 0;
    let mut slipping = false;
    for k in 0..r.time.len() {
        if r.time[k] < 0.1 {
            continue;
        }
        let rel = w_drive[k] - w_load[k];
        if !slipping && rel > 0.5 {
            slips += 1;
            slipping = true;
        } else if slipping && rel.abs() < 1e-3 {
            slipping = false;
        }
    }
    // winding up 25 N·m at 1 rad/s on 100 N·m/rad takes about 0.25 s, and
    // each slip unwinds to near 15 N·m: well over ten cycles in 4 s
    assert!(slips >= 10, "{slips} slips");
    // stuck stretches: the load follows the source within the threshold
    let stuck = (0..r.time.len())
        .filter(|&k| r.time[k] > 0.1 && (w_drive[k] - w_load[k]).abs() < 1e-4)
        .count();
    assert!(
        stuck > r.time.len() / 3,
        "stuck {stuck} of {}",
        r.time.len()
    );
    // the friction law is continuous at ±ω_th (the linear region meets
    // the curve there), so its located switches go on without restarts:
    // the residual's change, judged on the switching surface rather than
    // at the root next to it, is 1e-10 of the tolerance (at the root it
    // reached 0.4, and 25 of these switches restarted)
    assert!(r.stats.roots >= 2 * slips, "{:?}", r.stats);
    assert_eq!(r.stats.restarts, 0, "{:?}", r.stats);
}
