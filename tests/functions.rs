//! DSL functions (`function!`): a law written once with its units,
//! inlined where a component calls it, with a default argument, a call of
//! another function, and conditions that become the caller's events.
//! Checked against the law evaluated by hand along a pressure ramp.

use hydro::core::component::Block;
use hydro::prelude::*;
use hydro::{component, function};

function! {
    /// A dead band of half-width w: zero within ±w, the excess beyond.
    fn dead_band(x: "Pa", w: "Pa" = 1e4 "Pa") -> "Pa" {
        if x > w {
            x - w
        } else if x < -w {
            x + w
        } else {
            0.0
        }
    }
}

function! {
    /// A linear conductance k behind a dead band.
    fn band_flow(p: "Pa", k: "m^3/s/Pa") -> "m^3/s" {
        k * dead_band(p)
    }
}

component! {
    /// A conductance that passes nothing within 0.1 bar of balance.
    pub Band {
        nodes {
            /// Inlet.
            A: Hydraulic,
            /// Outlet.
            B: Hydraulic,
        }
        parameters {
            /// Conductance beyond the band.
            k: 1e-10 "m^3/s/Pa",
        }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        equations { q == band_flow(A.p - B.p, k); }
    }
}

#[test]
fn a_function_is_inlined_with_its_defaults_calls_and_events() {
    // the dead band's two conditions are the block's two relations, events
    assert_eq!(Band::default().info().relations.len(), 2);
    let mut c = Circuit::new();
    let ramp = c.add(
        "ramp",
        Source::new(Signal::Ramp {
            slope: 1e5,
            start: 0.0,
            offset: -5e4,
        }),
    );
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let band = c.add("band", Band::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(ramp.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, band.A);
    c.connect(band.B, tank.A);
    c.connect(fluid.A, tank.A);
    let opts = SimOptions {
        t1: 1.0,
        // flows of 1e-6 m^3/s: an absolute tolerance well below them
        atol: 1e-12,
        output_step: Some(0.05),
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    assert_eq!(r.stats.roots, 2, "the band's two edges are located events");
    let q = r.get("band.q").unwrap();
    for (t, q) in r.time.iter().zip(&q) {
        let p = 1e5 * t - 5e4;
        let by_hand = 1e-10
            * if p > 1e4 {
                p - 1e4
            } else if p < -1e4 {
                p + 1e4
            } else {
                0.0
            };
        assert!(
            (q - by_hand).abs() < 1e-6 * 4e-6,
            "t = {t}: {q} vs {by_hand}"
        );
    }
}
