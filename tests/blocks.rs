//! Block behaviour against the manual's equations evaluated by hand, bad
//! parameters, structural errors, every block's Jacobian against finite
//! differences of its residual, in every mode, and every demo circuit's
//! assembled iteration matrix against finite differences of the circuit's
//! residual.

mod common;

use hydro::core::component::{Block, Eval};
use hydro::core::fluid::FluidProps;
use hydro::core::network::BuildError;
use hydro::prelude::*;

fn blocks() -> Vec<Box<dyn Block>> {
    // every catalog block, plus the variants whose equations differ by option
    let mut v: Vec<Box<dyn Block>> = hydro::lib::catalog::catalog()
        .iter()
        .filter_map(|e| e.make.map(|m| m()))
        .collect();
    v.push(Box::new(
        ConstantVolumeChamber::default()
            .spec("By length and diameter")
            .wall("Compliant"),
    ));
    for option in [
        "By area vs. opening table",
        "By pressure-flow characteristic",
    ] {
        v.push(Box::new(
            VariableOrifice::default().parameterization(option),
        ));
    }
    for m in ["Cubic", "Spline"] {
        v.push(Box::new(PsLookupTable1d::default().method(m)));
        v.push(Box::new(PsLookupTable2d::default().method(m)));
    }
    v
}

/// A small deterministic generator (no dependency).
fn rand(seed: &mut u64) -> f64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    (*seed % 1_000_000) as f64 / 1_000_000.0
}

/// A vector function of (y, y').
type VectorFn<'a> = &'a dyn Fn(&[f64], &[f64]) -> Vec<f64>;

/// A block's Jacobian values over its patterns checked against central
/// differences of `eval` (rows `rows` of a vector function of y and y'),
/// relative to each row's largest exact entry; a Richardson-extrapolated
/// difference is accepted too, and one-sided differences where a table
/// breakpoint (not an event) sits within the step.
#[allow(clippy::too_many_arguments)]
fn check_jacobian(
    what: &str,
    y: &[f64],
    yp: &[f64],
    eval: VectorFn,
    rows: &[usize],
    (jac_y, jy): (&[(u32, u32)], &[f64]),
    (jac_yp, jyp): (&[(u32, u32)], &[f64]),
) {
    let r0 = eval(y, yp);
    let mut row_max = vec![0.0f64; r0.len()];
    for (pat, vals) in [(jac_y, jy), (jac_yp, jyp)] {
        for ((i, _), v) in pat.iter().zip(vals.iter()) {
            row_max[*i as usize] = row_max[*i as usize].max(v.abs());
        }
    }
    for (prime, pattern, vals) in [(false, jac_y, jy), (true, jac_yp, jyp)] {
        for j in 0..y.len() {
            let h = 1e-6 * (1.0 + if prime { yp[j] } else { y[j] }.abs());
            let moved = |delta: f64| {
                let (mut y2, mut yp2) = (y.to_vec(), yp.to_vec());
                if prime {
                    yp2[j] += delta
                } else {
                    y2[j] += delta
                }
                eval(&y2, &yp2)
            };
            let (rp, rm) = (moved(h), moved(-h));
            let (rp2, rm2) = (moved(h / 2.0), moved(-h / 2.0));
            for &i in rows {
                let fd = (rp[i] - rm[i]) / (2.0 * h);
                // Richardson's extrapolation, for steep laws (sqrt near zero)
                let fd4 = (4.0 * (rp2[i] - rm2[i]) / h - fd) / 3.0;
                let one_sided = [fd4, (rp[i] - r0[i]) / h, (r0[i] - rm[i]) / h];
                let exact: f64 = pattern
                    .iter()
                    .zip(vals.iter())
                    .filter(|((pi, pj), _)| *pi as usize == i && *pj as usize == j)
                    .map(|(_, v)| *v)
                    .sum();
                let tol = 1e-6 * (1.0 + row_max[i]);
                assert!(
                    (fd - exact).abs() <= tol || one_sided.iter().any(|d| (d - exact).abs() <= tol),
                    "{what}{i}/d {}{j} = {exact}, finite difference {fd} at y {y:?}",
                    if prime { "der " } else { "" },
                );
            }
        }
    }
}

/// Calls `check` at three random points of every block in every mode
/// combination whose residual is finite there (a mode combination can put
/// the state outside the selected branch's domain, as acos beyond ±1);
/// `check` gets the block, the point and the modes.
fn at_every_block_point(check: impl Fn(&dyn Block, &Eval)) {
    let fluid = FluidProps::default();
    let mut seed = 0x9e3779b97f4a7c15;
    for mut b in blocks() {
        b.prepare().unwrap();
        let info = b.info();
        let n = info.slots();
        let nrel = info.relations.len();
        let mut discrete = vec![0.0; info.discrete.len()];
        b.discrete_start(&mut discrete);
        let mut checked = 0;
        for mask in 0..(1u32 << nrel) {
            let modes: Vec<bool> = (0..nrel).map(|k| mask & (1 << k) != 0).collect();
            for _ in 0..3 {
                // scale: pressures ~1e6, flows ~1e-4, lengths ~1e-3
                // lengths and openings span 0..6e-3 and 0..6 alternately
                let span = if seed % 2 == 0 { 6.0 } else { 6e-3 };
                let y: Vec<f64> = (0..n).map(|_| 1e-5 + span * rand(&mut seed)).collect();
                let yp: Vec<f64> = (0..n).map(|_| rand(&mut seed) - 0.5).collect();
                let e = Eval {
                    t: 0.3,
                    y: &y,
                    yp: &yp,
                    modes: &modes,
                    discrete: &discrete,
                    fluid: &fluid,
                };
                let mut r0 = vec![0.0; info.variables.len()];
                b.residual(&e, &mut r0);
                if r0.iter().any(|v| !v.is_finite()) {
                    continue;
                }
                checked += 1;
                check(b.as_ref(), &e);
            }
        }
        assert!(
            checked > 0,
            "{}: no point in the domain was checked",
            info.name
        );
    }
}

/// The residual of `b` at (t, y, y') with the modes and discrete values of `e`.
fn residual_at(b: &dyn Block, e: &Eval, t: f64, y: &[f64], yp: &[f64]) -> Vec<f64> {
    let mut r = vec![0.0; b.info().variables.len()];
    b.residual(&Eval { t, y, yp, ..*e }, &mut r);
    r
}

#[test]
fn every_block_jacobian_matches_finite_differences() {
    at_every_block_point(|b, e| {
        let info = b.info();
        let mut jy = vec![0.0; info.jac_y.len()];
        let mut jyp = vec![0.0; info.jac_yp.len()];
        b.jacobian(e, &mut jy, &mut jyp);
        let rows: Vec<usize> = (0..info.variables.len()).collect();
        check_jacobian(
            &format!("{}: d r", info.name),
            e.y,
            e.yp,
            &|y, yp| residual_at(b, e, e.t, y, yp),
            &rows,
            (info.jac_y, &jy),
            (info.jac_yp, &jyp),
        );
    });
}

/// The one evaluation of a block's residual and zero-crossing functions
/// that following its continuous switches makes is, to the bit, the
/// residual and the functions evaluated each on its own, in every mode.
#[test]
fn every_blocks_residual_with_its_crossings_is_each_alone_to_the_bit() {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    at_every_block_point(|b, e| {
        let info = b.info();
        let (nv, nr) = (info.variables.len(), info.relations.len());
        let (mut r, mut g) = (vec![0.0; nv], vec![0.0; nr]);
        b.residual(e, &mut r);
        b.zero_crossings(e, &mut g);
        let (mut r2, mut g2) = (vec![1.0; nv], vec![1.0; nr]);
        b.residual_crossings(e, &mut r2, &mut g2);
        assert_eq!(
            bits(&r),
            bits(&r2),
            "{}: residual, modes {:?}",
            info.name,
            e.modes
        );
        assert_eq!(
            bits(&g),
            bits(&g2),
            "{}: crossings, modes {:?}",
            info.name,
            e.modes
        );
    });
}

#[test]
fn every_block_time_derivative_matches_finite_differences_along_the_trajectory() {
    at_every_block_point(|b, e| {
        let info = b.info();
        let nv = info.variables.len();
        let rows: Vec<usize> = info.dt.equations.iter().map(|i| *i as usize).collect();
        // every equation free of slot derivatives has its time derivative
        for i in 0..nv {
            let has_yp = info.jac_yp.iter().any(|(r, _)| *r as usize == i);
            assert_eq!(
                rows.contains(&i),
                !has_yp,
                "{}: equation {i} is listed for index reduction: {}",
                info.name,
                !has_yp
            );
        }
        let time_derivative = |y: &[f64], yp: &[f64]| {
            let mut d = vec![0.0; nv];
            b.time_derivative(&Eval { y, yp, ..*e }, &mut d);
            d
        };
        // dF/dt = (F(t + h, y + h·y') − F(t − h, y − h·y')) / 2h
        let d = time_derivative(e.y, e.yp);
        let h = 1e-6;
        let along = |s: f64| {
            let y: Vec<f64> = e.y.iter().zip(e.yp).map(|(y, v)| y + s * v).collect();
            residual_at(b, e, e.t + s, &y, e.yp)
        };
        let (rp, r0, rm) = (along(h), along(0.0), along(-h));
        for &i in &rows {
            let fd = (rp[i] - rm[i]) / (2.0 * h);
            let one_sided = [(rp[i] - r0[i]) / h, (r0[i] - rm[i]) / h];
            let tol = 1e-6 * (1.0 + d[i].abs() + r0[i].abs());
            assert!(
                (fd - d[i]).abs() <= tol || one_sided.iter().any(|s| (s - d[i]).abs() <= tol),
                "{}: dt r{i} = {}, finite difference {fd} at y {:?}",
                info.name,
                d[i],
                e.y
            );
        }
        let mut jy = vec![0.0; info.dt.jac_y.len()];
        let mut jyp = vec![0.0; info.dt.jac_yp.len()];
        b.time_derivative_jacobian(e, &mut jy, &mut jyp);
        check_jacobian(
            &format!("{}: d dt r", info.name),
            e.y,
            e.yp,
            &time_derivative,
            &rows,
            (info.dt.jac_y, &jy),
            (info.dt.jac_yp, &jyp),
        );
    });
}

/// The jumps of `b`'s residual along each slot: every slot is swept over
/// ±10^-12 … 10^8 (40 points a decade) from random points, and every
/// interval whose change is half as large again as a neighbour's (a jump or
/// a kink) is bisected down to adjacent floating-point numbers. A law that
/// is continuous there leaves a change of round-off size; a jump stays. The
/// modes of the continuous switches (`no_event`) follow the state, as the
/// solver sets them; the event relations' modes are held, all off and all
/// on in turn, and a jump is reported when it is there in both: a mode's
/// law may jump outside the mode's own region (the slip law's sign(v) at
/// v = 0, where the stick mode holds), but what jumps whatever the event
/// modes is a `no_event` switch (or a law outside any mode) whose sides
/// disagree.
fn jumps(b: &mut dyn Block) -> Vec<String> {
    b.prepare().unwrap();
    let info = b.info();
    let (n, nv, nrel) = (info.slots(), info.variables.len(), info.relations.len());
    let fluid = FluidProps::default();
    let mut discrete = vec![0.0; info.discrete.len()];
    b.discrete_start(&mut discrete);
    let grid: Vec<f64> = (-480..=320)
        .rev()
        .map(|k| -(10f64.powf(k as f64 / 40.0)))
        .chain(std::iter::once(0.0))
        .chain((-480..=320).map(|k| 10f64.powf(k as f64 / 40.0)))
        .collect();
    let mut seed = 0x2545f4914f6cdd1d;
    let mut found = Vec::new();
    for _ in 0..2 {
        let span = if seed % 2 == 0 { 6.0 } else { 6e-3 };
        let base: Vec<f64> = (0..n).map(|_| 1e-5 + span * rand(&mut seed)).collect();
        let yp: Vec<f64> = (0..n).map(|_| rand(&mut seed) - 0.5).collect();
        // (row, slot, where, by how much) for each mode setting
        let per_modes: Vec<Vec<(usize, usize, f64, f64)>> = [false, true]
            .iter()
            .map(|on| {
                let r = |j: usize, x: f64| {
                    let mut y = base.clone();
                    y[j] = x;
                    let mut modes = vec![*on; nrel];
                    let mut g = vec![0.0; nrel];
                    // the continuous switches follow the state (twice: one's
                    // function may depend on another's side)
                    for _ in 0..2 {
                        let e = Eval {
                            t: 0.3,
                            y: &y,
                            yp: &yp,
                            modes: &modes,
                            discrete: &discrete,
                            fluid: &fluid,
                        };
                        b.zero_crossings(&e, &mut g);
                        for k in 0..nrel {
                            if info.continuous[k] {
                                modes[k] = info.relations[k].holds(g[k]);
                            }
                        }
                    }
                    let mut r = vec![0.0; nv];
                    let e = Eval {
                        t: 0.3,
                        y: &y,
                        yp: &yp,
                        modes: &modes,
                        discrete: &discrete,
                        fluid: &fluid,
                    };
                    b.residual(&e, &mut r);
                    r
                };
                let mut jumps = Vec::new();
                for j in 0..n {
                    let values: Vec<Vec<f64>> = grid.iter().map(|x| r(j, *x)).collect();
                    for i in 0..nv {
                        let change = |k: usize| (values[k + 1][i] - values[k][i]).abs();
                        for k in 1..grid.len() - 2 {
                            let d = change(k);
                            let scale = values[k][i].abs().max(values[k + 1][i].abs());
                            if !d.is_finite()
                                || d <= 1e-12 * scale
                                || d <= 1.5 * change(k - 1).min(change(k + 1))
                            {
                                continue;
                            }
                            // bisect towards the larger change
                            let (mut a, mut c) = (grid[k], grid[k + 1]);
                            let (mut ra, mut rc) = (values[k][i], values[k + 1][i]);
                            loop {
                                let m = 0.5 * (a + c);
                                if m <= a || m >= c {
                                    break;
                                }
                                let rm = r(j, m)[i];
                                if (rm - ra).abs() >= (rc - rm).abs() {
                                    (c, rc) = (m, rm);
                                } else {
                                    (a, ra) = (m, rm);
                                }
                            }
                            if (rc - ra).abs()
                                > 1e-9 * ra.abs().max(rc.abs()).max(f64::MIN_POSITIVE)
                            {
                                jumps.push((i, j, a, rc - ra));
                            }
                        }
                    }
                }
                jumps
            })
            .collect();
        for &(i, j, at, by) in &per_modes[0] {
            let same = |&&(i2, j2, at2, _): &&(usize, usize, f64, f64)| {
                i2 == i && j2 == j && (at2 - at).abs() <= 1e-9 * at.abs().max(1e-300)
            };
            if per_modes[1].iter().any(|x| same(&x)) {
                found.push(format!(
                    "{}: r{i} jumps by {by:e} at slot {j} = {at:e}",
                    info.name
                ));
            }
        }
    }
    found
}

#[test]
fn every_no_event_law_is_continuous_across_its_surface() {
    let mut found = Vec::new();
    for mut b in blocks() {
        found.extend(jumps(b.as_mut()));
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

hydro::component! {
    /// A law declared `no_event` that is not continuous: the checker must see its jump.
    pub Discontinuous {
        nodes { A: Hydraulic, }
        variables { q: 0.0 "m^3/s", }
        branches { q: A.q -> *; }
        equations { q == if no_event(A.p > 1e5) { 1e-3 } else { 0.0 }; }
    }
}

#[test]
fn a_discontinuous_no_event_law_is_caught() {
    let found = jumps(&mut Discontinuous::default());
    assert!(!found.is_empty());
    assert!(
        found[0].contains("jumps by") && found[0].contains("slot 0 = 1e5"),
        "{found:?}"
    );
}

/// The orifice law by hand (errata §0), default parameters and fluid.
fn orifice_flow(p: f64) -> f64 {
    let (area, cd, re_cr, rho, nu) = (1e-4, 0.7, 12.0, 850.0, 1.8e-5);
    let dh = (4.0 * area / std::f64::consts::PI).sqrt();
    let p_cr = rho / 2.0 * (re_cr * nu / (cd * dh)).powi(2);
    if p.abs() >= p_cr {
        cd * area * (2.0 / rho * p.abs()).sqrt() * p.signum()
    } else {
        2.0 * (cd / re_cr.sqrt()).powi(2) * area * dh / (nu * rho) * p
    }
}

#[test]
fn orifice_law_is_continuous_at_the_critical_pressure() {
    let (area, cd, re_cr, rho, nu) = (1e-4, 0.7f64, 12.0f64, 850.0, 1.8e-5);
    let dh = (4.0 * area / std::f64::consts::PI).sqrt();
    let p_cr = rho / 2.0 * (re_cr * nu / (cd * dh)).powi(2);
    assert!(
        (p_cr - 0.3178).abs() < 1e-3,
        "p_cr {p_cr} (errata: about 0.32 Pa)"
    );
    let (below, above) = (orifice_flow(p_cr * (1.0 - 1e-9)), orifice_flow(p_cr));
    assert!((below / above - 1.0).abs() < 1e-6);
    // both give |q| = A·Re_cr·ν/D_H there
    assert!((above / (area * re_cr * nu / dh) - 1.0).abs() < 1e-9);
}

fn orifice_circuit(dp: f64) -> f64 {
    let mut c = Circuit::new();
    let s = c.add("s", Source::new(Signal::Constant(dp)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let o = c.add("orifice", FixedOrifice::default());
    let f = c.add("fluid", CustomHydraulicFluid::default());
    let g = c.add("g", HydraulicReference);
    c.connect_signal(s.Y, src.S);
    c.connect(src.P, o.A);
    c.connect(o.B, g.A);
    c.connect(src.T, g.A);
    c.connect(f.A, o.A);
    let r = common::run(c, 1e-3);
    *r.get("orifice.q").unwrap().last().unwrap()
}

#[test]
fn fixed_orifice_flow_matches_manual_in_both_regimes() {
    for dp in [1e5, 5e6, -2e6] {
        let q = orifice_circuit(dp);
        assert!(
            (q / orifice_flow(dp) - 1.0).abs() < 1e-6,
            "turbulent dp {dp}: {q}"
        );
    }
    // laminar: Re < 12 needs a tiny pressure drop
    let dp = 1e-3;
    let q = orifice_circuit(dp);
    assert!(
        (q / orifice_flow(dp) - 1.0).abs() < 1e-6,
        "laminar: {q} vs {}",
        orifice_flow(dp)
    );
}

#[test]
fn bad_parameters_are_refused_naming_block_and_parameter() {
    let mut c = Circuit::new();
    c.add("orifice", FixedOrifice::default().area(-1.0));
    match c.build() {
        Err(BuildError::Parameters { block, errors }) => {
            assert_eq!(block, "orifice");
            assert_eq!(errors[0].param, "area");
        }
        other => panic!("expected a parameter error, got {:?}", other.err()),
    }
    let mut c = Circuit::new();
    c.add("orifice", FixedOrifice::default().area((1.0, "bar")));
    let e = c.build().err().unwrap().to_string();
    assert!(e.contains("cannot convert `bar` to `m^2`"), "{e}");
    let mut c = Circuit::new();
    c.add(
        "chamber",
        ConstantVolumeChamber::default().spec("By weight"),
    );
    let e = c.build().err().unwrap().to_string();
    assert!(e.contains("`By weight` is not an option"), "{e}");
}

#[test]
fn structural_errors_name_the_blocks() {
    let mut c = Circuit::new();
    let o = c.add("orifice", FixedOrifice::default());
    let g = c.add("g", HydraulicReference);
    c.connect(o.A, g.A);
    assert_eq!(
        c.build().err(),
        Some(BuildError::UnconnectedPort("orifice.B".into()))
    );

    let mut c = Circuit::new();
    let o = c.add("orifice", FixedOrifice::default());
    let g = c.add("g", HydraulicReference);
    c.connect(o.A, g.A);
    c.connect(o.B, g.A);
    assert!(matches!(c.build(), Err(BuildError::NoFluid(_))));

    let mut c = Circuit::new();
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let g = c.add("g", HydraulicReference);
    let f = c.add("fluid", CustomHydraulicFluid::default());
    c.connect(src.P, g.A);
    c.connect(src.T, g.A);
    c.connect(f.A, g.A);
    assert_eq!(
        c.build().err(),
        Some(BuildError::UnconnectedInput("src.S".into()))
    );

    // two pressure sources in parallel: q of each is undetermined structurally? no: p is over-determined
    let mut c = Circuit::new();
    let s = c.add("s", Source::new(Signal::Constant(1.0)));
    let a = c.add("a", IdealHydraulicPressureSource::default());
    let b = c.add("b", IdealHydraulicPressureSource::default());
    let g = c.add("g", HydraulicReference);
    let f = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(s.Y, a.S);
    c.connect_signal(s.Y, b.S);
    c.connect(a.P, b.P);
    c.connect(a.T, g.A);
    c.connect(b.T, g.A);
    c.connect(f.A, a.P);
    assert!(matches!(
        c.build(),
        Err(BuildError::StructurallySingular { .. })
    ));
}

#[test]
fn velocity_source_on_a_mass_is_recognised_as_index_two() {
    let build = |with_mass: bool| {
        let mut c = Circuit::new();
        let s = c.add("s", Source::new(Signal::Constant(1.0)));
        let vs = c.add("vs", IdealTranslationalVelocitySource::default());
        let frame = c.add("frame", MechanicalTranslationalReference);
        c.connect_signal(s.Y, vs.S);
        c.connect(vs.C, frame.R);
        if with_mass {
            let m = c.add("m", Mass::default());
            c.connect(vs.R, m.M);
        } else {
            let d = c.add("d", TranslationalDamper::default());
            c.connect(vs.R, d.R);
            c.connect(d.C, frame.R);
        }
        c.build().unwrap()
    };
    assert!(build(true).high_index());
    assert!(!build(false).high_index());
}

#[test]
fn every_declared_alias_equation_is_a_difference_of_two_slots() {
    let mut seen = 0;
    at_every_block_point(|b, e| {
        let r = residual_at(b, e, e.t, e.y, e.yp);
        for &(eq, a, c) in b.alias_equations() {
            let want = e.y[a as usize] - e.y[c as usize];
            assert_eq!(r[eq as usize], want, "{}: equation {eq}", b.info().name);
        }
    });
    for b in blocks() {
        seen += b.alias_equations().len();
    }
    assert!(seen >= 10, "only {seen} alias equations in the catalog");
}

#[test]
fn every_demo_circuits_iteration_matrix_matches_finite_differences() {
    // the network's assembled matrix dF/dy + cj·dF/dy' (every block's
    // values gathered into the fixed pattern, duplicates added, an
    // index-reduced circuit's differentiated equations and constant
    // entries among them) against central differences of the network's
    // residual, at a point off the start
    let mut nonzero = 0;
    for entry in std::fs::read_dir("models").unwrap() {
        let path = entry.unwrap().path();
        let model = hydro::model::ModelFile::open(&path).unwrap();
        let mut net = model.network().unwrap();
        nonzero +=
            common::assert_matrix_matches_finite_differences(&mut net, &path.display().to_string());
    }
    assert!(nonzero > 500, "{nonzero} non-zero entries checked");
}
