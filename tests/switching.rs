//! What the solver does at a switch: a law declared `no_event` (continuous
//! across its switching surface, as the tube regimes) is no event at all, a
//! relation whose two laws agree on its surface switches without a restart,
//! one that makes the residual jump restarts, and the answers stay those of
//! the laws. (The dead zone into an
//! integrator, exact through two switches without a restart, is in
//! `physical_signals.rs`.) A run whose events chatter stops and names the
//! relation.

#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod hardstop;
#[allow(dead_code)]
#[path = "../examples/long_pipeline.rs"]
mod long_pipeline;

#[test]
fn tube_regime_switches_along_a_line_are_no_events() {
    let r = long_pipeline::run(10, 0.1, None).unwrap();
    // the tubes' regime laws make no crossing, nor does the end orifice's
    // laminar-turbulent switch
    assert_eq!(r.stats.roots, 0, "{} crossings", r.stats.roots);
    assert_eq!(r.stats.restarts, 0);
    // the orifice at the end obeys its law at every output: q = Cd·A·√(2p/ρ)
    // in the turbulent regime (the whole run past the first wave)
    let rho = 850.0; // the Custom Hydraulic Fluid's default density
    let (p, q) = (r.get("pipe.B.p").unwrap(), r.get("orifice.q").unwrap());
    for k in 0..r.time.len() {
        if p[k] > 1e5 {
            let law = 0.7 * 0.1e-4 * (2.0 * p[k] / rho).sqrt();
            // to the corrector's tolerance at the steps
            assert!((q[k] / law - 1.0).abs() < 1e-3, "{} vs {law}", q[k]);
        }
    }
}

#[test]
fn a_contact_with_damping_restarts() {
    // the hard stop's force jumps by D·v at contact: the residual is not
    // continuous, so each contact is a restart
    let r = hardstop::run(1.0).unwrap();
    assert!(r.stats.restarts > 0 && r.stats.restarts <= r.stats.roots);
}

#[test]
fn a_line_at_rest_keeps_no_subnormal_value() {
    // ahead of the wave the solution is zero; the linear solve's coupling
    // spreads each correction over the whole line, decaying segment by
    // segment, and without the solver's flush of negligible corrections
    // (below 1e-290) the unexcited part fell into the subnormal range
    let r = long_pipeline::run(200, 0.002, None).unwrap();
    let mut values = 0;
    for name in r.names() {
        for v in r.get(name).unwrap() {
            assert!(!v.is_subnormal(), "{name}: {v:e}");
            values += 1;
        }
    }
    assert!(values > 1000);
}

#[test]
fn a_line_of_tube_switches_converges_as_the_tolerance_tightens() {
    // the tubes' regime changes are taken without location; over two
    // decades of tolerance the answer stays within 200·rtol (of the
    // signal's range) of an rtol 1e-8 reference (itself 1.4e-6 off one at
    // 1e-9), with either linear solver. Measured: 32, 114, 117·rtol dense
    // and 94, 85, 97·rtol sparse at rtol 1e-5, 1e-6, 1e-7. The error at
    // one tolerance moves by a factor of 3 with the solves' rounding
    // alone (at 1e-5: 3.2e-4 dense, 4.9e-4 with faer's sparse LU, 9.4e-4
    // with its refactorisation), since the switches' modes follow the
    // iterates; what holds whatever the rounding is the proportionality.
    use hydro::core::dae::linalg::Choice;
    use hydro::prelude::*;
    let run = |rtol: f64, linear_solver: Choice| {
        let opts = SimOptions {
            t1: 0.1,
            rtol,
            output_step: Some(1e-3),
            linear_solver,
            ..SimOptions::default()
        };
        simulate(long_pipeline::circuit(30).build().unwrap(), &opts).unwrap()
    };
    let reference = run(1e-8, Choice::Auto);
    for linear_solver in [Choice::Dense, Choice::Sparse] {
        for rtol in [1e-5, 1e-6, 1e-7] {
            let coarse = run(rtol, linear_solver);
            for name in ["pipe.B.p", "orifice.q"] {
                let (c, f) = (coarse.get(name).unwrap(), reference.get(name).unwrap());
                assert_eq!(c.len(), f.len());
                let range = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let worst = c
                    .iter()
                    .zip(&f)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(
                    worst <= 200.0 * rtol * range,
                    "{linear_solver:?}, rtol {rtol:e}, {name}: {:e} of its range",
                    worst / range
                );
            }
        }
    }
}

#[test]
fn a_chattering_run_stops_naming_the_relation() {
    // more events within the window than allowed: the run stops, returns
    // what it computed, and names the relation that crossed last
    let opts = hydro::prelude::SimOptions {
        chatter_events: 3,
        chatter_window: 10.0,
        ..hardstop::options(6.0)
    };
    let err = hydro::prelude::simulate(hardstop::circuit().build().unwrap(), &opts).unwrap_err();
    assert!(
        err.reason
            .starts_with("chattering: 4 events within 1e1 s, the last of `mode")
            && err.reason.ends_with("` of `stop` (TranslationalHardStop)"),
        "{}",
        err.reason
    );
    assert_eq!(err.partial.stats.roots, 4);
    assert!(
        err.partial
            .time
            .last()
            .is_some_and(|t| *t > 0.1 && *t <= err.t)
    );
}

#[test]
fn a_continuous_switch_that_keeps_crossing_is_followed_without_events() {
    use hydro::prelude::*;
    // a fully open pressure compensator (its control ports at tank, so
    // its area is the maximum) whose pressure drop swings about its
    // critical pressure, crossing its located laminar-turbulent switch 40
    // times in 1 s; with the chatter window stretched to the whole run,
    // the crossings count as at one instant: after ten the switch is
    // followed without events, and the flow keeps the law of the side it
    // is on
    let (rho, nu, cd, re_cr, area) = (850.0, 1.8e-5, 0.7, 12.0, 1e-4);
    let d_h = (4.0 * area / std::f64::consts::PI).sqrt();
    let p_cr = (re_cr * nu / (cd * d_h)).powi(2) * rho / 2.0;
    let mut c = Circuit::new();
    let sine = c.add(
        "sine",
        Source::new(Signal::Sine {
            amplitude: 0.5 * p_cr,
            frequency: 20.0,
            phase: 0.0,
            bias: p_cr,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let orifice = c.add("orifice", PressureCompensator::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(sine.Y, src.S);
    c.connect(src.P, orifice.A);
    c.connect(orifice.B, tank.A);
    c.connect(orifice.X, tank.A);
    c.connect(orifice.Y, tank.A);
    c.connect(src.T, tank.A);
    c.connect(fluid.A, orifice.A);
    // every step recorded: a step end obeys the law of the side it ends on
    // (an output inside a step that spans the kink would interpolate
    // across it, as for any `no_event` switch)
    let opts = SimOptions {
        t1: 1.0,
        output_step: None,
        chatter_window: 1.0,
        // flows of 2e-6 m^3/s: the default atol (1e-6) would be half of them
        atol: 1e-12,
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    assert_eq!(r.stats.roots, 10, "{:?}", r.stats);
    assert!(
        r.warnings.iter().any(|w| w.contains(
            "`mode2` of `orifice` (PressureCompensator) kept crossing at one instant and is followed"
        )),
        "{:?}",
        r.warnings
    );
    let (p, q) = (r.get("orifice.A.p").unwrap(), r.get("orifice.q").unwrap());
    let mut sides = [0, 0];
    for ((p, q), t) in p.iter().zip(&q).zip(&r.time) {
        let law = if *p >= p_cr {
            sides[0] += 1;
            cd * area * (2.0 * p / rho).sqrt()
        } else {
            sides[1] += 1;
            2.0 * cd * cd * area * d_h / (re_cr * rho * nu) * p
        };
        // to the corrector's tolerance (rtol 1e-4)
        assert!((q / law - 1.0).abs() < 1e-4, "t {t}: p {p}: q {q} vs {law}");
    }
    assert!(sides[0] > 100 && sides[1] > 100, "{sides:?}");
}

#[test]
fn the_corrector_check_evaluates_the_switched_blocks_as_the_residual_does() {
    // the check of an accepted correction evaluates only the blocks with
    // relations, each gathered alone: on those rows it gives the residual's
    // own values at the same point, after an evaluation at another point
    // left the other blocks' slots stale, and it writes no other row
    use hydro::core::dae::DaeSystem;
    let mut checked = 0;
    for entry in std::fs::read_dir("models").unwrap() {
        let path = entry.unwrap().path();
        let model = hydro::model::ModelFile::open(&path).unwrap();
        let mut net = model.network().unwrap();
        let n = net.len();
        let rows = net.verified_rows().unwrap();
        let y0 = net.start();
        let moved = |s: f64| -> Vec<f64> {
            y0.iter()
                .enumerate()
                .map(|(i, y)| y + s * (1.0 + y.abs()) * (1.0 + i as f64 % 3.0))
                .collect()
        };
        let (y1, y2) = (moved(1e-3), moved(-2e-3));
        let (yp1, yp2) = (vec![0.5; n], vec![-0.25; n]);
        let mut r = vec![0.0; n];
        net.residual(0.1, &y1, &yp1, &mut r).unwrap();
        let mut only = vec![f64::NAN; n];
        net.begin_correction();
        net.verify_residual(0.2, &y2, &yp2, &mut only).unwrap();
        net.begin_correction();
        net.residual(0.2, &y2, &yp2, &mut r).unwrap();
        for i in 0..n {
            if rows[i] {
                checked += 1;
                assert_eq!(
                    only[i].to_bits(),
                    r[i].to_bits(),
                    "{}: {}",
                    path.display(),
                    net.equation_name(i)
                );
            } else {
                assert!(
                    only[i].is_nan(),
                    "{}: {}",
                    path.display(),
                    net.equation_name(i)
                );
            }
        }
    }
    assert!(checked > 50, "{checked} rows checked");
}

#[test]
fn a_check_that_found_every_switch_settled_leaves_the_settling_pass_nothing() {
    // the corrector skips its settling pass where the check of the
    // corrected point found every continuous switch on the side of its
    // function's sign (`verified_settled`); a switch frozen at its flip
    // limit by a correction that went back and forth across its surface
    // is not settled, and the settling pass (which starts the flips
    // afresh) would flip it
    use hydro::core::dae::DaeSystem;
    let (mut settled, mut unsettled) = (0, 0);
    for entry in std::fs::read_dir("models").unwrap() {
        let path = entry.unwrap().path();
        let model = hydro::model::ModelFile::open(&path).unwrap();
        let mut net = model.network().unwrap();
        let n = net.len();
        let y0 = net.start();
        let at = |s: f64| -> (Vec<f64>, Vec<f64>) {
            let y = y0
                .iter()
                .enumerate()
                .map(|(i, y)| y + s * (1.0 + y.abs()) * (1.0 + i as f64 % 3.0))
                .collect();
            (y, vec![s; n])
        };
        let mut r = vec![0.0; n];
        for (a, b) in [(1e-3, -2e-3), (1e3, -1e3), (1e5, -3e4), (0.5, -0.5)] {
            let ((ya, ypa), (yb, ypb)) = (at(a), at(b));
            net.begin_correction();
            // back and forth within one correction, then the check at b
            for (y, yp) in [
                (&ya, &ypa),
                (&yb, &ypb),
                (&ya, &ypa),
                (&yb, &ypb),
                (&ya, &ypa),
            ] {
                net.residual(0.1, y, yp, &mut r).unwrap();
            }
            net.verify_residual(0.1, &yb, &ypb, &mut r).unwrap();
            if net.verified_settled() {
                settled += 1;
                assert!(
                    !net.settle_continuous(0.1, &yb, &ypb),
                    "{}: a switch moved after a settled check",
                    path.display()
                );
            } else {
                unsettled += 1;
            }
        }
    }
    assert!(
        settled > 20 && unsettled > 0,
        "{settled} settled, {unsettled} not"
    );
}

hydro::component! {
    /// Three continuous switches in a chain (not a library block): each
    /// one's function reads the side of the one before, so following them
    /// from stale sides can take more than the two passes a block gets.
    pub SwitchChain {
        inputs {
            /// The signal the chain switches on.
            S: "1",
        }
        variables {
            /// The sum of the three sides.
            y: 0.0 "1",
        }
        intermediates {
            a = if no_event(S > 0.0) { 1.0 } else { -1.0 };
            b = if no_event(S > 0.5 * a) { 1.0 } else { -1.0 };
            c = if no_event(S > 0.5 * b) { 1.0 } else { -1.0 };
        }
        equations {
            y == a + b + c;
        }
    }
}

/// A [`SwitchChain`] driven by a constant signal, its sides followed at
/// S = −0.3 (a −, b +, c −) and a new correction begun; the unknowns with
/// S = 0.3 (the others zero), and zero derivatives.
fn switch_chain_on_stale_sides() -> (hydro::core::network::Network, Vec<f64>, Vec<f64>) {
    use hydro::core::dae::DaeSystem;
    use hydro::prelude::*;
    let mut c = Circuit::new();
    let signal = c.add("signal", Source::new(Signal::Constant(0.3)));
    let chain = c.add("chain", SwitchChain::default());
    c.connect_signal(signal.Y, chain.S);
    let mut net = c.build().unwrap();
    let (n, s) = (
        net.len(),
        net.names().iter().position(|u| u == "signal.Y").unwrap(),
    );
    let at = |v: f64| {
        let mut y = vec![0.0; n];
        y[s] = v;
        y
    };
    let yp = vec![0.0; n];
    net.begin_correction();
    net.residual(0.0, &at(-0.3), &yp, &mut vec![0.0; n])
        .unwrap();
    net.begin_correction();
    (net, at(0.3), yp)
}

#[test]
fn a_check_whose_second_pass_still_changed_a_mode_is_not_settled() {
    // from the sides at S = −0.3 (a −, b +, c −), following at S = 0.3
    // sets a in the first pass and b in the second, which leaves c on the
    // side b had: the check may not claim the switches settled, and the
    // settling pass does flip c
    use hydro::core::dae::DaeSystem;
    let (mut net, after, yp) = switch_chain_on_stale_sides();
    let mut r = vec![0.0; net.len()];
    net.verify_residual(0.0, &after, &yp, &mut r).unwrap();
    assert!(!net.verified_settled());
    assert!(net.settle_continuous(0.0, &after, &yp));
    // settled now: a check there finds every switch on its side
    net.begin_correction();
    net.verify_residual(0.0, &after, &yp, &mut r).unwrap();
    assert!(net.verified_settled());
    assert!(!net.settle_continuous(0.0, &after, &yp));
}

#[test]
fn a_block_left_unsettled_gives_the_residual_of_the_sides_it_was_left_on() {
    // the case above: following at S = 0.3 from the sides at S = −0.3
    // changes a mode in each of its two passes, ending on a +, b −, c −;
    // the residual y − (a + b + c) is the law of those sides (y = 0: +1),
    // not that of the sides the second pass evaluated (a +, b +, c −: −1)
    use hydro::core::dae::DaeSystem;
    let (mut net, after, yp) = switch_chain_on_stale_sides();
    let n = net.len();
    let mut r = vec![0.0; n];
    net.residual(0.0, &after, &yp, &mut r).unwrap();
    let row = (0..n)
        .find(|&i| net.equation_name(i).contains("chain"))
        .unwrap();
    assert_eq!(r[row], 1.0, "{}", net.equation_name(row));
}
