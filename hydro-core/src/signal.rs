//! Signal sources: what Simulink supplies in the manual's demos.
//!
//! A [`Source`] is a block with one physical-signal output `Y` = f(t). Its
//! discontinuity times (step, pulse edges) are published so that the solver
//! stops exactly on them and restarts.

use std::sync::Arc;

use crate::table::{Curve, Extrapolation, Method};

use crate::component::{
    Block, BlockId, Component, ComponentInfo, Eval, Output, ParamError, Priority, SignalInfo,
    TimeDerivatives, VarInfo,
};

/// A time function.
#[derive(Clone)]
pub enum Signal {
    /// Constant value.
    Constant(f64),
    /// `before` until `time`, then `after`.
    Step {
        /// Step time \[s\].
        time: f64,
        /// Initial value.
        before: f64,
        /// Final value.
        after: f64,
    },
    /// `slope·(t − start)` after `start`, plus `offset`.
    Ramp {
        /// Slope.
        slope: f64,
        /// Start time \[s\].
        start: f64,
        /// Initial output.
        offset: f64,
    },
    /// `amplitude·sin(2π·frequency·t + phase) + bias`.
    Sine {
        /// Amplitude.
        amplitude: f64,
        /// Frequency \[Hz\].
        frequency: f64,
        /// Phase \[rad\].
        phase: f64,
        /// Bias.
        bias: f64,
    },
    /// Pulse generator: `amplitude` for `width` percent of each `period`, after `delay`.
    Pulse {
        /// Amplitude.
        amplitude: f64,
        /// Period \[s\].
        period: f64,
        /// Pulse width [% of period].
        width: f64,
        /// Phase delay \[s\].
        delay: f64,
    },
    /// Simulink's Repeating Sequence: (time, value) pairs, linear in between,
    /// repeated with the period of the last time (times start at 0, increasing).
    Repeating {
        /// Breakpoint times \[s\].
        times: Vec<f64>,
        /// Values at the breakpoints.
        values: Vec<f64>,
    },
    /// A time table interpolated by a [`Curve`] (its method and extrapolation).
    Table(Curve),
    /// Any function of time, with its discontinuity times.
    Function(Arc<dyn Fn(f64) -> f64 + Send + Sync>, Vec<f64>),
}

impl std::fmt::Debug for Signal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Signal::Function(_, e) => write!(f, "Function(<closure>, {e:?})"),
            Signal::Repeating { times, values } => write!(f, "Repeating({times:?}, {values:?})"),
            Signal::Table(c) => write!(f, "Table({c:?})"),
            Signal::Constant(c) => write!(f, "Constant({c})"),
            Signal::Step {
                time,
                before,
                after,
            } => write!(f, "Step({time}, {before}, {after})"),
            Signal::Ramp {
                slope,
                start,
                offset,
            } => write!(f, "Ramp({slope}, {start}, {offset})"),
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                bias,
            } => {
                write!(f, "Sine({amplitude}, {frequency}, {phase}, {bias})")
            }
            Signal::Pulse {
                amplitude,
                period,
                width,
                delay,
            } => write!(f, "Pulse({amplitude}, {period}, {width}, {delay})"),
        }
    }
}

impl Signal {
    /// The value at `t`.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Constant(c) => *c,
            Signal::Step {
                time,
                before,
                after,
            } => {
                if t < *time {
                    *before
                } else {
                    *after
                }
            }
            Signal::Ramp {
                slope,
                start,
                offset,
            } => offset + if t > *start { slope * (t - start) } else { 0.0 },
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                bias,
            } => amplitude * (2.0 * std::f64::consts::PI * frequency * t + phase).sin() + bias,
            Signal::Pulse {
                amplitude,
                period,
                width,
                delay,
            } => {
                // the same edge formula as `discontinuities`, so that a restart
                // exactly on an edge sees the value after it
                let k0 = ((t - delay) / period).floor();
                let on = [k0 - 1.0, k0, k0 + 1.0]
                    .into_iter()
                    .filter(|k| *k >= 0.0)
                    .any(|k| {
                        let (start, end) = pulse_edges(*delay, *period, *width, k);
                        start <= t && t < end
                    });
                if on { *amplitude } else { 0.0 }
            }
            Signal::Repeating { times, values } => repeating(times, values, t, 0),
            Signal::Table(c) => c.eval(t, 0),
            Signal::Function(f, _) => f(t),
        }
    }

    /// The time derivative at `t` (what index reduction differentiates a
    /// source with). Steps and pulses are flat between their edges; a ramp
    /// has its slope from its start on; tables and repeating sequences give
    /// the slope of the segment in force (the one after a breakpoint, since
    /// the solver restarts there and integrates forward); a closure is
    /// differentiated by a second-order forward difference (step ∛ε·max(1, |t|)),
    /// forward so that it never straddles a declared discontinuity at t.
    pub fn derivative(&self, t: f64) -> f64 {
        match self {
            Signal::Constant(_) | Signal::Step { .. } | Signal::Pulse { .. } => 0.0,
            Signal::Ramp { slope, start, .. } => {
                if t >= *start {
                    *slope
                } else {
                    0.0
                }
            }
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                ..
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency;
                amplitude * w * (w * t + phase).cos()
            }
            Signal::Repeating { times, values } => repeating(times, values, t, 1),
            Signal::Table(c) => c.eval(t, 1),
            Signal::Function(f, _) => {
                let h = f64::EPSILON.cbrt() * t.abs().max(1.0);
                (-3.0 * f(t) + 4.0 * f(t + h) - f(t + 2.0 * h)) / (2.0 * h)
            }
        }
    }

    /// Checks the signal's own parameters: every number finite, a pulse's
    /// period positive and its width within 0..100 %, a repeating
    /// sequence's times from 0 and increasing.
    pub fn validate(&self) -> Result<(), String> {
        self.check()
            .map_err(|e| format!("{}: {}", e.param, e.message))
    }

    /// [`Signal::validate`], naming the parameter.
    fn check(&self) -> Result<(), ParamError> {
        let bad = |param: &str, message: &str| {
            Err(ParamError {
                param: param.into(),
                message: message.into(),
            })
        };
        let finite = |named: &[(&str, f64)]| match named.iter().find(|(_, v)| !v.is_finite()) {
            Some((param, v)) => bad(param, &format!("must be a finite number, not {v}")),
            None => Ok(()),
        };
        match self {
            Signal::Constant(v) => finite(&[("value", *v)]),
            Signal::Step {
                time,
                before,
                after,
            } => finite(&[("time", *time), ("before", *before), ("after", *after)]),
            Signal::Ramp {
                slope,
                start,
                offset,
            } => finite(&[("slope", *slope), ("start", *start), ("offset", *offset)]),
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                bias,
            } => finite(&[
                ("amplitude", *amplitude),
                ("frequency", *frequency),
                ("phase", *phase),
                ("bias", *bias),
            ]),
            Signal::Pulse {
                amplitude,
                period,
                width,
                delay,
            } => {
                finite(&[
                    ("amplitude", *amplitude),
                    ("period", *period),
                    ("width", *width),
                    ("delay", *delay),
                ])?;
                if *period <= 0.0 {
                    return bad("period", "a pulse needs period > 0");
                }
                if !(0.0..=100.0).contains(width) {
                    return bad("width", "a pulse's width is 0 to 100 % of its period");
                }
                Ok(())
            }
            Signal::Repeating { times, values } => {
                if let Err(e) =
                    Curve::new(times, values, Method::Linear, Extrapolation::FromLastPoint)
                {
                    return bad("times", &e);
                }
                if times[0] != 0.0 {
                    return bad("times", "a repeating sequence's times start at 0");
                }
                Ok(())
            }
            Signal::Table(_) | Signal::Function(..) => Ok(()),
        }
    }

    /// Discontinuity times within (t0, t1].
    pub fn discontinuities(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut v = match self {
            Signal::Step { time, .. } => vec![*time],
            Signal::Ramp { start, .. } => vec![*start],
            Signal::Pulse {
                period,
                width,
                delay,
                ..
            } if *period > 0.0 => {
                let mut v = Vec::new();
                let mut k = ((t0 - delay) / period).floor().max(0.0);
                loop {
                    let (on, off) = pulse_edges(*delay, *period, *width, k);
                    if on > t1 {
                        break;
                    }
                    v.push(on);
                    v.push(off);
                    k += 1.0;
                }
                v
            }
            Signal::Repeating { times, .. } => {
                let period = times[times.len() - 1];
                let mut v = Vec::new();
                let mut base = (t0 / period).floor() * period;
                while base <= t1 {
                    v.extend(times[..times.len() - 1].iter().map(|t| base + t));
                    base += period;
                }
                v
            }
            Signal::Table(c) => c.breakpoints().to_vec(),
            Signal::Function(_, e) => e.clone(),
            _ => vec![],
        };
        v.retain(|t| *t > t0 && *t <= t1);
        v
    }
}

/// A repeating sequence's `order`-th derivative at `t` (linear between its
/// breakpoints, with the period of its last time).
fn repeating(times: &[f64], values: &[f64], t: f64, order: usize) -> f64 {
    let tau = t.rem_euclid(times[times.len() - 1]);
    match Curve::new(times, values, Method::Linear, Extrapolation::FromLastPoint) {
        Ok(c) => c.eval(tau, order),
        Err(_) => f64::NAN,
    }
}

/// Rising and falling edge of pulse `k`.
fn pulse_edges(delay: f64, period: f64, width: f64, k: f64) -> (f64, f64) {
    let on = delay + k * period;
    (on, on + period * width / 100.0)
}

/// A source block: output `Y` = signal(t).
#[derive(Clone, Debug)]
pub struct Source {
    signal: Signal,
}

impl Source {
    /// A source of `signal`.
    pub fn new(signal: Signal) -> Self {
        Source { signal }
    }
}

/// Port handles of a [`Source`].
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct SourcePorts {
    /// The output.
    pub Y: Output,
}

impl crate::network::PortList for SourcePorts {
    fn port_list(&self) -> Vec<(&'static str, crate::network::AnyPort)> {
        vec![("Y", self.Y.into())]
    }
}

static SOURCE_INFO: ComponentInfo = ComponentInfo {
    name: "Source",
    doc: "Signal source: Y = f(t).",
    nodes: &[],
    inputs: &[],
    outputs: &[SignalInfo {
        name: "Y",
        unit: "1",
        var: 0,
        doc: "Output signal.",
    }],
    variables: &[VarInfo {
        name: "Y",
        unit: "1",
        priority: Priority::Low,
        doc: "Output signal.",
    }],
    branches: &[],
    parameters: &[],
    relations: &[],
    continuous: &[],
    discrete: &[],
    uses_fluid: false,
    jac_y: &[(0, 0)],
    jac_yp: &[],
    equations_text: "r0 = Y - f(time)\n  d/d Y = 1.0\ndt r0 = der(Y) - f'(time)\n  d/d der(Y) = 1.0\n",
    dt: TimeDerivatives {
        equations: &[0],
        jac_y: &[],
        jac_yp: &[(0, 0)],
    },
};

impl Block for Source {
    fn info(&self) -> &'static ComponentInfo {
        &SOURCE_INFO
    }
    fn prepare(&mut self) -> Result<(), Vec<ParamError>> {
        self.signal.check().map_err(|e| vec![e])
    }
    fn start(&self, y: &mut [f64]) {
        y[0] = self.signal.value(0.0);
    }
    fn residual(&self, e: &Eval, r: &mut [f64]) {
        r[0] = e.y[0] - self.signal.value(e.t);
    }
    fn jacobian(&self, _e: &Eval, jy: &mut [f64], _jyp: &mut [f64]) {
        jy[0] = 1.0;
    }
    fn zero_crossings(&self, _e: &Eval, _g: &mut [f64]) {}
    fn time_derivative(&self, e: &Eval, r: &mut [f64]) {
        r[0] = e.yp[0] - self.signal.derivative(e.t);
    }
    fn time_derivative_jacobian(&self, _e: &Eval, _jy: &mut [f64], jyp: &mut [f64]) {
        jyp[0] = 1.0;
    }
    fn time_events(&self, t0: f64, t1: f64) -> Vec<f64> {
        self.signal.discontinuities(t0, t1)
    }
}

impl Component for Source {
    type Ports = SourcePorts;
    fn ports(block: BlockId) -> SourcePorts {
        SourcePorts {
            Y: Output { block, var: 0 },
        }
    }
}

/// A pass-through: output `O` = input `I`. Composites use it to hand one
/// signal input to several parts.
#[derive(Clone, Copy, Debug, Default)]
pub struct Pass;

/// Port handles of a [`Pass`].
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct PassPorts {
    /// The input.
    pub I: crate::component::Input,
    /// The output.
    pub O: Output,
}

impl crate::network::PortList for PassPorts {
    fn port_list(&self) -> Vec<(&'static str, crate::network::AnyPort)> {
        vec![("I", self.I.into()), ("O", self.O.into())]
    }
}

/// The input `I` of a one-in, one-out signal block (a [`Pass`], a unit converter).
pub const SISO_INPUTS: &[SignalInfo] = &[SignalInfo {
    name: "I",
    unit: "1",
    var: 0,
    doc: "Input.",
}];

/// The output `O` of a one-in, one-out signal block: its only variable.
pub const SISO_OUTPUTS: &[SignalInfo] = &[SignalInfo {
    name: "O",
    unit: "1",
    var: 0,
    doc: "Output.",
}];

/// The time derivative of a one-in, one-out block's affine law O = a·I + b:
/// O' − a·I' (its Jacobian over dy' is the law's own over dy).
pub const SISO_DT: TimeDerivatives = TimeDerivatives {
    equations: &[0],
    jac_y: &[],
    jac_yp: &[(0, 0), (0, 1)],
};

/// The variable behind [`SISO_OUTPUTS`].
pub const SISO_VARIABLES: &[VarInfo] = &[VarInfo {
    name: "O",
    unit: "1",
    priority: Priority::Low,
    doc: "Output.",
}];

static PASS_INFO: ComponentInfo = ComponentInfo {
    name: "Pass",
    doc: "Signal pass-through: O = I.",
    nodes: &[],
    inputs: SISO_INPUTS,
    outputs: SISO_OUTPUTS,
    variables: SISO_VARIABLES,
    branches: &[],
    parameters: &[],
    relations: &[],
    continuous: &[],
    discrete: &[],
    uses_fluid: false,
    jac_y: &[(0, 0), (0, 1)],
    jac_yp: &[],
    equations_text: "r0 = O - I\n  d/d I = -1.0\n  d/d O = 1.0\ndt r0 = der(O) - der(I)\n  d/d der(I) = -1.0\n  d/d der(O) = 1.0\n",
    dt: SISO_DT,
};

impl Block for Pass {
    fn info(&self) -> &'static ComponentInfo {
        &PASS_INFO
    }
    fn prepare(&mut self) -> Result<(), Vec<ParamError>> {
        Ok(())
    }
    fn start(&self, y: &mut [f64]) {
        y[0] = 0.0;
    }
    fn residual(&self, e: &Eval, r: &mut [f64]) {
        r[0] = e.y[1] - e.y[0];
    }
    fn jacobian(&self, _e: &Eval, jy: &mut [f64], _jyp: &mut [f64]) {
        jy[0] = -1.0;
        jy[1] = 1.0;
    }
    fn zero_crossings(&self, _e: &Eval, _g: &mut [f64]) {}
    fn time_derivative(&self, e: &Eval, r: &mut [f64]) {
        r[0] = e.yp[1] - e.yp[0];
    }
    fn alias_equations(&self) -> &'static [(u32, u32, u32)] {
        // O − I = 0: the network makes output and input one unknown
        &[(0, 1, 0)]
    }
    fn time_derivative_jacobian(&self, e: &Eval, jy: &mut [f64], jyp: &mut [f64]) {
        self.jacobian(e, jyp, jy);
    }
}

impl PassPorts {
    /// The handles of the one-in, one-out signal block `block`.
    pub fn of(block: BlockId) -> PassPorts {
        PassPorts {
            I: crate::component::Input { block, index: 0 },
            O: Output { block, var: 0 },
        }
    }
}

impl Component for Pass {
    type Ports = PassPorts;
    fn ports(block: BlockId) -> PassPorts {
        PassPorts::of(block)
    }
}
