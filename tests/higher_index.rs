//! Circuits of index two, reduced at assembly (Pantelides' algorithm and
//! dummy derivatives), against their analytic solutions; a reduced
//! circuit's iteration matrix, with a nonlinear differentiated equation,
//! against finite differences; the diagnostic of a circuit of index three,
//! which hydro does not reduce.

mod common;

use std::f64::consts::PI;

use hydro::component;
use hydro::core::network::Network;
use hydro::core::results::Results;
use hydro::prelude::*;

/// Simulates `net` to `t1` with output every millisecond, tight tolerances.
fn run_fine(net: Network, t1: f64) -> Results {
    let opts = SimOptions {
        t1,
        rtol: 1e-7,
        atol: 1e-10,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    simulate(net, &opts).unwrap()
}

/// The largest |series(name) − exact(t)| over the outputs.
fn worst(r: &Results, name: &str, exact: impl Fn(f64) -> f64) -> f64 {
    let v = r.get(name).unwrap_or_else(|| panic!("no signal {name}"));
    r.time
        .iter()
        .zip(&v)
        .map(|(t, x)| (x - exact(*t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn a_velocity_source_on_a_mass_imposes_the_force_m_dv_dt() {
    // v = A·sin(ωt) imposed on a 2 kg mass: its force is m·A·ω·cos(ωt)
    let (amp, w, m) = (0.1, 2.0 * PI * 2.0, 2.0);
    let mut c = Circuit::new();
    let s = c.add(
        "s",
        Source::new(Signal::Sine {
            amplitude: amp,
            frequency: 2.0,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let vs = c.add("vs", IdealTranslationalVelocitySource::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    let mass = c.add("m", Mass::default().mass(m));
    c.connect_signal(s.Y, vs.S);
    c.connect(vs.C, frame.R);
    c.connect(vs.R, mass.M);
    let net = c.build().unwrap();
    assert!(net.high_index());
    assert_eq!(net.index_diagnostic(), None);
    let red = net.index_reduction().expect("reduced");
    assert!(
        red.differentiated.iter().any(|e| e.contains("`vs`"))
            && red.dummy_derivatives.iter().any(|d| d == "der(m.v)"),
        "{red:?}"
    );
    let r = run_fine(net, 1.0);
    let force = |t: f64| m * amp * w * (w * t).cos();
    let err = worst(&r, "m.f", force);
    assert!(err < 1e-5 * m * amp * w, "force off by {err}");
    let err = worst(&r, "m.v", |t| amp * (w * t).sin());
    assert!(err < 1e-9, "velocity off by {err}");
}

#[test]
fn a_pressure_source_straight_on_a_chamber_sets_its_compressibility_flow() {
    // p = p0 + P·sin(ωt) on a rigid chamber of pure liquid: q = (V/E)·dp/dt
    let (p0, amp, w, vol, e) = (1e6, 2e5, 2.0 * PI * 5.0, 1e-4, 1.5e9);
    let mut c = Circuit::new();
    let s = c.add(
        "p",
        Source::new(Signal::Sine {
            amplitude: amp,
            frequency: 5.0,
            phase: 0.0,
            bias: p0,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add(
        "fluid",
        CustomHydraulicFluid::default()
            .bulk_modulus(e)
            .trapped_air(0.0),
    );
    let ch = c.add("chamber", ConstantVolumeChamber::default().volume(vol));
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, ch.A);
    c.connect(fluid.A, ch.A);
    let net = c.build().unwrap();
    let red = net.index_reduction().expect("reduced");
    assert!(
        red.dummy_derivatives.iter().any(|d| d == "der(chamber.p)"),
        "{red:?}"
    );
    let r = run_fine(net, 0.4);
    let q = |t: f64| vol / e * amp * w * (w * t).cos();
    let err = worst(&r, "chamber.q", q);
    assert!(err < 1e-5 * vol / e * amp * w, "flow off by {err}");
    let err = worst(&r, "chamber.p", |t| p0 + amp * (w * t).sin());
    assert!(err < 1e-6 * p0, "pressure off by {err}");
}

#[test]
fn inertias_coupled_by_a_gear_box_accelerate_as_one() {
    // a torque T on J1 at S, J2 at O, ω_S = N·ω_O: the power balance
    // T·ω_S = (J1 + J2/N²)·ω_S·ω_S' gives ω_S = T·t/(J1 + J2/N²)
    let (torque, j1, j2, n) = (2.0, 0.01, 0.5, 5.0);
    let mut c = Circuit::new();
    let s = c.add("T", Source::new(Signal::Constant(torque)));
    let ts = c.add("ts", IdealTorqueSource::default());
    let case = c.add("case", MechanicalRotationalReference);
    let in_shaft = c.add("j1", Inertia::default().inertia(j1));
    let out_shaft = c.add("j2", Inertia::default().inertia(j2));
    let gear = c.add("gear", GearBox::default().ratio(n));
    c.connect_signal(s.Y, ts.S);
    c.connect(ts.C, case.R);
    c.connect(ts.R, in_shaft.I);
    c.connect(in_shaft.I, gear.S);
    c.connect(gear.O, out_shaft.I);
    let r = run_fine(c.build().unwrap(), 1.0);
    let a = torque / (j1 + j2 / (n * n));
    let err = worst(&r, "j1.w", |t| a * t);
    assert!(err < 1e-6 * a, "input shaft off by {err}");
    let err = worst(&r, "j2.w", |t| a * t / n);
    assert!(err < 1e-6 * a, "output shaft off by {err}");
}

/// An ideal pressure source straight on a cylinder's rod-side chamber: the
/// chamber's pressure is a state that the source fixes.
fn source_on_chamber() -> Circuit {
    let mut c = Circuit::new();
    let s = c.add("p", Source::new(Signal::Constant(1e6)));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let cyl = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default().x0(0.05),
    );
    let feed = c.add("feed", FixedOrifice::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    let load = c.add("load", Mass::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, cyl.B);
    c.connect(src.P, feed.A);
    c.connect(feed.B, cyl.A);
    c.connect(fluid.A, cyl.A);
    c.connect(cyl.C, frame.R);
    c.connect(cyl.R, load.M);
    c
}

#[test]
fn a_source_on_a_cylinder_chamber_holds_its_pressure() {
    let net = source_on_chamber().build().unwrap();
    assert!(net.high_index());
    let red = net.index_reduction().expect("reduced");
    assert!(
        red.dummy_derivatives
            .iter()
            .any(|d| d.starts_with("der(cylinder.")),
        "{red:?}"
    );
    // through the stroke end: the piston comes to rest on its stop, both
    // chambers at the source pressure (no flow through the feed orifice),
    // the stop carrying p·(A_A − A_B) = 1e6·(1e-3 − 5e-5) = 950 N
    let r = run_fine(net, 0.2);
    let err = worst(&r, "cylinder.B.p", |_| 1e6);
    assert!(err < 1e-3, "rod-side pressure off by {err}");
    let last = |name: &str| *r.get(name).unwrap().last().unwrap();
    assert!(
        last("load.v").abs() < 1e-6,
        "still moving at {}",
        last("load.v")
    );
    assert!((last("cylinder.A.p") / 1e6 - 1.0).abs() < 1e-6);
    let f = last("cylinder.stop.f").abs();
    assert!((f / 950.0 - 1.0).abs() < 1e-3, "stop force {f}");
}

component! {
    /// A position constraint (not a library block): the port's position x,
    /// with der(x) = R.v, is set to S.
    pub PositionSource {
        nodes {
            /// The driven port.
            R: Translational,
        }
        inputs {
            /// Position.
            S: "m",
        }
        variables {
            /// Force into the port.
            f: 0.0 "N",
            /// Position.
            x: 0.0 "m",
        }
        branches { f: R.f -> *; }
        equations {
            der(x) == R.v;
            x == S;
        }
    }
}

component! {
    /// A velocity constraint nonlinear in its input (not a library
    /// block): the port's velocity is S²/v0, so that the equation the
    /// reduction differentiates, R.v' = 2·S·S'/v0, depends on S itself.
    pub SquareVelocitySource {
        parameters {
            /// The velocity scale.
            v0: 1.0 "m/s",
        }
        nodes {
            /// The driven port.
            R: Translational,
        }
        inputs {
            /// The velocity whose square over v0 is the port's.
            S: "m/s",
        }
        variables {
            /// Force into the port.
            f: 0.0 "N",
        }
        branches { f: R.f -> *; }
        equations {
            R.v == S * S / v0;
        }
    }
}

#[test]
fn a_reduced_circuits_matrix_with_a_nonlinear_differentiated_equation_matches_finite_differences() {
    // the demos' differentiated equations are linear, whose time
    // derivatives' values with respect to y' repeat those of the
    // equations with respect to y; this one's depend on S, so a matrix
    // reading the wrong block values, or none, is off
    let mut c = Circuit::new();
    let s = c.add(
        "s",
        Source::new(Signal::Sine {
            amplitude: 0.5,
            frequency: 1.0,
            phase: 0.3,
            bias: 0.2,
        }),
    );
    let v = c.add("v", SquareVelocitySource::default());
    let mass = c.add("m", Mass::default().mass(2.0));
    c.connect_signal(s.Y, v.S);
    c.connect(v.R, mass.M);
    let mut net = c.build().unwrap();
    assert!(net.index_reduction().is_some());
    let nonzero = common::assert_matrix_matches_finite_differences(&mut net, "square velocity");
    assert!(nonzero > 5, "{nonzero} non-zero entries checked");
}

#[test]
fn a_position_constraint_on_a_mass_is_diagnosed_as_index_three() {
    let mut c = Circuit::new();
    let s = c.add(
        "s",
        Source::new(Signal::Sine {
            amplitude: 0.01,
            frequency: 1.0,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let pos = c.add("pos", PositionSource::default());
    let mass = c.add("m", Mass::default());
    c.connect_signal(s.Y, pos.S);
    c.connect(pos.R, mass.M);
    let net = c.build().unwrap();
    assert!(net.high_index());
    assert_eq!(net.index_reduction(), None);
    let note = net.index_diagnostic().expect("a diagnostic");
    assert!(
        note.contains("index three") && note.contains("`pos` equation 0") && note.contains("pos.x"),
        "{note}"
    );
    let Err(e) = simulate(net, &SimOptions::default()) else {
        panic!("an index-3 circuit was simulated")
    };
    assert!(e.reason.contains("index three"), "{}", e.reason);
    assert_eq!(e.t, 0.0);
}

#[test]
fn an_index_one_circuit_is_not_reduced() {
    let mut c = Circuit::new();
    let s = c.add("p", Source::new(Signal::Constant(1e6)));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    let o = c.add("orifice", FixedOrifice::default());
    let ch = c.add("chamber", ConstantVolumeChamber::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, o.A);
    c.connect(o.B, ch.A);
    c.connect(fluid.A, ch.A);
    let net = c.build().unwrap();
    assert!(!net.high_index());
    assert_eq!(net.index_diagnostic(), None);
    assert_eq!(net.index_reduction(), None);
}
