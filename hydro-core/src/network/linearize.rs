//! Linearisation of a circuit at an operating point, from the exact
//! Jacobians the compiler generates.
//!
//! At (t, y, y') the residual F(t, y, y', u) = 0 of the circuit, perturbed
//! by δy, δy' and the inputs δu, gives the descriptor system
//! E·δy' = A·δy + B·δu with E = ∂F/∂y', A = −∂F/∂y, B = −∂F/∂u, and the
//! outputs δz = C·δy (D = 0: outputs are unknowns of the circuit). An input
//! is a signal Source block, its residual Y − u(t) = 0, so ∂F/∂u is −1 on
//! that row. Modes are frozen at the operating point (a switching law is
//! linearised on the side it is on), discrete variables held.
//!
//! The reduced state-space form eliminates the algebraic unknowns (index
//! one), leaving the circuit's states; its eigenvalues are the circuit's
//! modes. Frequency responses solve the descriptor form
//! (jω·E − A)·x = B at each frequency (complex LU), which needs no
//! reduction.

use nalgebra::{DMatrix, DVector};

/// Complex numbers of eigenvalues and frequency responses (nalgebra's).
pub use nalgebra::Complex;

use crate::dae::{DaeSystem, Ida, InitMode, Options};
use crate::plot::{Panel, Series, plot};
use crate::results::Results;

use super::Network;
use super::simulate::initialize;

/// Where a circuit is linearised: time, unknowns, their derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct OperatingPoint {
    /// Time \[s\] (the inputs' values are taken there).
    pub t: f64,
    /// Unknowns, in the network's order ([`Network::names`]).
    pub y: Vec<f64>,
    /// Their time derivatives.
    pub yp: Vec<f64>,
}

impl OperatingPoint {
    /// The steady state of `net` at `t` for its inputs there (y' = 0; the
    /// Solver Configuration's steady-state start). Returns the network back
    /// with the point.
    pub fn steady(net: Network, t: f64) -> Result<(Network, OperatingPoint), String> {
        let y0 = net.start();
        let yp0 = vec![0.0; y0.len()];
        let mut net = net;
        net.set_modes(t, &y0, &yp0);
        let opts = Options {
            constraint_tol: net.settings().constraint_tolerance,
            ..Options::default()
        };
        let mut ida = Ida::new(net, t, &y0, &yp0, opts).map_err(|e| e.to_string())?;
        // the simulation's own start: the modes follow the steady state
        // until they settle
        initialize(&mut ida, InitMode::SteadyState, t + 1.0)
            .map_err(|e| format!("no steady state: {e}"))?;
        let (mut y, mut yp) = (y0, yp0);
        ida.solution_at(t, &mut y, &mut yp);
        yp.iter_mut().for_each(|v| *v = 0.0);
        Ok((ida.into_system(), OperatingPoint { t, y, yp }))
    }

    /// The state of a run at output time `t` (linear between outputs), its
    /// derivatives by differences of the neighbouring outputs.
    pub fn from_results(results: &Results, t: f64) -> Result<OperatingPoint, String> {
        let time = &results.time;
        if time.len() < 2 || !(time[0]..=time[time.len() - 1]).contains(&t) {
            return Err(format!("t = {t:e} s is not within the run's outputs"));
        }
        let k = time.partition_point(|s| *s <= t).clamp(1, time.len() - 1);
        let (t0, t1) = (time[k - 1], time[k]);
        let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
        let (mut y, mut yp) = (Vec::new(), Vec::new());
        for name in results.names() {
            let s = results
                .get(name)
                .ok_or_else(|| format!("no series {name}"))?;
            y.push(s[k - 1] + w * (s[k] - s[k - 1]));
            yp.push(if t1 > t0 {
                (s[k] - s[k - 1]) / (t1 - t0)
            } else {
                0.0
            });
        }
        Ok(OperatingPoint { t, y, yp })
    }
}

/// A linearised circuit: E·x' = A·x + B·u, z = C·x + D·u, in the circuit's
/// unknowns (x = δy), its chosen inputs and outputs.
#[derive(Clone, Debug)]
pub struct Linearization {
    /// ∂F/∂y'.
    pub e: DMatrix<f64>,
    /// −∂F/∂y.
    pub a: DMatrix<f64>,
    /// −∂F/∂u, a column per input.
    pub b: DMatrix<f64>,
    /// A row per output, selecting its unknown.
    pub c: DMatrix<f64>,
    /// Zero: outputs are unknowns.
    pub d: DMatrix<f64>,
    /// Names of the unknowns (the columns of A and E), with their units.
    pub states: Vec<(String, String)>,
    /// The input sources' names.
    pub inputs: Vec<String>,
    /// The outputs' names.
    pub outputs: Vec<String>,
}

/// A frequency response tabulated for a Bode plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Bode {
    /// Frequencies \[Hz\].
    pub frequency: Vec<f64>,
    /// Magnitudes \[dB\].
    pub magnitude_db: Vec<f64>,
    /// Phases \[deg\], unwrapped (continuous through ±180°).
    pub phase_deg: Vec<f64>,
    /// What it is from and to, for titles.
    pub label: String,
}

impl Bode {
    /// CSV: frequency \[Hz\], magnitude \[dB\], phase \[deg\].
    pub fn to_csv(&self) -> String {
        let mut csv = String::from("frequency [Hz],magnitude [dB],phase [deg]\n");
        for k in 0..self.frequency.len() {
            csv += &format!(
                "{},{},{}\n",
                self.frequency[k], self.magnitude_db[k], self.phase_deg[k]
            );
        }
        csv
    }

    /// The two panels, magnitude over phase, against log10 of the
    /// frequency, to `path` (`.svg` gives SVG, anything else PNG).
    pub fn plot(&self, path: &std::path::Path) -> Result<(), String> {
        let logf: Vec<f64> = self.frequency.iter().map(|f| f.log10()).collect();
        let (mag_title, phase_title) = (
            format!("{}: magnitude", self.label),
            format!("{}: phase", self.label),
        );
        plot(
            path,
            &[
                Panel {
                    title: &mag_title,
                    x_label: "log10 frequency [Hz]",
                    y_label: "magnitude [dB]",
                    series: vec![Series::new("|G|", &logf, &self.magnitude_db)],
                },
                Panel {
                    title: &phase_title,
                    x_label: "log10 frequency [Hz]",
                    y_label: "phase [deg]",
                    series: vec![Series::new("arg G", &logf, &self.phase_deg)],
                },
            ],
        )
    }
}

/// One eigenvalue of a linearised circuit.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// The eigenvalue \[1/s\].
    pub value: Complex<f64>,
    /// Natural frequency |λ| \[rad/s\].
    pub natural_frequency: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping: f64,
    /// The states that take part in the mode, most first, with their
    /// participation factors |vᵢ·wᵢ| (v, w its right and left
    /// eigenvectors, normalised to sum 1; independent of the states'
    /// units): those of at least 0.05.
    pub dominant: Vec<(String, f64)>,
}

/// `a` balanced by a diagonal similarity D⁻¹·a·D (Osborne's iteration,
/// scales powers of two, as LAPACK's `gebal`): the states of a circuit
/// span units whose coefficients differ by twenty orders of magnitude (a
/// pipe's 1/L of 4e-8 beside a small chamber's E/V of 1e15), and the QR
/// iteration without balancing turned an LC ladder's imaginary pairs into
/// real ones.
fn balanced(mut a: DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += a[(j, i)].abs();
                r += a[(i, j)].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (s, mut f) = (c + r, 1.0);
            let (mut c2, mut r2) = (c, r);
            while c2 < r2 / 2.0 {
                f *= 2.0;
                c2 *= 2.0;
                r2 /= 2.0;
            }
            while c2 >= r2 * 2.0 {
                f /= 2.0;
                c2 /= 2.0;
                r2 *= 2.0;
            }
            if c2 + r2 < 0.95 * s {
                converged = false;
                for j in 0..n {
                    a[(i, j)] /= f;
                    a[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    a
}

/// Participation factors of the states in eigenvalue `lambda` of `a`:
/// |vᵢ·wᵢ| normalised to sum 1, the right and left eigenvectors v, w by
/// inverse iteration at a shift a little off `lambda`. A similarity by a
/// diagonal (the balancing) leaves them unchanged.
fn participation(a: &DMatrix<f64>, lambda: Complex<f64>) -> Vec<f64> {
    let n = a.nrows();
    let nudge = 1e-9 * lambda.norm().max(1.0);
    let shift = lambda + Complex::new(nudge, nudge);
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0)
            - if i == j {
                shift
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let iterate = |m: DMatrix<Complex<f64>>| {
        let lu = m.lu();
        let mut v = DVector::from_element(n, Complex::new(1.0, 0.0));
        for _ in 0..3 {
            match lu.solve(&v) {
                Some(x) if x.norm() > 0.0 && x.norm().is_finite() => {
                    v = &x / Complex::new(x.norm(), 0.0)
                }
                _ => break,
            }
        }
        v
    };
    let (v, w) = (iterate(m.clone()), iterate(m.transpose()));
    let p: Vec<f64> = (0..n).map(|i| (v[i] * w[i]).norm()).collect();
    let total: f64 = p.iter().sum();
    if total > 0.0 && total.is_finite() {
        p.iter().map(|x| x / total).collect()
    } else {
        vec![0.0; n]
    }
}

/// Linearises `net` at `point`, inputs by Source block name, outputs by
/// unknown name (`block.var`, or an alias such as `chamber.A.p`).
pub fn linearize(
    net: &mut Network,
    point: &OperatingPoint,
    inputs: &[&str],
    outputs: &[&str],
) -> Result<Linearization, String> {
    let n = net.names().len();
    if point.y.len() != n || point.yp.len() != n {
        return Err(format!(
            "the operating point has {} values for {n} unknowns",
            point.y.len()
        ));
    }
    if net.index_reduction().is_some() {
        return Err(
            "the circuit was index-reduced: its inputs' derivatives enter the \
                    equations, which this linearisation does not model"
                .into(),
        );
    }
    net.set_modes(point.t, &point.y, &point.yp);
    let pattern = net.pattern();
    let (mut jy, mut j1) = (vec![0.0; pattern.len()], vec![0.0; pattern.len()]);
    net.jacobian(point.t, &point.y, &point.yp, 0.0, &mut jy);
    net.jacobian(point.t, &point.y, &point.yp, 1.0, &mut j1);
    let (mut e, mut a) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    for (k, &(i, j)) in pattern.iter().enumerate() {
        a[(i, j)] -= jy[k];
        e[(i, j)] += j1[k] - jy[k];
    }
    let mut b = DMatrix::zeros(n, inputs.len());
    for (col, name) in inputs.iter().enumerate() {
        let row = net
            .block_row(name)
            .ok_or_else(|| format!("no block `{name}` to take as an input"))?;
        if !net.is_source(name) {
            return Err(format!("`{name}` is not a signal Source block"));
        }
        b[(row, col)] = 1.0;
    }
    let aliases = net.port_aliases();
    let mut c = DMatrix::zeros(outputs.len(), n);
    for (row, name) in outputs.iter().enumerate() {
        let unknown = match net.names().iter().position(|u| u == name) {
            Some(i) => Some(i),
            None => {
                aliases
                    .iter()
                    .find(|(alias, _)| alias == name)
                    .ok_or_else(|| format!("no unknown `{name}` to take as an output"))?
                    .1
            }
        };
        if let Some(i) = unknown {
            c[(row, i)] = 1.0;
        }
    }
    Ok(Linearization {
        e,
        a,
        b,
        d: DMatrix::zeros(outputs.len(), inputs.len()),
        c,
        states: net
            .names()
            .iter()
            .cloned()
            .zip(net.units().iter().cloned())
            .collect(),
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
    })
}

/// The reduced state-space form x' = A·x + B·u, z = C·x + D·u in the
/// circuit's states (the unknowns whose derivatives appear), the algebraic
/// unknowns eliminated.
#[derive(Clone, Debug)]
pub struct StateSpace {
    /// State matrix.
    pub a: DMatrix<f64>,
    /// Input matrix, a column per input.
    pub b: DMatrix<f64>,
    /// Output matrix, a row per output.
    pub c: DMatrix<f64>,
    /// Feedthrough.
    pub d: DMatrix<f64>,
    /// The states' names and units.
    pub states: Vec<(String, String)>,
}

impl StateSpace {
    /// The response of output `output` to a unit step of input `input` at
    /// t = 0, from rest, at `times` \[s\]: z(t) = C·x(t) + D with
    /// x(t) = ∫₀ᵗ e^(A·s) ds·B, the integral as the upper right block of
    /// the exponential of [[A, B], [0, 0]]·t (Van Loan), so that a
    /// singular A (a free position) needs no special case.
    pub fn step_response(
        &self,
        input: usize,
        output: usize,
        times: &[f64],
    ) -> Result<Vec<f64>, String> {
        let n = self.a.nrows();
        if input >= self.b.ncols() || output >= self.c.nrows() {
            return Err(format!(
                "input {input} or output {output} out of {} inputs and {} outputs",
                self.b.ncols(),
                self.c.nrows()
            ));
        }
        let mut big = DMatrix::zeros(n + 1, n + 1);
        big.view_mut((0, 0), (n, n)).copy_from(&self.a);
        for i in 0..n {
            big[(i, n)] = self.b[(i, input)];
        }
        Ok(times
            .iter()
            .map(|t| {
                let e = (&big * *t).exp();
                (0..n).map(|i| self.c[(output, i)] * e[(i, n)]).sum::<f64>()
                    + self.d[(output, input)]
            })
            .collect())
    }
}

impl Linearization {
    /// The reduced form. With the equations that hold a derivative (the
    /// first rows) and those that do not, the states (the first columns)
    /// and the algebraic unknowns: E₁₁·x₁' = A₁₁·x₁ + A₁₂·x₂ + B₁·u and
    /// 0 = A₂₁·x₁ + A₂₂·x₂ + B₂·u. The algebraic unknowns x₂ are
    /// eliminated through A₂₂ (index one) and E₁₁ inverted; an error says
    /// which step the circuit's structure does not allow.
    pub fn reduced(&self) -> Result<StateSpace, String> {
        let n = self.a.nrows();
        let rows_d: Vec<usize> = (0..n)
            .filter(|&i| self.e.row(i).iter().any(|v| *v != 0.0))
            .collect();
        let cols_d: Vec<usize> = (0..n)
            .filter(|&j| self.e.column(j).iter().any(|v| *v != 0.0))
            .collect();
        if rows_d.len() != cols_d.len() {
            return Err(format!(
                "{} equations hold the derivatives of {} unknowns: no state-space form",
                rows_d.len(),
                cols_d.len()
            ));
        }
        let rows_a: Vec<usize> = (0..n).filter(|i| !rows_d.contains(i)).collect();
        let cols_a: Vec<usize> = (0..n).filter(|j| !cols_d.contains(j)).collect();
        let pick = |m: &DMatrix<f64>, rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
        };
        let all_in: Vec<usize> = (0..self.b.ncols()).collect();
        let all_out: Vec<usize> = (0..self.c.nrows()).collect();
        let (a11, a12) = (
            pick(&self.a, &rows_d, &cols_d),
            pick(&self.a, &rows_d, &cols_a),
        );
        let (a21, a22) = (
            pick(&self.a, &rows_a, &cols_d),
            pick(&self.a, &rows_a, &cols_a),
        );
        let (b1, b2) = (
            pick(&self.b, &rows_d, &all_in),
            pick(&self.b, &rows_a, &all_in),
        );
        let (c1, c2) = (
            pick(&self.c, &all_out, &cols_d),
            pick(&self.c, &all_out, &cols_a),
        );
        let e11 = pick(&self.e, &rows_d, &cols_d);
        // x₂ = −A₂₂⁻¹·(A₂₁·x₁ + B₂·u)
        let lu22 = a22.lu();
        let (s21, s2b) = match (lu22.solve(&a21), lu22.solve(&b2)) {
            (Some(x), Some(y)) if !cols_a.is_empty() => (x, y),
            _ if cols_a.is_empty() => (
                DMatrix::zeros(0, cols_d.len()),
                DMatrix::zeros(0, all_in.len()),
            ),
            _ => {
                return Err(
                    "the algebraic equations do not determine the algebraic unknowns \
                             at this point (index above one)"
                        .into(),
                );
            }
        };
        let lu11 = e11.lu();
        let (Some(a), Some(b)) = (
            lu11.solve(&(&a11 - &a12 * &s21)),
            lu11.solve(&(&b1 - &a12 * &s2b)),
        ) else {
            return Err("the derivatives' coefficients are singular at this point".into());
        };
        Ok(StateSpace {
            a,
            b,
            c: &c1 - &c2 * &s21,
            d: -(&c2 * &s2b),
            states: cols_d.iter().map(|&j| self.states[j].clone()).collect(),
        })
    }

    /// The eigenvalues of the reduced form, slowest first, with natural
    /// frequencies and damping ratios.
    pub fn modes(&self) -> Result<Vec<Mode>, String> {
        let ss = self.reduced()?;
        let ab = balanced(ss.a);
        let mut modes: Vec<Mode> = ab
            .complex_eigenvalues()
            .iter()
            .map(|&value| {
                let w = value.norm();
                let parts = participation(&ab, value);
                let mut dominant: Vec<(String, f64)> = parts
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| **p >= 0.05)
                    .map(|(i, p)| (ss.states[i].0.clone(), *p))
                    .collect();
                dominant.sort_by(|x, y| y.1.total_cmp(&x.1));
                Mode {
                    value,
                    natural_frequency: w,
                    damping: if w > 0.0 { -value.re / w } else { 1.0 },
                    dominant,
                }
            })
            .collect();
        modes.sort_by(|x, y| x.natural_frequency.total_cmp(&y.natural_frequency));
        Ok(modes)
    }

    /// The Bode diagram from input `input` to output `output` at the
    /// frequencies `hz` \[Hz\].
    pub fn bode(&self, input: usize, output: usize, hz: &[f64]) -> Result<Bode, String> {
        let omegas: Vec<f64> = hz.iter().map(|f| 2.0 * std::f64::consts::PI * f).collect();
        let g = self.frequency_response(input, output, &omegas)?;
        let mut phase_deg: Vec<f64> = Vec::with_capacity(g.len());
        for z in &g {
            let mut p = z.arg().to_degrees();
            if let Some(last) = phase_deg.last() {
                p += 360.0 * ((last - p) / 360.0).round();
            }
            phase_deg.push(p);
        }
        Ok(Bode {
            frequency: hz.to_vec(),
            magnitude_db: g.iter().map(|z| 20.0 * z.norm().log10()).collect(),
            phase_deg,
            label: format!("{} to {}", self.inputs[input], self.outputs[output]),
        })
    }

    /// The frequency response from input `input` to output `output` at the
    /// angular frequencies `omegas` \[rad/s\]: C·(jωE − A)⁻¹·B.
    pub fn frequency_response(
        &self,
        input: usize,
        output: usize,
        omegas: &[f64],
    ) -> Result<Vec<Complex<f64>>, String> {
        if input >= self.b.ncols() || output >= self.c.nrows() {
            return Err(format!(
                "input {input} or output {output} out of {} inputs and {} outputs",
                self.b.ncols(),
                self.c.nrows()
            ));
        }
        let n = self.a.nrows();
        let b: DVector<Complex<f64>> = self.b.column(input).map(|v| Complex::new(v, 0.0));
        omegas
            .iter()
            .map(|w| {
                let m = DMatrix::from_fn(n, n, |i, j| {
                    Complex::new(-self.a[(i, j)], w * self.e[(i, j)])
                });
                let x = m
                    .lu()
                    .solve(&b)
                    .ok_or_else(|| format!("jωE − A is singular at ω = {w:e} rad/s"))?;
                Ok((0..n).map(|j| x[j] * self.c[(output, j)]).sum())
            })
            .collect()
    }
}
