//! Signal sources of circuit files: Simulink's sources with their defaults.

use hydro_core::param::{Quantity, Values, nearest};
use hydro_core::signal::Signal;
use hydro_core::table::{Curve, Extrapolation, Method};
use hydro_units::default_registry;

use super::Param;

/// How a value of a signal is read: in a fixed unit, or in any unit (SI of its own).
#[derive(Clone, Copy, Debug)]
enum In {
    Unit(&'static str),
    Any,
}

/// One kind of signal source: its values with their units and Simulink's defaults.
#[derive(Debug)]
pub(super) struct Kind {
    name: &'static str,
    values: &'static [(&'static str, In, f64)],
}

/// The signal kinds of a circuit file (`repeating` has two vectors, `times` and `values`).
pub(super) const KINDS: &[Kind] = &[
    Kind {
        name: "constant",
        values: &[("value", In::Any, 1.0)],
    },
    Kind {
        name: "step",
        values: &[
            ("time", In::Unit("s"), 1.0),
            ("before", In::Any, 0.0),
            ("after", In::Any, 1.0),
        ],
    },
    Kind {
        name: "ramp",
        values: &[
            ("slope", In::Any, 1.0),
            ("start", In::Unit("s"), 0.0),
            ("offset", In::Any, 0.0),
        ],
    },
    Kind {
        name: "sine",
        values: &[
            ("amplitude", In::Any, 1.0),
            ("frequency", In::Unit("Hz"), 1.0),
            ("phase", In::Unit("rad"), 0.0),
            ("bias", In::Any, 0.0),
        ],
    },
    Kind {
        name: "pulse",
        values: &[
            ("amplitude", In::Any, 1.0),
            ("period", In::Unit("s"), 10.0),
            ("width", In::Unit("1"), 5.0),
            ("delay", In::Unit("s"), 0.0),
        ],
    },
    Kind {
        name: "repeating",
        values: &[],
    },
    Kind {
        name: "table",
        values: &[],
    },
];

/// The keys of the kinds that take vectors (and options) instead of scalars.
fn vector_keys(kind: &str) -> Option<&'static [&'static str]> {
    match kind {
        "repeating" => Some(&["times", "values"]),
        "table" => Some(&["times", "values", "method", "extrapolation"]),
        _ => None,
    }
}

/// The kind named `name` (any case).
pub(super) fn kind(name: &str) -> Result<&'static Kind, String> {
    KINDS
        .iter()
        .find(|k| k.name.eq_ignore_ascii_case(name))
        .ok_or_else(|| {
            let names: Vec<&str> = KINDS.iter().map(|k| k.name).collect();
            match nearest(name, names.iter().copied()) {
                Some(n) => format!("no signal kind `{name}`; did you mean `{n}`?"),
                None => format!("no signal kind `{name}`; kinds are {}", names.join(", ")),
            }
        })
}

/// Values in `unit` (none: already SI) to the SI of that unit's own
/// dimension: a signal has no dimension of its own.
fn own_si(values: &[f64], unit: Option<&str>) -> Result<Vec<f64>, String> {
    match unit {
        None => Ok(values.to_vec()),
        Some(u) => {
            let unit = default_registry().parse(u).map_err(|e| e.to_string())?;
            Ok(values.iter().map(|x| unit.to_si(*x)).collect())
        }
    }
}

fn si(q: &Quantity, unit: In) -> Result<f64, String> {
    match unit {
        In::Unit(u) => q.to_si(u),
        In::Any => own_si(&[q.value], q.unit.as_deref()).map(|v| v[0]),
    }
}

fn vector(v: &Values) -> Result<Vec<f64>, String> {
    own_si(&v.values, v.unit.as_deref())
}

impl Kind {
    /// The signal with `params`; an error names the parameter (its index
    /// in `params`, or `usize::MAX` for the block as a whole).
    pub(super) fn signal(&self, params: &[Param]) -> Result<Signal, (usize, String)> {
        let names: Vec<&str> = match vector_keys(self.name) {
            Some(keys) => keys.to_vec(),
            None => self.values.iter().map(|v| v.0).collect(),
        };
        for (k, p) in params.iter().enumerate() {
            if !names.contains(&p.name.as_str()) {
                let near = nearest(&p.name, names.iter().copied())
                    .map(|n| format!("; did you mean `{n}`?"))
                    .unwrap_or_else(|| format!("; it has {}", names.join(", ")));
                return Err((
                    k,
                    format!("a {} signal has no `{}`{near}", self.name, p.name),
                ));
            }
        }
        let find = |n: &str| params.iter().position(|p| p.name == n);
        let vec_of = |n: &str, default: [f64; 2]| match find(n) {
            None => Ok(default.to_vec()),
            Some(k) => params[k]
                .value
                .vector()
                .and_then(|v| vector(&v))
                .map_err(|m| (k, format!("`{n}`: {m}"))),
        };
        let option = |n: &str, options: &[&'static str]| match find(n) {
            None => Ok(0),
            Some(k) => params[k]
                .value
                .option(options)
                .map_err(|m| (k, format!("`{n}`: {m}"))),
        };
        match self.name {
            "repeating" => {
                return Ok(Signal::Repeating {
                    times: vec_of("times", [0.0, 2.0])?,
                    values: vec_of("values", [0.0, 2.0])?,
                });
            }
            "table" => {
                // the PS Lookup Table's options and defaults
                let method = [Method::Linear, Method::Cubic, Method::Spline]
                    [option("method", &["Linear", "Cubic", "Spline"])?];
                let extrapolation = [
                    Extrapolation::FromLastTwoPoints,
                    Extrapolation::FromLastPoint,
                ][option("extrapolation", &["From last 2 points", "From last point"])?];
                let (x, y) = (vec_of("times", [0.0, 1.0])?, vec_of("values", [0.0, 1.0])?);
                return Curve::new(&x, &y, method, extrapolation)
                    .map(Signal::Table)
                    .map_err(|m| (find("times").unwrap_or(usize::MAX), m));
            }
            _ => {}
        }
        let mut v = [0.0; 4];
        for (slot, (n, unit, default)) in v.iter_mut().zip(self.values) {
            *slot = match find(n) {
                None => *default,
                Some(k) => params[k]
                    .value
                    .scalar()
                    .and_then(|q| si(&q, *unit))
                    .map_err(|m| (k, format!("`{n}`: {m}")))?,
            };
        }
        Ok(match self.name {
            "constant" => Signal::Constant(v[0]),
            "step" => Signal::Step {
                time: v[0],
                before: v[1],
                after: v[2],
            },
            "ramp" => Signal::Ramp {
                slope: v[0],
                start: v[1],
                offset: v[2],
            },
            "sine" => Signal::Sine {
                amplitude: v[0],
                frequency: v[1],
                phase: v[2],
                bias: v[3],
            },
            _ => Signal::Pulse {
                amplitude: v[0],
                period: v[1],
                width: v[2],
                delay: v[3],
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hydro_core::param::Value;

    fn param(name: &str, text: &str) -> Param {
        Param {
            name: name.into(),
            key: 0..0,
            span: 0..0,
            value: Value::Text(text.into()),
        }
    }

    #[test]
    fn a_step_takes_units_and_simulink_defaults() {
        let s = kind("Step")
            .unwrap()
            .signal(&[param("after", "50 bar"), param("time", "10 ms")])
            .unwrap();
        match s {
            Signal::Step {
                time,
                before,
                after,
            } => {
                assert!((time - 0.01).abs() < 1e-15);
                assert_eq!(before, 0.0);
                assert!((after - 5e6).abs() < 1e-6);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_wrong_name_gets_the_nearest() {
        let e = kind("step")
            .unwrap()
            .signal(&[param("aftr", "1")])
            .unwrap_err();
        assert!(e.1.contains("did you mean `after`"), "{}", e.1);
        assert!(kind("sinus").unwrap_err().contains("`sine`"));
    }
}
