//! A domain declared by the user, not the library: a thermal network
//! (temperature across, heat flow through) with a thermal mass, a
//! conductive resistance and an ideal temperature source, written in this
//! file as an author of a new domain would, and checked against the
//! analytic cooling of a lumped mass.

use hydro::core::component::domain::DomainType;
use hydro::core::component::{Block, Domain};
use hydro::prelude::*;
use hydro::{component, domain};

domain! {
    /// The thermal domain: temperature across, heat flow through.
    pub Thermal {
        across T: "K",
        through Q: "W",
    }
}

component! {
    /// Thermal mass: C dT/dt = Q, the heat flowing in.
    pub ThermalMass {
        nodes {
            /// The mass's port.
            M: Thermal,
        }
        parameters {
            /// Heat capacity.
            capacity: 100.0 "J/K",
            /// Initial temperature.
            t0: 300.0 "K",
        }
        checks { capacity > 0.0; }
        variables {
            /// Heat flow into the mass.
            q: 0.0 "W",
            /// Temperature.
            temp: t0 "K" high,
        }
        branches { q: M.Q -> *; }
        equations {
            temp == M.T;
            capacity * der(temp) == q;
        }
    }
}

component! {
    /// Conductive heat transfer: Q = (T_A - T_B) / R.
    pub ThermalResistance {
        nodes {
            /// Hot side.
            A: Thermal,
            /// Cold side.
            B: Thermal,
        }
        parameters {
            /// Thermal resistance.
            resistance: 0.5 "K/W",
        }
        checks { resistance > 0.0; }
        variables {
            /// Heat flow from A to B.
            q: 0.0 "W",
        }
        branches { q: A.Q -> B.Q; }
        equations {
            A.T - B.T == resistance * q;
        }
    }
}

component! {
    /// Ideal temperature source: holds its port at a temperature.
    pub IdealTemperatureSource {
        nodes {
            /// The held port.
            A: Thermal,
        }
        parameters {
            /// Temperature.
            temperature: 350.0 "K",
        }
        variables {
            /// Heat flow delivered at A.
            q: 0.0 "W",
        }
        branches { q: * -> A.Q; }
        equations {
            A.T == temperature;
        }
    }
}

#[test]
fn a_thermal_mass_warms_as_its_time_constant_says() {
    // T(t) = Ts + (T0 - Ts) exp(-t / (R C)), R C = 0.5 K/W * 100 J/K = 50 s
    let (t0, ts, r, cap) = (300.0, 350.0, 0.5, 100.0);
    let mut c = Circuit::new();
    let src = c.add("src", IdealTemperatureSource::default().temperature(ts));
    let wall = c.add("wall", ThermalResistance::default().resistance(r));
    let mass = c.add("mass", ThermalMass::default().capacity(cap).t0(t0));
    c.connect(src.A, wall.A);
    c.connect(wall.B, mass.M);
    let opts = SimOptions {
        t1: 200.0,
        rtol: 1e-7,
        atol: 1e-9,
        output_step: Some(1.0),
        ..SimOptions::default()
    };
    let out = simulate(c.build().unwrap(), &opts).unwrap();
    let tau = r * cap;
    let temp = out.get("mass.temp").unwrap();
    let flow = out.get("wall.q").unwrap();
    for ((t, temp), flow) in out.time.iter().zip(&temp).zip(&flow) {
        let exact = ts + (t0 - ts) * (-t / tau).exp();
        assert!(
            (temp - exact).abs() < 1e-4,
            "T({t}) = {temp}, exact {exact}"
        );
        let q = (ts - exact) / r;
        assert!((flow - q).abs() < 1e-4, "Q({t}) = {flow}, exact {q}");
    }
}

#[test]
fn a_declared_domain_is_data_the_runtime_reads() {
    let d: Domain = Thermal::DOMAIN;
    assert_eq!(d.name, "thermal");
    assert_eq!(d.variables(), ("T", "K", "Q", "W"));
    // the ports of a block carry it: `hydro blocks --json` lists them so
    let info = ThermalResistance::default().info();
    assert!(info.nodes.iter().all(|n| n.domain == d));
    assert_eq!(info.nodes[0].domain.name(), "thermal");
    // and the library's domains are declared the same way
    assert_eq!(Hydraulic::DOMAIN.variables(), ("p", "Pa", "q", "m^3/s"));
    assert_ne!(Hydraulic::DOMAIN, d);
    // only the hydraulic domain carries a fluid
    let carries = |d: Domain| d.fluid;
    assert!(carries(Hydraulic::DOMAIN) && !carries(d));
}
