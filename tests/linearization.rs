//! Linearisation at an operating point against closed forms: the
//! hydraulic spring of a mass on a closed chamber, an RC charge, and the
//! linear model's frequency response.

mod common;

use hydro::core::network::{Complex, OperatingPoint, linearize};
use hydro::prelude::*;

/// A mass `m` pushed by a converter of area `area` on a closed chamber of
/// `vol` filled with pure liquid of modulus `e`, a damper `d` to the frame.
fn mass_on_oil(m: f64, area: f64, vol: f64, e: f64, d: f64) -> Circuit {
    let mut c = Circuit::new();
    let chamber = c.add("chamber", ConstantVolumeChamber::default().volume(vol));
    let piston = c.add(
        "piston",
        TranslationalHydroMechanicalConverter::default().area(area),
    );
    let mass = c.add("mass", Mass::default().mass(m));
    let damper = c.add("damper", TranslationalDamper::default().d(d));
    let frame = c.add("frame", MechanicalTranslationalReference);
    let fluid = c.add(
        "fluid",
        CustomHydraulicFluid::default()
            .bulk_modulus(e)
            .trapped_air(0.0),
    );
    c.connect(piston.A, chamber.A);
    c.connect(fluid.A, chamber.A);
    c.connect(piston.R, mass.M);
    c.connect(piston.C, frame.R);
    c.connect(damper.R, mass.M);
    c.connect(damper.C, frame.R);
    c
}

#[test]
fn a_mass_on_a_closed_chamber_rings_at_its_hydraulic_spring() {
    // ω² = E·A²/(V·m) = 1e4 for A = 1e-3 m², V = 1e-3 m³, m = 100 kg,
    // E = 1e9 Pa; a damper d adds −d/(2m) to the real part
    let (m, area, vol, e) = (100.0, 1e-3, 1e-3, 1e9);
    for d in [0.0, 2000.0] {
        let net = mass_on_oil(m, area, vol, e, d).build().unwrap();
        let (mut net, point) = OperatingPoint::steady(net, 0.0).unwrap();
        let lin = linearize(&mut net, &point, &[], &["mass.v"]).unwrap();
        let modes = lin.modes().unwrap();
        let w0 = (e * area * area / (vol * m)).sqrt();
        assert!((w0 - 100.0).abs() < 1e-9);
        let sigma = -d / (2.0 * m);
        let wd = (w0 * w0 - sigma * sigma).sqrt();
        let pair: Vec<_> = modes.iter().filter(|x| x.value.im.abs() > 1.0).collect();
        assert_eq!(pair.len(), 2, "{modes:?}");
        for x in pair {
            // the oil column's spring and the mass share the mode evenly
            let names: Vec<&str> = x.dominant.iter().map(|(n, _)| n.as_str()).collect();
            assert!(
                names.len() == 2 && names.contains(&"mass.v") && names.contains(&"chamber.p"),
                "{:?}",
                x.dominant
            );
            assert!(x.dominant.iter().all(|(_, p)| (p - 0.5).abs() < 1e-6));
            assert!((x.value.re - sigma).abs() < 1e-6 * w0, "{:?}", x.value);
            assert!((x.value.im.abs() - wd).abs() < 1e-6 * w0, "{:?}", x.value);
            assert!((x.natural_frequency - w0).abs() < 1e-6 * w0);
            assert!((x.damping - d / (2.0 * (e * area * area / vol * m).sqrt())).abs() < 1e-9);
        }
    }
}

#[test]
fn an_rc_charge_has_one_eigenvalue_at_minus_one_over_tau_and_its_first_order_response() {
    // a pure-liquid chamber (V/E) fed through a laminar resistance R from
    // a pressure source: τ = R·V/E, G(jω) = 1/(1 + jωτ) from source to pressure
    let (r, vol, e, p0) = (1e10, 1e-4, 1.5e9, 1e6);
    let liquid = CustomHydraulicFluid::default()
        .bulk_modulus(e)
        .trapped_air(0.0);
    let (c, _) = common::rc_charge(Signal::Constant(p0), r, vol, liquid);
    let (mut net, point) = OperatingPoint::steady(c.build().unwrap(), 0.0).unwrap();
    let p = net.names().iter().position(|n| n == "chamber.p").unwrap();
    assert!(
        (point.y[p] - p0).abs() < 1e-3,
        "steady pressure {}",
        point.y[p]
    );
    let lin = linearize(&mut net, &point, &["level"], &["chamber.p"]).unwrap();
    let tau = r * vol / e;
    let modes = lin.modes().unwrap();
    assert_eq!(modes.len(), 1, "{modes:?}");
    assert!(
        (modes[0].value.re * tau + 1.0).abs() < 1e-9,
        "{:?}",
        modes[0]
    );
    assert!(modes[0].value.im.abs() < 1e-9 / tau);
    let omegas = [0.0, 1.0 / tau, 10.0 / tau];
    let g = lin.frequency_response(0, 0, &omegas).unwrap();
    for (w, g) in omegas.iter().zip(&g) {
        let by_hand = Complex::new(1.0, 0.0) / Complex::new(1.0, w * tau);
        assert!((g - by_hand).norm() < 1e-9, "ω {w}: {g} vs {by_hand}");
    }
    // the Bode table: −3 dB and −45° at the corner 1/(2πτ) Hz
    let corner = 1.0 / (2.0 * std::f64::consts::PI * tau);
    let bode = lin.bode(0, 0, &[corner / 100.0, corner]).unwrap();
    assert!(bode.magnitude_db[0].abs() < 1e-3 && (bode.phase_deg[0] + 0.573).abs() < 1e-2);
    assert!((bode.magnitude_db[1] + 10.0 * 2f64.log10()).abs() < 1e-9);
    assert!(
        (bode.phase_deg[1] + 45.0).abs() < 1e-9,
        "{:?}",
        bode.phase_deg
    );
    assert!(
        bode.to_csv()
            .starts_with("frequency [Hz],magnitude [dB],phase [deg]\n")
    );
    // the reduced form, in the one state: p' = (u − p)/τ
    let ss = lin.reduced().unwrap();
    assert_eq!(ss.states, vec![("chamber.p".to_string(), "Pa".to_string())]);
    assert!((ss.a[(0, 0)] * tau + 1.0).abs() < 1e-9 && (ss.b[(0, 0)] * tau - 1.0).abs() < 1e-9);
    assert!((ss.c[(0, 0)] - 1.0).abs() < 1e-12 && ss.d[(0, 0)].abs() < 1e-12);
    // bad names are refused by name
    let err = linearize(&mut net, &point, &["r"], &[]).unwrap_err();
    assert!(err.contains("`r`"), "{err}");
    let err = linearize(&mut net, &point, &[], &["nowhere.p"]).unwrap_err();
    assert!(err.contains("`nowhere.p`"), "{err}");
}

#[test]
fn a_segmented_pipeline_closed_at_one_end_rings_as_its_lumped_ladder() {
    // N segments of a nearly inviscid pure liquid, the inlet held at a
    // pressure, the outlet on a small closed chamber: the ladder of N + 1
    // inertias L = ρ·(ℓ/(N+1))/A and N chambers C = (A·ℓ/N)/E (the
    // block's own split), plus the end chamber, built here by hand
    let (n, d, len, rho, e, v_end) = (5usize, 0.01, 5.0, 850.0, 1.5e9, 1e-6);
    let mut c = Circuit::new();
    let level = c.add("level", Source::new(Signal::Constant(1e5)));
    let source = c.add("source", IdealHydraulicPressureSource::default());
    let pipe = c.add(
        "pipe",
        SegmentedPipeline::default()
            .segments(n as i64)
            .diameter(d)
            .length(len)
            .length_eq(0.0),
    );
    let end = c.add("end", ConstantVolumeChamber::default().volume(v_end));
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add(
        "fluid",
        CustomHydraulicFluid::default()
            .density(rho)
            .viscosity(1e-12)
            .bulk_modulus(e)
            .trapped_air(0.0),
    );
    c.connect_signal(level.Y, source.S);
    c.connect(source.T, tank.A);
    c.connect(source.P, pipe.A);
    c.connect(pipe.B, end.A);
    c.connect(fluid.A, end.A);
    let (mut net, point) = OperatingPoint::steady(c.build().unwrap(), 0.0).unwrap();
    let lin = linearize(&mut net, &point, &[], &[]).unwrap();
    let mut ours: Vec<f64> = lin
        .modes()
        .unwrap()
        .iter()
        .filter(|m| m.value.im > 0.0)
        .map(|m| m.value.im)
        .collect();
    ours.sort_by(f64::total_cmp);
    // the ladder, lossless: L·q' = Kᵀ·p, C·p' = −K·q with K the node-branch
    // incidence (nodes 1..N and the end, branches q₀..q_N; the inlet
    // held), so ω² are the eigenvalues of the symmetric
    // C^(−1/2)·K·L⁻¹·Kᵀ·C^(−1/2)
    let area = std::f64::consts::PI * d * d / 4.0;
    let l = rho * (len / (n as f64 + 1.0)) / area;
    let caps: Vec<f64> = (0..=n)
        .map(|k| {
            if k < n {
                area * len / n as f64 / e
            } else {
                v_end / e
            }
        })
        .collect();
    let mut k = nalgebra::DMatrix::<f64>::zeros(n + 1, n + 1);
    for b in 0..=n {
        // branch b runs from node b (the inlet for b = 0) into node b + 1
        k[(b, b)] += 1.0;
        if b > 0 {
            k[(b - 1, b)] -= 1.0;
        }
    }
    let s = nalgebra::DMatrix::from_fn(n + 1, n + 1, |i, j| {
        (0..=n).map(|b| k[(i, b)] * k[(j, b)] / l).sum::<f64>() / (caps[i] * caps[j]).sqrt()
    });
    let mut ladder: Vec<f64> = s
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .map(|w2| w2.sqrt())
        .collect();
    ladder.sort_by(f64::total_cmp);
    assert_eq!(ours.len(), ladder.len(), "{ours:?} vs {ladder:?}");
    for (w, by_hand) in ours.iter().zip(&ladder) {
        assert!((w / by_hand - 1.0).abs() < 1e-6, "{w} vs {by_hand} rad/s");
    }
}

/// A chamber with entrained air (its modulus rises with pressure) charged
/// through a resistance from `p0`, stepping by `step` at 1 ms.
fn gas_charge(p0: f64, step: f64) -> Circuit {
    let level = Signal::Step {
        time: 1e-3,
        before: p0,
        after: p0 + step,
    };
    let gas = CustomHydraulicFluid::default().trapped_air(0.05);
    let (mut c, chamber) = common::rc_charge(level, 1e10, 1e-4, gas);
    let config = c.add("config", SolverConfiguration::default().steady_state(true));
    c.connect(config.A, chamber);
    c
}

#[test]
fn the_linear_step_response_agrees_with_the_nonlinear_run_to_the_step_squared() {
    // the gas makes the chamber's capacity depend on its pressure: the
    // linear model around 0.2 MPa is exact only to first order in the step
    let p0 = 2e5;
    let (mut net, point) =
        OperatingPoint::steady(gas_charge(p0, 0.0).build().unwrap(), 0.0).unwrap();
    let lin = linearize(&mut net, &point, &["level"], &["chamber.p"]).unwrap();
    let ss = lin.reduced().unwrap();
    let times: Vec<f64> = (1..=40).map(|k| k as f64 * 2.5e-3).collect();
    let unit = ss.step_response(0, 0, &times).unwrap();
    let worst = |step: f64| {
        let opts = SimOptions {
            t1: 0.101,
            output_step: Some(1e-4),
            rtol: 1e-9,
            atol: 1e-9,
            ..SimOptions::default()
        };
        let r = simulate(gas_charge(p0, step).build().unwrap(), &opts).unwrap();
        let p = r.get("chamber.p").unwrap();
        times
            .iter()
            .zip(&unit)
            .map(|(t, u)| {
                let k = r
                    .time
                    .iter()
                    .position(|s| (s - (t + 1e-3)).abs() < 1e-9)
                    .unwrap();
                (p[k] - p0 - step * u).abs()
            })
            .fold(0.0, f64::max)
    };
    let (e1, e2) = (worst(2e3), worst(4e3));
    // the difference is second order: doubling the step quadruples it
    assert!(e1 < 1e-2 * 2e3, "{e1}");
    assert!((e2 / e1 - 4.0).abs() < 0.5, "{e1} {e2}: ratio {}", e2 / e1);
}
