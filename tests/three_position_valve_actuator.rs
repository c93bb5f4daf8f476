//! The 3-Position Valve Actuator demo: actuators started away from neutral
//! travel to neutral along the switch-off profile (evaluated by hand), and
//! each input drives the push-pin to its own side by the stroke.

mod common;
#[allow(dead_code)]
#[path = "../examples/three_position_valve_actuator.rs"]
mod demo;

use common::{actuator_profile, at};

// outputs interpolate the solver's steps: positions are checked to 1e-7 m
// of a 6 to 10 mm stroke
#[test]
fn actuators_return_to_neutral_then_follow_each_input() {
    let r = demo::run(4.5).unwrap();
    for (name, initial, stroke, t_on, t_off) in demo::ACTUATORS {
        let out = format!("{name}.O");
        let start = match initial {
            "Extended positive" => stroke,
            "Extended negative" => -stroke,
            _ => 0.0,
        };
        for t in [0.0, 0.05, 0.1, 0.15, 0.25, 0.5] {
            let by_hand = start * (1.0 - actuator_profile(t / t_off));
            let x = at(&r, &out, t);
            assert!(
                (x - by_hand).abs() < 1e-7,
                "{name} at {t}: {x} vs {by_hand}"
            );
        }
        // input A from 1 s: positive side; input B from 3 s: negative side
        let x = at(&r, &out, 1.0 + 0.5 * t_on);
        assert!(
            (x - stroke * actuator_profile(0.5)).abs() < 1e-7,
            "{name}: {x}"
        );
        assert!((at(&r, &out, 1.9) - stroke).abs() < 1e-12);
        assert!((at(&r, &out, 3.9) + stroke).abs() < 1e-12);
        assert!(at(&r, &out, 2.9).abs() < 1e-12, "{name} neutral between");
        // the composite's output keeps its declared unit
        let mm = r.get_in(&out, "mm").unwrap();
        let k = r.time.iter().position(|t| (t - 1.9).abs() < 1e-9).unwrap();
        assert!((mm[k] - stroke * 1e3).abs() < 1e-9);
    }
}
