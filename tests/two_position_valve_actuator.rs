//! The 2-Position Valve Actuator demo: "the actuators start extending at
//! 1 s, but the second actuator first retracts from 0.01 m to zero, since it
//! was initially extended and there was no signal keeping it there", with
//! the three-phase profile (dwell, acceleration, constant speed) by hand.

mod common;
#[allow(dead_code)]
#[path = "../examples/two_position_valve_actuator.rs"]
mod demo;

use common::{actuator_profile, at};

// outputs interpolate the solver's steps: positions are checked to 1e-7 m
// of a 6 to 10 mm stroke
#[test]
fn second_actuator_first_retracts_then_both_extend_at_one_second() {
    let r = demo::run(2.5).unwrap();
    let s = 0.01;
    for t in [0.0, 0.05, 0.15, 0.25, 0.3, 0.5] {
        let by_hand = s * (1.0 - actuator_profile(t / demo::T_OFF));
        let x = at(&r, "extended.O", t);
        assert!(
            (x - by_hand).abs() < 1e-7,
            "retracting at {t}: {x} vs {by_hand}"
        );
        assert_eq!(at(&r, "retracted.O", t), 0.0, "the first stays at rest");
    }
    for t in [1.05, 1.1, 1.15, 1.2, 1.5] {
        let by_hand = s * actuator_profile((t - 1.0) / demo::T_ON);
        for name in ["retracted.O", "extended.O"] {
            let x = at(&r, name, t);
            assert!(
                (x - by_hand).abs() < 1e-7,
                "{name} at {t}: {x} vs {by_hand}"
            );
        }
    }
    // switched off at 2 s: back toward zero over t_off
    let x = at(&r, "retracted.O", 2.2);
    assert!(
        (x - s * (1.0 - actuator_profile(0.2 / demo::T_OFF))).abs() < 1e-7,
        "{x}"
    );
}
